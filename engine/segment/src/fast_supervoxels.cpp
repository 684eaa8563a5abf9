// Fast supervoxels for organized (depth-camera) clouds: image-space cells, split where they are not planar, cut
// where the depth jumps. No PCL, no per-point allocation: a quadtree over the image grid and one labelling pass.
#include <algorithm>
#include <array>
#include <cmath>

#include "arsurf/core/sensor_noise.h"
#include "arsurf/segment/supervoxels.h"

namespace arsurf::segment {
namespace {

// Two neighbouring pixels are on one surface when their depths differ by less than this share of the depth
// (a floor at grazing angle steps ~1 % per pixel at 4 m; a depth edge jumps far more).
constexpr float kDepthStep = 0.03f;

bool continuous(float za, float zb) { return std::abs(za - zb) <= kDepthStep * std::min(za, zb); }

class FastBuilder final : public SupervoxelBuilder {
 public:
  std::string_view name() const override { return "fast"; }

  core::Result<SupervoxelGraph> build(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                      const core::Progress& progress) const override {
    if (!cloud.organized())
      return core::makeError("fast supervoxels need an organized (depth-camera) cloud; use --supervoxels vccs");
    if (cloud.validCount() == 0) return core::makeError("supervoxels: the cloud has no valid points");
    if (progress.cancelled()) return core::makeError("cancelled");
    const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
    const double fx = cloud.intrinsics ? cloud.intrinsics->fx : core::Intrinsics{}.fx;
    // The cell: VCCS's seed spacing in its camera space (radians) as pixels, over 2.5 — calibrated so that the
    // built-in room gets about as many supervoxels as VCCS gives it (16.8 px at the defaults) — as the largest
    // power of two not above 1.5 times that, within 4..64 px (quadtree sizes): 16 px at the defaults.
    const double target = double(params.seedResolution) * fx / 2.5;
    int cell = 4;
    while (cell < 64 && 2.0 * cell <= 1.5 * target) cell *= 2;
    const core::DepthNoise noise;

    std::vector<std::int32_t> assignment(cloud.size(), -1);
    std::int32_t next = 0;
    std::vector<std::uint32_t> stack;  // BFS frontier, reused
    auto z = [&](int x, int y) { return cloud.positions[std::size_t(y) * std::size_t(w) + std::size_t(x)].z(); };
    auto valid = [&](int x, int y) { return cloud.isValid(std::size_t(y) * std::size_t(w) + std::size_t(x)); };

    // Leaf: each depth-connected component of the block's valid pixels is a supervoxel.
    auto label = [&](int x0, int y0, int size) {
      const int x1 = std::min(w, x0 + size), y1 = std::min(h, y0 + size);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
          if (!cloud.isValid(i) || assignment[i] >= 0) continue;
          const std::int32_t id = next++;
          assignment[i] = id;
          stack.assign(1, static_cast<std::uint32_t>(i));
          while (!stack.empty()) {
            const std::uint32_t p = stack.back();
            stack.pop_back();
            const int px = int(p % std::uint32_t(w)), py = int(p / std::uint32_t(w));
            const std::array<std::array<int, 2>, 4> nb{{{px - 1, py}, {px + 1, py}, {px, py - 1}, {px, py + 1}}};
            for (const auto& [qx, qy] : nb) {
              if (qx < x0 || qy < y0 || qx >= x1 || qy >= y1 || !valid(qx, qy)) continue;
              const std::size_t q = std::size_t(qy) * std::size_t(w) + std::size_t(qx);
              if (assignment[q] >= 0 || !continuous(z(px, py), z(qx, qy))) continue;
              assignment[q] = id;
              stack.push_back(static_cast<std::uint32_t>(q));
            }
          }
        }
    };
    // A block is kept whole when its points lie on a plane within 2 σ of the sensor's noise at their depth;
    // otherwise it is split in four, down to 4 px.
    auto process = [&](auto&& self, int x0, int y0, int size) -> void {
      if (size > 4) {
        core::Moments m;
        const int x1 = std::min(w, x0 + size), y1 = std::min(h, y0 + size);
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x)
            if (valid(x, y)) m.add(cloud.positions[std::size_t(y) * std::size_t(w) + std::size_t(x)]);
        if (m.weight() >= 3.0) {
          const core::PcaFit fit = m.pca();
          const double sigma = noise.sigma(double(m.mean().z()));
          if (double(fit.rms()) > 2.0 * sigma) {
            const int half = size / 2;
            for (int dy = 0; dy < 2; ++dy)
              for (int dx = 0; dx < 2; ++dx) self(self, x0 + dx * half, y0 + dy * half, half);
            return;
          }
        }
      }
      label(x0, y0, size);
    };
    for (int y0 = 0; y0 < h; y0 += cell) {
      if (progress.cancelled()) return core::makeError("cancelled");
      for (int x0 = 0; x0 < w; x0 += cell) process(process, x0, y0, cell);
    }

    // Adjacency: supervoxels that touch in the image across continuous depth.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        if (assignment[i] < 0) continue;
        for (const auto& [qx, qy] : {std::array<int, 2>{x + 1, y}, std::array<int, 2>{x, y + 1}}) {
          if (qx >= w || qy >= h) continue;
          const std::size_t q = std::size_t(qy) * std::size_t(w) + std::size_t(qx);
          if (assignment[q] < 0 || assignment[q] == assignment[i] || !continuous(z(x, y), z(qx, qy))) continue;
          edges.emplace_back(static_cast<std::uint32_t>(assignment[i]), static_cast<std::uint32_t>(assignment[q]));
        }
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    progress.report("supervoxels", 1.0f);
    return buildSupervoxelGraph(cloud, std::move(assignment), edges);
  }
};

// Picks VCCS or the fast builder by the parameters of each build.
class ChosenBuilder final : public SupervoxelBuilder {
 public:
  std::string_view name() const override { return "chosen by params"; }
  core::Result<SupervoxelGraph> build(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                      const core::Progress& progress) const override {
    return params.method == core::SupervoxelParams::Method::Fast ? fast_.build(cloud, params, progress)
                                                                  : vccs_->build(cloud, params, progress);
  }

 private:
  FastBuilder fast_;
  std::unique_ptr<SupervoxelBuilder> vccs_ = makeVccsBuilder();
};

}  // namespace

std::unique_ptr<SupervoxelBuilder> makeFastBuilder() { return std::make_unique<FastBuilder>(); }
std::unique_ptr<SupervoxelBuilder> makeSupervoxelBuilder() { return std::make_unique<ChosenBuilder>(); }

}  // namespace arsurf::segment
