// Per-voxel normals by the randomized Hough transform of Boulch & Marlet (2012), as docs/method.md §7 gives it: T
// random point triples of the voxel each vote their plane's normal into a spherical accumulator; the normal is the
// mean of the votes in the most-voted bin. Cost O(T) per voxel, whatever its point count. Random rotations of the votes
// (equivalent to rotating the points) reduce the binning effects; the estimate most rotations agree on wins.
// Each voxel's triples come from a uniform sample of 64 points of its neighbourhood and are binned once per rotation.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/progress.h"
#include "arsurf/core/rng.h"
#include "arsurf/nav/voxels.h"

namespace arsurf::nav {

// Borrmann et al. (2011)'s ball accumulator on the hemisphere z ≥ 0 (normals are directions modulo sign): `rings`
// rings of equal polar angle Δ = 90° / rings, each split in azimuth into as many equal bins as its mid-circumference
// holds bins Δ wide, so bins are near-square and near-equal in area. The default 8 rings give 163 bins about 11°
// across, with areas within ±5 % of each other (a test) — the size the seed report's table recommends (171).
class HemisphereAccumulator {
 public:
  explicit HemisphereAccumulator(int rings = 8);
  int bins() const { return static_cast<int>(binArea_.size()); }
  int rings() const { return static_cast<int>(ringStart_.size()) - 1; }
  int bin(const Eigen::Vector3f& unitNormal) const;  // the bin of ±n
  double area(int bin) const { return binArea_[static_cast<std::size_t>(bin)]; }  // steradians

 private:
  std::vector<int> ringStart_;   // first bin of each ring; back() = bins()
  std::vector<float> ringCos_;   // cos of each ring's polar angle at its pole side
  std::vector<double> binArea_;
};

struct HoughParams {
  int triples = 200;     // T: triples drawn (each rotation bins the same ones)
  int rotations = 3;     // accumulator rotations (1 = none)
  int rings = 8;         // accumulator rings over the hemisphere
  int minPoints = 6;     // voxels with fewer points get no normal
  // Triples are drawn from the voxel and its neighbours this many voxels away (2: a 5 × 5 × 5 block, 25 cm at
  // 5 cm voxels). A voxel alone is too small for real depth cameras: a Kinect quantizes depth into layers ~2.5 cm
  // apart at 3.5 m, so most triples inside one 5 cm voxel lie on one layer and vote for the layer (facing the
  // camera), not the floor. On PCL's office1 frame, each voxel alone gave 85 % of the floor's voxels a normal 80–90°
  // from up (the layer's); a 3 × 3 × 3 block, 23 %; the 5 × 5 × 5 block, 14 %, with 57 % within 10° of up.
  int neighbourhood = 2;
  std::uint64_t seed = 1;
  bool operator==(const HoughParams&) const = default;
};

// The normal of one neighbourhood (unit, sign arbitrary); NaN when it has fewer than 3 points or all triples are
// degenerate (collinear points).
Eigen::Vector3f houghNormal(std::span<const Eigen::Vector3f> points, const HoughParams& params, core::Rng& rng,
                            const HemisphereAccumulator& accumulator);

// One normal per voxel of `grid`, from the points of its neighbourhood (unit, in the cloud frame, turned toward `toward` when given — the sensor — else
// toward the grid's +z); NaN for voxels with fewer than params.minPoints points. Deterministic for a seed: voxel v
// draws from its own stream (seed, v).
// With `progress`, reports the share of voxels done and stops early when cancelled (the normals left are NaN).
std::vector<Eigen::Vector3f> houghNormals(const core::Cloud& cloud, const VoxelGrid& grid, const HoughParams& params,
                                          const std::optional<Eigen::Vector3f>& toward = std::nullopt,
                                          const core::Progress* progress = nullptr);

}  // namespace arsurf::nav
