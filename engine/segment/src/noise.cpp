// The noise of a cloud without a sensor model, measured from its supervoxels (see noise.h).
#include "arsurf/segment/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace arsurf::segment {
namespace {

// Supervoxels of fewer points say little about the noise (three points always lie on a plane).
constexpr std::uint32_t kMinPoints = 8;
// A region's σ needs this many measured supervoxels in its 3×3×3 blocks; fewer: the cloud's σ.
constexpr std::size_t kMinPerRegion = 6;
// The lower quartile, by points, of the residuals: in a region that holds a crease or a curved object beside a
// plane, the supervoxels straddling the crease or bent by the curvature read high, and they are seldom a quarter of
// the region's points; on a plane every supervoxel reads the noise.
constexpr double kQuantile = 0.25;
constexpr double kMinSigma = 1e-4;  // 0.1 mm: a floor under synthetic, exact clouds

// The point-weighted q-quantile of (value, weight) pairs; reorders them.
double weightedQuantile(std::vector<std::pair<float, std::uint32_t>>& v, double q) {
  std::sort(v.begin(), v.end());
  std::uint64_t total = 0;
  for (const auto& e : v) total += e.second;
  const double target = q * double(total);
  std::uint64_t acc = 0;
  for (const auto& e : v) {
    acc += e.second;
    if (double(acc) >= target) return double(e.first);
  }
  return v.empty() ? 0.0 : double(v.back().first);
}

std::uint64_t blockKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kBias = 1 << 20, kMask = (1 << 21) - 1;
  return (std::uint64_t((x + kBias) & kMask) << 42) | (std::uint64_t((y + kBias) & kMask) << 21) |
         std::uint64_t((z + kBias) & kMask);
}

}  // namespace

MeasuredNoise measureNoise(const SupervoxelGraph& g, double block) {
  MeasuredNoise out;
  const std::size_t m = g.size();
  out.sigma.assign(m, float(kMinSigma));
  if (m == 0 || !(block > 0.0)) return out;
  // Each supervoxel's residual about its own plane, corrected for the three degrees of freedom the fit took.
  std::vector<float> residual(m, -1.0f);
  std::vector<std::pair<float, std::uint32_t>> all;
  for (std::size_t i = 0; i < m; ++i) {
    const std::uint32_t n = g.pointCount(i);
    if (n < kMinPoints) continue;
    residual[i] = float(std::sqrt(std::max(0.0, double(g.planeVariance[i])) * double(n) / double(n - 3)));
    all.emplace_back(residual[i], n);
  }
  if (all.empty()) return out;
  const double global = std::max(kMinSigma, weightedQuantile(all, kQuantile));
  // Blocks of `block` metres, each with its measured supervoxels; a region is a block and its 26 neighbours.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> blocks;
  std::vector<std::uint64_t> keyOf(m);
  std::vector<std::array<std::int64_t, 3>> cellOf(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3f& c = g.centroids[i];
    cellOf[i] = {std::int64_t(std::floor(double(c.x()) / block)), std::int64_t(std::floor(double(c.y()) / block)),
                 std::int64_t(std::floor(double(c.z()) / block))};
    keyOf[i] = blockKey(cellOf[i][0], cellOf[i][1], cellOf[i][2]);
    if (residual[i] >= 0.0f) blocks[keyOf[i]].push_back(std::uint32_t(i));
  }
  std::unordered_map<std::uint64_t, float> regionSigma;
  std::vector<std::pair<float, std::uint32_t>> near;
  for (std::size_t i = 0; i < m; ++i) {
    auto [it, added] = regionSigma.try_emplace(keyOf[i], 0.0f);
    if (added) {
      near.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const auto b = blocks.find(blockKey(cellOf[i][0] + dx, cellOf[i][1] + dy, cellOf[i][2] + dz));
            if (b == blocks.end()) continue;
            for (std::uint32_t j : b->second) near.emplace_back(residual[j], g.pointCount(j));
          }
      it->second = float(near.size() >= kMinPerRegion ? std::max(kMinSigma, weightedQuantile(near, kQuantile)) : global);
    }
    out.sigma[i] = it->second;
  }
  // The summary: quantiles of σ over the points.
  std::vector<std::pair<float, std::uint32_t>> bySigma;
  for (std::size_t i = 0; i < m; ++i) bySigma.emplace_back(out.sigma[i], g.pointCount(i));
  out.p10 = float(weightedQuantile(bySigma, 0.1));
  out.median = float(weightedQuantile(bySigma, 0.5));
  out.p90 = float(weightedQuantile(bySigma, 0.9));
  return out;
}

}  // namespace arsurf::segment
