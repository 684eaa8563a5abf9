// Noise removal, plane/curved classification against the sensor's noise, and greedy planar recombination.
#include "arsurf/segment/refinement.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace arsurf::segment {
namespace {

// A surface under construction: its supervoxels and the merged moments of their points.
struct Group {
  std::vector<std::uint32_t> supervoxels;
  core::Moments moments;
  std::uint32_t points = 0;
};

// σ of a point's position along the plane normal: the sensor's depth noise at the point's range for clouds from a
// sensor, a fixed σ for prebuilt models.
class NoiseAt {
 public:
  NoiseAt(const core::Cloud& cloud, const core::RefineParams& p) : p_(p), origin_(cloud.sensorOrigin()) {}
  double operator()(const Eigen::Vector3f& x) const {
    if (!origin_) return p_.noiseSigma;
    return p_.noise.sigma((x - *origin_).norm());
  }

 private:
  const core::RefineParams& p_;
  std::optional<Eigen::Vector3f> origin_;
};

// The point-weighted q-quantile of (value, points) pairs; sorts them. 0 when empty.
float weightedQuantile(std::vector<std::pair<float, std::uint32_t>>& v, std::uint64_t num, std::uint64_t den) {
  if (v.empty()) return 0.0f;
  std::sort(v.begin(), v.end());
  std::uint64_t total = 0, acc = 0;
  for (const auto& [value, points] : v) total += points;
  for (const auto& [value, points] : v) {
    acc += points;
    if (acc * den >= total * num) return value;
  }
  return v.back().first;
}

void classify(const SupervoxelGraph& graph, const core::RefineParams& params, const NoiseAt& sigmaAt,
              RefinedSurface& s, std::vector<std::pair<float, std::uint32_t>>& scratch) {
  const core::Plane plane = s.fit.plane();
  // The spread of the points about their least-squares plane, in units of the sensor's σ: the point-weighted
  // median, over the surface's supervoxels, of each one's RMS distance to the plane (exact from its moments) over
  // σ at its centroid. A median, so that a table which absorbed the foot of an object at its border is still a
  // plane, while a cylinder or a sphere — whose supervoxels depart from any plane everywhere — is not; over
  // supervoxels, not points, so that it costs the surface's supervoxels, not its points.
  scratch.clear();
  for (std::uint32_t sv : s.supervoxels) {
    const double rms = std::sqrt(graph.moments[sv].meanSquaredDistance(plane));
    scratch.emplace_back(static_cast<float>(rms / sigmaAt(graph.centroids[sv])), graph.pointCount(sv));
  }
  s.normalizedRms = weightedQuantile(scratch, 1, 2);

  // The 90th percentile of the supervoxel normals' angles to the plane, each supervoxel weighted by its points:
  // slivers at depth edges have few points and noisy normals, and must not make a wall "curved". Left out: a
  // supervoxel whose normal is uncertain by more than 10° — fitted to N points spread by s in the plane (its
  // smaller in-plane spread) with noise σ, a normal is good to about σ / (s·√N) radians — and one that is not a
  // plate, its s under 3 times its thickness (far from the sensor, where the noise is as wide as the patch, the
  // fitted normal turns toward the view ray). When those left hold less than half of the surface's points, they are
  // too few to speak for its shape — on a wall 3 m away, seen as small quadtree cells, a single leftover patch of
  // the floor at its foot made the wall "curved" — and the spread is 0: the RMS test alone decides.
  scratch.clear();
  constexpr double kMaxNormalError = 0.1745;  // 10° in radians
  constexpr float kMinAspect = 3.0f;
  for (std::uint32_t sv : s.supervoxels) {
    if (!graph.inPlaneVariance.empty()) {  // filled by finishSupervoxelGraph, with planeVariance
      const double sigma = sigmaAt(graph.centroids[sv]);
      const double spread2N = double(graph.inPlaneVariance[sv]) * graph.pointCount(sv);
      if (spread2N * kMaxNormalError * kMaxNormalError < sigma * sigma) continue;
      if (graph.inPlaneVariance[sv] < kMinAspect * kMinAspect * graph.planeVariance[sv]) continue;
    }
    scratch.emplace_back(static_cast<float>(core::radToDeg(core::axisAngle(graph.normals[sv], plane.normal))),
                         graph.pointCount(sv));
  }
  std::uint64_t known = 0;
  for (const auto& e : scratch) known += e.second;
  if (2 * known < s.fit.count) scratch.clear();
  s.normalSpreadDeg = weightedQuantile(scratch, 9, 10);

  const bool flat = s.normalizedRms <= params.planeRmsSigmas && s.normalSpreadDeg <= params.planeNormalSpreadDeg;
  s.type = flat ? core::SurfaceType::Plane : core::SurfaceType::Curved;
}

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
  // SupervoxelGraph::supervoxelCount).
  std::vector<RefinedSurface> surfaces;
  std::vector<core::Moments> moments;
  for (Group& g : groups) {
    double count = 0.0;
    for (std::uint32_t sv : g.supervoxels) count += graph.supervoxelCount(sv);
    if (count < static_cast<double>(params.minSupervoxels) - 1e-9) {
      ++out.noiseCandidates;
      continue;
    }
    RefinedSurface s;
    s.fit = g.moments.pca();
    s.supervoxels = std::move(g.supervoxels);
    surfaces.push_back(std::move(s));
    moments.push_back(g.moments);
  }

  // 2. Plane or curved.
  const NoiseAt sigmaAt(cloud, params);
  std::vector<std::pair<float, std::uint32_t>> scratch;
  for (RefinedSurface& s : surfaces) classify(graph, params, sigmaAt, s, scratch);

  // 3. Planar recombination, largest first: each plane joins the first (largest) plane group whose current
  // least-squares plane it matches — normals within mergeAngle, and each centroid within mergeDistance of the
  // other's plane. Comparing against the group's refitted plane, not against any member, keeps a chain of
  // slightly tilted planes from drifting into one.
  std::vector<std::size_t> order(surfaces.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return surfaces[a].fit.count > surfaces[b].fit.count; });
  const double maxAngle = core::degToRad(params.mergeAngleDeg);
  std::vector<std::size_t> planeGroups;  // indices into `merged`
  std::vector<RefinedSurface> merged;
  std::vector<core::Moments> mergedMoments;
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
        g.supervoxels.insert(g.supervoxels.end(), s.supervoxels.begin(), s.supervoxels.end());
        mergedMoments[gi].merge(moments[i]);
        g.fit = mergedMoments[gi].pca();
        ++out.recombined;
        joined = true;
        break;
      }
      if (joined) continue;
      planeGroups.push_back(merged.size());
    }
    merged.push_back(std::move(s));
    mergedMoments.push_back(moments[i]);
  }
  // Recombined planes: measure again (the type stays plane: only planes were joined, on their planes' terms).
  for (std::size_t gi : planeGroups) {
    classify(graph, params, sigmaAt, merged[gi], scratch);
    merged[gi].type = core::SurfaceType::Plane;
  }

  // Largest first, so that surface 1 is the biggest.
  std::stable_sort(merged.begin(), merged.end(),
                   [](const RefinedSurface& a, const RefinedSurface& b) { return a.fit.count > b.fit.count; });
  out.labelOf.assign(graph.size(), 0);
  for (std::size_t k = 0; k < merged.size(); ++k)
    for (std::uint32_t sv : merged[k].supervoxels) out.labelOf[sv] = static_cast<std::uint32_t>(k + 1);
  out.surfaces = std::move(merged);
  return out;
}

}  // namespace arsurf::segment
