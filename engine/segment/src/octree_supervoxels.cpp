// Fast supervoxels for unorganized clouds (prebuilt models, merged scans): an octree one level deep over a hashed
// grid of cells, split where it is not planar. No PCL, no per-point allocation: three passes over the points
// (bounds, keys, grouping) and one over each cell's points; adjacency from the cells' occupancy bit masks.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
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
constexpr int kLevels = 2;        // cells of seedResolution and 4 × seedResolution (Build::deferSparse)
constexpr int kMinOccupancy = 8;  // of a cell's 64 subcubes, on average over its region, for its level to keep it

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

// The id of the cell (or subcube) at (x, y, z) in `table`, kNoCell if none or if the coordinates are outside the
// key's range (a neighbour of a cell at the edge of it).
std::uint32_t findAt(const CellTable& table, std::int64_t x, std::int64_t y, std::int64_t z) {
  if (x < 0 || y < 0 || z < 0 || x > kMaxCell || y > kMaxCell || z > kMaxCell) return kNoCell;
  return table.find(packKey(std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)));
}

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

// What the levels build together: the supervoxels of every level, numbered level after level.
struct Levels {
  std::vector<std::int32_t> assignment;  // per point: its supervoxel, −1 for none
  std::vector<core::Moments> moments;
  std::vector<float> full;  // per supervoxel: the points of a full one at its level (SupervoxelGraph::fullPoints)
  Edges edges;
  double nominal = 0.0;     // the finest level's full supervoxel
  std::size_t assigned = 0;  // points with a supervoxel
  std::vector<std::pair<float, std::uint32_t>> levels;  // SupervoxelGraph::levels
};

// One level's state. Every point is read three times: for the bounds, for its subcube's sums, and for its
// supervoxel (and once more to list it); everything between works on the subcubes' sums, which are as many as the
// surfaces' area needs, whatever the density.
class Build {
 public:
  // The `points` points of `active` (all valid points when it is null), in cells of side `cell` counted from `lo`
  // (the cloud's lower bound, shared by every level so that the levels' grids nest: a level's subcubes are the
  // cells of the level below).
  Build(const core::Cloud& cloud, const core::SupervoxelParams& params, double cell, const Eigen::Vector3d& lo,
        const std::vector<std::uint8_t>* active, std::size_t points)
      : cloud_(cloud), active_(active), points_(points), cell_(cell), sub_(cell_ / kSide),
        origin_(cloud.sensorOrigin()), modelTolerance_(0.5 * double(params.voxelResolution)), lo_(lo) {}

  // Each active point's subcube (a hash table over packed subcube coordinates) and the subcubes' sums about their
  // cells' corners.
  void gather() {
    const std::size_t n = cloud_.size();
    // Neighbouring points (a scan line, a mesh's vertices) mostly share a subcube: the table is asked only when
    // the key changes.
    subOf_.assign(n, kNoCell);
    subTable_ = CellTable(points_ / 32);
    RecentKeys recent;
    std::uint64_t lastKey = ~0ull;
    std::uint32_t last = kNoCell;
    Eigen::Vector3d corner = Eigen::Vector3d::Zero();
    Sums run;  // the sums of the current run of points in one subcube, added to its sums when the run ends
    const double inv = 1.0 / sub_;
    const Eigen::Vector3d lo = lo_;
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud_.isValid(i) || (active_ && !(*active_)[i])) continue;
      const Eigen::Vector3f& p = cloud_.positions[i];
      const double px = double(p.x()), py = double(p.y()), pz = double(p.z());
      auto axis = [&](double v, double l) { return std::min(kMaxCell, std::uint32_t((v - l) * inv)); };
      const std::uint64_t key = packKey(axis(px, lo.x()), axis(py, lo.y()), axis(pz, lo.z()));
      if (key != lastKey) {
        if (last != kNoCell) subSums_[last] += run;
        run = Sums{};
        last = recent.findOrAdd(subTable_, key, std::uint32_t(subKeys_.size()));
        if (last == subKeys_.size()) subKeys_.push_back(key), subSums_.emplace_back();
        lastKey = key;
        corner = cellCorner(key);
      }
      subOf_[i] = last;
      run.add(px - corner.x(), py - corner.y(), pz - corner.z());
    }
    if (last != kNoCell) subSums_[last] += run;
  }

  // The cells (a second, smaller table, over the subcubes' keys divided by 4) with their occupancy masks, and
  // their subcubes listed in bit order.
  void makeCells() {
    const std::size_t subs = subKeys_.size();
    cells_ = CellTable(subs / 8);
    cellOfSub_.assign(subs, 0);
    std::vector<std::uint32_t>& cellOfSub = cellOfSub_;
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

  // Where the points are too sparse for this level's cells (the scan lines of a lidar far from it, a few
  // centimetres to metres apart): the regions of 4×4×4 cells (a cell of the next level) whose occupied cells have
  // fewer than kMinOccupancy occupied subcubes on average. A surface crossing a cell occupies 16 of its 64
  // subcubes or more, one scan line 4 to 10, and subcubes that do not touch give no adjacency: a plane seen as lines
  // would be lines. Whole regions, not single cells: a straggler or the sliver of a surface at its border is sparse
  // in its cell, but not its region. (Deferring instead the sparse cells of regions where they are at least half
  // left the cells that two scan lines cross at the first level: the synthetic scan-line floor's IoU fell from 0.88
  // to 0.69 and pcl_room_scan1's share on surfaces to 89.5 %.) A region where a sparse floor meets a dense wall
  // stays at this level whole: that band of the floor is lines. Their points are marked in `next` for the next
  // level; they take no part here. Returns how many were marked.
  std::size_t deferSparse(std::vector<std::uint8_t>& next) {
    const std::size_t cells = cellKeys_.size();
    CellTable regions(cells / 16);
    std::vector<std::uint32_t> regionOf(cells), occupied, subcubes;
    for (std::size_t c = 0; c < cells; ++c) {
      const std::uint64_t k = cellKeys_[c];
      const std::uint64_t key = packKey(keyAxis(k, 0) / kSide, keyAxis(k, 1) / kSide, keyAxis(k, 2) / kSide);
      const std::uint32_t r = regions.findOrAdd(key, std::uint32_t(occupied.size()));
      if (r == occupied.size()) occupied.push_back(0), subcubes.push_back(0);
      regionOf[c] = r;
      ++occupied[r];
      subcubes[r] += std::uint32_t(std::popcount(cellMask_[c]));
    }
    deferred_.assign(cells, 0);
    bool any = false;
    for (std::size_t c = 0; c < cells; ++c) {
      const std::uint32_t r = regionOf[c];
      if (subcubes[r] < std::uint32_t(kMinOccupancy) * occupied[r]) deferred_[c] = 1, any = true;
    }
    std::size_t marked = 0;
    if (!any) return marked;
    for (std::size_t i = 0; i < subOf_.size(); ++i)
      if (subOf_[i] != kNoCell && deferred_[cellOfSub_[subOf_[i]]]) next[i] = 1, ++marked;
    return marked;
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
      if (deferred_.empty() || !deferred_[c]) cellOctree(c);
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
        const std::uint32_t o = findAt(cells_, x, y, z);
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
  // they are appended to `out`, numbered after those of the levels before, and each point of theirs assigned.
  void absorbInto(Levels& out) {
    std::vector<std::uint32_t>& w = wholeCounts_;
    if (w.empty())  // no cell kept whole: the median supervoxel
      for (const auto& m : moments_) w.push_back(std::uint32_t(m.weight()));
    double nominal = 0.0;
    if (!w.empty()) {
      std::nth_element(w.begin(), w.begin() + std::ptrdiff_t(w.size() / 2), w.end());
      nominal = double(w[w.size() / 2]);
      const std::vector<std::uint32_t> into =
          absorptionTargets(moments_, edges_, 0.25 * nominal, [&](const core::Moments& m) {
            const double t = 1.5 * tolerance(m.mean().cast<double>());
            return t * t;
          });
      const std::vector<std::int32_t> id = mergeAbsorbed(into, moments_, edges_);
      for (auto& o : subOwner_) o = o < 0 ? -1 : id[std::size_t(o)];
    }
    const auto first = std::int32_t(out.moments.size());
    for (auto& o : subOwner_)
      if (o >= 0) o += first;
    for (std::size_t i = 0; i < subOf_.size(); ++i)
      if (subOf_[i] != kNoCell && subOwner_[subOf_[i]] >= 0) out.assignment[i] = subOwner_[subOf_[i]], ++out.assigned;
    for (auto [x, y] : edges_) out.edges.emplace_back(x + std::uint32_t(first), y + std::uint32_t(first));
    out.full.insert(out.full.end(), moments_.size(), float(nominal));
    out.moments.insert(out.moments.end(), moments_.begin(), moments_.end());
    if (out.nominal == 0.0) out.nominal = nominal;
  }

  // Edges from this level's supervoxels to those of a coarser level, `up` levels above, whose subcubes touch the
  // cells next to this level's deferred cells (the only places where the two meet). A cell of this level is a
  // subcube of the next, 4^(up−1) cells a side of one `up` levels above.
  void linkTo(const Build& coarse, int up, Edges& edges) const {
    if (deferred_.empty()) return;
    std::vector<std::uint8_t> seam(cellKeys_.size(), 0);
    for (std::size_t c = 0; c < cellKeys_.size(); ++c)
      if (deferred_[c]) forBlock(c, [&](std::uint32_t o) { seam[o] = !deferred_[o]; });
    const std::uint32_t div = 1u << (2 * (up - 1));
    std::vector<std::int32_t> fine, near;
    for (std::size_t c = 0; c < cellKeys_.size(); ++c) {
      if (!seam[c]) continue;
      fine.clear();
      for (std::uint32_t k = cellSubStart_[c]; k < cellSubStart_[c + 1]; ++k)
        if (const std::int32_t o = subOwner_[cellSubs_[k]]; o >= 0) fine.push_back(o);
      std::sort(fine.begin(), fine.end());
      fine.erase(std::unique(fine.begin(), fine.end()), fine.end());
      near.clear();
      const std::int64_t x = keyAxis(cellKeys_[c], 0) / div, y = keyAxis(cellKeys_[c], 1) / div,
                         z = keyAxis(cellKeys_[c], 2) / div;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (const std::int32_t o = coarse.ownerAt(x + dx, y + dy, z + dz); o >= 0) near.push_back(o);
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      for (std::int32_t f : fine)
        for (std::int32_t o : near) edges.emplace_back(std::uint32_t(f), std::uint32_t(o));
    }
  }

 private:
  // The supervoxel (numbered as in Levels) owning the subcube at (x, y, z), −1 if none.
  std::int32_t ownerAt(std::int64_t x, std::int64_t y, std::int64_t z) const {
    const std::uint32_t s = findAt(subTable_, x, y, z);
    return s == kNoCell ? -1 : subOwner_[s];
  }

  // f(o) for every occupied cell o of the 3×3×3 block around cell c (c included).
  template <class F>
  void forBlock(std::size_t c, F&& f) const {
    const std::uint64_t key = cellKeys_[c];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int64_t x = std::int64_t(keyAxis(key, 0)) + dx, y = std::int64_t(keyAxis(key, 1)) + dy,
                             z = std::int64_t(keyAxis(key, 2)) + dz;
          if (const std::uint32_t o = findAt(cells_, x, y, z); o != kNoCell) f(o);
        }
  }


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
  const std::vector<std::uint8_t>* active_;  // the points of this level (null: every valid point)
  const std::size_t points_;                 // how many
  const double cell_, sub_;  // the cells' and subcubes' sides, m
  const std::optional<Eigen::Vector3f> origin_;
  const double modelTolerance_;
  const core::DepthNoise noise_;
  const Eigen::Vector3d lo_;
  CellTable subTable_{0};
  std::vector<std::uint32_t> subOf_;        // per point: its subcube (kNoCell: invalid or not of this level)
  std::vector<std::uint64_t> subKeys_;      // per subcube: its packed coordinates
  std::vector<Sums> subSums_;               // per subcube: its points' sums about its cell's corner
  std::vector<std::int32_t> subOwner_;      // per subcube: its supervoxel (−1: none; after absorbInto, numbered as in Levels)
  CellTable cells_{0};
  std::vector<std::uint64_t> cellKeys_, cellMask_;       // per cell: its coordinates, its occupied subcubes
  std::vector<std::uint32_t> cellSubStart_, cellSubs_;   // per cell: its subcubes in bit order
  std::vector<std::uint32_t> cellOfSub_;                 // per subcube: its cell
  std::vector<std::uint8_t> deferred_;                   // per cell: left to the next level (deferSparse)
  std::vector<std::uint32_t> groupStart_;  // per cell: its first supervoxel (they are numbered cell by cell)
  std::vector<std::uint64_t> groupMask_;   // per supervoxel until absorption: its subcubes in its cell
  std::vector<core::Moments> moments_;      // per supervoxel
  std::vector<std::uint32_t> wholeCounts_;  // the points of each cell kept whole as one supervoxel
  Edges edges_;
};

// The valid points' lower bound and count, and whether cells of `cell` metres (subcubes of a quarter of that) can
// key the cloud's extent.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  std::size_t valid = 0;
};
core::Result<Bounds> boundsFor(const core::Cloud& cloud, double cell) {
  Eigen::Array3f lof = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity()), hif = -lof;
  Bounds b;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Array3f p = cloud.positions[i].array();
    lof = lof.min(p), hif = hif.max(p);
    ++b.valid;
  }
  if (b.valid == 0) return core::makeError("supervoxels: the cloud has no valid points");
  b.lo = lof.cast<double>().matrix();
  const double span = (hif.cast<double>().matrix() - b.lo).maxCoeff();
  if (!(span / (cell / kSide) < double(kMaxCell)))
    return core::makeError("supervoxels: the cloud spans " + std::to_string(span) + " m, more than fast supervoxels' " +
                           std::to_string(double(kMaxCell) * cell / kSide) + " m at a seed resolution of " +
                           std::to_string(cell) + " m");
  return b;
}

}  // namespace

core::Result<std::vector<std::uint8_t>> sparsePoints(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                                     std::size_t& count) {
  const double cell = double(params.seedResolution);
  auto bounds = boundsFor(cloud, cell);
  if (!bounds) return bounds.error();
  Build b(cloud, params, cell, bounds->lo, nullptr, bounds->valid);
  b.gather();
  b.makeCells();
  std::vector<std::uint8_t> sparse(cloud.size(), 0);
  count = b.deferSparse(sparse);
  return sparse;
}

core::Result<SupervoxelGraph> buildOctreeSupervoxels(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                                     const core::Progress& progress) {
  if (progress.cancelled()) return core::makeError("cancelled");
  const std::size_t n = cloud.size();
  const double cell = double(params.seedResolution);
  auto bounds = boundsFor(cloud, cell);
  if (!bounds) return bounds.error();
  const Eigen::Vector3d lo = bounds->lo;
  const std::size_t valid = bounds->valid;

  // Level 0 has cells of seedResolution; where the points are too sparse for them (Build::deferSparse), level 1
  // takes them in cells four times as wide (32 cm by default: scan lines up to 8 cm apart still touch). A third
  // level, 16 times as wide, took the last 5 % of pcl_room_scan1's points onto surfaces, but its 1.28 m cells
  // gathered the stragglers of separate objects of the NavVis offices into one supervoxel (Hoover 5 of 44 parts
  // fell to 1): two levels, until sparse supervoxels can tell a far wall from clutter.
  Levels out;
  out.assignment.assign(n, -1);
  std::vector<std::unique_ptr<Build>> levels;
  std::vector<std::uint8_t> active, next;
  std::size_t points = valid, deferred = 0;
  for (int level = 0; level < kLevels; ++level) {
    const double side = cell * double(1 << (2 * level));
    levels.push_back(std::make_unique<Build>(cloud, params, side, lo, level == 0 ? nullptr : &active, points));
    Build& b = *levels.back();
    b.gather();
    b.makeCells();
    if (level + 1 < kLevels) {
      next.assign(n, 0);
      deferred = b.deferSparse(next);
    }
    if (!b.partition(progress)) return core::makeError("cancelled");
    b.connect();
    const std::size_t before = out.assigned;
    b.absorbInto(out);
    out.levels.emplace_back(float(side), std::uint32_t(out.assigned - before));
    if (level + 1 == kLevels || deferred == 0) break;
    active.swap(next);
    points = deferred;
  }
  for (std::size_t f = 0; f < levels.size(); ++f)
    for (std::size_t c = f + 1; c < levels.size(); ++c) levels[f]->linkTo(*levels[c], int(c - f), out.edges);
  progress.report("supervoxels", 0.9f);

  SupervoxelGraph g;
  g.pointToSupervoxel = std::move(out.assignment);
  listPoints(g, out.moments.size());
  g.moments = std::move(out.moments);
  g.nominalPoints = out.nominal;
  g.levels = std::move(out.levels);
  if (levels.size() > 1) g.fullPoints = std::move(out.full);
  finishSupervoxelGraph(cloud, g, std::move(out.edges));
  progress.report("supervoxels", 1.0f);
  return g;
}

}  // namespace arsurf::segment::fast
