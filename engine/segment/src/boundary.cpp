// Plane boundaries: an occupancy grid in each plane's frame, closed, its holes and outlines traced along the cells'
// edges and simplified (docs/method.md §5.3).
#include "arsurf/segment/boundary.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <bit>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "lanes.h"

namespace arsurf::segment {
namespace {

constexpr std::size_t kMaxCells = std::size_t(1) << 22;  // a plane's grid: 4 M cells at most (16 MB)
constexpr float kMinCell = 0.002f, kMaxCell = 0.25f;      // m
constexpr double kMinHole = 0.0025;                       // m²: 5 × 5 cm
constexpr std::size_t kMinHoleCells = 25, kMinPartCells = 4;
// Cells: the closing's reach. The grid's side is 1.2 times the points' mean spacing, so that the outline lies
// little beyond the points (half a cell on average); the closing fills the gaps between cells where the points are
// sparser than that (a plane seen obliquely, whose spacing is larger across the rays' direction).
constexpr float kCellSpacings = 1.2f;
constexpr int kClosing = 2;

// A plane's grid: cell (i, j) covers x in [x0 + i c, x0 + (i + 1) c), z likewise; one bit a cell, rows of `words`
// 64-bit words, so that the closing and the fills work on 64 cells at a time.
struct Grid {
  float cell = 0.0f, x0 = 0.0f, z0 = 0.0f;
  int w = 0, h = 0, words = 0;
  std::vector<std::uint64_t> bits;
  std::vector<std::uint8_t> cells;  // the pass's marks, a byte a cell (0xff: marked), packed into bits after
  void resize(int width, int height) {
    w = width, h = height, words = (w + 63) / 64;
    bits.assign(std::size_t(words) * std::size_t(h), 0);
    cells.assign(std::size_t(w) * std::size_t(h), 0);
  }
  // The marks into bits, 16 cells at a time.
  void pack() {
    for (int j = 0; j < h; ++j) {
      const std::uint8_t* c = cells.data() + std::size_t(j) * std::size_t(w);
      std::uint64_t* r = row(j);
      int i = 0;
#if defined(__SSE2__)
      for (; i + 16 <= w; i += 16) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(c + i));
        r[i >> 6] |= std::uint64_t(unsigned(_mm_movemask_epi8(v))) << (i & 63);
      }
#endif
      for (; i < w; ++i)
        if (c[i]) r[i >> 6] |= std::uint64_t(1) << (i & 63);
    }
    cells = {};
  }
  bool empty() const { return bits.empty(); }
  std::uint64_t* row(int j) { return bits.data() + std::size_t(j) * std::size_t(words); }
  const std::uint64_t* row(int j) const { return bits.data() + std::size_t(j) * std::size_t(words); }
  // The bits of row j's word k that are cells of the grid (the last word's tail is not).
  std::uint64_t valid(int k) const {
    const int tail = w - 64 * k;
    return tail >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << tail) - 1;
  }
};

using Bits = std::vector<std::uint64_t>;

// In word k of a row of `words` words (r), each cell's left neighbour (cell i − 1 at bit i), and its right one
// (cell i + 1 at bit i); beyond the row is empty.
std::uint64_t leftNeighbours(const std::uint64_t* r, std::size_t k) {
  return (r[k] << 1) | (k > 0 ? r[k - 1] >> 63 : 0);
}
std::uint64_t rightNeighbours(const std::uint64_t* r, std::size_t k, std::size_t words) {
  return (r[k] >> 1) | (k + 1 < words ? r[k + 1] << 63 : 0);
}

// Each cell OR (grow) or AND (shrink) its left and right neighbours, within rows; beyond the grid is empty.
void alongRows(const Grid& g, const Bits& in, Bits& out, bool grow) {
  for (int j = 0; j < g.h; ++j) {
    const std::uint64_t* r = in.data() + std::size_t(j) * std::size_t(g.words);
    std::uint64_t* o = out.data() + std::size_t(j) * std::size_t(g.words);
    const std::size_t words = std::size_t(g.words);
    for (std::size_t k = 0; k < words; ++k) {
      const std::uint64_t left = leftNeighbours(r, k), right = rightNeighbours(r, k, words);
      o[k] = (grow ? (r[k] | left | right) : (r[k] & left & right)) & g.valid(int(k));
    }
  }
}

// Each cell OR (grow) or AND (shrink) the cells above and below it.
void acrossRows(const Grid& g, const Bits& in, Bits& out, bool grow) {
  const std::size_t n = std::size_t(g.words);
  for (int j = 0; j < g.h; ++j)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t c = in[std::size_t(j) * n + k];
      const std::uint64_t up = j > 0 ? in[std::size_t(j - 1) * n + k] : 0, down = j + 1 < g.h ? in[std::size_t(j + 1) * n + k] : 0;
      out[std::size_t(j) * n + k] = grow ? (c | up | down) : (c & up & down);
    }
}

// The closing: kClosing dilations by the 3 × 3 square, then as many erosions.
void close(Grid& g) {
  Bits tmp(g.bits.size());
  for (int pass = 0; pass < 2 * kClosing; ++pass) {
    const bool grow = pass < kClosing;
    alongRows(g, g.bits, tmp, grow);
    acrossRows(g, tmp, g.bits, grow);
  }
}

// The outlines of the occupied cells along their edges, each a closed ring of grid vertices (i, j) — its corners
// only — the occupied side on its left: outer rings counter-clockwise, holes clockwise. Where two cells meet at a
// corner only, the walk turns left, so that each 4-connected group has rings of its own. The edges are found first, a
// word at a time: one bitmap per direction, a bit per cell for its side that is an edge (the cell occupied, its
// neighbour across that side not). The walk takes at each vertex the leftmost edge leaving it that is still in its
// bitmap, and clears it. A ring starts at the first cell, in row order, with an edge left.
std::vector<std::vector<Eigen::Vector2i>> traceRings(const Grid& g) {
  // Directions: 0 = +x, 1 = +y, 2 = −x, 3 = −y; turning left (occupied side on the left, y down) is d − 1.
  static constexpr int kDx[4] = {1, 0, -1, 0}, kDy[4] = {0, 1, 0, -1};
  // The edge leaving vertex (x, y) in direction d is a side of one cell: (x, y)'s top, (x − 1, y)'s right,
  // (x − 1, y − 1)'s bottom, (x, y − 1)'s left.
  static constexpr int kCellDx[4] = {0, -1, -1, 0}, kCellDy[4] = {0, 0, -1, -1};
  const std::size_t words = std::size_t(g.words);
  std::vector<Bits> edges(4, Bits(g.bits.size(), 0));  // by direction, at the side's cell: top, right, bottom, left
  for (int j = 0; j < g.h; ++j) {
    const std::uint64_t* r = g.row(j);
    const std::uint64_t* above = j > 0 ? g.row(j - 1) : nullptr;
    const std::uint64_t* below = j + 1 < g.h ? g.row(j + 1) : nullptr;
    const std::size_t at = std::size_t(j) * words;
    for (std::size_t k = 0; k < words; ++k) {
      const std::uint64_t c = r[k];
      if (!c) continue;
      edges[0][at + k] = c & ~(above ? above[k] : 0);
      edges[1][at + k] = c & ~rightNeighbours(r, k, words);
      edges[2][at + k] = c & ~(below ? below[k] : 0);
      edges[3][at + k] = c & ~leftNeighbours(r, k);
    }
  }
  // Takes the edge leaving vertex (x, y) in direction d out of its bitmap; false when there is none left.
  const auto take = [&](int x, int y, int d) {
    const int cx = x + kCellDx[d], cy = y + kCellDy[d];
    if (unsigned(cx) >= unsigned(g.w) || unsigned(cy) >= unsigned(g.h)) return false;
    std::uint64_t& word = edges[std::size_t(d)][std::size_t(cy) * words + std::size_t(cx >> 6)];
    const std::uint64_t bit = std::uint64_t(1) << (cx & 63);
    if (!(word & bit)) return false;
    word &= ~bit;
    return true;
  };
  std::vector<std::vector<Eigen::Vector2i>> rings;
  const auto walk = [&](int x0, int y0, int d0) {
    std::vector<Eigen::Vector2i> ring;
    int x = x0, y = y0, d = d0;
    ring.emplace_back(x, y);
    for (;;) {
      x += kDx[d], y += kDy[d];
      int next = -1;
      for (const int turn : {3, 0, 1}) {  // left, straight, right
        const int e = (d + turn) & 3;
        if (take(x, y, e)) {
          next = e;
          break;
        }
      }
      if (next < 0) break;  // back at the start
      if (next != d) ring.emplace_back(x, y);
      d = next;
    }
    // The start is a corner only if the last edge turns into the first.
    if (d == d0 && ring.size() > 1) ring.erase(ring.begin());
    rings.push_back(std::move(ring));
  };
  for (int j = 0; j < g.h; ++j) {
    const std::size_t at = std::size_t(j) * words;
    for (std::size_t k = 0; k < words; ++k) {
      for (std::uint64_t cells = edges[0][at + k] | edges[1][at + k] | edges[2][at + k] | edges[3][at + k]; cells;
           cells &= cells - 1) {
        const int i = 64 * int(k) + std::countr_zero(cells);
        // The cell's four sides as edges leaving a vertex: top from (i, j) along +x, right from (i + 1, j) along
        // +y, bottom from (i + 1, j + 1) along −x, left from (i, j + 1) along −y.
        const int sx[4] = {i, i + 1, i + 1, i}, sy[4] = {j, j, j + 1, j + 1};
        for (int d = 0; d < 4; ++d)
          if (take(sx[d], sy[d], d)) walk(sx[d], sy[d], d);
      }
    }
  }
  return rings;
}

// Douglas–Peucker on a chain pts[a..b], keeping the vertices farther than `eps` from the chord.
void simplifyChain(const std::vector<Eigen::Vector2f>& pts, std::size_t a, std::size_t b, float eps,
                   std::vector<char>& keep) {
  if (b <= a + 1) return;
  const Eigen::Vector2f p = pts[a], d = pts[b % pts.size()] - p;
  const float len = d.norm();
  // The farthest from the chord: the largest |d × q| (the distance times |d|), or for a closed chain, |q|.
  float worst = -1.0f;
  std::size_t at = a;
  for (std::size_t k = a + 1; k < b; ++k) {
    const Eigen::Vector2f q = pts[k] - p;
    const float far = len > 0.0f ? std::abs(d.x() * q.y() - d.y() * q.x()) : q.norm();
    if (far > worst) worst = far, at = k;
  }
  if (worst <= (len > 0.0f ? eps * len : eps)) return;
  keep[at] = 1;
  simplifyChain(pts, a, at, eps, keep);
  simplifyChain(pts, at, b, eps, keep);
}

// A closed ring of corners (as traceRings gives them) simplified by Douglas–Peucker between its first vertex and the
// one farthest from it.
core::Ring simplifyRing(const std::vector<Eigen::Vector2f>& pts, float eps) {
  if (pts.size() < 4) return pts;
  std::size_t far = 0;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if ((pts[k] - pts[0]).squaredNorm() > (pts[far] - pts[0]).squaredNorm()) far = k;
  std::vector<char> keep(pts.size(), 0);
  keep[0] = keep[far] = 1;
  simplifyChain(pts, 0, far, eps, keep);
  simplifyChain(pts, far, pts.size(), eps, keep);
  core::Ring out;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (keep[k]) out.push_back(pts[k]);
  return out;
}

// A ring's signed area (positive counter-clockwise), by the shoelace sum: of grid vertices in cells (exact: the
// sum of integer products is an integer well within a double's), of a polygon's (x, z) in m².
template <class Point>
double signedArea(const std::vector<Point>& r) {
  double a = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const Point& p = r[k];
    const Point& q = r[(k + 1) % r.size()];
    a += double(p.x()) * double(q.y()) - double(q.x()) * double(p.y());
  }
  return 0.5 * a;
}

bool insideRing(const core::Ring& r, const Eigen::Vector2f& p) {
  bool in = false;
  for (std::size_t k = 0, l = r.size() - 1; k < r.size(); l = k++) {
    const Eigen::Vector2f &a = r[k], &b = r[l];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace

bool insideBoundary(const core::PlaneBoundary& b, const Eigen::Vector2f& xz) {
  bool in = false;
  for (const core::Polygon& p : b.polygons) {
    if (!insideRing(p.outer, xz)) continue;
    in = true;
    for (const core::Ring& h : p.holes)
      if (insideRing(h, xz)) in = false;
    if (in) return true;
  }
  return false;
}

void setPlaneFrames(const std::vector<PointSpan>& spans, core::Segmentation& seg) {
  for (std::size_t k = 0; k < seg.surfaces.size() && k < spans.size(); ++k) {
    core::Surface& s = seg.surfaces[k];
    s.boundary = {};
    if (s.type != core::SurfaceType::Plane || s.pointCount == 0) continue;
    const PointSpan& span = spans[k];
    core::PlaneBoundary& b = s.boundary;
    b.origin = span.origin;
    b.xAxis = span.axes.col(0).normalized();
    b.zAxis = b.xAxis.cross(s.normal).normalized();
    const bool flip = b.zAxis.dot(span.axes.col(1)) < 0.0f;  // z = x × n is ± the middle axis: its span flips too
    b.xMin = span.lo.x(), b.xMax = span.hi.x();
    b.zMin = flip ? -span.hi.y() : span.lo.y(), b.zMax = flip ? -span.lo.y() : span.hi.y();
  }
}

bool planesOutlined(const core::Segmentation& seg) {
  return std::all_of(seg.surfaces.begin(), seg.surfaces.end(), [](const core::Surface& s) {
    return s.type != core::SurfaceType::Plane || s.pointCount == 0 || s.boundary.traced;
  });
}

void outlinePlanes(const core::Cloud& cloud, core::Segmentation& seg) {
  const std::size_t m = seg.surfaces.size();
  const std::vector<std::uint32_t>& labels = seg.labels;
  std::vector<Grid> grids(m + 1);
  for (std::size_t k = 0; k < m; ++k) {
    core::Surface& s = seg.surfaces[k];
    core::PlaneBoundary& b = s.boundary;
    if (s.type != core::SurfaceType::Plane || s.pointCount == 0 || b.traced) continue;
    b.polygons.clear();
    b.area = 0.0f;
    b.traced = true;
    Grid& g = grids[k + 1];
    const float spacing = s.area > 0.0f ? std::sqrt(s.area / float(s.pointCount)) : kMinCell;
    const float w = b.xMax - b.xMin, h = b.zMax - b.zMin;
    g.cell = std::clamp(kCellSpacings * spacing, kMinCell, kMaxCell);
    g.cell = std::max(g.cell, std::sqrt((w + 0.1f) * (h + 0.1f) / float(kMaxCells)));
    g.x0 = b.xMin - 3.0f * g.cell, g.z0 = b.zMin - 3.0f * g.cell;  // a margin: the closing needs kClosing
    g.resize(int(std::ceil(w / g.cell)) + 7, int(std::ceil(h / g.cell)) + 7);
  }

  // One pass over the points, run by run (consecutive points of one label), marking each plane's cells: the
  // plane's frame is looked up once a run, and the run's end found as its points are marked.
  const std::size_t n = std::min(labels.size(), cloud.size());
  const std::uint32_t* label = labels.data();
  const Eigen::Vector3f* pos = cloud.positions.data();
  for (std::size_t i = 0; i < n;) {
    const std::uint32_t l = label[i];
    std::size_t k = i + 1;
    if (l == 0 || l > m || grids[l].empty()) {
      while (k < n && label[k] == l) ++k;
      i = k;
      continue;
    }
    Grid& g = grids[l];
    const core::PlaneBoundary& b = seg.surfaces[l - 1].boundary;
    const Eigen::Vector3f x = b.xAxis / g.cell, z = b.zAxis / g.cell;
    const float ox = x.dot(b.origin) + g.x0 / g.cell, oz = z.dot(b.origin) + g.z0 / g.cell;
    const unsigned w = unsigned(g.w), h = unsigned(g.h);
    // Four points at a time in float lanes while the run lasts four more, then one at a time to its end.
    for (k = i; k + 4 <= n && ((label[k] ^ l) | (label[k + 1] ^ l) | (label[k + 2] ^ l) | (label[k + 3] ^ l)) == 0;
         k += 4) {
      const Points4 q(pos + k);
      const M4 ci = __builtin_convertvector(q.x * x.x() + q.y * x.y() + q.z * x.z() - ox, M4);
      const M4 cj = __builtin_convertvector(q.x * z.x() + q.y * z.y() + q.z * z.z() - oz, M4);
      for (int e = 0; e < 4; ++e)
        if (unsigned(ci[e]) < w && unsigned(cj[e]) < h) g.cells[std::size_t(cj[e]) * w + unsigned(ci[e])] = 0xff;
    }
    for (; k < n && label[k] == l; ++k) {
      const Eigen::Vector3f& p = pos[k];
      const int ci = int(x.dot(p) - ox), cj = int(z.dot(p) - oz);
      if (unsigned(ci) < w && unsigned(cj) < h) g.cells[std::size_t(cj) * w + unsigned(ci)] = 0xff;
    }
    i = k;
  }

  for (std::size_t k = 0; k < m; ++k) {
    Grid& g = grids[k + 1];
    if (g.empty()) continue;
    g.pack();
    core::Surface& s = seg.surfaces[k];
    close(g);
    const std::size_t minHoleCells = std::max(kMinHoleCells, std::size_t(kMinHole / (double(g.cell) * double(g.cell))));
    const float eps = std::min(0.5f * g.cell, std::max(s.noiseSigma, 0.25f * g.cell));
    std::vector<core::Ring> outers, holes;
    for (const auto& ring : traceRings(g)) {
      // A hole's ring encloses exactly its empty cells (its signed area in cells, negative): a small one is left
      // out, as if filled.
      const double cells = signedArea(ring);
      if (cells < 0.0 && cells > -double(minHoleCells)) continue;
      std::vector<Eigen::Vector2f> metres;
      metres.reserve(ring.size());
      for (const Eigen::Vector2i& v : ring) metres.emplace_back(g.x0 + float(v.x()) * g.cell, g.z0 + float(v.y()) * g.cell);
      core::Ring r = simplifyRing(metres, eps);
      if (r.size() < 3) continue;
      const double a = signedArea(r);
      if (a > 0.0 && a < double(kMinPartCells) * double(g.cell) * double(g.cell)) continue;  // stray points
      (a > 0.0 ? outers : holes).push_back(std::move(r));
    }
    std::vector<core::Polygon>& polygons = s.boundary.polygons;
    for (core::Ring& o : outers) polygons.push_back({std::move(o), {}});
    for (core::Ring& h : holes)
      for (core::Polygon& p : polygons)
        if (insideRing(p.outer, h.front())) {
          p.holes.push_back(std::move(h));
          break;
        }
    // A part inside another's outline and in none of its holes stood in a small hole left out: it is covered.
    // Only a part smaller than such a hole can be.
    const double minHoleArea = double(minHoleCells) * double(g.cell) * double(g.cell);
    std::vector<char> covered(polygons.size(), 0);
    for (std::size_t a = 0; a < polygons.size(); ++a) {
      if (signedArea(polygons[a].outer) >= minHoleArea) continue;
      const Eigen::Vector2f& at = polygons[a].outer.front();
      for (std::size_t c = 0; c < polygons.size() && !covered[a]; ++c)
        covered[a] = c != a && !covered[c] && insideRing(polygons[c].outer, at) &&
                     std::none_of(polygons[c].holes.begin(), polygons[c].holes.end(),
                                  [&](const core::Ring& h) { return insideRing(h, at); });
    }
    double area = 0.0;
    std::size_t kept = 0;
    for (std::size_t a = 0; a < polygons.size(); ++a) {
      if (covered[a]) continue;
      area += signedArea(polygons[a].outer);
      for (const core::Ring& h : polygons[a].holes) area += signedArea(h);
      if (kept != a) polygons[kept] = std::move(polygons[a]);
      ++kept;
    }
    polygons.resize(kept);
    s.boundary.area = float(area);
  }
}

}  // namespace arsurf::segment
