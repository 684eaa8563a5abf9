// Fast supervoxels for unorganized clouds (prebuilt models, merged scans): an octree one level deep over a hashed
// grid of cells, split where it is not planar. No PCL, no per-point allocation: three passes over the points
// (bounds, keys, grouping) and one over each cell's points; adjacency from the cells' occupancy bit masks.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "arsurf/core/sensor_noise.h"
#include "fast_common.h"
#include "graph_rows.h"

namespace arsurf::segment::fast {
namespace {

// A cell of seedResolution is cut in 4×4×4 subcubes, one bit each of a 64-bit mask (bit sx + 4 sy + 16 sz). The
// octree's nodes are the cell (all 64) and its octants (2×2×2 subcubes); the subcubes are the resolution at which
// pieces are told apart and neighbours found, and they carry the sums. The octants are not split further: where a
// model's noise is unknown and above the plane tolerance (a far wall's σ of 2.6 cm in the built-in room taken as a
// model), every node would fail the plane test, and subcube leaves would hold a fixed share of a cell's points
// that turned into ever more supervoxels of their own as the density grew (6,000 at 0.25 M points, 32,000 at 4 M,
// with Hoover 9/10 falling to 7/10); octant leaves keep the count and the scores the same at every density.
constexpr int kSide = 4;
constexpr std::uint64_t kOctant0 = 0x0000000000330033ull;  // the subcubes of octant (0, 0, 0)
constexpr std::uint32_t kMinPoints = 3;                    // fewer have no defined normal
constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();
// Cell coordinates, counted from the cloud's lower bound, are packed 21 bits per axis into one 64-bit key: a
// bijection (no collisions to resolve, unlike a pairing of signed coordinates that must fold them first), over
// 2²¹ cells a side (168 km at the default 8 cm).
constexpr int kKeyBits = 21;
constexpr std::uint32_t kMaxCell = (1u << kKeyBits) - 1;

constexpr std::uint64_t packKey(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return (std::uint64_t(x) << (2 * kKeyBits)) | (std::uint64_t(y) << kKeyBits) | std::uint64_t(z);
}
constexpr std::uint32_t keyAxis(std::uint64_t key, int axis) {
  return std::uint32_t(key >> (kKeyBits * (2 - axis))) & kMaxCell;
}

// Open addressing with linear probing, keys → dense ids, each slot a key and its id together (one cache line per
// probe). Fibonacci hashing spreads the packed coordinates (whose low bits are z) over the table; it doubles at
// half load. Empty slots hold a key packKey never makes.
class CellTable {
 public:
  explicit CellTable(std::size_t expected) { resize(std::bit_ceil(std::max<std::size_t>(64, 2 * expected))); }

  // The id of key, adding it with id `next` if it is new.
  std::uint32_t findOrAdd(std::uint64_t key, std::uint32_t next) {
    if (2 * (used_ + 1) > slots_.size()) resize(2 * slots_.size());
    for (std::size_t i = slot(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i].key == key) return slots_[i].id;
      if (slots_[i].key == kEmpty) {
        slots_[i] = {key, next}, ++used_;
        return next;
      }
    }
  }
  std::uint32_t find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i].key == key) return slots_[i].id;
      if (slots_[i].key == kEmpty) return kNoCell;
    }
  }

 private:
  static constexpr std::uint64_t kEmpty = ~0ull;
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t id = 0;
  };
  std::size_t slot(std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  void resize(std::size_t capacity) {
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    shift_ = 64 - std::countr_zero(capacity);
    for (const Slot& s : old) {
      if (s.key == kEmpty) continue;
      std::size_t j = slot(s.key);
      while (slots_[j].key != kEmpty) j = (j + 1) & (capacity - 1);
      slots_[j] = s;
    }
  }
  std::vector<Slot> slots_;
  int shift_ = 0;
  std::size_t used_ = 0;
};

// A direct-mapped cache of recently used keys in front of a CellTable, small enough for the L1 cache: the points
// of a scan line fall in the subcubes its previous lines did.
class RecentKeys {
 public:
  std::uint32_t findOrAdd(CellTable& table, std::uint64_t key, std::uint32_t next) {
    Entry& e = entries_[std::size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - kBits))];
    if (e.key != key) e = {key, table.findOrAdd(key, next)};
    return e.id;
  }

 private:
  static constexpr int kBits = 10;
  struct Entry {
    std::uint64_t key = ~0ull;
    std::uint32_t id = 0;
  };
  std::array<Entry, std::size_t(1) << kBits> entries_{};
};

// The 26-neighbourhood dilation of a 4×4×4 mask: shifts along x, y and z, with the bits that would wrap to the
// next row masked off.
constexpr std::uint64_t maskWhere(bool (*pred)(int, int, int)) {
  std::uint64_t m = 0;
  for (int b = 0; b < 64; ++b)
    if (pred(b % kSide, (b / kSide) % kSide, b / (kSide * kSide))) m |= 1ull << b;
  return m;
}
constexpr std::uint64_t kNotX0 = maskWhere([](int x, int, int) { return x != 0; });
constexpr std::uint64_t kNotX3 = maskWhere([](int x, int, int) { return x != kSide - 1; });
constexpr std::uint64_t kNotY0 = maskWhere([](int, int y, int) { return y != 0; });
constexpr std::uint64_t kNotY3 = maskWhere([](int, int y, int) { return y != kSide - 1; });

constexpr std::uint64_t dilate(std::uint64_t m) {
  m |= ((m << 1) & kNotX0) | ((m >> 1) & kNotX3);
  m |= ((m << kSide) & kNotY0) | ((m >> kSide) & kNotY3);
  return m | (m << (kSide * kSide)) | (m >> (kSide * kSide));
}

// The part of a 4×4×4 mask's 26-neighbourhood that lies in the neighbouring cell at offset (cx, cy, cz), in that
// cell's bits: along an axis of offset ±1 the face layer moves to the opposite face, along one of offset 0 the mask
// is dilated. (0, 0, 0) is dilate().
constexpr std::uint64_t spill(std::uint64_t m, int cx, int cy, int cz) {
  constexpr std::uint64_t kX0 = ~kNotX0, kX3 = ~kNotX3, kY0 = ~kNotY0, kY3 = ~kNotY3;
  constexpr std::uint64_t kZ0 = 0xFFFFull, kZ3 = 0xFFFFull << 48;
  constexpr int sy = kSide, sz = kSide * kSide;
  m = cx == 0 ? m | ((m << 1) & kNotX0) | ((m >> 1) & kNotX3) : (cx > 0 ? (m & kX3) >> 3 : (m & kX0) << 3);
  m = cy == 0 ? m | ((m << sy) & kNotY0) | ((m >> sy) & kNotY3) : (cy > 0 ? (m & kY3) >> (3 * sy) : (m & kY0) << (3 * sy));
  return cz == 0 ? m | (m << sz) | (m >> sz) : (cz > 0 ? (m & kZ3) >> (3 * sz) : (m & kZ0) << (3 * sz));
}

// The 13 of the 26 neighbouring cells that come after (0, 0, 0) in z, y, x order: each adjacent pair once.
constexpr std::array<std::array<int, 3>, 13> kForward = [] {
  std::array<std::array<int, 3>, 13> d{};
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)))) d[std::size_t(k++)] = {dx, dy, dz};
  return d;
}();

// One build's state. Every point is read three times: for the bounds, for its subcube's sums, and for its
// supervoxel (and once more to list it); everything between works on the subcubes' sums, which are as many as the
// surfaces' area needs, whatever the density.
class Build {
 public:
  Build(const core::Cloud& cloud, const core::SupervoxelParams& params)
      : cloud_(cloud), cell_(double(params.seedResolution)), sub_(cell_ / kSide), origin_(cloud.sensorOrigin()),
        modelTolerance_(0.5 * double(params.voxelResolution)) {}

  // The valid points' bounds, then each one's subcube (a hash table over packed subcube coordinates) and the
  // subcubes' sums about their cells' corners. Fails with the reason.
  core::Status gather() {
    const std::size_t n = cloud_.size();
    Eigen::Array3f lof = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity()), hif = -lof;
    std::size_t valid = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud_.isValid(i)) continue;
      const Eigen::Array3f p = cloud_.positions[i].array();
      lof = lof.min(p), hif = hif.max(p);
      ++valid;
    }
    const Eigen::Vector3d lo = lof.cast<double>().matrix(), hi = hif.cast<double>().matrix();
    if (valid == 0) return core::makeError("supervoxels: the cloud has no valid points");
    const double span = (hi - lo).maxCoeff();
    if (!(span / sub_ < double(kMaxCell)))
      return core::makeError("supervoxels: the cloud spans " + std::to_string(span) + " m, more than fast supervoxels' " +
                             std::to_string(double(kMaxCell) * sub_) + " m at a seed resolution of " +
                             std::to_string(cell_) + " m");
    lo_ = lo;
    // Neighbouring points (a scan line, a mesh's vertices) mostly share a subcube: the table is asked only when
    // the key changes.
    subOf_.assign(n, kNoCell);
    CellTable table(valid / 32);
    RecentKeys recent;
    std::uint64_t lastKey = ~0ull;
    std::uint32_t last = kNoCell;
    Eigen::Vector3d corner = Eigen::Vector3d::Zero();
    Sums run;  // the sums of the current run of points in one subcube, added to its sums when the run ends
    const double inv = 1.0 / sub_;
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud_.isValid(i)) continue;
      const Eigen::Vector3f& p = cloud_.positions[i];
      const double px = double(p.x()), py = double(p.y()), pz = double(p.z());
      auto axis = [&](double v, double l) { return std::min(kMaxCell, std::uint32_t((v - l) * inv)); };
      const std::uint64_t key = packKey(axis(px, lo.x()), axis(py, lo.y()), axis(pz, lo.z()));
      if (key != lastKey) {
        if (last != kNoCell) subSums_[last] += run;
        run = Sums{};
        last = recent.findOrAdd(table, key, std::uint32_t(subKeys_.size()));
        if (last == subKeys_.size()) subKeys_.push_back(key), subSums_.emplace_back();
        lastKey = key;
        corner = cellCorner(key);
      }
      subOf_[i] = last;
      run.add(px - corner.x(), py - corner.y(), pz - corner.z());
    }
    if (last != kNoCell) subSums_[last] += run;
    return {};
  }

  // The cells (a second, smaller table, over the subcubes' keys divided by 4) with their occupancy masks, and
  // their subcubes listed in bit order.
  void makeCells() {
    const std::size_t subs = subKeys_.size();
    cells_ = CellTable(subs / 8);
    std::vector<std::uint32_t> cellOfSub(subs);
    for (std::size_t s = 0; s < subs; ++s) {
      const std::uint64_t key = cellKey(subKeys_[s]);
      const std::uint32_t c = cells_.findOrAdd(key, std::uint32_t(cellKeys_.size()));
      if (c == cellKeys_.size()) cellKeys_.push_back(key), cellMask_.push_back(0);
      cellOfSub[s] = c;
      cellMask_[c] |= 1ull << bitOf(subKeys_[s]);
    }
    const std::size_t cells = cellKeys_.size();
    cellSubStart_.assign(cells + 1, 0);
    for (std::size_t c = 0; c < cells; ++c) cellSubStart_[c + 1] = cellSubStart_[c] + std::uint32_t(std::popcount(cellMask_[c]));
    cellSubs_.resize(subs);
    for (std::size_t s = 0; s < subs; ++s) {
      const std::uint32_t c = cellOfSub[s];
      const std::uint64_t below = cellMask_[c] & ((1ull << bitOf(subKeys_[s])) - 1);
      cellSubs_[cellSubStart_[c] + std::uint32_t(std::popcount(below))] = std::uint32_t(s);
    }
  }

  // Each cell's octree: the cell kept whole if its points are one plane, else its octants; each node kept is cut
  // into its 26-connected groups of occupied subcubes, each a supervoxel.
  bool partition(const core::Progress& progress) {
    const std::size_t cells = cellKeys_.size();
    subOwner_.assign(subKeys_.size(), -1);
    groupStart_.assign(cells + 1, 0);
    for (std::size_t c = 0; c < cells; ++c) {
      if (c % 4096 == 0) {
        if (progress.cancelled()) return false;
        progress.report("supervoxels", 0.5f + 0.3f * float(c) / float(cells));
      }
      cellOctree(c);
      groupStart_[c + 1] = std::uint32_t(groupMask_.size());
    }
    return true;
  }

  // Supervoxels whose subcubes touch (26-adjacent, within a cell or across cells) are neighbours.
  void connect() {
    const std::size_t cells = cellKeys_.size();
    for (std::size_t c = 0; c < cells; ++c) {
      const std::uint64_t key = cellKeys_[c];
      const std::uint32_t g0 = groupStart_[c], g1 = groupStart_[c + 1];
      for (std::uint32_t i = g0; i < g1; ++i) {
        const std::uint64_t near = dilate(groupMask_[i]);
        for (std::uint32_t j = i + 1; j < g1; ++j)
          if (near & groupMask_[j]) edges_.emplace_back(i, j);
      }
      for (const auto& d : kForward) {
        const std::int64_t x = std::int64_t(keyAxis(key, 0)) + d[0], y = std::int64_t(keyAxis(key, 1)) + d[1],
                           z = std::int64_t(keyAxis(key, 2)) + d[2];
        if (x < 0 || y < 0 || z < 0 || x > kMaxCell || y > kMaxCell || z > kMaxCell) continue;
        const std::uint32_t o = cells_.find(packKey(std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)));
        if (o == kNoCell || !(spill(cellMask_[c], d[0], d[1], d[2]) & cellMask_[o])) continue;
        for (std::uint32_t i = g0; i < g1; ++i) {
          const std::uint64_t near = spill(groupMask_[i], d[0], d[1], d[2]);
          if (!(near & cellMask_[o])) continue;
          for (std::uint32_t j = groupStart_[o]; j < groupStart_[o + 1]; ++j)
            if (near & groupMask_[j]) edges_.emplace_back(i, j);
        }
      }
    }
  }

  // Supervoxels under a quarter of a typical whole cell's points (the median over the cells kept whole) join the
  // neighbour whose plane they fit within 1.5 times the plane tolerance (3 σ where the tolerance is 2 σ). Then
  // every point gets its supervoxel, and the supervoxels their point lists (a counting sort).
  void absorbAndAssign() {
    std::vector<std::uint32_t>& w = wholeCounts_;
    if (w.empty())  // no cell kept whole: the median supervoxel
      for (const auto& m : moments_) w.push_back(std::uint32_t(m.weight()));
    if (!w.empty()) {
      std::nth_element(w.begin(), w.begin() + std::ptrdiff_t(w.size() / 2), w.end());
      nominal_ = double(w[w.size() / 2]);
      const std::vector<std::uint32_t> into =
          absorptionTargets(moments_, edges_, 0.25 * nominal_, [&](const core::Moments& m) {
            const double t = 1.5 * tolerance(m.mean().cast<double>());
            return t * t;
          });
      const std::vector<std::int32_t> id = mergeAbsorbed(into, moments_, edges_);
      for (auto& o : subOwner_) o = o < 0 ? -1 : id[std::size_t(o)];
    }

    auto& a = g_.pointToSupervoxel;
    a.resize(cloud_.size());
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = subOf_[i] == kNoCell ? -1 : subOwner_[subOf_[i]];
    listPoints(g_, moments_.size());
    g_.moments = std::move(moments_);
  }

  SupervoxelGraph finish() {
    g_.nominalPoints = nominal_;
    finishSupervoxelGraph(cloud_, g_, std::move(edges_));
    return std::move(g_);
  }

 private:

  static constexpr std::uint64_t cellKey(std::uint64_t subKey) {
    return packKey(keyAxis(subKey, 0) / kSide, keyAxis(subKey, 1) / kSide, keyAxis(subKey, 2) / kSide);
  }
  static constexpr int bitOf(std::uint64_t subKey) {
    return int(keyAxis(subKey, 0) % kSide) + kSide * int(keyAxis(subKey, 1) % kSide) +
           kSide * kSide * int(keyAxis(subKey, 2) % kSide);
  }
  Eigen::Vector3d cellCorner(std::uint64_t subKey) const {
    const std::uint64_t c = cellKey(subKey);
    return lo_ + cell_ * Eigen::Vector3d(double(keyAxis(c, 0)), double(keyAxis(c, 1)), double(keyAxis(c, 2)));
  }

  // The RMS distance to a plane within which points count as one plane: 2 σ of the sensor's depth noise at their
  // range when the cloud has a sensor, else half a voxel (VCCS's voxel resolution: detail it cannot see either).
  double tolerance(const Eigen::Vector3d& at) const {
    return origin_ ? 2.0 * noise_.sigma((at - origin_->cast<double>()).norm()) : modelTolerance_;
  }
  bool planar(const Sums& s, const Eigen::Vector3d& corner) const {
    const double t = tolerance(corner + Eigen::Vector3d(s.x, s.y, s.z) / s.n);
    return s.planeVarianceAtMost(t * t);
  }

  void cellOctree(std::size_t c) {
    const std::uint64_t mask = cellMask_[c];
    std::array<const Sums*, 64> sub{};
    for (std::uint32_t k = cellSubStart_[c]; k < cellSubStart_[c + 1]; ++k) {
      const std::uint32_t s = cellSubs_[k];
      sub[std::size_t(bitOf(subKeys_[s]))] = &subSums_[s];
    }
    const std::uint32_t* subs = cellSubs_.data() + cellSubStart_[c];
    auto sumOf = [&](std::uint64_t m) {
      Sums s;
      for (; m; m &= m - 1) s += *sub[std::size_t(std::countr_zero(m))];
      return s;
    };
    const Eigen::Vector3d corner = cellCorner(subKeys_[subs[0]]);
    auto own = [&](std::uint64_t group, std::uint32_t id) {
      for (std::uint64_t m = group; m; m &= m - 1) {
        const std::uint64_t below = mask & ((1ull << std::countr_zero(m)) - 1);
        subOwner_[subs[std::popcount(below)]] = std::int32_t(id);
      }
    };
    // A node kept together: each of its 26-connected groups of subcubes a supervoxel, but for groups of too few
    // points, kept aside.
    std::uint64_t tiny = 0;
    auto keep = [&](std::uint64_t node, bool wholeCell) {
      for (std::uint64_t rest = node; rest;) {
        std::uint64_t group = rest & (~rest + 1);
        for (std::uint64_t grown = dilate(group) & node; grown != group; grown = dilate(group) & node) group = grown;
        rest &= ~group;
        const Sums s = sumOf(group);
        if (s.n < double(kMinPoints)) {
          tiny |= group;
          continue;
        }
        const auto id = std::uint32_t(moments_.size());
        if (wholeCell && group == node) wholeCounts_.push_back(std::uint32_t(s.n));
        own(group, id);
        moments_.push_back(s.moments(corner));
        groupMask_.push_back(group);
      }
    };
    const std::size_t first = groupMask_.size();
    const Sums all = sumOf(mask);
    if (all.n < double(kMinPoints) || planar(all, corner)) {
      keep(mask, true);
    } else {
      for (int o = 0; o < 8; ++o) {
        const int shift = 2 * (o & 1) + 2 * kSide * ((o >> 1) & 1) + 2 * kSide * kSide * (o >> 2);
        if (const std::uint64_t octant = (kOctant0 << shift) & mask) keep(octant, false);
      }
    }
    // A group of one or two points (a noisy surface's stragglers) joins the largest supervoxel of its cell that it
    // touches; with none, its points are in no supervoxel.
    for (std::uint64_t m = tiny; m; m &= m - 1) {
      const std::uint64_t bit = m & (~m + 1), near = dilate(bit);
      const std::size_t none = groupMask_.size();
      std::size_t best = none;
      for (std::size_t k = first; k < groupMask_.size(); ++k)
        if ((groupMask_[k] & near) && (best == none || moments_[k].weight() > moments_[best].weight())) best = k;
      if (best == none) continue;
      own(bit, std::uint32_t(best));
      moments_[best].merge(sub[std::size_t(std::countr_zero(bit))]->moments(corner));
      groupMask_[best] |= bit;
    }
  }

  const core::Cloud& cloud_;
  const double cell_, sub_;  // the cells' and subcubes' sides, m
  const std::optional<Eigen::Vector3f> origin_;
  const double modelTolerance_;
  const core::DepthNoise noise_;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  std::vector<std::uint32_t> subOf_;        // per point: its subcube (kNoCell: invalid)
  std::vector<std::uint64_t> subKeys_;      // per subcube: its packed coordinates
  std::vector<Sums> subSums_;               // per subcube: its points' sums about its cell's corner
  std::vector<std::int32_t> subOwner_;      // per subcube: its supervoxel (−1: none)
  CellTable cells_{0};
  std::vector<std::uint64_t> cellKeys_, cellMask_;       // per cell: its coordinates, its occupied subcubes
  std::vector<std::uint32_t> cellSubStart_, cellSubs_;   // per cell: its subcubes in bit order
  std::vector<std::uint32_t> groupStart_;  // per cell: its first supervoxel (they are numbered cell by cell)
  std::vector<std::uint64_t> groupMask_;   // per supervoxel until absorption: its subcubes in its cell
  std::vector<core::Moments> moments_;      // per supervoxel
  std::vector<std::uint32_t> wholeCounts_;  // the points of each cell kept whole as one supervoxel
  Edges edges_;
  double nominal_ = 0.0;
  SupervoxelGraph g_;
};

}  // namespace

core::Result<SupervoxelGraph> buildOctreeSupervoxels(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                                     const core::Progress& progress) {
  if (progress.cancelled()) return core::makeError("cancelled");
  Build b(cloud, params);
  if (auto s = b.gather(); !s) return s.error();
  progress.report("supervoxels", 0.5f);
  b.makeCells();
  if (!b.partition(progress)) return core::makeError("cancelled");
  b.connect();
  b.absorbAndAssign();
  progress.report("supervoxels", 1.0f);
  return b.finish();
}

}  // namespace arsurf::segment::fast
