// Golden-image comparison and the failure artefacts.
#include "arsurf_test/golden.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "arsurf/io/png.h"

namespace arsurf::test {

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

std::filesystem::path goldenPath(const std::string& suite, const std::string& name) {
  return std::filesystem::path(ARSURF_SOURCE_DIR) / "screenshots" / "golden" / suite / (name + ".png");
}

::testing::AssertionResult matchesGolden(const core::Image& actual, const std::string& suite, const std::string& name,
                                         GoldenTolerance tolerance) {
  const auto golden = goldenPath(suite, name);
  const char* update = std::getenv("ARSURF_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    if (auto s = io::writePng(golden, actual); !s) return ::testing::AssertionFailure() << s.error().message;
    std::printf("updated golden %s\n", golden.string().c_str());
    return ::testing::AssertionSuccess();
  }
  const auto outDir = std::filesystem::path(ARSURF_BINARY_DIR) / "golden-failures" / suite;
  std::filesystem::create_directories(outDir);
  const auto actualPath = outDir / (name + ".actual.png");
  auto expected = io::readPng(golden);
  if (!expected) {
    (void)io::writePng(actualPath, actual);
    return ::testing::AssertionFailure() << "golden " << golden << " is missing or unreadable ("
                                         << expected.error().message << "); the actual image is " << actualPath
                                         << " — review it, then run `cmake --build build --target update-goldens`";
  }
  const ImageDiff d = compareImages(actual, expected.value(), tolerance.channel);
  if (!d.sizeMismatch && d.share() <= tolerance.failingShare) return ::testing::AssertionSuccess();
  (void)io::writePng(actualPath, actual);
  const auto expectedPath = outDir / (name + ".expected.png"), diffPath = outDir / (name + ".diff.png");
  (void)io::writePng(expectedPath, expected.value());
  std::ostringstream m;
  if (d.sizeMismatch) {
    m << name << ": size " << actual.width << "x" << actual.height << " but the golden is " << expected->width << "x"
      << expected->height;
  } else {
    (void)io::writePng(diffPath, d.diff);
    m << name << ": " << d.failing << " of " << d.total << " pixels (" << 100.0 * d.share() << " %) differ by more than "
      << tolerance.channel << " (budget " << 100.0 * tolerance.failingShare << " %, largest difference "
      << d.maxDelta << "); diff " << diffPath;
  }
  m << "; actual " << actualPath << ", expected " << expectedPath;
  return ::testing::AssertionFailure() << m.str();
}

}  // namespace arsurf::test
