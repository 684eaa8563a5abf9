// onImageGrid: an unorganized cloud put back on the image grid of the one camera that measured it.
//
// A pinhole camera at the origin puts a point seen at pixel (u, v) on the ray x/z = (u − cx)/fx, y/z = (v − cy)/fy:
// depth noise moves a point along its ray, so a frame's x/z values stay on a lattice of step 1/fx whatever its
// noise, one value per image column (y/z likewise per row). The lattice is found from the sorted values (equal
// values are a column, the gaps between columns are whole multiples of 1/fx), fitted to every point, and accepted
// only when every point lies on it and no two share a pixel.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "arsurf/core/limits.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::io {

namespace {

// A point fits its pixel when its projection is within this many pixels of the pixel's centre, in each axis. A
// frame's points are far closer: x and z are floats, so x/z is off by a few 1e-7 of itself (about 1e-3 px at the
// edge of a 4096-pixel-wide image), and the fitted intrinsics add some 1e-5 px. A cloud that is not a frame lands
// anywhere in its pixel, within 0.05 px of the centre in both axes once in a hundred points (0.1 x 0.1): the
// kMinPoints points a grid needs at least fit by chance with odds below 1e-2000.
constexpr double kFitPixels = 0.05;

// Two neighbouring sorted x/z values closer than this fraction of their size are one column (one ray direction):
// a frame's values in one column differ only by the float rounding of x and z (a few 1e-7 of themselves, as
// above), while neighbouring columns differ by 1 / |u − cx| of themselves, 2.4e-4 at the edge of an 8192-pixel-
// wide image. 1e-5 lies between, with a factor of 20 to either side.
constexpr double kSameColumn = 1e-5;

// Counting columns before the fit, a gap between two columns must be within this many columns of a whole number
// of them: looser than kFitPixels, since the column step is still an estimate (from the neighbouring columns).
constexpr double kGapSlack = 0.25;

// Clouds of fewer valid points stay unorganized: a frame that small gains nothing from its image (a handful of
// supervoxels either way), and small hand-made clouds with round coordinates (a 20 x 20 patch of a plane, 1 cm
// apart) lie on a lattice because they were typed so, not because a camera measured them.
constexpr std::size_t kMinPoints = 1024;

// The grid holds at most this many pixels per point. A frame's valid points fill a good part of the box around them
// (more than half in mOSD's crops to the table), and an organized cloud costs its pixels, not its points: a few
// points far apart (three can span a grid of 2^23 pixels) must not make a cloud many times their size.
constexpr std::uint64_t kMaxPixelsPerPoint = 64;

// No accepted camera sees a ray with |x/z| or |y/z| beyond this: a pixel lies within 2^23 pixels
// (core::limits::kMaxImagePixels) of the principal point, which lies within 1e5 of the image (validate()), and fx,
// fy >= 1. A cloud with a larger one (a point a hair in front of the origin) is no frame, and is refused before its
// ratios are taken as floats (which would overflow).
constexpr double kMaxRatio = 1e7;

// What a pixel of the grid costs while it is built: position and normal (12 bytes each), colour (3), label (4),
// and the index of the point it holds (4).
constexpr std::uint64_t kBytesPerPixel = 35;
// What a point costs while its ratios are sorted: its key and the radix sort's spare copy (4 bytes each).
constexpr std::uint64_t kBytesPerRatio = 8;

constexpr std::uint32_t kNoPoint = std::numeric_limits<std::uint32_t>::max();

// One axis of a camera: pixel = scale * ratio + offset, for pixels 0 .. cells - 1 (ratio = x/z, or y/z).
struct Axis {
  double scale = 0, offset = 0;
  std::uint64_t cells = 0;
};

bool sameColumn(double a, double b) {  // a <= b, neighbours in sorted order
  return b - a <= kSameColumn * std::max(std::abs(a), std::abs(b));
}

// The ratio of a valid point (x/z or y/z) as a key that orders as the floats do: the float's bits with the sign bit
// flipped, and all of them for negative values (whose bits order backwards), so that they sort as integers.
std::uint32_t orderKey(float f) {
  const auto b = std::bit_cast<std::uint32_t>(f);
  return b ^ (b >> 31 ? 0xFFFFFFFFu : 0x80000000u);
}
float fromOrderKey(std::uint32_t k) {
  return std::bit_cast<float>(k ^ (k >> 31 ? 0x80000000u : 0xFFFFFFFFu));
}

// The ratios of one axis of a cloud's valid points, sorted. A least-significant-digit radix sort of their keys, 11
// bits a pass, 3 passes: linear, and on 4 M shuffled values ten times faster than std::sort (0.03 s against 0.34 s
// here, where reading such a cloud from a PCD file takes 0.6 s: std::sort would make refusing a large model cost
// half as much as reading it). The buffers serve both axes.
class SortedRatios {
 public:
  void sort(const core::Cloud& cloud, int axis, std::size_t points) {
    keys_.resize(points);
    spare_.resize(points);
    std::size_t j = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.isValid(i)) keys_[j++] = orderKey(cloud.positions[i][axis] / cloud.positions[i].z());
    constexpr int kBits = 11;
    constexpr std::uint32_t kMask = (1u << kBits) - 1;
    for (int shift = 0; shift < 32; shift += kBits) {
      std::vector<std::size_t> start(kMask + 2, 0);
      for (const std::uint32_t k : keys_) ++start[((k >> shift) & kMask) + 1];
      for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
      for (const std::uint32_t k : keys_) spare_[start[(k >> shift) & kMask]++] = k;
      keys_.swap(spare_);
    }
  }
  std::size_t size() const { return keys_.size(); }
  double operator[](std::size_t i) const { return double(fromOrderKey(keys_[i])); }

 private:
  std::vector<std::uint32_t> keys_, spare_;
};

// The columns of the sorted ratios `t` (not empty), in order: the runs of values sameColumn joins, each given to `f`
// as its number of points and the sum and the sum of squares of its values less `origin`. Stops when `f` returns
// false: false then, else true.
template <class F>
bool forEachColumn(const SortedRatios& t, double origin, F&& f) {
  std::size_t count = 0;
  double sum = 0, squares = 0, previous = t[0];
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double value = t[i];
    if (count > 0 && !sameColumn(previous, value)) {
      if (!f(count, sum, squares)) return false;
      count = 0, sum = squares = 0;
    }
    const double r = value - origin;
    ++count, sum += r, squares += r * r, previous = value;
  }
  return f(count, sum, squares);
}

// The lattice the sorted ratios `t` (one per point, not empty) lie on, on at most `maxCells` pixels, or nothing. The
// column step is the smallest gap between the means of two neighbouring columns, averaged over the gaps of about its
// size (a column's mean, not its ends: its spread of float roundings would shorten every gap by some 1e-4 of a
// step, which adds up over thousands of columns); each column is then a whole number of steps after the one before
// it, and the scale and offset are fitted by least squares to all points. A hostile spread of values (a 10^9-pixel
// axis) is refused by its extent over the step, before any column is numbered or any grid sized by it.
std::optional<Axis> fitAxis(const SortedRatios& t, std::uint64_t maxCells) {
  const double origin = t[0];
  double smallest = std::numeric_limits<double>::infinity(), previous = 0;
  std::size_t columns = 0;
  forEachColumn(t, origin, [&](std::size_t n, double sum, double) {
    const double mean = sum / double(n);
    if (columns++ > 0) smallest = std::min(smallest, mean - previous);
    previous = mean;
    return true;
  });
  if (columns < 2) return std::nullopt;  // one column: no step to measure
  double gaps = 0;
  std::size_t neighbours = 0;
  columns = 0;
  forEachColumn(t, origin, [&](std::size_t n, double sum, double) {
    const double mean = sum / double(n);
    if (columns++ > 0 && mean - previous < 1.5 * smallest) gaps += mean - previous, ++neighbours;
    previous = mean;
    return true;
  });
  const double step = gaps / double(neighbours);
  if (!((t[t.size() - 1] - origin) / step < double(maxCells))) return std::nullopt;

  // Sums for the least-squares line column = scale * (ratio − origin) + c, over all points.
  double sr = 0, sc = 0, srr = 0, src = 0, column = 0;
  columns = 0;
  const bool lattice = forEachColumn(t, origin, [&](std::size_t n, double sum, double squares) {
    const double mean = sum / double(n);
    if (columns++ > 0) {
      const double k = (mean - previous) / step, whole = std::round(k);
      if (std::abs(k - whole) > kGapSlack || whole < 1) return false;
      column += whole;
    }
    previous = mean;
    sr += sum, sc += column * double(n), srr += squares, src += column * sum;
    return column < double(maxCells);
  });
  if (!lattice) return std::nullopt;
  const double n = double(t.size());
  const double scale = (src - sr * sc / n) / (srr - sr * sr / n);
  const double c = (sc - scale * sr) / n;
  return Axis{scale, c - scale * origin, static_cast<std::uint64_t>(column) + 1};
}

// `grid` can be built for `points` valid points: at least 2 rows (an organized cloud's), within
// core::limits::kMaxImagePixels and kMaxPixelsPerPoint, intrinsics that validate() accepts, and memory for it.
bool acceptable(const CameraGrid& grid, std::size_t points) {
  const std::uint64_t pixels = std::uint64_t{grid.width} * grid.height;
  if (grid.width < 1 || grid.height < 2 || pixels > core::limits::kMaxImagePixels ||
      pixels > kMaxPixelsPerPoint * points)
    return false;
  RgbdOptions camera;
  camera.intrinsics = grid.intrinsics;
  return !validate(camera) && core::checkAllocation(pixels * kBytesPerPixel, "an image grid").ok();
}

// The point each pixel of `grid` holds (kNoPoint for none) when every valid point of `cloud` projects within
// kFitPixels of a pixel's centre, inside the grid, and no two onto one pixel; else nothing.
std::optional<std::vector<std::uint32_t>> pixelsOf(const core::Cloud& cloud, const CameraGrid& grid) {
  const core::Intrinsics& k = grid.intrinsics;
  std::vector<std::uint32_t> owner(std::size_t{grid.width} * grid.height, kNoPoint);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector3d p = cloud.positions[i].cast<double>();
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    const double ur = std::round(u), vr = std::round(v);
    if (!(std::abs(u - ur) <= kFitPixels && std::abs(v - vr) <= kFitPixels)) return std::nullopt;
    if (ur < 0 || vr < 0 || ur >= grid.width || vr >= grid.height) return std::nullopt;
    std::uint32_t& o = owner[static_cast<std::size_t>(vr) * grid.width + static_cast<std::size_t>(ur)];
    if (o != kNoPoint) return std::nullopt;
    o = static_cast<std::uint32_t>(i);
  }
  return owner;
}

// The grid of the lattice the valid points of `cloud` lie on (`points` of them), estimated, or nothing.
std::optional<CameraGrid> estimateGrid(const core::Cloud& cloud, std::size_t points) {
  if (!core::checkAllocation(points * kBytesPerRatio, "sorting a cloud's rays")) return std::nullopt;
  SortedRatios ratios;
  ratios.sort(cloud, 0, points);
  const auto x = fitAxis(ratios, core::limits::kMaxImagePixels / 2);  // a grid has 2 rows at least
  if (!x) return std::nullopt;
  ratios.sort(cloud, 1, points);
  const auto y = fitAxis(ratios, core::limits::kMaxImagePixels / x->cells);
  if (!y) return std::nullopt;
  return CameraGrid{static_cast<std::uint32_t>(x->cells), static_cast<std::uint32_t>(y->cells),
                    core::Intrinsics{x->scale, y->scale, x->offset, y->offset}};
}

// `cloud`'s points moved to the pixels `owner` gives them, on `grid`; the pixels without a point missing (NaN).
core::Cloud moved(const core::Cloud& cloud, const CameraGrid& grid, const std::vector<std::uint32_t>& owner) {
  core::Cloud out;
  out.width = grid.width;
  out.height = grid.height;
  out.intrinsics = grid.intrinsics;
  out.viewpoint = cloud.viewpoint;
  out.up = cloud.up;
  const std::size_t pixels = owner.size();
  out.positions.assign(pixels, core::missingPoint());
  if (cloud.hasColors()) out.colors.assign(pixels, core::Rgb{});
  if (!cloud.normals.empty()) out.normals.assign(pixels, core::missingPoint());
  if (cloud.hasLabels()) out.labels.assign(pixels, 0);
  for (std::size_t p = 0; p < pixels; ++p) {
    const std::uint32_t i = owner[p];
    if (i == kNoPoint) continue;
    out.positions[p] = cloud.positions[i];
    if (cloud.hasColors()) out.colors[p] = cloud.colors[i];
    if (!cloud.normals.empty()) out.normals[p] = cloud.normals[i];
    if (cloud.hasLabels()) out.labels[p] = cloud.labels[i];
  }
  return out;
}

}  // namespace

core::Cloud onImageGrid(core::Cloud cloud, const std::optional<CameraGrid>& recorded) {
  // A frame is seen from its camera at the origin: a file whose viewpoint is elsewhere is not in its camera's frame.
  if (cloud.organized() || (cloud.viewpoint && !cloud.viewpoint->isZero(0.0f))) return cloud;
  const std::size_t n = cloud.size();
  const auto attribute = [n](std::size_t size) { return size == 0 || size == n; };
  if (n > kNoPoint || !attribute(cloud.colors.size()) || !attribute(cloud.normals.size()) ||
      !attribute(cloud.labels.size()))
    return cloud;
  std::size_t points = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector3f& p = cloud.positions[i];
    // Every point must be in front of the camera and on a ray an accepted camera has, or it would be lost.
    const double z = p.z();
    if (!(z > 0) || !(std::abs(double(p.x()) / z) <= kMaxRatio) || !(std::abs(double(p.y()) / z) <= kMaxRatio))
      return cloud;
    ++points;
  }

  if (recorded && acceptable(*recorded, points))
    if (auto owner = pixelsOf(cloud, *recorded)) return moved(cloud, *recorded, *owner);
  if (points < kMinPoints) return cloud;
  const auto grid = estimateGrid(cloud, points);
  if (!grid || !acceptable(*grid, points)) return cloud;
  if (auto owner = pixelsOf(cloud, *grid)) return moved(cloud, *grid, *owner);
  return cloud;
}

}  // namespace arsurf::io
