// Picking by projecting every valid point: exact, GL-free, and fast enough per mouse move.
#include "arsurf/render/picking.h"

#include <Eigen/Geometry>
#include <limits>

namespace arsurf::render {

std::optional<std::uint32_t> pickPoint(const core::Cloud& cloud, const Camera& camera, int width, int height,
                                       float x, float y, float radiusPx) {
  if (width <= 0 || height <= 0) return std::nullopt;
  const Eigen::Matrix4f vp =
      camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view();
  const float r2 = radiusPx * radiusPx;
  float bestDepth = std::numeric_limits<float>::max();
  std::optional<std::uint32_t> best;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector4f c = vp * cloud.positions[i].homogeneous();
    if (c.w() <= 0.0f) continue;  // behind the eye
    const float px = (c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(width);
    const float py = (0.5f - c.y() / c.w() * 0.5f) * static_cast<float>(height);
    const float dx = px - x, dy = py - y;
    if (dx * dx + dy * dy > r2) continue;
    if (c.w() < bestDepth) {  // w is the distance along the view axis
      bestDepth = c.w();
      best = static_cast<std::uint32_t>(i);
    }
  }
  return best;
}

}  // namespace arsurf::render
