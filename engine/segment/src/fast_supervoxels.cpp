// Fast supervoxels for organized (depth-camera) clouds: image-space cells, split where they are not planar, cut
// where the depth jumps. No PCL, no per-point allocation: a quadtree over the image grid and one labelling pass.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arsurf/core/sensor_noise.h"
#include "arsurf/segment/supervoxels.h"

namespace arsurf::segment {
namespace {

// Two neighbouring pixels are on one surface when their depths differ by less than this share of the depth
// (a floor at grazing angle steps ~1 % per pixel at 4 m; a depth edge jumps far more).
constexpr float kDepthStep = 0.03f;
// The quadtree's leaves: 4×4-pixel blocks, whose sums are gathered in the one pass over the pixels.
constexpr int kBlock = 4;
// Smaller pieces have no defined normal (as buildSupervoxelGraph's minPoints).
constexpr std::uint32_t kMinPoints = 3;
// assignment[] while building: an invalid pixel, and a valid one not yet in a supervoxel.
constexpr std::int32_t kInvalid = -1, kUnassigned = -2;

bool continuous(float za, float zb) { return std::abs(za - zb) <= kDepthStep * std::min(za, zb); }

// One block's valid points: float sums about its first valid point (offsets of centimetres keep float exact
// enough: the plane test needs variances of ~1e-6 m²), and its depth range.
struct BlockSums {
  float rx = 0, ry = 0, rz = 0;                          // reference: the first valid point
  float sx = 0, sy = 0, sz = 0;                          // Σ q, q = p − ref
  float sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;  // Σ q qᵀ
  std::uint32_t n = 0;
  // Depth breaks (neighbouring valid pixels not continuous) between two of the block's pixels, and across its
  // left and its top border.
  bool innerBreak = false, leftBreak = false, upBreak = false;

  void add(const Eigen::Vector3f& p) {
    if (n == 0) rx = p.x(), ry = p.y(), rz = p.z();
    const float x = p.x() - rx, y = p.y() - ry, z = p.z() - rz;
    sx += x, sy += y, sz += z;
    sxx += x * x, sxy += x * y, sxz += x * z, syy += y * y, syz += y * z, szz += z * z;
    ++n;
  }
  core::Moments moments() const {
    if (n == 0) return {};
    Eigen::Matrix3d ss;
    ss << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
    return core::Moments::fromSums({rx, ry, rz}, double(n), {sx, sy, sz}, ss);
  }
};

class FastBuilder final : public SupervoxelBuilder {
 public:
  std::string_view name() const override { return "fast"; }

  core::Result<SupervoxelGraph> build(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                      const core::Progress& progress) const override {
    if (!cloud.organized())
      return core::makeError("fast supervoxels need an organized (depth-camera) cloud; use --supervoxels vccs");
    if (progress.cancelled()) return core::makeError("cancelled");
    Build b(cloud, params);
    if (!b.gather()) return core::makeError("supervoxels: the cloud has no valid points");
    if (!b.partition(progress)) return core::makeError("cancelled");
    b.connect();
    progress.report("supervoxels", 1.0f);
    return b.finish();
  }

 private:
  // One build's state. Passes: gather (every pixel once: validity, block sums), partition (the quadtree over the
  // blocks; each leaf's pixels written once, to the assignment and the point lists), connect (the pixel pairs on
  // block borders only: inside a block, pieces are apart by construction).
  class Build {
   public:
    Build(const core::Cloud& cloud, const core::SupervoxelParams& params)
        : cloud_(cloud), w_(int(cloud.width)), h_(int(cloud.height)), bw_((w_ + kBlock - 1) / kBlock),
          bh_((h_ + kBlock - 1) / kBlock) {
      const double fx = cloud.intrinsics ? cloud.intrinsics->fx : core::Intrinsics{}.fx;
      // The cell: VCCS's seed spacing in its camera space (radians) as pixels, over 2.5 — calibrated so that the
      // built-in room gets about as many supervoxels as VCCS gives it (16.8 px at the defaults) — as the largest
      // power of two not above 1.5 times that, within 4..64 px (quadtree sizes): 16 px at the defaults.
      const double target = double(params.seedResolution) * fx / 2.5;
      int cell = kBlock;
      while (cell < 64 && 2.0 * cell <= 1.5 * target) cell *= 2;
      cellBlocks_ = cell / kBlock;
    }

    bool gather() {
      g_.pointToSupervoxel.assign(cloud_.size(), kInvalid);
      blocks_.assign(std::size_t(bw_) * std::size_t(bh_), BlockSums{});
      std::size_t valid = 0;
      const auto& pos = cloud_.positions;
      for (int y = 0; y < h_; ++y) {
        BlockSums* row = &blocks_[std::size_t(y / kBlock) * std::size_t(bw_)];
        const std::size_t base = std::size_t(y) * std::size_t(w_);
        const bool upInside = y % kBlock != 0;
        float left = std::numeric_limits<float>::quiet_NaN();  // z of the pixel to the left (NaN: invalid)
        for (int x = 0; x < w_; ++x) {
          const Eigen::Vector3f& p = pos[base + std::size_t(x)];
          if (!std::isfinite(p.x())) {
            left = std::numeric_limits<float>::quiet_NaN();
            continue;
          }
          g_.pointToSupervoxel[base + std::size_t(x)] = kUnassigned;
          BlockSums& b = row[x / kBlock];
          b.add(p);
          ++valid;
          // Comparisons with NaN are false: an invalid neighbour is no break.
          if (std::abs(p.z() - left) > kDepthStep * std::min(p.z(), left))
            (x % kBlock ? b.innerBreak : b.leftBreak) = true;
          left = p.z();
          if (y > 0) {
            const float up = pos[base + std::size_t(x) - std::size_t(w_)].z();
            if (std::abs(p.z() - up) > kDepthStep * std::min(p.z(), up)) (upInside ? b.innerBreak : b.upBreak) = true;
          }
        }
      }
      g_.pointIndices.reserve(valid);
      return valid > 0;
    }

    bool partition(const core::Progress& progress) {
      for (int by = 0; by < bh_; by += cellBlocks_) {
        if (progress.cancelled()) return false;
        for (int bx = 0; bx < bw_; bx += cellBlocks_) split(bx, by, cellBlocks_, sum(bx, by, cellBlocks_));
      }
      return true;
    }

    void connect() {
      const auto& a = g_.pointToSupervoxel;
      std::vector<std::uint64_t> lastRight(std::size_t(bw_), ~0ull);  // per block border column: the last pair
      std::uint64_t lastDown = ~0ull;
      auto link = [&](std::size_t i, std::size_t j, std::uint64_t& last) {
        const std::int32_t si = a[i], sj = a[j];
        if (si < 0 || sj < 0 || si == sj) return;
        if (!continuous(cloud_.positions[i].z(), cloud_.positions[j].z())) return;
        const auto lo = std::uint32_t(std::min(si, sj)), hi = std::uint32_t(std::max(si, sj));
        const std::uint64_t key = (std::uint64_t(lo) << 32) | hi;
        if (key == last) return;  // the same pair as the border pixel before: most border pixels are
        last = key;
        edges_.emplace_back(lo, hi);
      };
      for (int y = 0; y < h_; ++y) {
        const std::size_t base = std::size_t(y) * std::size_t(w_);
        for (int x = kBlock - 1; x + 1 < w_; x += kBlock)
          link(base + std::size_t(x), base + std::size_t(x) + 1, lastRight[std::size_t(x / kBlock)]);
        if (y % kBlock == kBlock - 1 && y + 1 < h_)
          for (int x = 0; x < w_; ++x) link(base + std::size_t(x), base + std::size_t(x + w_), lastDown);
      }
    }

    SupervoxelGraph finish() {
      finishSupervoxelGraph(cloud_, g_, std::move(edges_));
      return std::move(g_);
    }

   private:
    // The sums of the blocks of the square of n blocks at (bx, by), clipped to the image.
    core::Moments sum(int bx, int by, int n) const {
      core::Moments m;
      for (int y = by; y < std::min(bh_, by + n); ++y)
        for (int x = bx; x < std::min(bw_, bx + n); ++x) m.merge(blocks_[std::size_t(y) * std::size_t(bw_) + std::size_t(x)].moments());
      return m;
    }

    // A square is kept whole when its points lie on a plane within 2 σ of the sensor's noise at their depth;
    // otherwise it is split in four, down to one block.
    void split(int bx, int by, int n, const core::Moments& m) {
      if (bx >= bw_ || by >= bh_) return;
      const bool planar = m.weight() < 3.0 || double(m.pca().eigenvalues.z()) <= square(2.0 * noise_.sigma(double(m.mean().z())));
      if (n > 1 && !planar) {
        const int half = n / 2;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) split(bx + dx * half, by + dy * half, half, sum(bx + dx * half, by + dy * half, half));
        return;
      }
      const int x0 = bx * kBlock, y0 = by * kBlock, x1 = std::min(w_, (bx + n) * kBlock),
                y1 = std::min(h_, (by + n) * kBlock);
      if (broken(bx, by, n))
        pieces(x0, y0, x1, y1);
      else
        whole(x0, y0, x1, y1, m);
    }

    // Whether a depth break runs between two pixels of the square of n blocks at (bx, by).
    bool broken(int bx, int by, int n) const {
      for (int y = by; y < std::min(bh_, by + n); ++y)
        for (int x = bx; x < std::min(bw_, bx + n); ++x) {
          const BlockSums& b = blocks_[std::size_t(y) * std::size_t(bw_) + std::size_t(x)];
          if (b.innerBreak || (b.leftBreak && x > bx) || (b.upBreak && y > by)) return true;
        }
      return false;
    }

    static double square(double v) { return v * v; }

    // The valid pixels of [x0, x1) × [y0, y1) as one supervoxel with moments m (too few: in none).
    void whole(int x0, int y0, int x1, int y1, const core::Moments& m) {
      const bool keep = m.weight() >= double(kMinPoints);
      const std::int32_t id = keep ? std::int32_t(g_.moments.size()) : kInvalid;
      auto& a = g_.pointToSupervoxel;
      for (int y = y0; y < y1; ++y)
        for (std::size_t i = std::size_t(y) * std::size_t(w_) + std::size_t(x0), e = i + std::size_t(x1 - x0); i < e;
             ++i) {
          if (a[i] != kUnassigned) continue;
          a[i] = id;
          if (keep) g_.pointIndices.push_back(std::uint32_t(i));
        }
      if (keep) closeSupervoxel(m);
    }

    // A square crossed by a depth break: each depth-connected piece of its valid pixels a supervoxel.
    void pieces(int x0, int y0, int x1, int y1) {
      auto& a = g_.pointToSupervoxel;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const std::size_t seed = std::size_t(y) * std::size_t(w_) + std::size_t(x);
          if (a[seed] != kUnassigned) continue;
          // Flood fill over the square, 4-connected across continuous depth; `piece_` is both list and queue.
          const std::int32_t id = std::int32_t(g_.moments.size());
          piece_.assign(1, std::uint32_t(seed));
          a[seed] = id;
          for (std::size_t k = 0; k < piece_.size(); ++k) {
            const std::uint32_t p = piece_[k];
            const int px = int(p % std::uint32_t(w_)), py = int(p / std::uint32_t(w_));
            const float zp = cloud_.positions[p].z();
            const std::array<std::array<int, 2>, 4> nb{{{px - 1, py}, {px + 1, py}, {px, py - 1}, {px, py + 1}}};
            for (const auto& [qx, qy] : nb) {
              if (qx < x0 || qy < y0 || qx >= x1 || qy >= y1) continue;
              const std::size_t q = std::size_t(qy) * std::size_t(w_) + std::size_t(qx);
              if (a[q] != kUnassigned || !continuous(zp, cloud_.positions[q].z())) continue;
              a[q] = id;
              piece_.push_back(std::uint32_t(q));
            }
          }
          if (piece_.size() < kMinPoints) {
            for (std::uint32_t q : piece_) a[q] = kInvalid;
            continue;
          }
          std::sort(piece_.begin(), piece_.end());  // cloud order, as every builder's
          core::Moments m;
          for (std::uint32_t q : piece_) {
            g_.pointIndices.push_back(q);
            m.add(cloud_.positions[q]);
          }
          closeSupervoxel(m);
        }
    }

    // Closes the supervoxel whose points were just appended.
    void closeSupervoxel(const core::Moments& m) {
      g_.moments.push_back(m);
      g_.pointOffsets.push_back(std::uint32_t(g_.pointIndices.size()));
    }

    const core::Cloud& cloud_;
    const int w_, h_, bw_, bh_;
    int cellBlocks_ = 4;
    const core::DepthNoise noise_;
    std::vector<BlockSums> blocks_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
    std::vector<std::uint32_t> piece_;  // flood fill buffer, reused
    SupervoxelGraph g_;
  };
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
