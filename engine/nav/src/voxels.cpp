#include "arsurf/nav/voxels.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "arsurf/nav/szudzik.h"

namespace arsurf::nav {

std::optional<std::uint32_t> VoxelGrid::find(const Eigen::Vector3i& c) const {
  if (!inSzudzikRange(c.x(), c.y(), c.z())) return std::nullopt;
  const auto it = index.find(szudzik3(c));
  if (it == index.end()) return std::nullopt;
  return it->second;
}

Eigen::Vector3i VoxelGrid::coordOf(const Eigen::Vector3f& p) const {
  const Eigen::Vector3f q = toGrid * p / sizeM;
  return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
          static_cast<int>(std::floor(q.z()))};
}

Eigen::Vector3f VoxelGrid::centre(const Eigen::Vector3i& c) const {
  return toGrid.transpose() * ((c.cast<float>() + Eigen::Vector3f::Constant(0.5f)) * sizeM);
}

Eigen::Matrix3f rotationTaking(const Eigen::Vector3f& up) {
  return Eigen::Quaternionf::FromTwoVectors(up.normalized(), Eigen::Vector3f::UnitZ()).toRotationMatrix();
}

core::Result<VoxelGrid> voxelize(const core::Cloud& cloud, float sizeM, const Eigen::Matrix3f& toGrid) {
  if (!(sizeM > 0.0f) || !std::isfinite(sizeM))
    return core::Error{"voxel size must be a positive number of metres, got " + std::to_string(sizeM)};
  VoxelGrid g;
  g.sizeM = sizeM;
  g.toGrid = toGrid;
  // Key every valid point, then group the points by key (a sort: one pass, no per-voxel allocation).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(cloud.size());
  const double limit = static_cast<double>(kSzudzikMaxCoord);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector3f q = toGrid * cloud.positions[i] / sizeM;
    const Eigen::Vector3d f(std::floor(double(q.x())), std::floor(double(q.y())), std::floor(double(q.z())));
    if (!(f.cwiseAbs().maxCoeff() <= limit))
      return core::Error{"point " + std::to_string(i) + " is too far from the origin for " + std::to_string(sizeM) +
                         " m voxels: voxel coordinates are exact within ±" + std::to_string(kSzudzikMaxCoord)};
    keyed.emplace_back(szudzik3(std::int64_t(f.x()), std::int64_t(f.y()), std::int64_t(f.z())),
                       static_cast<std::uint32_t>(i));
  }
  if (keyed.empty()) return core::Error{"the cloud has no valid point to voxelize"};
  std::sort(keyed.begin(), keyed.end());
  g.points.reserve(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) {
      const auto c = unszudzik3(keyed[k].first);
      g.index.emplace(keyed[k].first, static_cast<std::uint32_t>(g.coords.size()));
      g.coords.emplace_back(static_cast<int>(c.x()), static_cast<int>(c.y()), static_cast<int>(c.z()));
      g.start.push_back(static_cast<std::uint32_t>(k));
    }
    g.points.push_back(keyed[k].second);
  }
  g.start.push_back(static_cast<std::uint32_t>(keyed.size()));
  return g;
}

}  // namespace arsurf::nav
