// Noise removal, plane/curved classification against the sensor's noise, and greedy planar recombination.
#include "arsurf/segment/refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "arsurf/segment/noise.h"
#include "quantile.h"

namespace arsurf::segment {
namespace {

constexpr std::uint32_t kNoCandidate = 0xFFFFFFFFu;
constexpr double kNoiseBlock = 0.32;  // m: for graphs that come without measured noise, 4 default seed cells

// A surface under construction: its supervoxels and the merged moments of their points.
struct Group {
  std::vector<std::uint32_t> supervoxels;
  core::Moments moments;
  std::uint32_t points = 0;
};

// Whether supervoxel i's own normal is certain: fitted to N points spread by s in the plane with noise σ, a normal
// is good to about σ / (s·√N) radians. Whether it means something: certain, and the patch a plate, at least 3 times
// as wide as it is thick (far from the sensor, where the noise is as wide as the patch, its fitted normal turns
// toward the view ray, so the plane test leaves it out; the split below still uses it: a far cylinder's patches
// are thick with noise, but their normals still turn with the surface).
bool normalIsCertain(const SupervoxelGraph& g, std::size_t i, double sigma) {
  if (g.inPlaneVariance.empty()) return true;  // filled by finishSupervoxelGraph, with planeVariance
  constexpr double kMaxNormalError = 0.1745;   // 10° in radians
  const double spread2N = double(g.inPlaneVariance[i]) * g.pointCount(i);
  return spread2N * kMaxNormalError * kMaxNormalError >= sigma * sigma;
}
bool normalIsMeaningful(const SupervoxelGraph& g, std::size_t i, double sigma) {
  if (!normalIsCertain(g, i, sigma)) return false;
  constexpr float kMinAspect = 3.0f;
  return g.inPlaneVariance.empty() || g.inPlaneVariance[i] >= kMinAspect * kMinAspect * g.planeVariance[i];
}

// What refinement asks of each supervoxel many times over (every surface, split trial and recombination test),
// computed once per run: σ at its centroid, the unit view ray to it, whether its normal is certain and whether it
// means something (the same numbers NoiseAt gives), and its points' mean and covariance, for their mean squared
// distance to a plane (Moments::meanSquaredDistance, in float about the mean: a split tests thousands).
class SupervoxelNoise {
 public:
  // σ from the sensor's model at each centroid (noise), or per supervoxel (measured, when not empty).
  SupervoxelNoise(const SupervoxelGraph& g, const NoiseAt& noise, const std::optional<Eigen::Vector3f>& origin,
                  const std::vector<float>& measured)
      : sigma_(g.size()), flags_(g.size(), 0), mean_(g.size()), cov_(g.size()) {
    if (origin) ray_.resize(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
      mean_[i] = g.moments[i].mean();
      const Eigen::Matrix3d c = g.moments[i].covariance();
      cov_[i] = {float(c(0, 0)), float(c(1, 1)), float(c(2, 2)), float(c(0, 1)), float(c(0, 2)), float(c(1, 2))};
      sigma_[i] = measured.empty() ? noise(g.centroids[i]) : double(measured[i]);
      if (origin) {
        const Eigen::Vector3f r = g.centroids[i] - *origin;
        const float n = r.norm();
        ray_[i] = n > 0.0f ? Eigen::Vector3f(r / n) : Eigen::Vector3f::Zero();
      }
      flags_[i] = std::uint8_t((normalIsCertain(g, i, sigma_[i]) ? kCertain : 0) |
                               (normalIsMeaningful(g, i, sigma_[i]) ? kMeaningful : 0));
    }
  }
  double sigma(std::size_t i) const { return sigma_[i]; }
  // NoiseAt::alongNormal at the supervoxel's centroid.
  double alongNormal(std::size_t i, const Eigen::Vector3f& n, double minCos) const {
    if (ray_.empty()) return sigma_[i];
    const Eigen::Vector3f& r = ray_[i];
    const double c = r.isZero(0.0f) ? 1.0 : std::abs(double(r.dot(n)));
    return sigma_[i] * std::max(c, minCos);
  }
  bool sensor() const { return !ray_.empty(); }
  bool certain(std::size_t i) const { return flags_[i] & kCertain; }
  bool meaningful(std::size_t i) const { return flags_[i] & kMeaningful; }
  // The mean squared distance of supervoxel i's points to the plane: nᵀΣn + (n·mean + d)².
  float meanSquaredDistance(std::size_t i, const core::Plane& plane) const {
    const Eigen::Vector3f& n = plane.normal;
    const auto& c = cov_[i];
    const float spread = c[0] * n.x() * n.x() + c[1] * n.y() * n.y() + c[2] * n.z() * n.z() +
                         2.0f * (c[3] * n.x() * n.y() + c[4] * n.x() * n.z() + c[5] * n.y() * n.z());
    const float offset = n.dot(mean_[i]) + plane.d;
    return std::max(0.0f, spread) + offset * offset;
  }

 private:
  static constexpr std::uint8_t kCertain = 1, kMeaningful = 2;
  std::vector<double> sigma_;
  std::vector<Eigen::Vector3f> ray_;  // empty without a sensor
  std::vector<std::uint8_t> flags_;
  std::vector<Eigen::Vector3f> mean_;
  std::vector<std::array<float, 6>> cov_;  // xx yy zz xy xz yz
};

void classify(const SupervoxelGraph& graph, const core::RefineParams& params, const SupervoxelNoise& noise,
              RefinedSurface& s, std::vector<std::pair<float, std::uint32_t>>& scratch) {
  const core::Plane plane = s.fit.plane();
  // The spread of the points about their least-squares plane, in units of the sensor's σ: the point-weighted
  // median, over the surface's supervoxels, of each one's RMS distance to the plane (exact from its moments) over
  // σ at its centroid. A median, so that a table which absorbed the foot of an object at its border is still a
  // plane, while a cylinder or a sphere — whose supervoxels depart from any plane everywhere — is not; over
  // supervoxels, not points, so that it costs the surface's supervoxels, not its points.
  scratch.clear();
  for (std::uint32_t sv : s.supervoxels) {
    const double rms = std::sqrt(double(noise.meanSquaredDistance(sv, plane)));
    scratch.emplace_back(static_cast<float>(rms / noise.sigma(sv)), graph.pointCount(sv));
  }
  s.normalizedRms = weightedQuantile(scratch, 1, 2);
  // A model's surfaces (no sensor: the noise measured from the data) may also be flat at their own scale: merged
  // scans and fused reconstructions are warped by millimetres over metres — more than their local noise, far less
  // than any curved object bends. Such a surface is a plane when the same median RMS, in metres, is at most
  // kFlatShare of its narrower extent (√(12 λ₂), the width of a rectangle of the fit's in-plane spread): a floor
  // 2 m wide within 2 cm of its plane; the visible half of a cylinder departs from its plane by about 0.3 r, 10 %
  // of its width.
  bool flatAtItsScale = false;
  if (!noise.sensor()) {
    constexpr double kFlatShare = 0.01;
    scratch.clear();
    for (std::uint32_t sv : s.supervoxels)
      scratch.emplace_back(std::sqrt(noise.meanSquaredDistance(sv, plane)), graph.pointCount(sv));
    const double width = std::sqrt(12.0 * double(std::max(0.0f, s.fit.eigenvalues.y())));
    flatAtItsScale = double(weightedQuantile(scratch, 1, 2)) <= kFlatShare * width;
  }

  // The 90th percentile of the supervoxel normals' angles to the plane, each supervoxel weighted by its points:
  // slivers at depth edges have few points and noisy normals, and must not make a wall "curved". Left out: the
  // supervoxels whose normal means little (normalIsMeaningful). When those left hold less than half of the
  // surface's points, they are too few to speak for its shape — on a wall 3 m away, seen as small quadtree cells, a
  // single leftover patch of the floor at its foot made the wall "curved" — and the spread is 0: the RMS test alone
  // decides.
  // Ranked by tan² of the angle (|n × p|² / (n·p)², the same order as the angle, without an atan2 each).
  scratch.clear();
  for (std::uint32_t sv : s.supervoxels) {
    if (!noise.meaningful(sv)) continue;
    const Eigen::Vector3f& n = graph.normals[sv];
    const float c = n.dot(plane.normal);
    scratch.emplace_back(n.cross(plane.normal).squaredNorm() / (c * c), graph.pointCount(sv));  // +inf at 90°
  }
  std::uint64_t known = 0;
  for (const auto& e : scratch) known += e.second;
  if (2 * known < s.fit.count) scratch.clear();
  s.normalSpreadDeg =
      scratch.empty() ? 0.0f : float(core::radToDeg(std::atan(std::sqrt(double(weightedQuantile(scratch, 9, 10))))));

  const bool flat = (s.normalizedRms <= params.planeRmsSigmas || flatAtItsScale) &&
                    s.normalSpreadDeg <= params.planeNormalSpreadDeg;
  s.type = flat ? core::SurfaceType::Plane : core::SurfaceType::Curved;
}

// The moments of the supervoxels among `svs` nearest to `at` (by centroid) that hold at least `points` points
// (all of them when they hold fewer): the part of a plane group next to a piece that may join it.
core::Moments nearestPart(const SupervoxelGraph& graph, const std::vector<std::uint32_t>& svs,
                          const Eigen::Vector3f& at, std::size_t points,
                          std::vector<std::pair<float, std::uint32_t>>& scratch) {
  scratch.clear();
  std::size_t total = 0;
  for (std::uint32_t sv : svs) {
    scratch.emplace_back((graph.centroids[sv] - at).squaredNorm(), sv);
    total += graph.pointCount(sv);
  }
  // Only the nearest few are sorted: twice as many supervoxels as `points` would fill at the group's mean size
  // (all of them when that is not enough).
  const std::size_t guess =
      std::min(scratch.size(), 2 * (points * scratch.size() / std::max<std::size_t>(total, 1) + 1));
  for (std::size_t k = guess;; k = scratch.size()) {
    const auto end = scratch.begin() + std::ptrdiff_t(k);
    if (end != scratch.end()) std::nth_element(scratch.begin(), end, scratch.end());
    std::sort(scratch.begin(), end);
    core::Moments m;
    std::size_t n = 0;
    for (std::size_t i = 0; i < k; ++i) {
      m.merge(graph.moments[scratch[i].second]);
      n += graph.pointCount(scratch[i].second);
      if (n >= points) return m;
    }
    if (k == scratch.size()) return m;
  }
}

// The index of supervoxel sv's point nearest its centroid: where it is in the image of an organized cloud.
std::uint32_t centralPoint(const core::Cloud& cloud, const SupervoxelGraph& graph, std::uint32_t sv) {
  std::uint32_t best = graph.points(sv)[0];
  float bestD2 = std::numeric_limits<float>::infinity();
  for (std::uint32_t i : graph.points(sv)) {
    const float d2 = (cloud.positions[i] - graph.centroids[sv]).squaredNorm();
    if (d2 < bestD2) bestD2 = d2, best = i;
  }
  return best;
}

// The supervoxel among `svs` whose centroid is nearest to `at`.
std::uint32_t nearestSupervoxel(const SupervoxelGraph& graph, const std::vector<std::uint32_t>& svs,
                                const Eigen::Vector3f& at) {
  std::uint32_t best = svs[0];
  float bestD2 = std::numeric_limits<float>::infinity();
  for (std::uint32_t sv : svs) {
    const float d2 = (graph.centroids[sv] - at).squaredNorm();
    if (d2 < bestD2) bestD2 = d2, best = sv;
  }
  return best;
}

// Planes that do not climb. Growing compares normals only, so a table grows over the books lying flat on it (their
// tops are parallel to it) and up a bowl's side, through the supervoxels that straddle their borders; the surface
// is then a plane holding a book, or "curved". Each surface is therefore split where it holds a plane and
// something else: a plane grows inside it from its largest supervoxel whose points are within the noise of their
// own plane, round by round, against its refitted least-squares plane. A neighbour joins when its points' RMS
// distance to that plane is within kSigmas σ — σ along the plane's normal (NoiseAt::alongNormal), exact from the
// moments; a book's top 1.5 cm above a table 1–1.5 m away is 4–6 σ off, and a patch tilted across the plane fails
// too — and its normal, where it is certain, within kAngleDeg of the plane's. The supervoxels of the surface that
// the growth did not reach but that lie on its final plane join it (parts of one table that the objects on it
// cut apart). The plane is split off when it holds at least kMinFraction of the surface (a true curved surface, a
// ball or a can, holds only strips within the noise of a plane, well under that; a stack of two books is a plane
// and a smaller one) and kMinShare of all points (the smallest surface the scores count). The rest falls into
// its connected pieces, each split again in turn (a book on a book). Each trial that fails
// bars its supervoxels from seeding another, and a surface gets at most kMaxTrials: the cost is the surfaces'
// supervoxels, not their points.
class PlaneSplitter {
 public:
  PlaneSplitter(const SupervoxelGraph& g, const SupervoxelNoise& n)
      : graph_(g), noise_(n), owner_(g.size(), kOutside), trialOf_(g.size(), 0), noSeed_(g.size(), 0) {
    minPoints_ = std::uint64_t(kMinShare * double(g.pointIndices.size()));
  }

  // {the plane, the connected pieces of the rest}, or nothing when `svs` holds no such plane or only the plane and
  // its seams.
  std::vector<std::vector<std::uint32_t>> split(const std::vector<std::uint32_t>& svs) {
    std::uint64_t surfacePoints = 0;
    for (std::uint32_t sv : svs) surfacePoints += graph_.pointCount(sv);
    if (surfacePoints < minPoints_) return {};  // no plane in it could be kept
    for (std::uint32_t sv : svs) owner_[sv] = kRest;
    // The seeds, largest first (ties in their order in `svs`): plates within the noise of their own plane. Sorted
    // as one integer each: the point count's complement (ascending = largest first), then the position.
    bySize_.clear();
    for (std::size_t k = 0; k < svs.size(); ++k) {
      const std::uint32_t sv = svs[k];
      const double sigma = noise_.sigma(sv);
      if (double(graph_.planeVariance[sv]) <= kSigmas * kSigmas * sigma * sigma && noise_.meaningful(sv))
        bySize_.push_back(std::uint64_t(~graph_.pointCount(sv)) << 32 | k);
    }
    std::sort(bySize_.begin(), bySize_.end());
    std::vector<std::vector<std::uint32_t>> pieces;
    int trials = 0;
    for (const std::uint64_t key : bySize_) {
      const std::uint32_t seed = svs[key & 0xFFFFFFFFu];
      if (noSeed_[seed]) continue;
      if (++trials > kMaxTrials) break;
      std::uint64_t points = 0;
      growPlane(seed, svs, points);
      if (points >= minPoints_ && double(points) >= kMinFraction * double(surfacePoints)) {
        for (std::uint32_t a : members_) owner_[a] = 1;
        pieces.push_back(members_);
        break;
      }
      for (std::uint32_t a : members_) noSeed_[a] = 1;  // it may still join another trial
    }
    if (!pieces.empty()) {
      for (std::uint32_t sv : svs) {
        if (owner_[sv] != kRest) continue;
        const auto id = static_cast<std::uint32_t>(pieces.size() + 1);
        std::vector<std::uint32_t> piece{sv};
        owner_[sv] = id;
        for (std::size_t k = 0; k < piece.size(); ++k)
          for (std::uint32_t a : graph_.neighbours(piece[k]))
            if (owner_[a] == kRest) owner_[a] = id, piece.push_back(a);
        // A piece lying all along the plane's border is the seam where it meets another surface (supervoxels
        // straddling the crease between a floor and a wall): it stays with the plane, as it was grown. An object
        // on the plane (a book's top, a bowl) has an inside that does not touch it.
        std::uint64_t all = 0, border = 0;
        for (std::uint32_t a : piece) {
          all += graph_.pointCount(a);
          for (std::uint32_t b : graph_.neighbours(a))
            if (owner_[b] == 1) {
              border += graph_.pointCount(a);
              break;
            }
        }
        if (double(border) >= kSeamShare * double(all))
          pieces[0].insert(pieces[0].end(), piece.begin(), piece.end());
        else
          pieces.push_back(std::move(piece));
      }
      if (pieces.size() == 1) pieces.clear();
    }
    for (std::uint32_t sv : svs) owner_[sv] = kOutside, noSeed_[sv] = 0;
    return pieces;
  }

 private:
  static constexpr double kSigmas = 4.0, kAngleDeg = 15.0, kMinCos = 0.5, kMinFraction = 0.4, kMinShare = 0.005;
  static constexpr double kSeamShare = 0.8;  // of a rest piece's points in supervoxels that touch the plane
  static constexpr int kMaxTrials = 16;
  static constexpr std::uint32_t kOutside = 0xFFFFFFFFu, kRest = 0;  // owner_: not in the surface; not yet taken

  // Whether supervoxel a lies on `plane`: its points' RMS distance within kSigmas σ, its normal (where it means
  // something) within kAngleDeg.
  bool fits(std::uint32_t a, const core::Plane& plane) const {
    const double tol = kSigmas * noise_.alongNormal(a, plane.normal, kMinCos);
    if (double(noise_.meanSquaredDistance(a, plane)) > tol * tol) return false;
    static const double cosAngle = std::cos(core::degToRad(kAngleDeg));
    return !noise_.certain(a) || double(std::abs(graph_.normals[a].dot(plane.normal))) >= cosAngle;
  }

  // Grows the plane from `seed` over the not yet taken supervoxels of `svs` into members_, then adds those of them
  // not reached that lie on its final plane too: parts of one table that the objects on it cut apart.
  void growPlane(std::uint32_t seed, const std::vector<std::uint32_t>& svs, std::uint64_t& points) {
    ++trial_;
    core::Moments m = graph_.moments[seed];
    points = graph_.pointCount(seed);
    members_.assign(1, seed);
    edge_.assign(1, seed);
    trialOf_[seed] = trial_;
    core::Plane plane;
    while (!edge_.empty()) {
      plane = m.pca().plane();
      next_.clear();
      for (std::uint32_t e : edge_)
        for (std::uint32_t a : graph_.neighbours(e)) {
          if (owner_[a] != kRest || trialOf_[a] == trial_) continue;
          trialOf_[a] = trial_;  // tested once per trial
          if (fits(a, plane)) next_.push_back(a);
        }
      for (std::uint32_t a : next_) {
        m.merge(graph_.moments[a]);
        points += graph_.pointCount(a);
        members_.push_back(a);
      }
      edge_.swap(next_);
    }
    // `plane` is the final one: the last round added nothing.
    const std::size_t grown = members_.size();
    for (std::uint32_t a : svs)
      if (owner_[a] == kRest && trialOf_[a] != trial_ && fits(a, plane)) members_.push_back(a);
    for (std::size_t k = grown; k < members_.size(); ++k) {
      trialOf_[members_[k]] = trial_;
      points += graph_.pointCount(members_[k]);
    }
  }

  const SupervoxelGraph& graph_;
  const SupervoxelNoise& noise_;
  std::uint64_t minPoints_ = 0;
  std::vector<std::uint32_t> owner_, trialOf_;  // per supervoxel: its piece (kOutside, kRest, or 1 + piece); trial
  std::vector<std::uint8_t> noSeed_;            // per supervoxel: in a trial that was not kept
  std::uint32_t trial_ = 0;
  std::vector<std::uint32_t> members_, edge_, next_;
  std::vector<std::uint64_t> bySize_;  // seed keys, see split
};

}  // namespace

RefinementResult refineSurfaces(const core::Cloud& cloud, const SupervoxelGraph& graph, const GrowingResult& grown,
                                const core::RefineParams& params) {
  RefinementResult out;
  const std::size_t nCand = grown.seeds.size();
  std::vector<Group> groups(nCand);
  for (std::size_t sv = 0; sv < graph.size(); ++sv) {
    Group& g = groups[grown.candidateOf[sv]];
    g.supervoxels.push_back(static_cast<std::uint32_t>(sv));
    g.moments.merge(graph.moments[sv]);
    g.points += graph.pointCount(sv);
  }

  // 1. Noise: candidates with fewer than minSupervoxels supervoxels (counted at their nominal size, see
  // SupervoxelGraph::supervoxelCount); the split below asks the same of its pieces.
  std::vector<RefinedSurface> surfaces;
  std::vector<core::Moments> moments;
  const auto tooSmall = [&](const std::vector<std::uint32_t>& svs) {
    double count = 0.0;
    for (std::uint32_t sv : svs) count += graph.supervoxelCount(sv);
    return count < static_cast<double>(params.minSupervoxels) - 1e-9;
  };
  // On a cloud without a sensor, a candidate too small to be a surface joins the neighbouring candidate it shares
  // the most points' worth of edges with, if that one is large enough: there such fragments are the supervoxels
  // straddling a crease, or a scan line alone in its cell, that the growth left to themselves, not a depth
  // camera's stray measurements (frames keep the paper's rule: noise). Measured (arsurf_score, 2026-12-22): PCL's
  // room scan 90.2 % → 93.1 % of its points on a surface; the NavVis offices' parts whole 5 → 8 of 44 and 8 → 10 of
  // 48, F1 0.117 → 0.154 and 0.165 → 0.168; the generated laser models as before.
  if (!cloud.sensorOrigin()) {
    std::vector<std::uint8_t> small(nCand, 0);
    for (std::size_t k = 0; k < nCand; ++k) small[k] = tooSmall(groups[k].supervoxels) ? 1 : 0;
    std::vector<std::uint32_t> into(nCand, kNoCandidate);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> near;  // (neighbouring candidate, points)
    for (std::size_t k = 0; k < nCand; ++k) {
      if (!small[k]) continue;
      near.clear();
      for (std::uint32_t sv : groups[k].supervoxels)
        for (std::uint32_t a : graph.neighbours(sv))
          if (const std::uint32_t o = grown.candidateOf[a]; o != k && !small[o]) near.emplace_back(o, graph.pointCount(sv));
      std::sort(near.begin(), near.end());
      std::uint64_t best = 0;
      for (std::size_t i = 0; i < near.size();) {
        std::size_t j = i;
        std::uint64_t w = 0;
        for (; j < near.size() && near[j].first == near[i].first; ++j) w += near[j].second;
        if (w > best) best = w, into[k] = near[i].first;
        i = j;
      }
    }
    for (std::size_t k = 0; k < nCand; ++k) {
      if (into[k] == kNoCandidate) continue;
      Group& to = groups[into[k]];
      to.supervoxels.insert(to.supervoxels.end(), groups[k].supervoxels.begin(), groups[k].supervoxels.end());
      to.moments.merge(groups[k].moments);
      to.points += groups[k].points;
      groups[k] = Group{};
    }
  }
  for (Group& g : groups) {
    if (g.supervoxels.empty()) continue;  // mended into another
    if (tooSmall(g.supervoxels)) {
      ++out.noiseCandidates;
      continue;
    }
    RefinedSurface s;
    s.fit = g.moments.pca();
    s.supervoxels = std::move(g.supervoxels);
    surfaces.push_back(std::move(s));
    moments.push_back(g.moments);
  }

  const NoiseAt sigmaAt(cloud, params);
  // The noise: the sensor's model, or for a cloud without one the σ measured from the data (noise.h; once per
  // graph, by the pipeline, or here for a graph that came without it), never under noiseSigma.
  std::vector<float> measured;  // per supervoxel; empty with a sensor
  if (!cloud.sensorOrigin()) {
    measured = graph.measuredSigma.size() == graph.size() ? graph.measuredSigma : measureNoise(graph, kNoiseBlock).sigma;
    for (float& x : measured) x = std::max(x, params.noiseSigma);
  }
  const SupervoxelNoise noise(graph, sigmaAt, cloud.sensorOrigin(), measured);
  out.noise.source = cloud.sensorOrigin() ? "sensor" : "measured";
  {
    std::vector<std::pair<float, std::uint32_t>> q;
    for (std::size_t i = 0; i < graph.size(); ++i) q.emplace_back(float(noise.sigma(i)), graph.pointCount(i));
    const Deciles d = deciles(std::move(q));
    out.noise.p10 = d.p10, out.noise.median = d.median, out.noise.p90 = d.p90;
  }
  std::vector<std::pair<float, std::uint32_t>> scratch;
  // A surface's σ: its supervoxels' median σ, by points.
  const auto medianSigma = [&](const RefinedSurface& s) {
    scratch.clear();
    for (std::uint32_t sv : s.supervoxels) scratch.emplace_back(float(noise.sigma(sv)), graph.pointCount(sv));
    return weightedQuantile(scratch, 1, 2);
  };

  // 2. Surfaces that hold a plane and something else: split (PlaneSplitter), the pieces appended and split in
  // their turn. Rest pieces too small to be a surface (slivers at the plane's border) stay with the plane. Where the
  // noise is known: the sensor's, or measured from the data (with a fixed σ of 5 mm, the built-in rooms taken as
  // models, whose far walls are noisier than it, were cut apart: Hoover 32 of 38 instead of 34 in
  // OctreeSupervoxels.OnBuiltinModels...; measured, VCCS's supervoxels find all 38).
  {
    PlaneSplitter splitter(graph, noise);
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      auto pieces = splitter.split(surfaces[i].supervoxels);
      if (pieces.empty()) continue;
      std::vector<std::vector<std::uint32_t>> kept{std::move(pieces[0])};
      for (std::size_t k = 1; k < pieces.size(); ++k) {
        if (tooSmall(pieces[k]))
          kept[0].insert(kept[0].end(), pieces[k].begin(), pieces[k].end());
        else
          kept.push_back(std::move(pieces[k]));
      }
      if (kept.size() == 1) continue;  // the plane and its border: the surface as it was
      for (std::size_t k = 0; k < kept.size(); ++k) {
        core::Moments pm;
        for (std::uint32_t sv : kept[k]) pm.merge(graph.moments[sv]);
        RefinedSurface ps;
        ps.fit = pm.pca();
        ps.supervoxels = std::move(kept[k]);
        if (k == 0) {
          surfaces[i] = std::move(ps);
          moments[i] = pm;
        } else {
          surfaces.push_back(std::move(ps));
          moments.push_back(pm);
        }
      }
    }
  }

  // 3. Plane or curved (after the split, which does not ask: each final surface is measured once).
  for (RefinedSurface& s : surfaces) classify(graph, params, noise, s, scratch);

  // 4. Planar recombination, largest first: each plane joins the first (largest) plane group whose current
  // least-squares plane it matches — normals within mergeAngle, and each centroid within mergeDistance of the
  // other's plane — and that passes two tests of the sensor's noise and of what the image shows:
  //  - its centroid within kMergeSigmas σ of the plane of the group's part nearest to it (nearestPart: as many
  //    points as the piece holds). Not the whole group's plane: a real table 1 m across is bent by a few σ from
  //    one end to the other (the Kinect's depth distortion), while a book lying on it is off its nearby part by
  //    its thickness (1.5 cm at 1.2 m away is 6 σ). mergeDistance stays the user's cap;
  //  - the gap between them covered (gapIsCovered, below).
  // Comparing against the group's refitted plane, not against any member, keeps a chain of slightly tilted planes
  // from drifting into one.
  constexpr double kMergeSigmas = 4.0;
  std::vector<std::size_t> order(surfaces.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return surfaces[a].fit.count > surfaces[b].fit.count; });
  const double maxAngle = core::degToRad(params.mergeAngleDeg);
  std::vector<std::pair<float, std::uint32_t>> nearScratch;
  std::vector<std::size_t> planeGroups;  // indices into `merged`
  std::vector<RefinedSurface> merged;
  std::vector<core::Moments> mergedMoments;
  std::vector<std::size_t> firstSize;  // per group: the supervoxels of the surface that opened it
  // Which surface each supervoxel is in (kNoSurface: noise), and which merged group each surface went to.
  constexpr std::uint32_t kNoSurface = 0xFFFFFFFFu;
  std::vector<std::uint32_t> surfaceOf(graph.size(), kNoSurface), groupOf(surfaces.size(), kNoSurface);
  for (std::size_t k = 0; k < surfaces.size(); ++k)
    for (std::uint32_t sv : surfaces[k].supervoxels) surfaceOf[sv] = static_cast<std::uint32_t>(k);
  const auto inPair = [&](std::int32_t sv, std::size_t gi, std::size_t si) {
    if (sv < 0 || surfaceOf[std::size_t(sv)] == kNoSurface) return false;
    const std::uint32_t k = surfaceOf[std::size_t(sv)];
    return k == si || groupOf[k] == gi;
  };
  // Occlusion-aware recombination (organized clouds): two coplanar pieces that do not touch are one plane cut
  // in two only if what the image shows between them hides that plane — points in front of it (an occluder) or
  // no data. Walked along the image line between their nearest supervoxels: when more than kSeenThrough of the
  // pixels there show something behind the plane (the floor between two equal boxes' tops), they stay two.
  // Pieces that touch in the graph were told apart by the growing and the split: for them the distance tests
  // alone decide.
  const auto gapIsCovered = [&](std::size_t gi, std::size_t si, core::Plane plane) {
    if (!cloud.organized()) return true;
    const RefinedSurface& g = merged[gi];
    const RefinedSurface& s = surfaces[si];
    for (std::uint32_t sv : s.supervoxels)
      for (std::uint32_t nb : graph.neighbours(sv))
        if (surfaceOf[nb] != kNoSurface && groupOf[surfaceOf[nb]] == gi) return true;  // they touch
    const std::uint32_t a = nearestSupervoxel(graph, g.supervoxels, s.fit.centroid);
    const std::uint32_t b = nearestSupervoxel(graph, s.supervoxels, graph.centroids[a]);
    const std::uint32_t pa = centralPoint(cloud, graph, a), pb = centralPoint(cloud, graph, b);
    const int w = int(cloud.width);
    const int ua = int(pa % cloud.width), va = int(pa / cloud.width), ub = int(pb % cloud.width),
              vb = int(pb / cloud.width);
    const Eigen::Vector3f origin = *cloud.sensorOrigin();
    if (plane.signedDistance(origin) < 0.0f) plane = {-plane.normal, -plane.d};  // + = the sensor's side
    const int steps = std::max(std::abs(ub - ua), std::abs(vb - va));
    int seen = 0, through = 0;
    for (int k = 1; k < steps; ++k) {
      const int u = ua + int(std::lround(double(ub - ua) * k / steps));
      const int v = va + int(std::lround(double(vb - va) * k / steps));
      const std::size_t idx = std::size_t(v) * std::size_t(w) + std::size_t(u);
      if (!cloud.isValid(idx) || inPair(graph.pointToSupervoxel[idx], gi, si)) continue;
      ++seen;
      const Eigen::Vector3f& p = cloud.positions[idx];
      if (double(plane.signedDistance(p)) < -3.0 * sigmaAt(p)) ++through;  // behind the plane: seen past it
    }
    constexpr double kSeenThrough = 0.1;
    return through <= kSeenThrough * std::max(seen, 1);
  };
  for (std::size_t i : order) {
    RefinedSurface& s = surfaces[i];
    if (s.type == core::SurfaceType::Plane) {
      bool joined = false;
      for (std::size_t gi : planeGroups) {
        RefinedSurface& g = merged[gi];
        const core::Plane gp = g.fit.plane(), sp = s.fit.plane();
        if (core::axisAngle(gp.normal, sp.normal) > maxAngle) continue;
        if (std::abs(gp.signedDistance(s.fit.centroid)) > params.mergeDistance) continue;
        if (std::abs(sp.signedDistance(g.fit.centroid)) > params.mergeDistance) continue;
        const core::Moments local = nearestPart(graph, g.supervoxels, s.fit.centroid, s.fit.count, nearScratch);
        const core::Plane lp = local.pca().plane();
        // σ where the piece is: the sensor's at its centroid, or its measured σ
        const double sigma = measured.empty() ? sigmaAt(s.fit.centroid) : double(medianSigma(s));
        if (double(std::abs(lp.signedDistance(s.fit.centroid))) > kMergeSigmas * sigma) continue;
        if (!gapIsCovered(gi, i, gp)) continue;
        g.supervoxels.insert(g.supervoxels.end(), s.supervoxels.begin(), s.supervoxels.end());
        groupOf[i] = static_cast<std::uint32_t>(gi);
        mergedMoments[gi].merge(moments[i]);
        g.fit = mergedMoments[gi].pca();
        ++out.recombined;
        joined = true;
        break;
      }
      if (joined) continue;
      planeGroups.push_back(merged.size());
    }
    groupOf[i] = static_cast<std::uint32_t>(merged.size());
    firstSize.push_back(s.supervoxels.size());
    merged.push_back(std::move(s));
    mergedMoments.push_back(moments[i]);
  }
  // Recombined planes: measure again (the type stays plane: only planes were joined, on their planes' terms). A
  // group that took no other plane is the surface it was, measured.
  for (std::size_t gi : planeGroups) {
    if (merged[gi].supervoxels.size() == firstSize[gi]) continue;
    classify(graph, params, noise, merged[gi], scratch);
    merged[gi].type = core::SurfaceType::Plane;
  }

  // Largest first, so that surface 1 is the biggest.
  std::stable_sort(merged.begin(), merged.end(),
                   [](const RefinedSurface& a, const RefinedSurface& b) { return a.fit.count > b.fit.count; });
  for (RefinedSurface& s : merged) s.sigma = medianSigma(s);
  out.labelOf.assign(graph.size(), 0);
  for (std::size_t k = 0; k < merged.size(); ++k)
    for (std::uint32_t sv : merged[k].supervoxels) out.labelOf[sv] = static_cast<std::uint32_t>(k + 1);
  out.surfaces = std::move(merged);
  out.sigmaOf.resize(graph.size());
  for (std::size_t i = 0; i < graph.size(); ++i) out.sigmaOf[i] = float(noise.sigma(i));
  return out;
}

}  // namespace arsurf::segment
