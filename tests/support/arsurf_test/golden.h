// Golden-image comparison (after Filament's libs/imagediff and VTK's vtkTesting): a pixel matches when every channel
// is within a tolerance; an image matches when the share of failing pixels is within a budget; a size mismatch
// fails at once. Goldens live in screenshots/golden/<suite>/<name>.png and change only through the update-goldens
// target (ARSURF_UPDATE_GOLDENS=1), so every change to them is reviewed in the diff.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "arsurf/core/image.h"
#include "arsurf/render/image_diff.h"

namespace arsurf::test {

// The comparison is the product's own (render/image_diff.h), which `arsurf render --expect` uses too.
using GoldenTolerance = render::ImageTolerance;
using render::ImageDiff;
using render::compareImages;

// screenshots/golden/<suite>/<name>.png in the source tree.
std::filesystem::path goldenPath(const std::string& suite, const std::string& name);

// Compares `actual` with its golden. On failure (or a missing golden) writes actual/expected/diff PNGs under
// <build>/golden-failures/<suite>/ and says where, with the numbers. With ARSURF_UPDATE_GOLDENS=1 it writes the
// golden instead and succeeds.
::testing::AssertionResult matchesGolden(const core::Image& actual, const std::string& suite, const std::string& name,
                                         GoldenTolerance tolerance = {});

}  // namespace arsurf::test
