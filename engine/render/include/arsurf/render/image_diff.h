// Comparing two pictures as golden-image tests do (after Filament's libs/imagediff and VTK's vtkTesting): a pixel
// matches when every channel is within a tolerance; a picture matches when the share of failing pixels is within a
// budget; pictures of different sizes never match. The project's golden tests and `arsurf render --expect` use the
// same comparison with the same defaults.
#pragma once

#include <cstddef>

#include "arsurf/core/image.h"

namespace arsurf::render {

struct ImageTolerance {
  int channel = 8;              // max |actual − expected| per 8-bit channel for a matching pixel
  double failingShare = 0.002;  // max share of failing pixels (0.2 %)
};

struct ImageDiff {
  bool sizeMismatch = false;
  std::size_t failing = 0, total = 0;
  int maxDelta = 0;   // the largest channel difference seen
  core::Image diff;   // failing pixels red over a dimmed copy of the expected image
  double share() const { return total ? static_cast<double>(failing) / static_cast<double>(total) : 1.0; }
  bool matches(const ImageTolerance& t) const { return !sizeMismatch && share() <= t.failingShare; }
};

ImageDiff compareImages(const core::Image& actual, const core::Image& expected, int channelTolerance);

}  // namespace arsurf::render
