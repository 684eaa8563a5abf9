#include "arsurf/nav/display.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace arsurf::nav {

core::Model walkableTiles(const NavMap& map, const std::vector<std::uint8_t>& hidden, const Eigen::Vector4f& color,
                          float fill, float liftM) {
  core::Model m;
  m.name = "walkable";
  m.materials.push_back({color, -1, true});
  core::MeshPart part;
  part.material = 0;
  const Eigen::Matrix3f toCloud = map.grid.toGrid.transpose();
  const Eigen::Vector3f ax = toCloud.col(0), ay = toCloud.col(1), up = toCloud.col(2);
  const float half = 0.5f * fill * map.grid.sizeM;
  for (std::size_t n = 0; n < map.graph.nodes(); ++n) {
    if (!hidden.empty() && hidden[n]) continue;
    const Eigen::Vector3f c = map.graph.position[n] + liftM * up;
    const auto base = static_cast<std::uint32_t>(part.positions.size());
    part.positions.push_back(c - half * ax - half * ay);
    part.positions.push_back(c + half * ax - half * ay);
    part.positions.push_back(c + half * ax + half * ay);
    part.positions.push_back(c - half * ax + half * ay);
    for (int k = 0; k < 4; ++k) part.normals.push_back(up);
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) part.indices.push_back(base + i);
  }
  m.parts.push_back(std::move(part));
  return m;
}

std::vector<Eigen::Vector3f> pathPoints(const NavMap& map, const Path& path, float liftM) {
  std::vector<Eigen::Vector3f> out;
  for (std::uint32_t n : path.nodes) out.push_back(map.graph.position[n] + liftM * map.up.direction);
  return out;
}

Eigen::Matrix4f obstaclePose(const core::Model& tower, const Obstacle& o, const Eigen::Vector3f& up) {
  const auto [lo, hi] = core::modelBounds(tower);
  const float across = std::max({hi.x() - lo.x(), hi.z() - lo.z(), 1e-6f});
  const float s = 2.0f * o.radiusM / across;
  // Model +Y onto up, the base (its lowest point) on the obstacle's base, its X/Z centre on the axis.
  const Eigen::Matrix3f r =
      Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitY(), up.normalized()).toRotationMatrix();
  const Eigen::Vector3f centre(0.5f * (lo.x() + hi.x()), lo.y(), 0.5f * (lo.z() + hi.z()));
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = s * r;
  m.block<3, 1>(0, 3) = o.base - s * (r * centre);
  return m;
}

}  // namespace arsurf::nav
