// Voxelization: every valid point into the voxel floor(R·p / size), the non-empty voxels in a hash set keyed by the
// Szudzik pairing of their coordinates (docs/method.md §7). R turns the cloud into the grid's frame, in which +z is
// "up", so that a voxel's column (free space above it) and its horizontal neighbours are steps along the grid's axes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::nav {

struct VoxelGrid {
  float sizeM = 0.05f;
  Eigen::Matrix3f toGrid = Eigen::Matrix3f::Identity();  // cloud frame → grid frame (a rotation; grid +z = up)
  std::vector<Eigen::Vector3i> coords;                     // per voxel, in the grid frame (in first-seen order)
  std::vector<std::uint32_t> start;                        // voxel v's points: points[start[v] .. start[v + 1])
  std::vector<std::uint32_t> points;                       // cloud point indices, grouped by voxel, in cloud order
  std::unordered_map<std::uint64_t, std::uint32_t> index;  // szudzik3(coords) → voxel

  std::size_t size() const { return coords.size(); }
  std::uint32_t count(std::uint32_t v) const { return start[v + 1] - start[v]; }
  std::optional<std::uint32_t> find(const Eigen::Vector3i& c) const;
  // The voxel a cloud-frame point falls in (whether or not that voxel is occupied), in grid coordinates.
  Eigen::Vector3i coordOf(const Eigen::Vector3f& p) const;
  // The centre of voxel coordinate c, back in the cloud frame.
  Eigen::Vector3f centre(const Eigen::Vector3i& c) const;
};

// Errors: a size that is not a positive finite number of metres; a point whose voxel coordinate lies outside the
// Szudzik key's exact range (kSzudzikMaxCoord: the cloud is too large for this voxel size); no valid point.
core::Result<VoxelGrid> voxelize(const core::Cloud& cloud, float sizeM,
                                 const Eigen::Matrix3f& toGrid = Eigen::Matrix3f::Identity());

// A rotation taking `up` (unit) onto +z, turning as little as possible (about up × z).
Eigen::Matrix3f rotationTaking(const Eigen::Vector3f& up);

}  // namespace arsurf::nav
