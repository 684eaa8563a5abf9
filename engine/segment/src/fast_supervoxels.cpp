// Fast supervoxels for organized (depth-camera) clouds: image-space cells, split where they are not planar, cut
// where the depth jumps. No PCL, no per-point allocation: four passes over the image grid (gather, partition,
// connect, absorb) and a quadtree over 4×4-pixel blocks.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arsurf/core/sensor_noise.h"
#include "arsurf/segment/supervoxels.h"
#include "fast_common.h"
#include "lanes.h"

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

using fast::Sums;
using fast::smallestEigenvalueAtMost;

// One 4×4 block: the sums of its valid points, and where depth breaks (neighbouring valid pixels whose depths are
// not continuous) run: between two of its pixels, across its left border, across its top border.
struct Block {
  Sums sums;
  bool innerBreak = false, leftBreak = false, upBreak = false;
};


// Whether the depths z and their neighbours' nz are not continuous, lane by lane (false where either is NaN).
inline M4 broke(V4 z, V4 nz) {
  const V4 d = z - nz;
  const V4 ad = d < 0 ? -d : d;
  const V4 lo = z < nz ? z : nz;
  return ad > kDepthStep * lo;
}

// A block's sums over its rows in float lanes, about a reference point.
struct Lanes {
  V4 n{}, x{}, y{}, z{}, xx{}, xy{}, xz{}, yy{}, yz{}, zz{};

  // The sums in double about the origin: Σp = Σq + n·r, Σppᵀ = Σqqᵀ + Σq rᵀ + r Σqᵀ + n r rᵀ.
  Sums sumsAbout(const Eigen::Vector3f& ref) const {
    // The four lanes are added in float too, and converted once: sums of 16 squared offsets of centimetres keep 7
    // digits of 1e-3 m², far below the 1e-6 m² variances they feed. 2.6 % of a frame's instructions less.
    auto total = [](V4 v) { return double((v[0] + v[1]) + (v[2] + v[3])); };
    const double cnt = total(n), qx = total(x), qy = total(y), qz = total(z);
    const double rx = ref.x(), ry = ref.y(), rz = ref.z();
    Sums s;
    s.n = cnt;
    s.x = qx + cnt * rx, s.y = qy + cnt * ry, s.z = qz + cnt * rz;
    s.xx = total(xx) + 2.0 * qx * rx + cnt * rx * rx;
    s.yy = total(yy) + 2.0 * qy * ry + cnt * ry * ry;
    s.zz = total(zz) + 2.0 * qz * rz + cnt * rz * rz;
    s.xy = total(xy) + qx * ry + rx * qy + cnt * rx * ry;
    s.xz = total(xz) + qx * rz + rx * qz + cnt * rx * rz;
    s.yz = total(yz) + qy * rz + ry * qz + cnt * ry * rz;
    return s;
  }
};

class FastBuilder final : public SupervoxelBuilder {
 public:
  std::string_view name() const override { return "fast"; }

  core::Result<SupervoxelGraph> build(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                      const core::Progress& progress) const override {
    if (!cloud.organized()) return fast::buildOctreeSupervoxels(cloud, params, progress);
    if (progress.cancelled()) return core::makeError("cancelled");
    Build b(cloud, params);
    if (!b.gather()) return core::makeError("supervoxels: the cloud has no valid points");
    if (!b.partition(progress)) return core::makeError("cancelled");
    b.connect();
    b.absorbSmall();
    progress.report("supervoxels", 1.0f);
    return b.finish();
  }

 private:
  // One build's state. Passes: gather (every pixel once: validity, block sums, depth breaks), partition (the
  // quadtree over the blocks; each leaf's pixels written once, to the assignment and the point lists), connect
  // (the pixel pairs on block borders only: inside a leaf, pieces are apart by construction), absorb (small
  // supervoxels into their best-fitting neighbours; the point lists rewritten once).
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
      auto& a = g_.pointToSupervoxel;
      a.assign(cloud_.size(), kInvalid);
      blocks_.assign(std::size_t(bw_) * std::size_t(bh_), Block{});
      const Eigen::Vector3f* pos = cloud_.positions.data();
      std::size_t valid = 0;
      // A band of 4 rows is a row of blocks. Whole blocks are summed 4 pixels at a time in float lanes, about the
      // block's first valid point (offsets of centimetres keep float exact enough: variances of ~1e-6 m² against
      // offsets of ~1e-2 m), and turned into double sums about the origin once per block; the image's last,
      // partial block column pixel by pixel.
      const int whole = w_ / kBlock;
      std::vector<Lanes> lanes(static_cast<std::size_t>(whole));
      std::vector<Eigen::Vector3f> ref(static_cast<std::size_t>(whole));
      std::vector<char> hasRef(static_cast<std::size_t>(whole));
      for (int band = 0; band < bh_; ++band) {
        Block* row = &blocks_[std::size_t(band) * std::size_t(bw_)];
        std::fill(lanes.begin(), lanes.end(), Lanes{});
        std::fill(hasRef.begin(), hasRef.end(), 0);
        for (int y = band * kBlock; y < std::min(h_, (band + 1) * kBlock); ++y) {
          const std::size_t base = std::size_t(y) * std::size_t(w_);
          const bool upInside = y % kBlock != 0;
          float left = std::numeric_limits<float>::quiet_NaN();  // z of the pixel to the left (NaN: invalid)
          for (int bx = 0; bx < whole; ++bx) {
            const std::size_t i = base + std::size_t(bx * kBlock);
            const Eigen::Vector3f* p = pos + i;
            const Points4 four(p);
            const V4 px = four.x, py = four.y, pz = four.z;
            const M4 ok = px == px;  // false for NaN: a missing point
            if (!(ok[0] | ok[1] | ok[2] | ok[3])) {
              left = std::numeric_limits<float>::quiet_NaN();
              continue;
            }
            if (!hasRef[std::size_t(bx)]) {
              for (int k = 0; k < kBlock; ++k)
                if (ok[k]) {
                  ref[std::size_t(bx)] = p[k];
                  break;
                }
              hasRef[std::size_t(bx)] = 1;
            }
            for (int k = 0; k < kBlock; ++k) a[i + std::size_t(k)] = ok[k] ? kUnassigned : kInvalid;
            const Eigen::Vector3f& r = ref[std::size_t(bx)];
            const V4 zero{0, 0, 0, 0}, one{1, 1, 1, 1};
            const V4 qx = ok ? px - r.x() : zero, qy = ok ? py - r.y() : zero, qz = ok ? pz - r.z() : zero;
            Lanes& l = lanes[std::size_t(bx)];
            l.n += ok ? one : zero;
            l.x += qx, l.y += qy, l.z += qz;
            l.xx += qx * qx, l.xy += qx * qy, l.xz += qx * qz, l.yy += qy * qy, l.yz += qy * qz, l.zz += qz * qz;
            // Depth breaks with the pixel to the left and the one above (comparisons with NaN are false: an
            // invalid neighbour is no break).
            const V4 lz{left, pz[0], pz[1], pz[2]};
            Block& b = row[bx];
            const M4 leftBreak = broke(pz, lz);
            b.leftBreak = b.leftBreak || leftBreak[0];
            b.innerBreak = b.innerBreak || leftBreak[1] || leftBreak[2] || leftBreak[3];
            left = pz[3];
            if (y > 0) {
              const Eigen::Vector3f* u = p - w_;
              const M4 upBreak = broke(pz, V4{u[0].z(), u[1].z(), u[2].z(), u[3].z()});
              const bool any = upBreak[0] || upBreak[1] || upBreak[2] || upBreak[3];
              (upInside ? b.innerBreak : b.upBreak) = (upInside ? b.innerBreak : b.upBreak) || any;
            }
          }
          // The partial block column, if the width is not a multiple of 4.
          if (whole < bw_) {
            Block& b = row[whole];
            for (int x = whole * kBlock; x < w_; ++x) {
              const std::size_t i = base + std::size_t(x);
              const Eigen::Vector3f& p = pos[i];
              if (!std::isfinite(p.x())) {
                left = std::numeric_limits<float>::quiet_NaN();
                continue;
              }
              a[i] = kUnassigned;
              b.sums.add(p);
              ++valid;
              if (std::abs(p.z() - left) > kDepthStep * std::min(p.z(), left))
                (x > whole * kBlock ? b.innerBreak : b.leftBreak) = true;
              left = p.z();
              if (y > 0) {
                const float up = pos[i - std::size_t(w_)].z();
                if (std::abs(p.z() - up) > kDepthStep * std::min(p.z(), up)) (upInside ? b.innerBreak : b.upBreak) = true;
              }
            }
          }
        }
        for (int bx = 0; bx < whole; ++bx) {
          if (!hasRef[std::size_t(bx)]) continue;
          row[bx].sums = lanes[std::size_t(bx)].sumsAbout(ref[std::size_t(bx)]);
          valid += std::size_t(row[bx].sums.n);
        }
      }
      g_.pointIndices.assign(valid + 1, 0);  // + 1: whole()'s branch-free writes go one past the last point
      return valid > 0;
    }

    bool partition(const core::Progress& progress) {
      for (int by = 0; by < bh_; by += cellBlocks_) {
        if (progress.cancelled()) return false;
        for (int bx = 0; bx < bw_; bx += cellBlocks_) split(bx, by, cellBlocks_, sum(bx, by, cellBlocks_));
      }
      g_.pointIndices.resize(filled_);  // less the points of pieces too small to keep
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
        if (key == last) return;  // the same pair as the border pixel before it: most border pixels are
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

    // Leaves of a single block and the pieces cut off at depth breaks hold a few points each: their normals are
    // noise, and they would seed fragments of their own. Each supervoxel of fewer than a quarter of a cell's
    // pixels joins the neighbour (across continuous depth) whose plane its points fit best — the mean squared
    // distance, exact from its moments — when they fit it within 3 σ; only supervoxels of a quarter cell or more
    // take others in, so nothing chains.
    void absorbSmall() {
      const std::vector<std::uint32_t> into = fast::absorptionTargets(
          g_.moments, edges_, 0.25 * cellPixels(),
          [&](const core::Moments& m) { return square(3.0 * noise_.sigma(double(m.mean().z()))); });
      const std::size_t m = g_.moments.size();
      const std::vector<std::int32_t> id = fast::mergeAbsorbed(into, g_.moments, edges_);
      if (g_.moments.size() == m) return;
      // Each old point list (the old offsets stand until the end) is copied, as a run, to the end of its new
      // owner's (a host's list: its own points, then those it took in; none of the stages reads the points in
      // cloud order), and its points' assignment rewritten on the way.
      const std::size_t next = g_.moments.size();
      std::vector<std::uint32_t> pointOffsets(next + 1, 0);
      for (std::size_t s = 0; s < m; ++s) pointOffsets[std::size_t(id[s]) + 1] += g_.pointCount(s);
      for (std::size_t i = 0; i < next; ++i) pointOffsets[i + 1] += pointOffsets[i];
      std::vector<std::uint32_t> fill(pointOffsets.begin(), pointOffsets.end() - 1);
      std::vector<std::uint32_t> indices(pointOffsets.back());
      auto& a = g_.pointToSupervoxel;
      for (std::size_t s = 0; s < m; ++s) {
        const auto d = id[s];
        std::uint32_t* out = indices.data() + fill[std::size_t(d)];
        for (std::uint32_t p : g_.points(s)) *out++ = p, a[p] = d;
        fill[std::size_t(d)] += g_.pointCount(s);
      }
      g_.pointOffsets = std::move(pointOffsets);
      g_.pointIndices = std::move(indices);
    }

    SupervoxelGraph finish() {
      g_.nominalPoints = cellPixels();
      finishSupervoxelGraph(cloud_, g_, std::move(edges_));
      return std::move(g_);
    }

   private:
    static double square(double v) { return v * v; }
    // The pixels of a full cell: the size small supervoxels are measured against, and the graph's nominalPoints.
    double cellPixels() const { return double(cellBlocks_ * cellBlocks_ * kBlock * kBlock); }

    const Block& block(int bx, int by) const { return blocks_[std::size_t(by) * std::size_t(bw_) + std::size_t(bx)]; }

    // The sums of the square of n blocks at (bx, by), clipped to the image.
    Sums sum(int bx, int by, int n) const {
      Sums s;
      for (int y = by; y < std::min(bh_, by + n); ++y)
        for (int x = bx; x < std::min(bw_, bx + n); ++x) s += block(x, y).sums;
      return s;
    }

    // One plane: the points' RMS distance to their least-squares plane is within 2 σ of the sensor's noise at
    // their depth, and the blocks' centroids lie on one plane as closely as the noise allows. A block's centroid
    // of n_b points scatters by σ/√n_b, so for k blocks T = min over planes of Σ n_b r_b² / σ² (r_b: a centroid's
    // distance to the plane) — the smallest eigenvalue of B = Σ n_b (c_b − c)(c_b − c)ᵀ over σ² — is at most χ²
    // with k − 3 degrees of freedom (less: the noise runs along the rays, not the normal); above its mean plus 4
    // of its standard deviations, k − 3 + 4√(2(k − 3)), the cell bends. The RMS test alone lets a crease pass
    // wherever its sag is under 1.7 σ (a 16-pixel cell across a box's edge 2.5 m away), while its blocks'
    // centroids sit off any one plane by several σ/4. The plane is fitted to the centroids, not to the points:
    // far away, where the noise is as wide as a cell, the points' own plane is ill-defined but the centroids'
    // (4× less noisy) is not.
    bool planar(int bx, int by, int n, const Sums& s) const {
      const double sigma = noise_.sigma(s.z / s.n);
      if (!s.planeVarianceAtMost(square(2.0 * sigma))) return false;
      // B = Σ n_b (c_b − c)(c_b − c)ᵀ over the blocks, from their sums: Σ s_b s_bᵀ / n_b − s sᵀ / n.
      Eigen::Matrix3d between = Eigen::Matrix3d::Zero();
      int k = 0;
      for (int y = by; y < std::min(bh_, by + n); ++y)
        for (int x = bx; x < std::min(bw_, bx + n); ++x) {
          const Sums& b = block(x, y).sums;
          if (b.n <= 0.0) continue;
          const Eigen::Vector3d sb(b.x, b.y, b.z);
          between += sb * sb.transpose() / b.n;
          ++k;
        }
      const Eigen::Vector3d st(s.x, s.y, s.z);
      between -= st * st.transpose() / s.n;
      const int dof = k - 3;
      if (dof < 1) return true;
      return smallestEigenvalueAtMost(between(0, 0), between(0, 1), between(0, 2), between(1, 1), between(1, 2),
                                      between(2, 2),
                                      sigma * sigma * (double(dof) + 4.0 * std::sqrt(2.0 * double(dof))));
    }

    // Whether the square of n blocks at (bx, by) may fall apart: a depth break runs between two of its pixels, or
    // a block holds 2 or more invalid pixels. Dropouts ring silhouettes and separate an object from the floor
    // behind it as a depth break would (the two can even pass the plane test together: two small clusters far
    // apart lie near many planes). A cut, 4-connected, needs a chain of invalid pixels 8-connected from border to
    // border, and any such chain puts 2 of its pixels in one block (2 cut off a corner pixel; a chain with one
    // pixel in each block it crosses ends after 3), so squares whose blocks have at most one hole each are whole.
    bool broken(int bx, int by, int n) const {
      for (int y = by; y < std::min(bh_, by + n); ++y)
        for (int x = bx; x < std::min(bw_, bx + n); ++x) {
          const Block& b = block(x, y);
          if (b.innerBreak || (b.leftBreak && x > bx) || (b.upBreak && y > by)) return true;
          const int area = (std::min(w_, (x + 1) * kBlock) - x * kBlock) * (std::min(h_, (y + 1) * kBlock) - y * kBlock);
          if (double(area) - b.sums.n >= 2.0 && b.sums.n > 0.0) return true;
        }
      return false;
    }

    // A square is kept whole when it is one plane (planar()), otherwise split in four, down to one block; a leaf
    // that may fall apart (broken()) is cut into its connected pieces.
    void split(int bx, int by, int n, const Sums& s) {
      if (bx >= bw_ || by >= bh_) return;
      if (n > 1 && s.n >= 3.0) {
        const int half = n / 2;
        if (!planar(bx, by, n, s)) {
          for (int k = 0; k < 4; ++k) {
            const int qx = bx + (k % 2) * half, qy = by + (k / 2) * half;
            split(qx, qy, half, sum(qx, qy, half));
          }
          return;
        }
      }
      const int x0 = bx * kBlock, y0 = by * kBlock, x1 = std::min(w_, (bx + n) * kBlock),
                y1 = std::min(h_, (by + n) * kBlock);
      if (broken(bx, by, n))
        pieces(x0, y0, x1, y1);
      else
        whole(x0, y0, x1, y1, s);
    }

    // The valid pixels of [x0, x1) × [y0, y1) as one supervoxel with sums s (too few: in none).
    void whole(int x0, int y0, int x1, int y1, const Sums& s) {
      const bool keep = s.n >= double(kMinPoints);
      const std::int32_t id = keep ? std::int32_t(g_.moments.size()) : kInvalid;
      std::int32_t* a = g_.pointToSupervoxel.data();
      std::uint32_t* out = g_.pointIndices.data();
      for (int y = y0; y < y1; ++y) {
        const std::size_t row = std::size_t(y) * std::size_t(w_);
        // Branch-free: holes in the depth image would make every branch here a guess.
        for (std::size_t i = row + std::size_t(x0), e = row + std::size_t(x1); i < e; ++i) {
          const bool mine = a[i] == kUnassigned;
          a[i] = mine ? id : a[i];
          out[filled_] = std::uint32_t(i);
          filled_ += mine && keep ? 1 : 0;
        }
      }
      if (keep) closeSupervoxel(s.moments());
    }

    // A leaf crossed by a depth break: each depth-connected piece of its valid pixels (4-connected across
    // continuous depth) a supervoxel. Two-pass connected components over the leaf (union-find on its local pixel
    // indices), then one scan that numbers the pieces by their first pixel and lists each one's points in cloud
    // order.
    void pieces(int x0, int y0, int x1, int y1) {
      const int W = x1 - x0, H = y1 - y0;
      std::int32_t* a = g_.pointToSupervoxel.data();
      const Eigen::Vector3f* pos = cloud_.positions.data();
      parent_.resize(std::size_t(W) * std::size_t(H));
      auto find = [&](std::int32_t k) {
        while (parent_[std::size_t(k)] != k) k = parent_[std::size_t(k)] = parent_[std::size_t(parent_[std::size_t(k)])];
        return k;
      };
      auto unite = [&](std::int32_t p, std::int32_t q) {
        p = find(p), q = find(q);
        if (p != q) parent_[std::size_t(std::max(p, q))] = std::min(p, q);  // the root is the first pixel
      };
      for (int ly = 0; ly < H; ++ly) {
        const std::size_t row = std::size_t(y0 + ly) * std::size_t(w_) + std::size_t(x0);
        for (int lx = 0; lx < W; ++lx) {
          const std::int32_t k = ly * W + lx;
          const std::size_t i = row + std::size_t(lx);
          if (a[i] != kUnassigned) {
            parent_[std::size_t(k)] = -1;
            continue;
          }
          parent_[std::size_t(k)] = k;
          const float z = pos[i].z();
          if (lx > 0 && parent_[std::size_t(k - 1)] >= 0 && continuous(z, pos[i - 1].z())) unite(k, k - 1);
          if (ly > 0 && parent_[std::size_t(k - W)] >= 0 && continuous(z, pos[i - std::size_t(w_)].z())) unite(k, k - W);
        }
      }
      // Number the pieces in the order of their first pixel (their roots) and count their points.
      counts_.clear();
      pieceOf_.assign(parent_.size(), -1);
      for (std::int32_t k = 0; k < W * H; ++k) {
        if (parent_[std::size_t(k)] < 0) continue;
        const std::int32_t r = find(k);
        if (r == k) {
          pieceOf_[std::size_t(k)] = std::int32_t(counts_.size());
          counts_.push_back(0);
        }
        pieceOf_[std::size_t(k)] = pieceOf_[std::size_t(r)];
        ++counts_[std::size_t(pieceOf_[std::size_t(k)])];
      }
      // Pieces big enough become supervoxels; their point lists are laid out one after the other.
      const std::size_t nPieces = counts_.size();
      ids_.assign(nPieces, kInvalid);
      starts_.assign(nPieces, 0);
      pieceMoments_.assign(nPieces, core::Moments{});
      std::size_t next = filled_;
      std::int32_t id = std::int32_t(g_.moments.size());
      for (std::size_t q = 0; q < nPieces; ++q) {
        if (counts_[q] < kMinPoints) continue;
        ids_[q] = id++;
        starts_[q] = next;
        next += counts_[q];
      }
      std::uint32_t* out = g_.pointIndices.data();
      for (int ly = 0; ly < H; ++ly) {
        const std::size_t row = std::size_t(y0 + ly) * std::size_t(w_) + std::size_t(x0);
        for (int lx = 0; lx < W; ++lx) {
          const std::int32_t q = pieceOf_[std::size_t(ly * W + lx)];
          if (q < 0) continue;
          const std::size_t i = row + std::size_t(lx);
          a[i] = ids_[std::size_t(q)];
          if (a[i] == kInvalid) continue;
          out[starts_[std::size_t(q)]++] = std::uint32_t(i);
          pieceMoments_[std::size_t(q)].add(pos[i]);
        }
      }
      for (std::size_t q = 0; q < nPieces; ++q) {
        if (ids_[q] == kInvalid) continue;
        filled_ = starts_[q];  // each piece's list now ends where its start pointer stopped
        closeSupervoxel(pieceMoments_[q]);
      }
      filled_ = next;
    }

    // Closes the supervoxel whose points were just listed.
    void closeSupervoxel(const core::Moments& m) {
      g_.moments.push_back(m);
      g_.pointOffsets.push_back(std::uint32_t(filled_));
    }

    const core::Cloud& cloud_;
    const int w_, h_, bw_, bh_;
    int cellBlocks_ = 4;
    const core::DepthNoise noise_;
    std::vector<Block> blocks_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
    // Connected components of the leaf being cut, reused: union-find parents (−1: not to label), each pixel's
    // piece, and each piece's points, supervoxel id, list position and moments.
    std::vector<std::int32_t> parent_, pieceOf_, ids_;
    std::vector<std::size_t> counts_, starts_;
    std::vector<core::Moments> pieceMoments_;
    std::size_t filled_ = 0;             // points listed so far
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
