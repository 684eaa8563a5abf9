// Colours of the views: a stable colour per label and per supervoxel, and the curvature colour map.
#pragma once

#include <cstdint>

#include "arsurf/core/cloud.h"
#include "arsurf/core/surface.h"

namespace arsurf::render {

// Grey for points that belong to no surface (noise, or not yet detected).
inline constexpr core::Rgb kUnlabelledColor{115, 115, 115};

// The colour of surface `id` (1..N): a function of the id alone, so a label keeps its colour between runs and
// between the window, the command line and the goldens. Hues step by the golden angle in OKLCH (perceptually even
// lightness and chroma), lightness alternating in three steps, so neighbouring ids differ clearly. id 0 is grey.
core::Rgb labelColor(std::uint32_t id);

// The colour of a surface: labelColor of its stable key (its id when the key is unset).
inline core::Rgb surfaceColor(const core::Surface& s) { return labelColor(s.key ? s.key : s.id); }

// The colour of supervoxel `index`: the same scheme at a different phase, so supervoxels and surfaces do not look
// alike.
core::Rgb supervoxelColor(std::uint32_t index);

// The curvature colour map at t in [0, 1] (clamped): reversed viridis, so lighter = flatter (paper Fig. 5C):
// t = 0 (flat) is viridis' light yellow, t = 1 (most curved) its dark violet. Lightness falls monotonically.
core::Rgb curvatureColor(float t);

// sRGB relative luminance in [0, 1] (for tests and for picking legible text colours).
float luminance(core::Rgb c);

}  // namespace arsurf::render
