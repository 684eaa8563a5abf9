#include "arsurf/nav/voxels.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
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
  // Key every valid point and give each new key the next voxel id. Neighbouring points (pixels of a row, points of
  // a scan line) mostly share a voxel, so the hash is consulted only when the key changes. Then group the points by
  // voxel with a counting sort: two passes, no per-voxel allocation.
  std::vector<std::uint32_t> ids(cloud.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> counts;
  const double limit = static_cast<double>(kSzudzikMaxCoord);
  const float inv = 1.0f / sizeM;
  std::uint64_t lastKey = std::numeric_limits<std::uint64_t>::max();
  std::uint32_t lastId = 0;
  std::size_t valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector3f q = toGrid * cloud.positions[i] * inv;
    const double fx = std::floor(double(q.x())), fy = std::floor(double(q.y())), fz = std::floor(double(q.z()));
    if (!(std::abs(fx) <= limit && std::abs(fy) <= limit && std::abs(fz) <= limit))
      return core::Error{"point " + std::to_string(i) + " is too far from the origin for " + std::to_string(sizeM) +
                         " m voxels: voxel coordinates are exact within ±" + std::to_string(kSzudzikMaxCoord)};
    const auto x = static_cast<std::int64_t>(fx), y = static_cast<std::int64_t>(fy), z = static_cast<std::int64_t>(fz);
    const std::uint64_t key = szudzik3(x, y, z);
    if (key != lastKey) {
      const auto [it, added] = g.index.try_emplace(key, static_cast<std::uint32_t>(g.coords.size()));
      if (added) {
        g.coords.emplace_back(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z));
        counts.push_back(0);
      }
      lastKey = key, lastId = it->second;
    }
    ids[i] = lastId;
    ++counts[lastId];
    ++valid;
  }
  if (valid == 0) return core::Error{"the cloud has no valid point to voxelize"};
  g.start.resize(g.coords.size() + 1);
  g.start[0] = 0;
  for (std::size_t v = 0; v < counts.size(); ++v) g.start[v + 1] = g.start[v] + counts[v];
  g.points.resize(valid);
  std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (ids[i] != std::numeric_limits<std::uint32_t>::max()) g.points[fill[ids[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

}  // namespace arsurf::nav
