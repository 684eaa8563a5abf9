#include "arsurf/nav/hough.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace arsurf::nav {

namespace {

// atan2 to within 1e-5 rad (a minimax polynomial for atan on [0, 1], then the octant): binning needs far less,
// and std::atan2 was the most of the Hough transform's time.
float fastAtan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = std::max(ax, ay);
  if (hi == 0.0f) return 0.0f;
  const float a = std::min(ax, ay) / hi, s = a * a;
  float r = ((((-0.0134804f * s + 0.0574773f) * s - 0.1212390f) * s + 0.1956359f) * s - 0.3329946f) * s * a + a;
  if (ay > ax) r = 1.5707963f - r;
  if (x < 0.0f) r = 3.1415927f - r;
  return y < 0.0f ? -r : r;
}

}  // namespace

HemisphereAccumulator::HemisphereAccumulator(int rings) {
  rings = std::max(1, rings);
  const double step = std::numbers::pi / 2.0 / rings;
  ringStart_.push_back(0);
  for (int i = 0; i < rings; ++i) {
    ringCos_.push_back(static_cast<float>(std::cos(i * step)));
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
  // The ring: the first whose lower boundary's cosine is below z (rings go from the pole down to the equator).
  int ring = 0;
  while (ring + 1 < rings() && u.z() < ringCos_[static_cast<std::size_t>(ring) + 1]) ++ring;
  const int inRing = ringStart_[static_cast<std::size_t>(ring) + 1] - ringStart_[static_cast<std::size_t>(ring)];
  float theta = fastAtan2(u.y(), u.x());
  if (theta < 0.0f) theta += 2.0f * std::numbers::pi_v<float>;
  const int k = std::min(inRing - 1, static_cast<int>(theta / (2.0f * std::numbers::pi_v<float>) * float(inRing)));
  return ringStart_[static_cast<std::size_t>(ring)] + k;
}

namespace {

// A uniformly random rotation: a normalized quaternion of four standard normals.
Eigen::Matrix3f randomRotation(core::Rng& rng) {
  Eigen::Quaternionf q(float(rng.normal()), float(rng.normal()), float(rng.normal()), float(rng.normal()));
  if (q.norm() < 1e-6f) return Eigen::Matrix3f::Identity();
  return q.normalized().toRotationMatrix();
}

constexpr std::uint32_t kSample = 64;  // points per neighbourhood the triples are drawn from

// Buffers reused from voxel to voxel.
struct Scratch {
  struct Estimate {
    Eigen::Vector3f normal;
    int votes;
  };
  std::vector<int> votes;
  std::vector<Eigen::Vector3f> sum;
  std::vector<Estimate> estimates;
  std::vector<std::uint32_t> blockStart, blockCum;  // the neighbourhood's voxels: first points, cumulative counts
  std::vector<Eigen::Vector3f> sample;              // the points the triples are drawn from
  std::vector<Eigen::Vector3f> normals;             // the triples' normals
};

// The votes of one neighbourhood of n points, point k being at(k); `extent2` is the squared size of the
// neighbourhood. Triangles much smaller than the neighbourhood see mostly the noise: a triple votes only when its
// triangle's doubled area (|cross|) is at least 5 % of extent2.
template <class PointAt>
Eigen::Vector3f vote(PointAt&& at, std::uint32_t n, float extent2, const HoughParams& params, core::Rng& rng,
                     const HemisphereAccumulator& acc, Scratch& scratch) {
  const Eigen::Vector3f none = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  if (n < 3) return none;
  const float minCross = 0.05f * extent2;
  std::vector<int>& votes = scratch.votes;
  std::vector<Eigen::Vector3f>& sum = scratch.sum;
  votes.resize(static_cast<std::size_t>(acc.bins()));
  sum.resize(votes.size());
  std::vector<Scratch::Estimate>& estimates = scratch.estimates;
  estimates.clear();
  // The triples' normals, drawn once; each rotation bins the same normals turned (turning the votes is turning the
  // points: the rotations vary the binning, not the sample).
  std::vector<Eigen::Vector3f>& normals = scratch.normals;
  normals.clear();
  for (int attempt = 0; int(normals.size()) < params.triples && attempt < 5 * params.triples; ++attempt) {
    const std::uint32_t a = rng.below(n), b = rng.below(n), c = rng.below(n);
    if (a == b || b == c || a == c) continue;
    const Eigen::Vector3f pa = at(a), u = at(b) - pa, v = at(c) - pa;
    const Eigen::Vector3f cr = u.cross(v);
    const float len = cr.norm();
    if (!(len > 1e-3f * u.norm() * v.norm()) || len < minCross) continue;  // (nearly) collinear, or too small
    normals.push_back(cr / len);
  }
  for (int r = 0; r < std::max(1, params.rotations); ++r) {
    const Eigen::Matrix3f rot = r == 0 ? Eigen::Matrix3f::Identity() : randomRotation(rng);
    std::fill(votes.begin(), votes.end(), 0);
    for (const Eigen::Vector3f& nrm : normals) {
      const Eigen::Vector3f normal = rot * nrm;
      const auto k = static_cast<std::size_t>(acc.bin(normal));
      if (votes[k] == 0) {
        sum[k] = normal;
      } else {
        sum[k] += sum[k].dot(normal) < 0.0f ? Eigen::Vector3f(-normal) : normal;  // directions modulo sign
      }
      ++votes[k];
    }
    const auto best = static_cast<std::size_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    if (votes[best] == 0) continue;
    estimates.push_back({rot.transpose() * sum[best].normalized(), votes[best]});
  }
  if (estimates.empty()) return none;
  // The estimate with the most votes, averaged with those of the other rotations that agree with it (within 15°).
  const Scratch::Estimate& ref = *std::max_element(
      estimates.begin(), estimates.end(), [](const auto& x, const auto& y) { return x.votes < y.votes; });
  Eigen::Vector3f total = Eigen::Vector3f::Zero();
  const float agree = std::cos(15.0f * std::numbers::pi_v<float> / 180.0f);
  for (const Scratch::Estimate& e : estimates) {
    const float d = e.normal.dot(ref.normal);
    if (std::abs(d) >= agree) total += float(e.votes) * (d < 0.0f ? Eigen::Vector3f(-e.normal) : e.normal);
  }
  return total.normalized();
}

}  // namespace

Eigen::Vector3f houghNormal(std::span<const Eigen::Vector3f> pts, const HoughParams& params, core::Rng& rng,
                            const HemisphereAccumulator& acc) {
  if (pts.empty()) return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  Eigen::Vector3f lo = pts[0], hi = pts[0];
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  Scratch scratch;
  return vote([&](std::uint32_t k) { return pts[k]; }, static_cast<std::uint32_t>(pts.size()),
              (hi - lo).squaredNorm(), params, rng, acc, scratch);
}

std::vector<Eigen::Vector3f> houghNormals(const core::Cloud& cloud, const VoxelGrid& grid, const HoughParams& params,
                                          const std::optional<Eigen::Vector3f>& toward, const core::Progress* progress) {
  const HemisphereAccumulator acc(params.rings);
  std::vector<Eigen::Vector3f> normals(grid.size(), Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  Scratch scratch;
  const Eigen::Vector3f gridUp = grid.toGrid.transpose() * Eigen::Vector3f::UnitZ();
  for (std::uint32_t v = 0; v < grid.size(); ++v) {
    if (progress && v % 1024 == 0) {
      if (progress->cancelled()) break;
      progress->report("normals", float(v) / float(grid.size()));
    }
    if (grid.count(v) < static_cast<std::uint32_t>(std::max(3, params.minPoints))) continue;
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (std::uint32_t k = grid.start[v]; k < grid.start[v + 1]; ++k) mean += cloud.positions[grid.points[k]];
    mean /= float(grid.count(v));
    // The neighbourhood: the voxel and its neighbours within params.neighbourhood voxels (a 5 × 5 × 5 block by
    // default), as point ranges of the grid; triples are drawn from them without copying a point.
    scratch.blockStart.clear(), scratch.blockCum.clear();
    const int r = params.neighbourhood;
    std::uint32_t total = 0;
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          const Eigen::Vector3i c = grid.coords[v] + Eigen::Vector3i(dx, dy, dz);
          const auto u = grid.find(c);
          if (!u) continue;
          scratch.blockStart.push_back(grid.start[*u]);
          total += grid.count(*u);
          scratch.blockCum.push_back(total);
        }
    // Triples come from a uniform sample of the neighbourhood's points (64, or all when fewer), gathered once:
    // 300 triples then read a small contiguous array instead of 900 scattered points.
    core::Rng rng(params.seed * 0x9E3779B97F4A7C15ull + v);
    scratch.sample.clear();
    const std::uint32_t want = std::min<std::uint32_t>(total, kSample);
    for (std::uint32_t s = 0; s < want; ++s) {
      const std::uint32_t k = total <= kSample ? s : rng.below(total);
      const auto b = static_cast<std::size_t>(
          std::upper_bound(scratch.blockCum.begin(), scratch.blockCum.end(), k) - scratch.blockCum.begin());
      const std::uint32_t before = b == 0 ? 0 : scratch.blockCum[b - 1];
      scratch.sample.push_back(cloud.positions[grid.points[scratch.blockStart[b] + (k - before)]]);
    }
    Eigen::Vector3f plo = scratch.sample[0], phi = scratch.sample[0];
    for (const auto& p : scratch.sample) plo = plo.cwiseMin(p), phi = phi.cwiseMax(p);
    Eigen::Vector3f nrm = vote([&](std::uint32_t k) { return scratch.sample[k]; }, want, (phi - plo).squaredNorm(),
                               params, rng, acc, scratch);
    if (!std::isfinite(nrm.x())) continue;
    const Eigen::Vector3f to = toward ? Eigen::Vector3f(*toward - mean) : gridUp;
    if (nrm.dot(to) < 0.0f) nrm = -nrm;
    normals[v] = nrm;
  }
  return normals;
}

}  // namespace arsurf::nav
