// Fitting curved surfaces as spheres, cylinders and cones, and choosing between them (docs/method.md §5.1).
#include "arsurf/segment/primitives.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "lanes.h"

namespace arsurf::segment {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr std::size_t kFitSamples = 192;    // points the refinement and the criterion use
constexpr std::size_t kRangeSamples = 4096;  // points the height and angular ranges are measured on
constexpr int kIterations = 5;              // Levenberg–Marquardt steps a round (the linear starts are close)
constexpr double kClip = 3.0;               // σ: a point farther off is an outlier (χ² capped, Huber weight)
constexpr double kFitRms = 1.5;             // σ: a primitive fits when its inliers' RMS is within this ...
constexpr double kFitInliers = 0.8;         // ... and at least this share of the points is within kClip σ
constexpr double kMaxRadius = 20.0;  // m: a larger sphere or cylinder is a plane to any AR use
constexpr double kAgreeDeg = 15.0;   // a supervoxel whose normal is farther from the fit's is not its own
// The criterion's price of a parameter, in units of ln N: twice the Bayesian information criterion's, since the
// residuals are not independent (neighbouring points share the sensor's structured error and, at a surface's edge,
// the few points of its neighbour): on the room's upright cylinder (seed 6), with 1.5 % of floor points at its
// foot, a cone of 1.2° bought 4.4 of χ² for its one more parameter, under the ln N = 6.2 it then cost.
constexpr double kPenalty = 2.0;
constexpr double kContender = 2.0;  // × the best criterion after the first rounds: the models refined further

// Every `step`-th point of the surface, at most `limit` of them (and when `from` is given, the index in
// sp.supervoxels of each one's supervoxel).
std::vector<Vec3> samplePoints(const core::Cloud& cloud, const SupervoxelGraph& graph, const SurfacePoints& sp,
                               std::size_t limit, std::vector<std::uint32_t>* from = nullptr) {
  std::size_t total = 0;
  for (std::uint32_t sv : sp.supervoxels) total += graph.pointCount(sv);
  const std::size_t step = std::max<std::size_t>(1, (total + limit - 1) / limit);
  std::vector<Vec3> out;
  out.reserve(std::min(total, limit) + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < sp.supervoxels.size(); ++i) {
    const auto members = graph.points(sp.supervoxels[i]);
    if (sp.labels.empty()) {  // every point is the surface's: straight to every step-th (per supervoxel, not point)
      for (std::size_t j = (step - k % step) % step; j < members.size(); j += step) {
        out.push_back(cloud.positions[members[j]].cast<double>());
        if (from) from->push_back(std::uint32_t(i));
      }
      k += members.size();
      continue;
    }
    for (std::uint32_t p : members) {
      if (sp.labels[p] != sp.label) continue;
      if (k++ % step != 0) continue;
      out.push_back(cloud.positions[p].cast<double>());
      if (from) from->push_back(std::uint32_t(i));
    }
  }
  return out;
}

// The supervoxels' centroids, normals (oriented alike: toward the sensor, or else along their main direction) and
// points, for the linear starts.
struct Patches {
  std::vector<Vec3> c, n;
  std::vector<double> w;
};
Patches patchesOf(const SupervoxelGraph& graph, std::span<const std::uint32_t> supervoxels) {
  Patches p;
  for (std::uint32_t sv : supervoxels) {
    p.c.push_back(graph.centroids[sv].cast<double>());
    p.n.push_back(graph.normals[sv].cast<double>());
    p.w.push_back(double(graph.pointCount(sv)));
  }
  if (!graph.orientedNormals && !p.n.empty()) {
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < p.n.size(); ++i) s += p.w[i] * p.n[i] * p.n[i].transpose();
    const Vec3 main = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s).eigenvectors().col(2);
    for (Vec3& n : p.n)
      if (n.dot(main) < 0.0) n = -n;
  }
  return p;
}

// Two unit vectors completing `a` to a right-handed frame.
void basisOf(const Vec3& a, Vec3& e1, Vec3& e2) {
  e1 = a.unitOrthogonal();
  e2 = a.cross(e1);
}

// A sphere: d = |p − o| − r.
struct Sphere {
  static constexpr int kDof = 4;
  Vec3 o = Vec3::Zero();
  double r = 0.0;
  double residual(const Vec3& p) const { return (p - o).norm() - r; }
  // The model in float lanes about `origin` (Lanes4): four points' residuals, and their Jacobian rows.
  struct Lanes {
    V4 ox, oy, oz;
    float r;
    Lanes(const Sphere& m, const Vec3& origin) {
      const Vec3 c = m.o - origin;
      ox = lanes(float(c.x())), oy = lanes(float(c.y())), oz = lanes(float(c.z())), r = float(m.r);
    }
    V4 residual(V4 x, V4 y, V4 z) const {
      const V4 qx = x - ox, qy = y - oy, qz = z - oz;
      return lanesSqrt(qx * qx + qy * qy + qz * qz) - r;
    }
    V4 row(V4 x, V4 y, V4 z, V4* j) const {
      const V4 qx = x - ox, qy = y - oy, qz = z - oz;
      const V4 l = lanesSqrt(qx * qx + qy * qy + qz * qz);
      const M4 away = l > 0.0f;
      const V4 inv = 1.0f / (away ? l : lanes(1.0f));
      j[0] = -qx * inv, j[1] = -qy * inv, j[2] = away ? -qz * inv : lanes(-1.0f), j[3] = lanes(-1.0f);  // −u, −1
      return l - r;
    }
  };
  Sphere moved(const Eigen::Matrix<double, kDof, 1>& d) const { return {o + d.head<3>(), r + d[3]}; }
  Vec3 normal(const Vec3& p) const { return (p - o).normalized(); }
};

// A cylinder (Cone = false: slope fixed at 0) or a cone about the axis through o along a: the radius at height
// h = (p − o)·a is r + t h, and d = (ρ − r − t h) / √(1 + t²), ρ the distance from the axis. A cylinder is the
// cone of slope 0, so the two nest, and a cone near a cylinder has no apex at infinity to fit.
template <bool Cone>
struct Axial {
  static constexpr int kDof = Cone ? 6 : 5;
  Vec3 o = Vec3::Zero(), a = Vec3::UnitZ();
  double r = 0.0, t = 0.0;
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();  // ⊥ a, the directions the axis point and the axis move in
  double c = 1.0;                                // 1 / √(1 + t²): set with t (slope), read by every point

  void setSlope(double slope) { t = slope, c = 1.0 / std::sqrt(1.0 + t * t); }
  double residual(const Vec3& p) const {
    const Vec3 q = p - o;
    const double h = q.dot(a);
    return ((q - h * a).norm() - r - t * h) * c;
  }
  struct Lanes {  // as Sphere::Lanes
    V4 ox, oy, oz;
    float ax, ay, az, e1x, e1y, e1z, e2x, e2y, e2z, r, t, c;
    Lanes(const Axial& m, const Vec3& origin) {
      const Vec3 p = m.o - origin;
      ox = lanes(float(p.x())), oy = lanes(float(p.y())), oz = lanes(float(p.z()));
      ax = float(m.a.x()), ay = float(m.a.y()), az = float(m.a.z());
      e1x = float(m.e1.x()), e1y = float(m.e1.y()), e1z = float(m.e1.z());
      e2x = float(m.e2.x()), e2y = float(m.e2.y()), e2z = float(m.e2.z());
      r = float(m.r), t = float(m.t), c = float(m.c);
    }
    V4 residual(V4 x, V4 y, V4 z) const {
      const V4 qx = x - ox, qy = y - oy, qz = z - oz;
      const V4 h = qx * ax + qy * ay + qz * az;
      const V4 rx = qx - h * ax, ry = qy - h * ay, rz = qz - h * az;
      return (lanesSqrt(rx * rx + ry * ry + rz * rz) - r - t * h) * c;
    }
    V4 row(V4 x, V4 y, V4 z, V4* j) const {
      const V4 qx = x - ox, qy = y - oy, qz = z - oz;
      const V4 h = qx * ax + qy * ay + qz * az;
      const V4 rx = qx - h * ax, ry = qy - h * ay, rz = qz - h * az;
      const V4 rho = lanesSqrt(rx * rx + ry * ry + rz * rz);
      const M4 away = rho > 0.0f;  // on the axis, u = e1
      const V4 inv = 1.0f / (away ? rho : lanes(1.0f));
      const V4 ue1 = away ? (rx * e1x + ry * e1y + rz * e1z) * inv : lanes(1.0f);
      const V4 ue2 = away ? (rx * e2x + ry * e2y + rz * e2z) * inv : lanes(0.0f);
      const V4 d = rho - r - t * h;
      j[0] = -ue1 * c, j[1] = -ue2 * c;
      j[2] = (-h * ue1 - t * (qx * e1x + qy * e1y + qz * e1z)) * c;
      j[3] = (-h * ue2 - t * (qx * e2x + qy * e2y + qz * e2z)) * c;
      j[4] = lanes(-c);
      if constexpr (Cone) j[5] = -h * c - d * (t * c * c * c);
      return d * c;
    }
  };
  Vec3 normal(const Vec3& p) const {  // the side's, at the point of it nearest p: radial, tilted by the slope
    const Vec3 q = p - o;
    const Vec3 radial = q - q.dot(a) * a;
    return (radial.normalized() - t * a).normalized();
  }
  Axial moved(const Eigen::Matrix<double, kDof, 1>& d) const {
    Axial m = *this;
    m.o = o + d[0] * e1 + d[1] * e2;
    m.a = (a + d[2] * e1 + d[3] * e2).normalized();
    m.r = r + d[4];
    if constexpr (Cone) m.setSlope(t + d[5]);
    basisOf(m.a, m.e1, m.e2);
    return m;
  }
};

// A sample's points in float lanes, four a group, each less the sample's mean, so that a float resolves a fraction
// of a micrometre over a surface of metres; `valid` is 1 in a point's lane and 0 in the last group's padding. The
// fits' per-point loops run on them: four points at a time, in a third of the double loops' time.
struct Lanes4 {
  Vec3 origin = Vec3::Zero();
  std::vector<V4> x, y, z, valid;
  std::size_t count = 0;
};
Lanes4 lanesOf(const std::vector<Vec3>& pts) {
  Lanes4 s;
  s.count = pts.size();
  for (const Vec3& p : pts) s.origin += p;
  if (!pts.empty()) s.origin /= double(pts.size());
  const std::size_t groups = (pts.size() + 3) / 4;
  for (auto* v : {&s.x, &s.y, &s.z, &s.valid}) v->assign(groups, lanes(0.0f));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 q = pts[i] - s.origin;
    s.x[i / 4][i % 4] = float(q.x()), s.y[i / 4][i % 4] = float(q.y()), s.z[i / 4][i % 4] = float(q.z());
    s.valid[i / 4][i % 4] = 1.0f;
  }
  return s;
}

// The Huber cost of the residuals at σ·kClip, each point's weighted (0: left out), for accepting a step.
template <class M>
double robustCost(const M& m, const Lanes4& s, const std::vector<V4>& weight, double sigma) {
  const typename M::Lanes f(m, s.origin);
  const float k = float(kClip * sigma);
  V4 sum = lanes(0.0f);
  for (std::size_t g = 0; g < s.x.size(); ++g) {
    const V4 d = lanesAbs(f.residual(s.x[g], s.y[g], s.z[g]));
    sum += weight[g] * (d <= k ? 0.5f * d * d : k * (d - 0.5f * k));
  }
  return double(horizontalSum(sum));
}

// Levenberg–Marquardt on the points with Huber weights at kClip·sigma; returns the refined model. The normal
// equations are summed in float lanes (their upper triangle), then solved in double.
template <class M>
M refineAt(M m, const Lanes4& s, const std::vector<V4>& weight, double sigma) {
  constexpr int n = M::kDof;
  const float k = float(kClip * sigma);
  double cost = robustCost(m, s, weight, sigma), lambda = 1e-3;
  for (int it = 0; it < kIterations; ++it) {
    const typename M::Lanes f(m, s.origin);
    V4 jtjLanes[n * (n + 1) / 2], jtrLanes[n];
    for (V4& v : jtjLanes) v = lanes(0.0f);
    for (V4& v : jtrLanes) v = lanes(0.0f);
    for (std::size_t g = 0; g < s.x.size(); ++g) {
      V4 j[n];
      const V4 r = f.row(s.x[g], s.y[g], s.z[g], j);
      const V4 a = lanesAbs(r);
      const V4 w = weight[g] * (a <= k ? lanes(1.0f) : k / a);  // Huber
      for (int u = 0, e = 0; u < n; ++u) {
        const V4 wu = w * j[u];
        jtrLanes[u] += wu * r;
        for (int v = u; v < n; ++v) jtjLanes[e++] += wu * j[v];
      }
    }
    Eigen::Matrix<double, n, n> jtj;
    Eigen::Matrix<double, n, 1> jtr;
    for (int u = 0, e = 0; u < n; ++u) {
      jtr[u] = double(horizontalSum(jtrLanes[u]));
      for (int v = u; v < n; ++v) jtj(u, v) = jtj(v, u) = double(horizontalSum(jtjLanes[e++]));
    }
    bool improved = false;
    for (int tries = 0; tries < 4 && !improved; ++tries) {
      Eigen::Matrix<double, n, n> damped = jtj;
      damped.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      const Eigen::Matrix<double, n, 1> step = damped.ldlt().solve(-jtr);
      if (!step.allFinite()) break;
      const M next = m.moved(step);
      const double c = robustCost(next, s, weight, sigma);
      if (c < cost) {
        // Done when a step gains less than 10⁻⁴ of the cost: the χ² criterion compares costs that differ by
        // ln N ≈ 5 per parameter on costs of a few hundred, so a smaller gain cannot change the choice.
        const bool converged = cost - c < 1e-4 * cost;
        m = next, cost = c, lambda = std::max(1e-7, lambda / 10.0), improved = true;
        if (converged) return m;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return m;
}

// Every point's |residual|.
template <class M>
std::vector<float> absResiduals(const M& m, const Lanes4& s) {
  const typename M::Lanes f(m, s.origin);
  std::vector<float> a(4 * s.x.size());
  for (std::size_t g = 0; g < s.x.size(); ++g) {
    const V4 d = lanesAbs(f.residual(s.x[g], s.y[g], s.z[g]));
    for (int l = 0; l < 4; ++l) a[4 * g + std::size_t(l)] = d[l];
  }
  a.resize(s.count);
  return a;
}

// The residuals' robust scale: 1.4826 × their median absolute value (σ for Gaussian residuals).
double residualScale(std::vector<float> a) {
  std::nth_element(a.begin(), a.begin() + std::ptrdiff_t(a.size() / 2), a.end());
  return 1.4826 * double(a[a.size() / 2]);
}

// The sample and, for each point, the supervoxel (an index into Patches) it came from.
struct Sample {
  std::vector<Vec3> p;
  std::vector<std::uint32_t> from;
  Lanes4 lanes;  // p, for the per-point loops
};

// Three rounds. First at the surface's σ from the linear start (refineFirst); then (refineRest) at the residuals'
// own scale where that is smaller (the sensor model's σ bounds the noise along the rays; off a surface seen
// obliquely it is less); then without the supervoxels that disagree with the fit — a centroid more than 3 scales off
// it, or a normal more than 15° from its normal there. Those are the few supervoxels of a neighbouring surface that
// the detection gave it, or that straddle the edge where an object stands on the floor: near the contact, the
// floor's points lie within the noise of the object's side, and kept, they widen a cone or a lying drum by several
// per cent.
template <class M>
M refineFirst(const M& m, const Sample& s, double sigma) {
  return refineAt(m, s.lanes, s.lanes.valid, sigma);
}
template <class M>
M refineRest(M m, const Sample& s, const Patches& patches, double sigma) {
  const double scale = std::max(std::min(residualScale(absResiduals(m, s.lanes)), sigma), 0.25 * sigma);
  m = refineAt(m, s.lanes, s.lanes.valid, scale);
  const double cosMax = std::cos(kAgreeDeg * M_PI / 180.0);
  std::vector<char> agrees(patches.c.size());
  for (std::size_t i = 0; i < patches.c.size(); ++i)
    agrees[i] = std::abs(m.residual(patches.c[i])) <= kClip * scale &&
                std::abs(m.normal(patches.c[i]).dot(patches.n[i])) >= cosMax;
  const std::vector<float> off = absResiduals(m, s.lanes);
  std::vector<V4> weight(s.lanes.valid.size(), lanes(0.0f));
  std::size_t kept = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    if (agrees[s.from[i]] && double(off[i]) <= kClip * scale) weight[i / 4][i % 4] = 1.0f, ++kept;
  if (kept * 2 >= s.p.size() && kept < s.p.size()) m = refineAt(m, s.lanes, weight, scale);
  return m;
}

// The linear start of a sphere: every supervoxel's centroid is its centre plus r times its normal, c = o + r n,
// solved for (o, r) in least squares, each supervoxel weighted by its points. A negative r is a concave side (a
// bowl seen from within): the same sphere.
std::optional<Sphere> startSphere(const Patches& p) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < p.c.size(); ++i) {
    Eigen::Matrix<double, 3, 4> row;
    row << Eigen::Matrix3d::Identity(), p.n[i];
    a += p.w[i] * row.transpose() * row;
    b += p.w[i] * row.transpose() * p.c[i];
  }
  const Eigen::Vector4d x = a.ldlt().solve(b);
  if (!x.allFinite() || std::abs(x[3]) <= 0.0) return std::nullopt;
  return Sphere{x.head<3>(), std::abs(x[3])};
}

// The linear start of a cylinder or a cone: the axis is the direction the normals vary least along (a cylinder's
// are all perpendicular to it, a cone's all at one angle to it: the smallest eigenvector of their covariance);
// then, seen along the axis, each centroid is the axis point plus the radius at its height times its normal's
// radial part, c⊥ = o + (r + t h) u, a linear solve for o (two coordinates), r and t.
template <bool Cone>
std::optional<Axial<Cone>> startAxial(const Patches& p) {
  double wsum = 0.0;
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < p.n.size(); ++i) mean += p.w[i] * p.n[i], wsum += p.w[i];
  if (wsum <= 0.0 || p.n.size() < 3) return std::nullopt;
  mean /= wsum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p.n.size(); ++i) cov += p.w[i] * (p.n[i] - mean) * (p.n[i] - mean).transpose();
  Axial<Cone> m;
  m.a = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
  basisOf(m.a, m.e1, m.e2);
  constexpr int n = Cone ? 4 : 3;
  Eigen::Matrix<double, n, n> ata = Eigen::Matrix<double, n, n>::Zero();
  Eigen::Matrix<double, n, 1> atb = Eigen::Matrix<double, n, 1>::Zero();
  double hMean = 0.0;
  for (std::size_t i = 0; i < p.c.size(); ++i) hMean += p.w[i] * p.c[i].dot(m.a);
  hMean /= wsum;
  for (std::size_t i = 0; i < p.c.size(); ++i) {
    const Vec3 radial = p.n[i] - p.n[i].dot(m.a) * m.a;
    if (radial.norm() < 1e-6) continue;
    const Vec3 u = radial.normalized();
    const double h = p.c[i].dot(m.a) - hMean;
    for (const Vec3& e : {m.e1, m.e2}) {
      Eigen::Matrix<double, n, 1> row;
      row[0] = e.dot(m.e1), row[1] = e.dot(m.e2), row[2] = u.dot(e);
      if constexpr (Cone) row[3] = h * u.dot(e);
      ata += p.w[i] * row * row.transpose();
      atb += p.w[i] * row * p.c[i].dot(e);
    }
  }
  const Eigen::Matrix<double, n, 1> x = ata.ldlt().solve(atb);
  if (!x.allFinite()) return std::nullopt;
  m.o = x[0] * m.e1 + x[1] * m.e2 + hMean * m.a;
  m.r = x[2];
  if constexpr (Cone) m.setSlope(x[3]);
  if (m.r < 0.0) m.r = -m.r, m.t = -m.t;  // normals facing the axis: a concave side (c is even in t)
  return m;
}

// A plane through the points' centroid along their least variance.
struct Flat {
  Vec3 c = Vec3::Zero(), n = Vec3::UnitZ();
  struct Lanes {  // as Sphere::Lanes
    float nx, ny, nz, d;
    Lanes(const Flat& m, const Vec3& origin)
        : nx(float(m.n.x())), ny(float(m.n.y())), nz(float(m.n.z())), d(float(m.n.dot(m.c - origin))) {}
    V4 residual(V4 x, V4 y, V4 z) const { return x * nx + y * ny + z * nz - d; }
  };
};
Flat fitFlat(const std::vector<Vec3>& pts) {
  core::Moments m;  // the project's least-squares plane (geometry.h)
  for (const Vec3& p : pts) m.add(p.cast<float>());
  const core::PcaFit fit = m.pca();
  return {fit.centroid.cast<double>(), fit.normal.cast<double>()};
}

// How well a model explains the points: the criterion (capped χ² + kPenalty ln N per parameter), the inliers' RMS
// (m) and share.
struct Score {
  double criterion = std::numeric_limits<double>::infinity();
  double rms = 0.0, inliers = 0.0;
};
template <class M>
Score score(const M& m, const Lanes4& s, double sigma, int dof) {
  const typename M::Lanes f(m, s.origin);
  const float inv = float(1.0 / sigma), clip2 = float(kClip * kClip);
  V4 chi = lanes(0.0f), all = chi, sum2 = chi, in = chi;
  for (std::size_t g = 0; g < s.x.size(); ++g) {
    const V4 z = f.residual(s.x[g], s.y[g], s.z[g]) * inv, z2 = z * z, valid = s.valid[g];
    all += valid * z2;  // not finite when a residual is not
    chi += valid * (z2 < clip2 ? z2 : lanes(clip2));
    const M4 inlier = z2 <= clip2;
    sum2 += inlier ? valid * z2 : lanes(0.0f);
    in += inlier ? valid : lanes(0.0f);
  }
  if (!std::isfinite(horizontalSum(all))) return {};
  const double inliers = double(horizontalSum(in));
  Score out;
  out.criterion = double(horizontalSum(chi)) + kPenalty * double(dof) * std::log(double(s.count));
  out.rms = inliers > 0.0 ? sigma * std::sqrt(double(horizontalSum(sum2)) / inliers) : 0.0;
  out.inliers = inliers / double(s.count);
  return out;
}

// The axis's sign: toward up, or for a level axis toward +x (the sensor's right), else +y.
Vec3 signedAxis(Vec3 a, const Eigen::Vector3f& up) {
  const Vec3 u = up.cast<double>();
  const double toUp = a.dot(u);
  if (std::abs(toUp) >= 0.1) return toUp < 0.0 ? Vec3(-a) : a;
  if (std::abs(a.x()) >= 1e-3) return a.x() < 0.0 ? Vec3(-a) : a;
  return a.y() < 0.0 ? Vec3(-a) : a;
}

// The cylinder's or cone's record, with the ranges its points span along and about the axis.
core::Primitive axialRecord(const Axial<true>& m, bool cone, const std::vector<Vec3>& range, const Eigen::Vector3f& up) {
  core::Primitive out;
  Vec3 a = m.a;
  double r = m.r, t = m.t;
  Vec3 apex = m.o;
  if (cone) {
    if (t < 0.0) a = -a, t = -t;  // from the apex toward the opening: the radius grows along a
    apex = m.o - (r / t) * a;
  } else {
    a = signedAxis(a, up);
  }
  // Ranges: along the axis (from the apex, or about the axis point), and about it from the points' mean direction.
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  Vec3 meanRadial = Vec3::Zero();
  for (const Vec3& p : range) {
    const Vec3 q = p - apex;
    const double h = q.dot(a);
    lo = std::min(lo, h), hi = std::max(hi, h);
    const Vec3 radial = q - h * a;
    if (radial.norm() > 0.0) meanRadial += radial.normalized();
  }
  if (cone) {
    out.shape = core::Shape::Cone;
    out.center = apex.cast<float>();
    out.halfAngleDeg = float(std::atan(t) * 180.0 / M_PI);
    out.axialMin = float(lo), out.axialMax = float(hi);
  } else {
    out.shape = core::Shape::Cylinder;
    out.center = (apex + 0.5 * (lo + hi) * a).cast<float>();
    out.radius = float(r);
    out.axialMin = float(-0.5 * (hi - lo)), out.axialMax = float(0.5 * (hi - lo));
    const Vec3 ref = meanRadial.norm() > 0.0 ? Vec3(meanRadial.normalized()) : a.unitOrthogonal();
    const Vec3 side = a.cross(ref);
    // The extremes by a pseudo-angle, monotone in the angle over (−180°, 180°] (1 − x / (|x| + |y|), signed as y):
    // the arc tangent only at the two points found.
    double pmin = 0.0, pmax = 0.0;
    Vec3 qmin = ref, qmax = ref;
    for (const Vec3& p : range) {
      const Vec3 q = p - apex;
      const double x = q.dot(ref), y = q.dot(side), l1 = std::abs(x) + std::abs(y);
      if (!(l1 > 0.0)) continue;  // on the axis: no angle
      const double pseudo = std::copysign(1.0 - x / l1, y);
      if (pseudo < pmin) pmin = pseudo, qmin = q;
      if (pseudo > pmax) pmax = pseudo, qmax = q;
    }
    const double amin = std::atan2(qmin.dot(side), qmin.dot(ref)) * 180.0 / M_PI;
    const double amax = std::atan2(qmax.dot(side), qmax.dot(ref)) * 180.0 / M_PI;
    out.reference = ref.cast<float>();
    out.angleMinDeg = float(amin), out.angleMaxDeg = float(amax);
  }
  out.axis = a.cast<float>();
  return out;
}

}  // namespace

core::Primitive fitPrimitive(const core::Cloud& cloud, const SupervoxelGraph& graph, const SurfacePoints& points,
                             float sigmaIn, const Eigen::Vector3f& up) {
  core::Primitive none;
  none.shape = core::Shape::FreeForm;
  Sample sample;
  sample.p = samplePoints(cloud, graph, points, kFitSamples, &sample.from);
  const std::vector<Vec3>& pts = sample.p;
  if (pts.size() < 16 || points.supervoxels.size() < 3) return none;
  sample.lanes = lanesOf(pts);
  const double sigma = std::max(1e-4, double(sigmaIn));
  const Patches patches = patchesOf(graph, points.supervoxels);

  struct Candidate {
    core::Shape shape;
    Score s;
  };
  // Each model's first round, then the other two for the models within kContender of the best criterion so far:
  // a model twice as far from the points as another after its first round is not the one they are (on the curved
  // surfaces of the built-in scenes, seeds 1-10, none of the 255 models so left out was the one chosen with all
  // its rounds), and a wrong model is the slowest to converge.
  const Score plane = score(fitFlat(pts), sample.lanes, sigma, 3);
  std::optional<Sphere> sphere = startSphere(patches);
  std::optional<Axial<false>> cylinder = startAxial<false>(patches);
  std::optional<Axial<true>> cone = startAxial<true>(patches);
  Score scored[3];  // after the first round; a model refined further is scored again
  if (sphere) sphere = refineFirst(*sphere, sample, sigma), scored[0] = score(*sphere, sample.lanes, sigma, 4);
  if (cylinder) cylinder = refineFirst(*cylinder, sample, sigma), scored[1] = score(*cylinder, sample.lanes, sigma, 5);
  if (cone) cone = refineFirst(*cone, sample, sigma), scored[2] = score(*cone, sample.lanes, sigma, 6);
  const double contender =
      kContender * std::min({plane.criterion, scored[0].criterion, scored[1].criterion, scored[2].criterion});
  if (sphere && scored[0].criterion <= contender)
    sphere = refineRest(*sphere, sample, patches, sigma), scored[0] = score(*sphere, sample.lanes, sigma, 4);
  if (cylinder && scored[1].criterion <= contender)
    cylinder = refineRest(*cylinder, sample, patches, sigma), scored[1] = score(*cylinder, sample.lanes, sigma, 5);
  if (cone && scored[2].criterion <= contender)
    cone = refineRest(*cone, sample, patches, sigma), scored[2] = score(*cone, sample.lanes, sigma, 6);

  std::vector<Candidate> tried;
  tried.push_back({core::Shape::Plane, plane});
  if (sphere && sphere->r > 0.0 && sphere->r < kMaxRadius) tried.push_back({core::Shape::Sphere, scored[0]});
  if (cylinder && cylinder->r > 0.0 && cylinder->r < kMaxRadius) tried.push_back({core::Shape::Cylinder, scored[1]});
  // A cone of slope under 1° is a cylinder (and its apex too far to mean anything): it cannot be preferred.
  if (cone && std::abs(cone->t) > std::tan(M_PI / 180.0) && std::abs(cone->t) < std::tan(85.0 * M_PI / 180.0))
    tried.push_back({core::Shape::Cone, scored[2]});
  const Candidate best = *std::min_element(tried.begin(), tried.end(), [](const Candidate& x, const Candidate& y) {
    return x.s.criterion < y.s.criterion;
  });

  core::Primitive out;
  const bool fits = best.s.rms <= kFitRms * sigma && best.s.inliers >= kFitInliers;
  if (best.shape == core::Shape::Plane) {
    // Preferred, but only a plane if it fits: with every model far off, the capped χ² of all is alike.
    out.shape = fits ? core::Shape::Plane : core::Shape::FreeForm;
  } else if (best.shape == core::Shape::Sphere) {
    out.shape = core::Shape::Sphere;
    out.center = sphere->o.cast<float>();
    out.radius = float(sphere->r);
  } else {
    const std::vector<Vec3> range = samplePoints(cloud, graph, points, kRangeSamples);
    Axial<true> m;
    if (best.shape == core::Shape::Cone) {
      m = *cone;
    } else {
      m.o = cylinder->o, m.a = cylinder->a, m.r = cylinder->r, m.t = 0.0;
    }
    out = axialRecord(m, best.shape == core::Shape::Cone, range, up);
  }
  out.rms = float(best.s.rms);
  out.inlierShare = float(best.s.inliers);
  if (out.shape != core::Shape::Plane && !fits) {
    core::Primitive freeForm;
    freeForm.shape = core::Shape::FreeForm;
    freeForm.rms = out.rms, freeForm.inlierShare = out.inlierShare;
    return freeForm;
  }
  return out;
}

bool onePlaneHoldsMost(const SupervoxelGraph& graph, std::span<const std::uint32_t> supervoxels, float sigma) {
  // Each supervoxel's own plane is a hypothesis; it holds the supervoxels whose centroid lies within 2 σ of it and
  // whose normal is within 10° of its normal. k² tests for k supervoxels (a surface this is asked of has tens).
  const double cosMax = std::cos(10.0 * M_PI / 180.0), near = 2.0 * double(sigma);
  double total = 0.0, best = 0.0;
  for (std::uint32_t j : supervoxels) total += graph.pointCount(j);
  for (std::uint32_t i : supervoxels) {
    const Vec3 c = graph.centroids[i].cast<double>(), n = graph.normals[i].cast<double>();
    double held = 0.0;
    for (std::uint32_t j : supervoxels)
      if (std::abs(n.dot(graph.centroids[j].cast<double>() - c)) <= near &&
          std::abs(n.dot(graph.normals[j].cast<double>())) >= cosMax)
        held += graph.pointCount(j);
    best = std::max(best, held);
  }
  return best >= 0.5 * total;
}

float distanceToPrimitive(const core::Primitive& m, const Eigen::Vector3f& pf) {
  const Vec3 p = pf.cast<double>(), c = m.center.cast<double>(), a = m.axis.cast<double>();
  switch (m.shape) {
    case core::Shape::Sphere: return float((p - c).norm() - double(m.radius));
    case core::Shape::Cylinder: {
      const Vec3 q = p - c;
      return float((q - q.dot(a) * a).norm() - double(m.radius));
    }
    case core::Shape::Cone: {
      const Vec3 q = p - c;
      const double h = q.dot(a), alpha = double(m.halfAngleDeg) * M_PI / 180.0;
      return float((q - h * a).norm() * std::cos(alpha) - h * std::sin(alpha));
    }
    case core::Shape::Plane:
    case core::Shape::FreeForm: break;
  }
  return std::numeric_limits<float>::quiet_NaN();
}

}  // namespace arsurf::segment
