// The noise of a cloud without a sensor model, measured from its supervoxels (see noise.h).
#include "arsurf/segment/noise.h"

#include "quantile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace arsurf::segment {
namespace {

// Supervoxels of fewer points say little about the noise (three points always lie on a plane).
constexpr std::uint32_t kMinPoints = 8;
// A region's σ needs this many measured supervoxels in its 3×3×3 blocks; fewer: the cloud's σ.
constexpr std::size_t kMinPerRegion = 6;
// The lower quartile, by points, of the residuals: in a region that holds a crease or a curved object beside a
// plane, the supervoxels straddling the crease or bent by the curvature read high, and they are seldom a quarter of
// the region's points; on a plane every supervoxel reads the noise.
constexpr std::uint64_t kQuantileNum = 1, kQuantileDen = 4;
constexpr double kMinSigma = 1e-4;  // 0.1 mm: a floor under synthetic, exact clouds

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
  const double global = std::max(kMinSigma, double(weightedQuantile(all, kQuantileNum, kQuantileDen)));
  // Blocks of `block` metres, each with its measured supervoxels (sorted by block: a block's are one run); a region
  // is a block and its 26 neighbours, its σ computed once for all the supervoxels of its block.
  std::vector<std::uint64_t> keyOf(m);
  std::vector<std::array<std::int64_t, 3>> cellOf(m);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> byBlock;  // (block, measured supervoxel)
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3f& c = g.centroids[i];
    cellOf[i] = {std::int64_t(std::floor(double(c.x()) / block)), std::int64_t(std::floor(double(c.y()) / block)),
                 std::int64_t(std::floor(double(c.z()) / block))};
    keyOf[i] = blockKey(cellOf[i][0], cellOf[i][1], cellOf[i][2]);
    if (residual[i] >= 0.0f) byBlock.emplace_back(keyOf[i], std::uint32_t(i));
  }
  std::sort(byBlock.begin(), byBlock.end());
  std::vector<std::uint32_t> order(m);
  for (std::size_t i = 0; i < m; ++i) order[i] = std::uint32_t(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keyOf[a] < keyOf[b]; });
  std::vector<std::pair<float, std::uint32_t>> near;
  float sigma = 0.0f;
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t i = order[k];
    if (k == 0 || keyOf[i] != keyOf[order[k - 1]]) {  // a new block: its region's σ
      near.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const std::uint64_t key = blockKey(cellOf[i][0] + dx, cellOf[i][1] + dy, cellOf[i][2] + dz);
            auto it = std::lower_bound(byBlock.begin(), byBlock.end(), std::make_pair(key, std::uint32_t(0)));
            for (; it != byBlock.end() && it->first == key; ++it)
              near.emplace_back(residual[it->second], g.pointCount(it->second));
          }
      sigma = float(near.size() >= kMinPerRegion
                        ? std::max(kMinSigma, double(weightedQuantile(near, kQuantileNum, kQuantileDen)))
                        : global);
    }
    out.sigma[i] = sigma;
  }
  // The summary: quantiles of σ over the points.
  std::vector<std::pair<float, std::uint32_t>> bySigma;
  for (std::size_t i = 0; i < m; ++i) bySigma.emplace_back(out.sigma[i], g.pointCount(i));
  const Deciles d = deciles(std::move(bySigma));
  out.p10 = d.p10, out.median = d.median, out.p90 = d.p90;
  return out;
}

}  // namespace arsurf::segment
