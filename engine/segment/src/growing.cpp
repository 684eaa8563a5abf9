// Agglomerative growing, breadth-first by rounds, with the region-varying criterion of equations (1)–(3).
#include "arsurf/segment/growing.h"

#include <cmath>

#include "arsurf/core/geometry.h"
#include "arsurf/core/rng.h"

namespace arsurf::segment {
namespace {

constexpr std::uint32_t kUnreached = 0xFFFFFFFFu;

}  // namespace

GrowingResult growSurfaces(const SupervoxelGraph& graph, const core::GrowingParams& params) {
  const std::size_t n = graph.size();
  GrowingResult out;
  out.candidateOf.assign(n, kUnreached);
  if (n == 0) return out;

  const float t = static_cast<float>(std::cos(core::degToRad(params.angleDeg)));
  const float mu = params.mu;

  // Normals as the growth sees them. For unoriented normals (no sensor), a supervoxel's normal is flipped to agree
  // with its cluster when it is included, so that the means below add like vectors.
  std::vector<Eigen::Vector3f> normal(graph.normals);
  // Means are point-weighted: a supervoxel counts as much as the points it holds, so large, well-measured
  // supervoxels steer the criterion more than slivers at depth edges.
  std::vector<float> weight(n);
  for (std::size_t i = 0; i < n; ++i) weight[i] = static_cast<float>(graph.pointCount(i));

  // The seed order: a seeded shuffle of all supervoxels, skipping the reached ones. This is "a random seed among the
  // unreached supervoxels" (each unreached one is equally likely next) at O(1) per draw.
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  core::Rng rng(params.seed);
  rng.shuffle(order);

  // Per-candidate scratch: the point-weighted sum of the edge normals touching it this round.
  std::vector<Eigen::Vector3f> edgeSum(n, Eigen::Vector3f::Zero());
  std::vector<std::uint32_t> touchedRound(n, kUnreached);  // round stamp: candidate already listed this round
  std::vector<std::uint32_t> edge, next, candidates;
  std::uint32_t round = 0;

  for (std::uint32_t seed : order) {
    if (out.candidateOf[seed] != kUnreached) continue;
    const auto cand = static_cast<std::uint32_t>(out.seeds.size());
    out.seeds.push_back(seed);
    out.candidateOf[seed] = cand;

    const Eigen::Vector3f seedNormal = normal[seed];
    Eigen::Vector3f clusterSum = weight[seed] * seedNormal;  // Σ w·n over the whole cluster
    Eigen::Vector3f edgeTotal = clusterSum;                  // Σ w·n over the current edge
    edge.assign(1, seed);

    while (!edge.empty()) {
      ++round;
      // N_clus−edge: the mean normal of the cluster without its edge; in the first round the cluster is only the
      // seed, and the seed normal stands for both (then (2) is (1)).
      const Eigen::Vector3f inner = clusterSum - edgeTotal;
      const Eigen::Vector3f nInner = inner.squaredNorm() > 0.0f ? inner.normalized() : seedNormal;

      // Candidates: unreached neighbours of the edge, each with the sum of the edge normals that touch it.
      candidates.clear();
      for (std::uint32_t e : edge) {
        for (std::uint32_t a : graph.neighbours(e)) {
          if (out.candidateOf[a] != kUnreached) continue;
          if (touchedRound[a] != round) {
            touchedRound[a] = round;
            edgeSum[a].setZero();
            candidates.push_back(a);
          }
          edgeSum[a] += weight[e] * normal[e];
        }
      }

      next.clear();
      for (std::uint32_t a : candidates) {
        // (3): N_clus = μ·N_edge + (1 − μ)·N_clus−edge, normalised; N_edge = mean normal of the edge touching a.
        const Eigen::Vector3f nEdge = edgeSum[a].normalized();
        const Eigen::Vector3f nClus = (mu * nEdge + (1.0f - mu) * nInner).normalized();
        ++out.criterionTests;
        float c = nClus.dot(normal[a]);
        if (!graph.orientedNormals && c < 0.0f) {
          c = -c;
          normal[a] = -normal[a];  // join the cluster's orientation
        }
        if (c > t) next.push_back(a);  // (2); in the first round N_clus = N_seed, which is (1)
      }

      // Include the whole round at once: the criterion of this round used the previous edge only.
      edgeTotal.setZero();
      for (std::uint32_t a : next) {
        out.candidateOf[a] = cand;
        edgeTotal += weight[a] * normal[a];
      }
      clusterSum += edgeTotal;
      edge.swap(next);
    }
  }
  return out;
}

}  // namespace arsurf::segment
