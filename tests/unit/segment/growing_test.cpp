// Growing (docs/method.md §2–3) on hand-made supervoxel graphs whose outcome follows from equations (1)–(3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "arsurf/segment/growing.h"

namespace arsurf::segment {
namespace {

// A graph with one point per supervoxel (equal weights), the given normals and undirected edges.
SupervoxelGraph makeGraph(const std::vector<Eigen::Vector3f>& normals,
                          const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges, bool oriented = true) {
  SupervoxelGraph g;
  const std::size_t n = normals.size();
  g.normals = normals;
  g.centroids.assign(n, Eigen::Vector3f::Zero());
  g.moments.resize(n);
  g.pointOffsets.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i) g.pointOffsets[i] = static_cast<std::uint32_t>(i);
  g.pointIndices.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.pointIndices[i] = static_cast<std::uint32_t>(i);
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (auto [a, b] : edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  g.adjOffsets.assign(1, 0);
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    g.adjIndices.insert(g.adjIndices.end(), a.begin(), a.end());
    g.adjOffsets.push_back(static_cast<std::uint32_t>(g.adjIndices.size()));
  }
  g.orientedNormals = oriented;
  return g;
}

Eigen::Vector3f unitAt(double deg) {
  const double r = deg * std::numbers::pi / 180.0;
  return {static_cast<float>(std::sin(r)), 0.0f, static_cast<float>(std::cos(r))};
}

// A chain of n supervoxels whose normals turn by `stepDeg` per link: a bent strip (a cylinder's cross-section).
SupervoxelGraph bentChain(int n, double stepDeg) {
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (int i = 0; i < n; ++i) normals.push_back(unitAt(i * stepDeg - (n - 1) * stepDeg / 2));
  for (int i = 0; i + 1 < n; ++i) edges.emplace_back(i, i + 1);
  return makeGraph(normals, edges);
}

std::size_t candidateCount(const GrowingResult& r) { return r.seeds.size(); }

TEST(Growing, EverySupervoxelIsSeededOrIncludedOnce) {
  // Non-duplicated seeds: each supervoxel ends in exactly one candidate, each seed is its candidate's own.
  const SupervoxelGraph g = bentChain(60, 3.0);
  for (float mu : {0.0f, 0.2f, 0.5f, 1.0f}) {
    const GrowingResult r = growSurfaces(g, {mu, 20.0f, 7});
    ASSERT_EQ(r.candidateOf.size(), g.size());
    std::set<std::uint32_t> seeds(r.seeds.begin(), r.seeds.end());
    EXPECT_EQ(seeds.size(), r.seeds.size()) << "a supervoxel was seeded twice";
    for (std::size_t k = 0; k < r.seeds.size(); ++k) EXPECT_EQ(r.candidateOf[r.seeds[k]], k);
    for (std::uint32_t c : r.candidateOf) EXPECT_LT(c, r.seeds.size());
  }
}

TEST(Growing, WorkIsBoundedByTheEdgesWhateverMu) {
  // Linear time: a criterion test happens once per (edge supervoxel, unreached neighbour) pair and every
  // supervoxel is an edge once, so the tests are at most the sum of degrees = 2·edges, for every μ.
  const SupervoxelGraph g = bentChain(500, 2.0);
  for (float mu : {0.0f, 0.1f, 0.2f, 0.4f, 0.5f, 1.0f}) {
    const GrowingResult r = growSurfaces(g, {mu, 15.0f, 3});
    EXPECT_LE(r.criterionTests, 2 * g.edgeCount()) << "mu " << mu;
  }
}

TEST(Growing, MuOneFollowsAnySmoothBend) {
  // μ = 1: N_clus = N_edge, so a candidate is compared with its touching edge only. Neighbours differ by 6° < 20°,
  // so the whole half-turn (174°) is one candidate from any seed.
  const SupervoxelGraph g = bentChain(30, 6.0);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) EXPECT_EQ(candidateCount(growSurfaces(g, {1.0f, 20.0f, seed})), 1u);
}

TEST(Growing, MuZeroIsPlanarAndSplitsTheBend) {
  // μ = 0: a candidate is compared with the mean normal of the cluster without its edge. On the 174° half-turn
  // with 6° steps and a 20° threshold, a cluster can span at most ~40° on either side of its mean, so the turn
  // needs at least 174 / 80 > 2 candidates, and no candidate may span more than 2 × (20 + 6)° = 52°... per side.
  const SupervoxelGraph g = bentChain(30, 6.0);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const GrowingResult r = growSurfaces(g, {0.0f, 20.0f, seed});
    EXPECT_GE(candidateCount(r), 3u) << "seed " << seed;
    std::vector<int> lo(r.seeds.size(), 1000), hi(r.seeds.size(), -1);
    for (int i = 0; i < 30; ++i) {
      lo[r.candidateOf[i]] = std::min(lo[r.candidateOf[i]], i);
      hi[r.candidateOf[i]] = std::max(hi[r.candidateOf[i]], i);
    }
    for (std::size_t k = 0; k < r.seeds.size(); ++k) EXPECT_LE((hi[k] - lo[k]) * 6, 2 * 52) << "seed " << seed;
  }
}

TEST(Growing, HigherMuGivesFewerCandidatesOnABend) {
  // Paper Fig. 8: larger μ, fewer patches. Averaged over seeds to be independent of one draw.
  const SupervoxelGraph g = bentChain(90, 2.0);
  auto mean = [&](float mu) {
    double s = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) s += candidateCount(growSurfaces(g, {mu, 10.0f, seed}));
    return s / 20;
  };
  EXPECT_GT(mean(0.0f), mean(0.2f));
  EXPECT_GT(mean(0.2f), mean(0.5f));
  EXPECT_GE(mean(0.5f), mean(1.0f));
}

TEST(Growing, PerpendicularPlanesNeverJoin) {
  // Two 10×10 grids with normals 90° apart, joined along a seam: the seam fails (1)/(2) for any threshold < 90°
  // and any μ, since every blend of the two sides' normals stays within one side... both sides are flat.
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  auto id = [](int plane, int x, int y) { return static_cast<std::uint32_t>(plane * 100 + y * 10 + x); };
  for (int p = 0; p < 2; ++p)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        normals.push_back(p == 0 ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ());
        if (x + 1 < 10) edges.emplace_back(id(p, x, y), id(p, x + 1, y));
        if (y + 1 < 10) edges.emplace_back(id(p, x, y), id(p, x, y + 1));
      }
  for (int x = 0; x < 10; ++x) edges.emplace_back(id(0, x, 9), id(1, x, 0));
  const SupervoxelGraph g = makeGraph(normals, edges);
  for (float mu : {0.0f, 0.5f, 1.0f}) {
    const GrowingResult r = growSurfaces(g, {mu, 45.0f, 11});
    EXPECT_EQ(candidateCount(r), 2u) << "mu " << mu;
  }
}

TEST(Growing, SameSeedSameResultOtherSeedOtherOrder) {
  const SupervoxelGraph g = bentChain(200, 1.5);
  const GrowingResult a = growSurfaces(g, {0.2f, 10.0f, 42});
  const GrowingResult b = growSurfaces(g, {0.2f, 10.0f, 42});
  const GrowingResult c = growSurfaces(g, {0.2f, 10.0f, 43});
  EXPECT_EQ(a.candidateOf, b.candidateOf);
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_NE(a.seeds, c.seeds);
}

TEST(Growing, UnorientedNormalsCompareByAbsoluteDot) {
  // Without a sensor, n and −n are the same surface direction: a flat chain with alternating signs is one candidate.
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (int i = 0; i < 20; ++i) normals.push_back(i % 2 ? Eigen::Vector3f(-Eigen::Vector3f::UnitZ()) : Eigen::Vector3f::UnitZ());
  for (int i = 0; i + 1 < 20; ++i) edges.emplace_back(i, i + 1);
  EXPECT_EQ(candidateCount(growSurfaces(makeGraph(normals, edges, false), {0.2f, 10.0f, 1})), 1u);
  // With oriented normals the same chain is opposite-facing at every link: 20 candidates.
  EXPECT_EQ(candidateCount(growSurfaces(makeGraph(normals, edges, true), {0.2f, 10.0f, 1})), 20u);
}

}  // namespace
}  // namespace arsurf::segment
