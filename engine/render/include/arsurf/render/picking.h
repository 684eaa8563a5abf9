// Picking: which point of the cloud is under a pixel — for hovering and clicking surfaces in the viewer. GL-free.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/render/camera.h"

namespace arsurf::render {

// The index of the valid point nearest the eye among those that project within `radiusPx` of pixel (x, y) (from
// the top-left corner of a width × height view), or nothing. O(points); a few milliseconds for a 640×480 frame.
std::optional<std::uint32_t> pickPoint(const core::Cloud& cloud, const Camera& camera, int width, int height,
                                       float x, float y, float radiusPx = 4.0f);

// The indices of the valid points that project inside the pixel rectangle [x0, x1] × [y0, y1] (any corner order)
// of a width × height view, hidden ones included (a box selection cuts through the volume it spans).
std::vector<std::uint32_t> pointsInRect(const core::Cloud& cloud, const Camera& camera, int width, int height,
                                        float x0, float y0, float x1, float y1);

}  // namespace arsurf::render
