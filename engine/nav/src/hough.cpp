#include "arsurf/nav/hough.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace arsurf::nav {

HemisphereAccumulator::HemisphereAccumulator(int rings) {
  rings = std::max(1, rings);
  const double step = std::numbers::pi / 2.0 / rings;
  ringStart_.push_back(0);
  for (int i = 0; i < rings; ++i) {
    const double ringArea = 2.0 * std::numbers::pi * (std::cos(i * step) - std::cos((i + 1) * step));
    // As many bins as the ring's mid-circumference holds bins `step` wide: square bins of area ≈ step².
    const double circumference = 2.0 * std::numbers::pi * std::sin((i + 0.5) * step);
    const int n = std::max(1, static_cast<int>(std::lround(circumference / step)));
    for (int k = 0; k < n; ++k) binArea_.push_back(ringArea / n);
    ringStart_.push_back(ringStart_.back() + n);
  }
}

int HemisphereAccumulator::bin(const Eigen::Vector3f& n) const {
  const Eigen::Vector3f u = n.z() < 0.0f ? Eigen::Vector3f(-n) : n;
  const int r = rings();
  const double phi = std::acos(std::clamp(double(u.z()), -1.0, 1.0));
  const int ring = std::min(r - 1, static_cast<int>(phi / (std::numbers::pi / 2.0 / r)));
  const int inRing = ringStart_[static_cast<std::size_t>(ring) + 1] - ringStart_[static_cast<std::size_t>(ring)];
  double theta = std::atan2(double(u.y()), double(u.x()));
  if (theta < 0.0) theta += 2.0 * std::numbers::pi;
  const int k = std::min(inRing - 1, static_cast<int>(theta / (2.0 * std::numbers::pi) * inRing));
  return ringStart_[static_cast<std::size_t>(ring)] + k;
}

namespace {

// A uniformly random rotation: a normalized quaternion of four standard normals.
Eigen::Matrix3f randomRotation(core::Rng& rng) {
  Eigen::Quaternionf q(float(rng.normal()), float(rng.normal()), float(rng.normal()), float(rng.normal()));
  if (q.norm() < 1e-6f) return Eigen::Matrix3f::Identity();
  return q.normalized().toRotationMatrix();
}

}  // namespace

Eigen::Vector3f houghNormal(std::span<const Eigen::Vector3f> pts, const HoughParams& params, core::Rng& rng,
                            const HemisphereAccumulator& acc) {
  const Eigen::Vector3f none = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  if (pts.size() < 3) return none;
  const auto n = static_cast<std::uint32_t>(pts.size());
  // Triangles much smaller than the neighbourhood see mostly the noise: a triple votes only when its triangle's
  // doubled area (|cross|) is at least 5 % of the squared extent of the points.
  Eigen::Vector3f lo = pts[0], hi = pts[0];
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const float minCross = 0.05f * (hi - lo).squaredNorm();
  const int bins = acc.bins();
  std::vector<int> votes(static_cast<std::size_t>(bins));
  std::vector<Eigen::Vector3f> sum(static_cast<std::size_t>(bins));
  struct Estimate {
    Eigen::Vector3f normal;
    int votes;
  };
  std::vector<Estimate> estimates;
  for (int r = 0; r < std::max(1, params.rotations); ++r) {
    const Eigen::Matrix3f rot = r == 0 ? Eigen::Matrix3f::Identity() : randomRotation(rng);
    std::fill(votes.begin(), votes.end(), 0);
    int cast = 0;
    for (int attempt = 0; cast < params.triples && attempt < 5 * params.triples; ++attempt) {
      const std::uint32_t a = rng.below(n), b = rng.below(n), c = rng.below(n);
      if (a == b || b == c || a == c) continue;
      const Eigen::Vector3f u = pts[b] - pts[a], v = pts[c] - pts[a];
      const Eigen::Vector3f cr = u.cross(v);
      const float len = cr.norm();
      if (!(len > 1e-3f * u.norm() * v.norm()) || len < minCross) continue;  // (nearly) collinear, or too small
      Eigen::Vector3f normal = rot * (cr / len);
      const auto k = static_cast<std::size_t>(acc.bin(normal));
      if (votes[k] == 0) {
        sum[k] = normal;
      } else {
        sum[k] += sum[k].dot(normal) < 0.0f ? Eigen::Vector3f(-normal) : normal;  // directions modulo sign
      }
      ++votes[k];
      ++cast;
    }
    const auto best = static_cast<std::size_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    if (votes[best] == 0) continue;
    estimates.push_back({rot.transpose() * sum[best].normalized(), votes[best]});
  }
  if (estimates.empty()) return none;
  // The estimate with the most votes, averaged with those of the other rotations that agree with it (within 15°).
  const Estimate& ref = *std::max_element(estimates.begin(), estimates.end(),
                                          [](const Estimate& x, const Estimate& y) { return x.votes < y.votes; });
  Eigen::Vector3f total = Eigen::Vector3f::Zero();
  const float agree = std::cos(15.0f * std::numbers::pi_v<float> / 180.0f);
  for (const Estimate& e : estimates) {
    const float d = e.normal.dot(ref.normal);
    if (std::abs(d) >= agree) total += float(e.votes) * (d < 0.0f ? Eigen::Vector3f(-e.normal) : e.normal);
  }
  return total.normalized();
}

std::vector<Eigen::Vector3f> houghNormals(const core::Cloud& cloud, const VoxelGrid& grid, const HoughParams& params,
                                          const std::optional<Eigen::Vector3f>& toward) {
  const HemisphereAccumulator acc(params.rings);
  std::vector<Eigen::Vector3f> normals(grid.size(), Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  std::vector<Eigen::Vector3f> pts;
  const Eigen::Vector3f gridUp = grid.toGrid.transpose() * Eigen::Vector3f::UnitZ();
  for (std::uint32_t v = 0; v < grid.size(); ++v) {
    if (grid.count(v) < static_cast<std::uint32_t>(std::max(3, params.minPoints))) continue;
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (std::uint32_t k = grid.start[v]; k < grid.start[v + 1]; ++k) mean += cloud.positions[grid.points[k]];
    mean /= float(grid.count(v));
    // The neighbourhood: the voxel and its neighbours within params.neighbourhood voxels (a 3×3×3 block by default).
    pts.clear();
    const int r = params.neighbourhood;
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          const auto u = grid.find(grid.coords[v] + Eigen::Vector3i(dx, dy, dz));
          if (!u) continue;
          for (std::uint32_t k = grid.start[*u]; k < grid.start[*u + 1]; ++k) pts.push_back(cloud.positions[grid.points[k]]);
        }
    core::Rng rng(params.seed * 0x9E3779B97F4A7C15ull + v);
    Eigen::Vector3f nrm = houghNormal(pts, params, rng, acc);
    if (!std::isfinite(nrm.x())) continue;
    const Eigen::Vector3f to = toward ? Eigen::Vector3f(*toward - mean) : gridUp;
    if (nrm.dot(to) < 0.0f) nrm = -nrm;
    normals[v] = nrm;
  }
  return normals;
}

}  // namespace arsurf::nav
