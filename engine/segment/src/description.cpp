// Curvature, area, extent and orientation of every surface, and the per-point labels.
#include "arsurf/segment/description.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "arsurf/core/clock.h"
#include "arsurf/core/geometry.h"
#include "arsurf/segment/boundary.h"
#include "arsurf/segment/kinds.h"
#include "arsurf/segment/primitives.h"
#include "lanes.h"

namespace arsurf::segment {
namespace {

using core::Orientation;

using core::msSince;

// The normal curvature along one adjacency edge: (n_j − n_i)·(c_j − c_i) / |c_j − c_i|², in 1/m. On a sphere of
// radius r, n = (p − o) / r, so every edge reads exactly 1/r; on a cylinder an edge at angle φ to the axis's
// normal plane reads cos²φ / r (1/(2r) averaged over directions); on a plane, 0. It is signed (convex toward the
// normals' side is positive), so the noise of the supervoxel normals averages out over many edges instead of
// piling up as the unsigned angle between normals would. NaN for coincident centroids.
double edgeCurvature(const SupervoxelGraph& g, std::uint32_t i, std::uint32_t j) {
  const Eigen::Vector3f dc = g.centroids[j] - g.centroids[i];
  const double d2 = static_cast<double>(dc.squaredNorm());
  if (d2 <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3f nj = g.normals[j];
  if (!g.orientedNormals && nj.dot(g.normals[i]) < 0.0f) nj = -nj;
  return static_cast<double>((nj - g.normals[i]).dot(dc)) / d2;
}

// Unorganized clouds' area cells: 1 cm, finer than any surface an AR user places things on, coarser than a dense
// scan's spacing.
constexpr float kAreaCell = 0.01f;

// What surface normals face: the sensor; without one, the middle of the cloud (the inside of a scanned room).
Eigen::Vector3f facingPoint(const core::Cloud& cloud, const SupervoxelGraph& graph) {
  if (const auto origin = cloud.sensorOrigin()) return *origin;
  core::Moments all;
  for (std::size_t sv = 0; sv < graph.size(); ++sv) all.merge(graph.moments[sv]);
  return all.empty() ? Eigen::Vector3f::Zero() : all.mean();
}

// A surface's normal, facing `facing` (facingPoint); where that point lies on the surface's plane (within 1 cm: a
// model that is one floor, whose middle is on it), facing up instead, since a side cannot be told from it.
Eigen::Vector3f facedNormal(const Eigen::Vector3f& n, const Eigen::Vector3f& centroid, const Eigen::Vector3f& facing,
                            const Eigen::Vector3f& up) {
  constexpr float kOnPlane = 0.01f;  // m
  if (std::abs(n.dot(facing - centroid)) < kOnPlane) return n.dot(up) < 0.0f ? Eigen::Vector3f(-n) : n;
  return core::orientToward(n, centroid, facing);
}

Orientation orientationOf(const Eigen::Vector3f& normal, const Eigen::Vector3f& up, double toleranceDeg) {
  const double a = core::radToDeg(core::angleBetween(normal, up));  // 0 = faces up
  if (a <= toleranceDeg) return Orientation::HorizontalUp;
  if (a >= 180.0 - toleranceDeg) return Orientation::HorizontalDown;
  if (std::abs(a - 90.0) <= toleranceDeg) return Orientation::Vertical;
  return Orientation::Sloped;
}

// Area of an organized surface: the sum of its pixels' footprints. A pixel of a pinhole camera (pitch 1/fx by
// 1/fy in x/z and y/z) seeing a surface of normal n at point p covers z³ / (fx·fy·|n·p|) of it — z²/(fx·fy) facing
// the camera, more the more obliquely it is seen — so the footprints of a surface's pixels tile what the camera
// sees of it. n is the point's supervoxel normal: fitted over many points, it keeps the sensor's depth noise out of
// the area (the sum of triangles between neighbouring noisy points at 4 m measures the noise's roughness, not the
// surface: +80 % on the built-in room's floor). Seen at grazing angles the footprint is capped at that of 85°.
class PixelFootprint {
 public:
  explicit PixelFootprint(const core::Cloud& cloud) {
    double fx = 0.0, fy = 0.0;
    if (cloud.intrinsics) {
      fx = cloud.intrinsics->fx, fy = cloud.intrinsics->fy;
    } else {
      fx = pitch(cloud, 1), fy = pitch(cloud, cloud.width);
    }
    scale_ = fx > 0.0 && fy > 0.0 ? 1.0 / (fx * fy) : 0.0;
  }
  // The footprint of a pixel at p on a surface of unit normal n, in m².
  double operator()(const Eigen::Vector3f& p, const Eigen::Vector3f& n) const {
    const double z = p.z(), np = std::abs(double(n.dot(p)));  // |n·p| = range · cos
    const double range2 = double(p.squaredNorm());
    if (np * np >= kMinCosine * kMinCosine * range2) return scale_ * z * z * z / np;
    return range2 > 0.0 ? scale_ * z * z * z / (kMinCosine * std::sqrt(range2)) : 0.0;  // grazing: capped
  }
  // Four pixels' footprints over 1/(fx·fy) (scale() is that factor), in float lanes, 0 where `counted` is false.
  V4 unscaled(const Points4& p, const Eigen::Vector3f& n, M4 counted) const {
    V4 np = n.x() * p.x + n.y() * p.y + n.z() * p.z;
    np = lanesAbs(np);
    const V4 range2 = p.x * p.x + p.y * p.y + p.z * p.z, z3 = p.z * p.z * p.z;
    const M4 seen = np * np >= float(kMinCosine * kMinCosine) * range2;
    V4 f = z3 / (seen ? np : lanes(1.0f));
    for (int k = 0; k < 4; ++k)  // grazing: capped (rare)
      if (!seen[k]) f[k] = range2[k] > 0.0f ? z3[k] / (float(kMinCosine) * std::sqrt(range2[k])) : 0.0f;
    return counted ? f : lanes(0.0f);
  }
  double scale() const { return scale_; }

 private:
  static constexpr double kMinCosine = 0.0871557;  // cos 85°

  // An organized cloud without intrinsics: its focal length in pixels, from the step of x/z (step 1) or y/z (step
  // = width) between neighbouring valid pixels, the median over a sample of every 61st pixel; 0 when none. (It runs
  // with every description. Every 7th took 0.5 ms a frame; on the organized clouds of shared/data every 61st gives
  // the same focal length to 0.03 %.)
  static double pitch(const core::Cloud& cloud, std::size_t step) {
    std::vector<double> d;
    const bool across = step == 1;
    for (std::size_t i = 0; i + step < cloud.size(); i += 61) {
      if (across && (i + 1) % cloud.width == 0) continue;
      const Eigen::Vector3f &a = cloud.positions[i], &b = cloud.positions[i + step];
      if (!cloud.isValid(i) || !cloud.isValid(i + step) || a.z() <= 0.0f || b.z() <= 0.0f) continue;
      const double t = across ? double(b.x() / b.z() - a.x() / a.z()) : double(b.y() / b.z() - a.y() / a.z());
      if (t > 0.0) d.push_back(t);
    }
    if (d.empty()) return 0.0;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return 1.0 / d[d.size() / 2];
  }

  double scale_ = 0.0;
};

// Areas of an unorganized cloud's supervoxels: each one's points projected on its own tangent plane, counted in
// square cells of `cell` metres (a cell is covered when a point falls in it) — or, where its points are sparser
// than the cells (a laser scan's far floor, its scan lines 10–20 cm apart, each cell a point), the rectangle of
// its points' spread, 12 √(λ₁λ₂), if that is more: counted in 1 cm cells, pcl_room_scan1's floor of about 25 m²
// came to 0.6 m². One pass over the points in cloud
// order (a scan's neighbouring points share a supervoxel: its frame is looked up once per run); supervoxels are
// small, so each one's cells are marked in a 32×32 bitmap about its centroid, and the few cells beyond it (a large
// supervoxel's) are counted by sorting.
std::vector<double> supervoxelAreas(const core::Cloud& cloud, const SupervoxelGraph& graph, float cell) {
  constexpr std::int64_t kSide = 32, kHalf = kSide / 2;
  constexpr std::int64_t kFarBits = 20, kFarMask = (std::int64_t(1) << kFarBits) - 1;
  const std::size_t m = graph.size();
  std::vector<std::uint32_t> bits(m * std::size_t(kSide), 0);
  std::vector<std::uint64_t> far;  // supervoxel << 40 | cell x << 20 | cell y (20 bits each, two's complement)
  std::int32_t run = -1;
  Eigen::Vector3f c = Eigen::Vector3f::Zero(), a = c, b = c;
  std::uint32_t* rows = nullptr;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::int32_t sv = graph.pointToSupervoxel[i];
    if (sv < 0) continue;
    if (sv != run) {
      run = sv;
      const Eigen::Vector3f n = graph.normals[std::size_t(sv)];
      a = n.unitOrthogonal(), b = n.cross(a), a /= cell, b /= cell;
      c = graph.centroids[std::size_t(sv)];
      rows = bits.data() + std::size_t(sv) * std::size_t(kSide);
    }
    const Eigen::Vector3f d = cloud.positions[i] - c;
    const auto x = static_cast<std::int64_t>(std::floor(a.dot(d))) + kHalf;
    const auto y = static_cast<std::int64_t>(std::floor(b.dot(d))) + kHalf;
    if (x >= 0 && y >= 0 && x < kSide && y < kSide)
      rows[y] |= 1u << x;
    else
      far.push_back((std::uint64_t(sv) << (2 * kFarBits)) | (std::uint64_t(x & kFarMask) << kFarBits) |
                    std::uint64_t(y & kFarMask));
  }
  std::vector<double> area(m, 0.0);
  const double c2 = static_cast<double>(cell) * static_cast<double>(cell);
  for (std::size_t sv = 0; sv < m; ++sv) {
    std::size_t covered = 0;
    for (std::size_t r = 0; r < std::size_t(kSide); ++r)
      covered += std::size_t(std::popcount(bits[sv * std::size_t(kSide) + r]));
    area[sv] = static_cast<double>(covered) * c2;
  }
  std::sort(far.begin(), far.end());
  far.erase(std::unique(far.begin(), far.end()), far.end());
  for (std::uint64_t k : far) area[std::size_t(k >> (2 * kFarBits))] += c2;
  for (std::size_t sv = 0; sv < m; ++sv) {  // at least the rectangle of the points' spread, 12 √(λ₁λ₂)
    const double l2 = double(graph.inPlaneVariance[sv]);
    const double l1 = graph.moments[sv].covariance().trace() - l2 - double(graph.planeVariance[sv]);
    area[sv] = std::max(area[sv], 12.0 * std::sqrt(std::max(0.0, l1 * l2)));
  }
  return area;
}

}  // namespace

std::vector<float> supervoxelCurvature(const SupervoxelGraph& graph, const std::vector<std::uint32_t>& labelOf) {
  std::vector<float> k(graph.size(), 0.0f);
  for (std::size_t i = 0; i < graph.size(); ++i) {
    double inside = 0.0, all = 0.0;
    int nInside = 0, nAll = 0;
    for (std::uint32_t j : graph.neighbours(i)) {
      const double kij = edgeCurvature(graph, static_cast<std::uint32_t>(i), j);
      if (std::isnan(kij)) continue;
      all += kij;
      ++nAll;
      if (labelOf[i] != 0 && labelOf[j] == labelOf[i]) {
        inside += kij;
        ++nInside;
      }
    }
    k[i] = static_cast<float>(std::abs(nInside ? inside / nInside : (nAll ? all / nAll : 0.0)));
  }
  return k;
}

namespace {

// "Up" for orientations and which one it was, in the JSON's words (docs/json.md): the parameter, else the
// cloud's own, else the sensor's −y for camera clouds (settleUpAndKinds then prefers the frame's support), else +z
// (prebuilt models and scans are usually z-up).
struct UpChoice {
  Eigen::Vector3f direction;
  std::string_view source;
};
UpChoice chooseUp(const core::Cloud& cloud, const core::DescribeParams& params) {
  if (params.up) return {params.up->normalized(), "parameter"};
  if (cloud.up) return {cloud.up->normalized(), "cloud"};
  if (cloud.sensorOrigin()) return {-Eigen::Vector3f::UnitY(), "sensor"};
  return {Eigen::Vector3f::UnitZ(), "default"};
}

// The up, its source and what the normals face, as the description used them (Segmentation::up).
void recordFrame(const core::Cloud& cloud, const core::DescribeParams& params, core::Segmentation& out) {
  const UpChoice up = chooseUp(cloud, params);
  out.up = up.direction;
  out.upSource = up.source;
  out.normalsFace = cloud.sensorOrigin() ? "sensor" : "centre";
}

// A plane whose points lie farther from it than this many σ (RMS), and that no one plane holds most of
// (onePlaneHoldsMost), is fitted as the curved surfaces are: the refinement's plane test judges each supervoxel's
// points against the surface's plane, and a strip of a drum or a cone seen from the front, or a cylinder 3 m away
// (σ 1.3 cm), can pass it.
constexpr float kPlaneRmsSigmas = 1.5f;
bool planeMayBeCurved(const SupervoxelGraph& graph, std::span<const std::uint32_t> supervoxels,
                      const core::Surface& s) {
  return s.type == core::SurfaceType::Plane && s.rms > kPlaneRmsSigmas * s.noiseSigma &&
         !onePlaneHoldsMost(graph, supervoxels, s.noiseSigma);
}

// A surface's primitive (primitives.h): a curved one that is flat after all becomes a plane; a plane that may be
// curved becomes curved only when a sphere, a cylinder or a cone fits it within its noise (free-form: it stays a
// plane, as the plane test found it).
void fitShape(const core::Cloud& cloud, const SupervoxelGraph& graph, const SurfacePoints& points,
              const Eigen::Vector3f& up, core::Surface& s) {
  if (s.type == core::SurfaceType::Plane) {
    const core::Primitive fitted = fitPrimitive(cloud, graph, points, s.noiseSigma, up);
    if (fitted.shape == core::Shape::Plane || fitted.shape == core::Shape::FreeForm) return;
    s.type = core::SurfaceType::Curved;
    s.plane = Eigen::Vector4f::Zero();
    s.primitive = fitted;
    return;
  }
  s.primitive = fitPrimitive(cloud, graph, points, s.noiseSigma, up);
  if (s.primitive.shape != core::Shape::Plane) return;
  s.type = core::SurfaceType::Plane;
  s.plane = core::Plane{s.normal, -s.normal.dot(s.centroid)}.coefficients();
}

// The last step of both descriptions: a camera frame with no up of its own takes its support's normal
// (supportUp) and its surfaces' orientations against it; then every surface gets its kind (kinds.h).
void settleUpAndKinds(const core::Cloud& cloud, const core::DescribeParams& params, core::Segmentation& out) {
  if (out.upSource == "sensor")
    if (const auto support = supportUp(cloud, out)) {
      out.up = *support;
      out.upSource = "support";
      for (core::Surface& s : out.surfaces) s.orientation = orientationOf(s.normal, out.up, params.orientationToleranceDeg);
    }
  assignKinds(cloud, out);
}

// The label most of supervoxel sv's points carry, ties to the lower one (a label past m counts as none, 0).
// `count` is scratch of m + 1 zeros, left so.
std::uint32_t majorityLabel(const SupervoxelGraph& graph, std::size_t sv, const std::vector<std::uint32_t>& labels,
                            std::size_t m, std::vector<std::uint32_t>& count) {
  const auto label = [&](std::uint32_t p) { return labels[p] <= m ? labels[p] : 0u; };
  for (std::uint32_t p : graph.points(sv)) ++count[label(p)];
  std::uint32_t best = 0, most = 0;
  for (std::uint32_t p : graph.points(sv)) {
    const std::uint32_t l = label(p);
    if (count[l] > most || (count[l] == most && l < best)) best = l, most = count[l];
  }
  for (std::uint32_t p : graph.points(sv)) count[label(p)] = 0;
  return best;
}

}  // namespace

void describeSurfaces(const core::Cloud& cloud, const SupervoxelGraph& graph, const RefinementResult& refined,
                      const core::DescribeParams& params, core::Segmentation& out) {
  const std::size_t n = cloud.size();
  const std::size_t m = refined.surfaces.size();
  const std::vector<float> svCurv = supervoxelCurvature(graph, refined.labelOf);

  recordFrame(cloud, params, out);
  const Eigen::Vector3f up = out.up;
  const Eigen::Vector3f facing = facingPoint(cloud, graph);

  // The surfaces as the detection's supervoxels describe them, each with its shape (fitShape: a curved surface
  // may be a plane, a plane may be curved), before the pass over the points, which reads the shapes: it takes off
  // a plane only the points far from it.
  out.surfaces.clear();
  out.surfaces.reserve(m);
  double typingMs = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const RefinedSurface& r = refined.surfaces[k];
    core::Surface s;
    s.id = static_cast<std::uint32_t>(k + 1);
    s.key = s.id;
    s.type = r.type;
    s.pointCount = static_cast<std::uint32_t>(r.fit.count);
    s.supervoxelCount = static_cast<std::uint32_t>(r.supervoxels.size());
    s.centroid = r.fit.centroid;
    // Toward the sensor; without one, toward the middle of the cloud (the inside of a scanned room).
    s.normal = facedNormal(r.fit.normal, r.fit.centroid, facing, up);
    if (s.type == core::SurfaceType::Plane) s.plane = core::Plane{s.normal, -s.normal.dot(s.centroid)}.coefficients();
    s.rms = r.fit.rms();
    s.noiseSigma = r.sigma;
    const auto t0 = std::chrono::steady_clock::now();
    if (s.type == core::SurfaceType::Curved || planeMayBeCurved(graph, r.supervoxels, s))
      fitShape(cloud, graph, {r.supervoxels, {}, 0}, up, s);
    typingMs += msSince(t0);
    out.surfaces.push_back(s);
  }

  // Labels, curvature and extent along the principal axes, and for organized clouds the pixels' footprints: one
  // pass over the points, in params.threads contiguous ranges (each with its own sums, merged after).
  out.labels.resize(n);
  out.curvature.resize(n);
  std::vector<Eigen::Matrix3f> axesT(m + 1, Eigen::Matrix3f::Identity());
  std::vector<Eigen::Vector3f> origin(m + 1, Eigen::Vector3f::Zero());
  for (std::size_t k = 0; k < m; ++k) {
    axesT[k + 1] = refined.surfaces[k].fit.axes.transpose();
    origin[k + 1] = refined.surfaces[k].fit.centroid;
  }
  struct Range {
    std::vector<Eigen::Vector3f> lo, hi;
    std::vector<double> area;
    std::vector<core::Moments> lost, gained;  // per surface: the points moved to another plane, and from one
    std::vector<std::uint32_t> movedOf;       // per supervoxel: how many of its points moved
  };
  const bool organized = cloud.organized();
  const PixelFootprint footprint(cloud);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A plane's point farther from it than kOffPlane σ (σ along the view ray at its supervoxel: the sensor's model)
  // and within as much of the plane of a neighbouring supervoxel's surface is that surface's: the supervoxels that
  // straddle the edge between two surfaces bring a few of the other's points along — a table's points under a
  // book's edge, 1.5–3 cm below its top, which made the top's polygon and area 20 % too large. Over seeds 1–10 of
  // the built-in room, clutter, shapes, twins and occluded scenes, 0.24 % of the planes' points lie so far off, and
  // 73 % of those belong to another surface by the ground truth. A point that no neighbouring plane holds keeps its
  // label: unlabelled instead, the real frames lost the sensor's mixed pixels at depth edges from the surfaces
  // their ground truth gives them to (mOSD test: table IoU 0.979 from 0.984, Hoover 74 of 206 from 77;
  // docs/method.md §5). Only where the noise is the sensor's model; a measured σ is a supervoxel's own residual,
  // and a point off its plane by three of those is a rough surface's.
  constexpr float kOffPlane = 3.0f;
  std::vector<char> testOffPlane(m + 1, 0);
  std::vector<Eigen::Vector4f> planeOf(m + 1, Eigen::Vector4f::Zero());  // the detection's plane of each
  if (cloud.sensorOrigin() && refined.sigmaOf.size() == graph.size())
    for (std::size_t k = 0; k < m; ++k) {
      testOffPlane[k + 1] = out.surfaces[k].type == core::SurfaceType::Plane;
      planeOf[k + 1] = refined.surfaces[k].fit.plane().coefficients();
    }
  // Point p (of supervoxel sv, in plane l, farther from it than `off`): the neighbouring supervoxels' plane it lies
  // nearest to, within `off`; 0 when none does.
  auto otherPlane = [&](std::size_t sv, std::uint32_t l, const Eigen::Vector3f& p, float off) {
    std::uint32_t best = 0;
    float nearest = off;
    for (std::uint32_t nb : graph.neighbours(sv)) {
      const std::uint32_t other = refined.labelOf[nb];
      if (other == l || other == 0 || !testOffPlane[other]) continue;
      const float d = std::abs(planeOf[other].head<3>().dot(p) + planeOf[other].w());
      if (d <= nearest) nearest = d, best = other;
    }
    return best;
  };
  // A run of `count` points of supervoxel sv in surface l, from point `first`: their extent along the surface's axes
  // about its centroid, and for organized clouds the sum of their pixels' footprints (on the supervoxel's plane),
  // added to r's; on a plane, a point farther than `off` from it that a neighbouring plane holds is labelled, and
  // measured, as that plane's instead (its moments kept in r.lost and r.gained, counted in r.movedOf). Four
  // points at a time; the last group is padded with the run's last point, which cannot move a minimum or a
  // maximum, and whose footprint is masked off.
  auto measureRun = [&](std::size_t first, std::size_t count, std::size_t sv, Range& r, std::uint32_t l, float off) {
    const Eigen::Matrix3f& A = axesT[l];
    const Eigen::Vector3f& o = origin[l];
    const Eigen::Vector3f& nrm = graph.normals[sv];
    const float offPlane2 = off * off;
    const Eigen::Vector3f* p = cloud.positions.data() + first;
    const float big = std::numeric_limits<float>::max();
    V4 lo0 = lanes(big), lo1 = lo0, lo2 = lo0, hi0 = lanes(-big), hi1 = hi0, hi2 = hi0, area = lanes(0.0f);
    // The lanes of points `at`.. that are off the plane (away): each one a neighbouring plane holds goes to it;
    // returns the lanes still counted. Out of line, so that the per-point loop stays tight.
    const auto moveOff = [&](std::size_t at, M4 away, M4 counted) __attribute__((noinline)) {
      for (int e = 0; e < 4; ++e) {
        if (!away[e]) continue;
        const Eigen::Vector3f& pe = p[at + std::size_t(e)];
        const std::uint32_t to = otherPlane(sv, l, pe, off);
        if (to == 0) continue;
        out.labels[first + at + std::size_t(e)] = to;
        r.lost[l].add(pe), r.gained[to].add(pe), ++r.movedOf[sv];
        const Eigen::Vector3f along = axesT[to] * (pe - origin[to]);
        r.lo[to] = r.lo[to].cwiseMin(along), r.hi[to] = r.hi[to].cwiseMax(along);
        if (organized) r.area[to] += footprint(pe, nrm);  // on its supervoxel's plane, as every point
        counted[e] = 0;
      }
      return counted;
    };
    auto add = [&](const Points4& q, M4 counted, std::size_t at) {
      const V4 dx = q.x - o.x(), dy = q.y - o.y(), dz = q.z - o.z();
      V4 e0 = A(0, 0) * dx + A(0, 1) * dy + A(0, 2) * dz, e1 = A(1, 0) * dx + A(1, 1) * dy + A(1, 2) * dz,
         e2 = A(2, 0) * dx + A(2, 1) * dy + A(2, 2) * dz;
      const M4 away = counted & (e2 * e2 > offPlane2);  // ∞ for a surface that is not a plane
      if (laneBits(away)) [[unlikely]] {
        counted = moveOff(at, away, counted);
        // A moved point's lane takes a counted one's coordinates, so that it moves no minimum or maximum.
        const int keep = counted[0] ? 0 : counted[1] ? 1 : counted[2] ? 2 : counted[3] ? 3 : -1;
        if (keep < 0) return;
        const M4 in = counted != 0;
        e0 = in ? e0 : lanes(e0[keep]), e1 = in ? e1 : lanes(e1[keep]), e2 = in ? e2 : lanes(e2[keep]);
      }
      lo0 = lanesMin(lo0, e0), lo1 = lanesMin(lo1, e1), lo2 = lanesMin(lo2, e2);
      hi0 = lanesMax(hi0, e0), hi1 = lanesMax(hi1, e1), hi2 = lanesMax(hi2, e2);
      if (organized) area += footprint.unscaled(q, nrm, counted);
    };
    std::size_t k = 0;
    for (; k + 4 <= count; k += 4) add(Points4(p + k), M4{-1, -1, -1, -1}, k);
    if (k < count) {
      const Eigen::Vector3f last = p[count - 1];
      const Eigen::Vector3f tail[4] = {p[k], k + 1 < count ? p[k + 1] : last, k + 2 < count ? p[k + 2] : last, last};
      const std::int32_t left = std::int32_t(count - k);
      add(Points4(tail), M4{-1, left > 1 ? -1 : 0, left > 2 ? -1 : 0, 0}, k);
    }
    r.lo[l] = r.lo[l].cwiseMin(Eigen::Vector3f(horizontalMin(lo0), horizontalMin(lo1), horizontalMin(lo2)));
    r.hi[l] = r.hi[l].cwiseMax(Eigen::Vector3f(horizontalMax(hi0), horizontalMax(hi1), horizontalMax(hi2)));
    if (organized) r.area[l] += footprint.scale() * double(horizontalSum(area));
  };
  auto pass = [&](std::size_t begin, std::size_t end, Range& r) {
    r.lo.assign(m + 1, Eigen::Vector3f::Constant(std::numeric_limits<float>::max()));
    r.hi.assign(m + 1, Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest()));
    r.area.assign(m + 1, 0.0);
    r.lost.assign(m + 1, core::Moments{});
    r.gained.assign(m + 1, core::Moments{});
    r.movedOf.assign(graph.size(), 0);
    // Neighbouring points mostly share a supervoxel: the pass goes run by run (a run: consecutive points of one
    // supervoxel), looks up its label, curvature, surface frame and normal once, and projects and measures its
    // points four at a time in float lanes.
    const std::int32_t* assigned = graph.pointToSupervoxel.data();
    for (std::size_t i = begin; i < end;) {
      const std::int32_t sv = assigned[i];
      std::size_t j = i + 1;
      while (j < end && assigned[j] == sv) ++j;
      if (sv < 0) {
        for (std::size_t k = i; k < j; ++k) {
          out.labels[k] = 0;
          out.curvature[k] = cloud.isValid(k) ? 0.0f : nan;
        }
        i = j;
        continue;
      }
      const std::uint32_t l = refined.labelOf[static_cast<std::size_t>(sv)];
      std::fill(out.labels.begin() + std::ptrdiff_t(i), out.labels.begin() + std::ptrdiff_t(j), l);
      std::fill(out.curvature.begin() + std::ptrdiff_t(i), out.curvature.begin() + std::ptrdiff_t(j),
                svCurv[static_cast<std::size_t>(sv)]);
      if (l != 0) {
        const float off = testOffPlane[l] ? kOffPlane * refined.sigmaOf[std::size_t(sv)]
                                          : std::numeric_limits<float>::infinity();
        measureRun(i, j - i, std::size_t(sv), r, l, off);
      }
      i = j;
    }
  };
  // A thread pays for its start (~50 µs) only on frame-sized clouds.
  const std::size_t parts = n >= 65536 ? std::size_t(std::clamp(params.threads, 1, 8)) : 1;
  std::vector<Range> ranges(parts);
  {
    std::vector<std::thread> helpers;
    for (std::size_t t = 1; t < parts; ++t)
      helpers.emplace_back(pass, n * t / parts, n * (t + 1) / parts, std::ref(ranges[t]));
    pass(0, n / parts, ranges[0]);
    for (auto& h : helpers) h.join();
  }
  std::vector<Eigen::Vector3f>& lo = ranges[0].lo;
  std::vector<Eigen::Vector3f>& hi = ranges[0].hi;
  std::vector<double>& area = ranges[0].area;
  std::vector<core::Moments>& lost = ranges[0].lost;
  std::vector<core::Moments>& gained = ranges[0].gained;
  std::vector<std::uint32_t>& movedOf = ranges[0].movedOf;
  for (std::size_t t = 1; t < parts; ++t) {
    for (std::size_t l = 0; l <= m; ++l) {
      lo[l] = lo[l].cwiseMin(ranges[t].lo[l]);
      hi[l] = hi[l].cwiseMax(ranges[t].hi[l]);
      area[l] += ranges[t].area[l];
      lost[l].merge(ranges[t].lost[l]);
      gained[l].merge(ranges[t].gained[l]);
    }
    for (std::size_t sv = 0; sv < graph.size(); ++sv) movedOf[sv] += ranges[t].movedOf[sv];
  }
  // Each supervoxel belongs to the surface most of its points are labelled with (ties to the lower label), as
  // describeLabelledPoints judges it: one that lost points is counted again.
  std::vector<std::uint32_t> labelOf = refined.labelOf;
  {
    std::vector<std::uint32_t> count(m + 1, 0);
    for (std::size_t sv = 0; sv < graph.size(); ++sv)
      if (movedOf[sv] != 0) labelOf[sv] = majorityLabel(graph, sv, out.labels, m, count);
  }
  std::vector<std::uint32_t> supervoxelsOf(m + 1, 0);
  for (const std::uint32_t l : labelOf) ++supervoxelsOf[l];

  // Surface curvature: |mean edge curvature| over the adjacency edges inside the surface (each edge once), each
  // edge weighted by the smaller of its two supervoxels' points. Every edge of a sphere reads 1/r, so the weights
  // change nothing there; on a plane they keep the slivers at its borders (a few points, close centroids, noisy
  // normals, so edges that read several 1/m) from outweighing its cells: on the built-in room's table, seen as
  // fast supervoxels, the unweighted mean read 0.63 1/m.
  std::vector<double> curvSum(m + 1, 0.0), curvWeight(m + 1, 0.0);  // no weight: no edge inside the surface
  for (std::size_t i = 0; i < graph.size(); ++i) {
    const std::uint32_t l = labelOf[i];
    if (l == 0) continue;
    for (std::uint32_t j : graph.neighbours(i)) {
      if (j <= i || labelOf[j] != l) continue;
      const double kij = edgeCurvature(graph, static_cast<std::uint32_t>(i), j);
      if (std::isnan(kij)) continue;
      const double w = double(std::min(graph.pointCount(i), graph.pointCount(j)));
      curvSum[l] += w * kij;
      curvWeight[l] += w;
    }
  }

  if (!cloud.organized()) {
    const std::vector<double> svArea = supervoxelAreas(cloud, graph, kAreaCell);
    for (std::size_t sv = 0; sv < graph.size(); ++sv) area[refined.labelOf[sv]] += svArea[sv];
  }

  for (std::size_t k = 0; k < m; ++k) {
    const RefinedSurface& r = refined.surfaces[k];
    core::Surface& s = out.surfaces[k];
    // A plane that lost or gained points: the plane of those it has (its supervoxels' moments, less and plus).
    if (!lost[k + 1].empty() || !gained[k + 1].empty()) {
      core::Moments kept;
      for (std::uint32_t sv : r.supervoxels) kept.merge(graph.moments[sv]);
      kept.remove(lost[k + 1]);
      kept.merge(gained[k + 1]);
      const core::PcaFit fit = kept.empty() ? core::PcaFit{} : kept.pca();
      s.pointCount = static_cast<std::uint32_t>(fit.count);
      s.centroid = fit.centroid;
      s.normal = facedNormal(fit.normal, fit.centroid, facing, up);
      s.plane = core::Plane{s.normal, -s.normal.dot(s.centroid)}.coefficients();
      s.rms = fit.rms();
    }
    s.supervoxelCount = supervoxelsOf[k + 1];
    s.curvature = curvWeight[k + 1] > 0.0 ? static_cast<float>(std::abs(curvSum[k + 1] / curvWeight[k + 1]))
                                   : (r.supervoxels.empty() ? 0.0f : svCurv[r.supervoxels.front()]);
    s.area = static_cast<float>(area[k + 1]);
    s.orientation = orientationOf(s.normal, up, params.orientationToleranceDeg);
  }

  std::vector<PointSpan> spans(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (out.surfaces[k].pointCount > 0) out.surfaces[k].extent = hi[k + 1] - lo[k + 1];
    spans[k] = {origin[k + 1], refined.surfaces[k].fit.axes, lo[k + 1], hi[k + 1]};
  }
  setPlaneFrames(spans, out);
  const auto t0 = std::chrono::steady_clock::now();
  settleUpAndKinds(cloud, params, out);
  out.stats.typingMs = typingMs + msSince(t0);
}

}  // namespace arsurf::segment

namespace arsurf::segment {

void describeLabelledPoints(const core::Cloud& cloud, const SupervoxelGraph& graph,
                            const std::vector<LabelledSurface>& given, const core::DescribeParams& params,
                            core::Segmentation& out) {
  const std::size_t m = given.size();
  const std::size_t n = cloud.size();
  std::vector<core::Moments> moments(m + 1);
  for (std::size_t i = 0; i < n; ++i)
    if (out.labels[i] != 0 && out.labels[i] <= m && cloud.isValid(i)) moments[out.labels[i]].add(cloud.positions[i]);

  // Each supervoxel belongs to the label most of its points carry (0 when most carry none).
  std::vector<std::uint32_t> majority(graph.size(), 0);
  {
    std::vector<std::uint32_t> count(m + 1, 0);
    for (std::size_t sv = 0; sv < graph.size(); ++sv) majority[sv] = majorityLabel(graph, sv, out.labels, m, count);
  }

  std::vector<double> curvSum(m + 1, 0.0), curvWeight(m + 1, 0.0), area(m + 1, 0.0);  // curvature as above
  std::vector<std::uint32_t> svCount(m + 1, 0);
  for (std::size_t i = 0; i < graph.size(); ++i) {
    const std::uint32_t l = majority[i];
    if (l == 0) continue;
    ++svCount[l];
    for (std::uint32_t j : graph.neighbours(i)) {
      if (j <= i || majority[j] != l) continue;
      const double kij = edgeCurvature(graph, static_cast<std::uint32_t>(i), j);
      if (std::isnan(kij)) continue;
      const double w = double(std::min(graph.pointCount(i), graph.pointCount(j)));
      curvSum[l] += w * kij;
      curvWeight[l] += w;
    }
  }
  if (cloud.organized()) {
    // Each point's footprint on its supervoxel's plane (the view ray's, for a point in no supervoxel).
    const PixelFootprint footprint(cloud);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t l = out.labels[i];
      if (l == 0 || l > m || !cloud.isValid(i)) continue;
      const std::int32_t sv = graph.pointToSupervoxel[i];
      const Eigen::Vector3f& p = cloud.positions[i];
      area[l] += footprint(p, sv >= 0 ? graph.normals[static_cast<std::size_t>(sv)] : Eigen::Vector3f(p.normalized()));
    }
  } else {
    // Each supervoxel's covered area, shared among the labels of its points in proportion to their counts.
    const std::vector<double> svArea = supervoxelAreas(cloud, graph, kAreaCell);
    for (std::size_t sv = 0; sv < graph.size(); ++sv) {
      if (graph.pointCount(sv) == 0) continue;
      const double a = svArea[sv];
      for (std::uint32_t p : graph.points(sv))
        if (out.labels[p] != 0 && out.labels[p] <= m) area[out.labels[p]] += a / graph.pointCount(sv);
    }
  }

  recordFrame(cloud, params, out);
  const Eigen::Vector3f up = out.up;
  const Eigen::Vector3f facing = facingPoint(cloud, graph);
  std::vector<core::PcaFit> fits(m + 1);
  out.surfaces.assign(m, core::Surface{});
  for (std::size_t l = 1; l <= m; ++l) {
    core::Surface& s = out.surfaces[l - 1];
    s.id = static_cast<std::uint32_t>(l);
    s.key = given[l - 1].key ? given[l - 1].key : s.id;
    s.type = given[l - 1].type;
    s.noiseSigma = given[l - 1].noiseSigma;
    if (moments[l].empty()) continue;
    fits[l] = moments[l].pca();
    s.pointCount = static_cast<std::uint32_t>(fits[l].count);
    s.supervoxelCount = svCount[l];
    s.centroid = fits[l].centroid;
    s.normal = facedNormal(fits[l].normal, fits[l].centroid, facing, up);
    if (s.type == core::SurfaceType::Plane) s.plane = core::Plane{s.normal, -s.normal.dot(s.centroid)}.coefficients();
    s.rms = fits[l].rms();
    if (curvWeight[l] > 0.0) {
      s.curvature = static_cast<float>(std::abs(curvSum[l] / curvWeight[l]));
    } else {  // a piece smaller than a supervoxel: the mean curvature of its points' supervoxels
      double sum = 0.0;
      std::size_t k = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (out.labels[i] == l && std::isfinite(out.curvature[i])) sum += std::abs(double(out.curvature[i])), ++k;
      s.curvature = k ? static_cast<float>(sum / static_cast<double>(k)) : 0.0f;
    }
    s.area = static_cast<float>(area[l]);
    s.orientation = orientationOf(s.normal, up, params.orientationToleranceDeg);
  }
  std::vector<std::vector<std::uint32_t>> members(m + 1);  // each surface's majority supervoxels, for the fits
  for (std::size_t sv = 0; sv < graph.size(); ++sv)
    if (majority[sv] != 0) members[majority[sv]].push_back(static_cast<std::uint32_t>(sv));
  const auto fitsStart = std::chrono::steady_clock::now();
  for (std::size_t l = 1; l <= m; ++l)
    if (out.surfaces[l - 1].type == core::SurfaceType::Curved && out.surfaces[l - 1].pointCount > 0)
      fitShape(cloud, graph, {members[l], out.labels, static_cast<std::uint32_t>(l)}, up, out.surfaces[l - 1]);
  const double fitsMs = msSince(fitsStart);
  std::vector<Eigen::Vector3f> lo(m + 1, Eigen::Vector3f::Constant(std::numeric_limits<float>::max()));
  std::vector<Eigen::Vector3f> hi(m + 1, Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest()));
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t l = out.labels[i];
    if (l == 0 || l > m || !cloud.isValid(i)) continue;
    const Eigen::Vector3f q = fits[l].axes.transpose() * (cloud.positions[i] - fits[l].centroid);
    lo[l] = lo[l].cwiseMin(q);
    hi[l] = hi[l].cwiseMax(q);
  }
  std::vector<PointSpan> spans(m);
  for (std::size_t l = 1; l <= m; ++l) {
    if (out.surfaces[l - 1].pointCount > 0) out.surfaces[l - 1].extent = hi[l] - lo[l];
    spans[l - 1] = {fits[l].centroid, fits[l].axes, lo[l], hi[l]};
  }
  setPlaneFrames(spans, out);
  const auto kindsStart = std::chrono::steady_clock::now();
  settleUpAndKinds(cloud, params, out);
  out.stats.typingMs = fitsMs + msSince(kindsStart);
  for (std::size_t l = 1; l <= m; ++l)
    if (given[l - 1].kind != core::SurfaceKind::Unset) {
      out.surfaces[l - 1].kind = given[l - 1].kind;
      out.surfaces[l - 1].kindByUser = true;
      out.surfaces[l - 1].kindConfidence = 1.0f;
    }
}

}  // namespace arsurf::segment
