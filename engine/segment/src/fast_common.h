// What the two fast supervoxel builders share (the image-space one for depth-camera frames, the octree one for
// unorganized clouds): point sums with a cheap plane test, small-supervoxel absorption, and the octree builder's
// entry point for the fast builder to hand unorganized clouds to.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/progress.h"
#include "arsurf/core/result.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment::fast {

using Edges = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// Whether the smallest eigenvalue of the symmetric 3×3 matrix with upper triangle (a, b, c; d, e; f) is at most
// t: exactly when the matrix minus tI is not positive definite, which Sylvester's criterion (every leading
// principal minor positive) tells with a few products and no eigen-decomposition.
inline bool smallestEigenvalueAtMost(double a, double b, double c, double d, double e, double f, double t) {
  a -= t, d -= t, f -= t;
  const double minor2 = a * d - b * b;
  const double det = a * (d * f - e * e) - b * (b * f - c * e) + c * (b * e - c * d);
  return !(a > 0.0 && minor2 > 0.0 && det > 0.0);
}

// Sums of points: count, Σq and the upper triangle of Σqqᵀ, in double, for q = p − ref with a reference point the
// caller keeps (the camera origin for depth frames, which are within metres of it; a cell's corner for the octree,
// whatever the cloud's coordinates). Merging is adding.
struct Sums {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;

  void add(double px, double py, double pz) {
    n += 1, x += px, y += py, z += pz;
    xx += px * px, xy += px * py, xz += px * pz, yy += py * py, yz += py * pz, zz += pz * pz;
  }
  void add(const Eigen::Vector3f& q) { add(q.x(), q.y(), q.z()); }
  Sums& operator+=(const Sums& o) {
    n += o.n, x += o.x, y += o.y, z += o.z;
    xx += o.xx, xy += o.xy, xz += o.xz, yy += o.yy, yz += o.yz, zz += o.zz;
    return *this;
  }
  // Whether the smallest eigenvalue of the covariance (the mean squared distance to the least-squares plane) is
  // at most t.
  bool planeVarianceAtMost(double t) const {
    const double mx = x / n, my = y / n, mz = z / n;
    return smallestEigenvalueAtMost(xx / n - mx * mx, xy / n - mx * my, xz / n - mx * mz, yy / n - my * my,
                                    yz / n - my * mz, zz / n - mz * mz, t);
  }
  core::Moments moments(const Eigen::Vector3d& ref = Eigen::Vector3d::Zero()) const {
    Eigen::Matrix3d ss;
    ss << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return core::Moments::fromSums(ref, n, {x, y, z}, ss);
  }
};

// Supervoxels of fewer than `smallPoints` points (slivers cut off at boundaries, the leaves of fine subdivision)
// have noisy normals and would seed fragments of their own. Each joins, whole, the neighbour of at least
// `smallPoints` points whose plane its points fit best — the mean squared distance, exact from the moments — when
// that is at most maxMeanSquaredDistance(its moments); only supervoxels of `smallPoints` or more take others in,
// so nothing chains. Returns, for each supervoxel, the one it joins (itself if none).
std::vector<std::uint32_t> absorptionTargets(const std::vector<core::Moments>& moments, const Edges& edges,
                                             double smallPoints,
                                             const std::function<double(const core::Moments&)>& maxMeanSquaredDistance);

// Carries out absorptionTargets' answer: the supervoxels that stay are numbered densely in order, each one's
// moments merged with those it takes in, the edges renumbered. Returns each old supervoxel's new number.
std::vector<std::int32_t> mergeAbsorbed(const std::vector<std::uint32_t>& into, std::vector<core::Moments>& moments,
                                        Edges& edges);

// Unorganized clouds: an octree over a hashed grid of seedResolution cells (see makeFastBuilder's comment).
core::Result<SupervoxelGraph> buildOctreeSupervoxels(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                                     const core::Progress& progress);

// The points of an unorganized cloud too sparse for cells of seedResolution (marked 1, `count` of them): the
// regions the octree builder leaves to its second level of cells four times as wide. VCCS takes them at four times
// its resolutions too.
core::Result<std::vector<std::uint8_t>> sparsePoints(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                                     std::size_t& count);

}  // namespace arsurf::segment::fast
