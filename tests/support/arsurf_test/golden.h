// Golden-image comparison (after Filament's libs/imagediff and VTK's vtkTesting): a pixel matches when every channel
// is within a tolerance; an image matches when the share of failing pixels is within a budget; a size mismatch
// fails at once. Goldens live in screenshots/golden/<suite>/<name>.png and change only through the update-goldens
// target (ARSURF_UPDATE_GOLDENS=1), so every change to them is reviewed in the diff.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "arsurf/core/image.h"

namespace arsurf::test {

struct GoldenTolerance {
  int channel = 8;               // max |actual − expected| per 8-bit channel for a matching pixel
  double failingShare = 0.002;   // max share of failing pixels (0.2 %)
};

struct ImageDiff {
  bool sizeMismatch = false;
  std::size_t failing = 0, total = 0;
  int maxDelta = 0;   // the largest channel difference seen
  core::Image diff;   // failing pixels red over a dimmed copy of the expected image
  double share() const { return total ? static_cast<double>(failing) / static_cast<double>(total) : 1.0; }
};

ImageDiff compareImages(const core::Image& actual, const core::Image& expected, int channelTolerance);

// screenshots/golden/<suite>/<name>.png in the source tree.
std::filesystem::path goldenPath(const std::string& suite, const std::string& name);

// Compares `actual` with its golden. On failure (or a missing golden) writes actual/expected/diff PNGs under
// <build>/golden-failures/<suite>/ and says where, with the numbers. With ARSURF_UPDATE_GOLDENS=1 it writes the
// golden instead and succeeds.
::testing::AssertionResult matchesGolden(const core::Image& actual, const std::string& suite, const std::string& name,
                                         GoldenTolerance tolerance = {});

}  // namespace arsurf::test
