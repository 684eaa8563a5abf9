// The golden-image comparison (image_diff.h).
#include "arsurf/render/image_diff.h"

#include <algorithm>
#include <cstdlib>

namespace arsurf::render {

ImageDiff compareImages(const core::Image& actual, const core::Image& expected, int channelTolerance) {
  ImageDiff d;
  if (actual.width != expected.width || actual.height != expected.height) {
    d.sizeMismatch = true;
    return d;
  }
  d.total = std::size_t(actual.width) * actual.height;
  d.diff = core::Image(actual.width, actual.height);
  for (std::size_t p = 0; p < d.total; ++p) {
    const std::uint8_t* a = actual.rgba.data() + 4 * p;
    const std::uint8_t* e = expected.rgba.data() + 4 * p;
    int delta = 0;
    for (int c = 0; c < 4; ++c) delta = std::max(delta, std::abs(int(a[c]) - int(e[c])));
    d.maxDelta = std::max(d.maxDelta, delta);
    std::uint8_t* o = d.diff.rgba.data() + 4 * p;
    if (delta > channelTolerance) {
      ++d.failing;
      o[0] = 255, o[1] = 0, o[2] = 0;
    } else {
      for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(e[c] / 4);
    }
    o[3] = 255;
  }
  return d;
}

}  // namespace arsurf::render
