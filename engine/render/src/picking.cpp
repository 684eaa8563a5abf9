// Picking by projecting every valid point: exact, GL-free, and fast enough per mouse move.
#include "arsurf/render/picking.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace arsurf::render {

namespace {
// Calls f(index, pixel x, pixel y, depth) for every valid point in front of the eye.
template <class F>
void project(const core::Cloud& cloud, const Camera& camera, int width, int height, F&& f) {
  const Eigen::Matrix4f vp =
      camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector4f c = vp * cloud.positions[i].homogeneous();
    if (c.w() <= 0.0f) continue;  // behind the eye
    f(static_cast<std::uint32_t>(i), (c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(width),
      (0.5f - c.y() / c.w() * 0.5f) * static_cast<float>(height), c.w());  // w: the distance along the view axis
  }
}
}  // namespace

std::vector<std::uint32_t> pointsInRect(const core::Cloud& cloud, const Camera& camera, int width, int height,
                                        float x0, float y0, float x1, float y1) {
  std::vector<std::uint32_t> out;
  if (width <= 0 || height <= 0) return out;
  const float lx = std::min(x0, x1), hx = std::max(x0, x1), ly = std::min(y0, y1), hy = std::max(y0, y1);
  project(cloud, camera, width, height, [&](std::uint32_t i, float px, float py, float) {
    if (px >= lx && px <= hx && py >= ly && py <= hy) out.push_back(i);
  });
  return out;
}

std::optional<std::uint32_t> pickPoint(const core::Cloud& cloud, const Camera& camera, int width, int height,
                                       float x, float y, float radiusPx) {
  if (width <= 0 || height <= 0) return std::nullopt;
  const float r2 = radiusPx * radiusPx;
  float bestDepth = std::numeric_limits<float>::max();
  std::optional<std::uint32_t> best;
  project(cloud, camera, width, height, [&](std::uint32_t i, float px, float py, float depth) {
    const float dx = px - x, dy = py - y;
    if (dx * dx + dy * dy <= r2 && depth < bestDepth) bestDepth = depth, best = i;
  });
  return best;
}

}  // namespace arsurf::render
