// Refinement's plane/curved test on hand-made supervoxels whose answer follows from their geometry.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "arsurf/segment/refinement.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {
namespace {

// A prebuilt-model cloud (no sensor: σ is RefineParams::noiseSigma, 5 mm) of supervoxels given as point lists,
// all adjacent in a chain and all in one surface candidate.
struct Patches {
  core::Cloud cloud;
  std::vector<std::int32_t> assignment;
  std::int32_t next = 0;

  // A 1 cm square of 50 points on the plane z = 0, 5 mm of noise across it: thicker than it is wide, so its
  // fitted normal means nothing and the spread test leaves it out.
  void addNoisySpeck(float x, std::mt19937& rng) {
    std::uniform_real_distribution<float> side(0.0f, 0.01f);
    std::normal_distribution<float> noise(0.0f, 0.005f);
    for (int i = 0; i < 50; ++i) add({x + side(rng), side(rng), noise(rng)});
    ++next;
  }
  // An exact 10 cm square plate of 200 points through (x, 0, 0), tilted by `deg` about the x axis.
  void addPlate(float x, float deg) {
    const float c = std::cos(deg * 3.14159265f / 180.0f), s = std::sin(deg * 3.14159265f / 180.0f);
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 10; ++j) {
        const float u = 0.005f * float(i) - 0.05f, v = 0.01f * float(j) - 0.05f;
        add({x + u, c * v, s * v});
      }
    ++next;
  }
  void add(const Eigen::Vector3f& p) {
    cloud.positions.push_back(p);
    assignment.push_back(next);
  }

  RefinementResult refine() {
    cloud.width = std::uint32_t(cloud.positions.size());
    cloud.height = 1;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::int32_t k = 0; k + 1 < next; ++k) edges.emplace_back(std::uint32_t(k), std::uint32_t(k + 1));
    const SupervoxelGraph graph = buildSupervoxelGraph(cloud, assignment, edges);
    GrowingResult grown;
    grown.candidateOf.assign(graph.size(), 0);
    grown.seeds = {0};
    return refineSurfaces(cloud, graph, grown, core::RefineParams{});
  }
};

// Forty noisy specks of a plane and one exact plate crossing it at 60°: the plate is the only supervoxel with a
// meaningful normal, but it holds 200 of 2,200 points — too few to speak for the surface — so its 60° (over the
// default 35° spread limit) must not make the plane curved. The median RMS of the specks (about 1 σ) decides.
TEST(Refinement, AFewMeaningfulNormalsDoNotOutvoteTheRmsTest) {
  std::mt19937 rng(7);
  Patches p;
  for (int k = 0; k < 40; ++k) p.addNoisySpeck(0.02f * float(k), rng);
  p.addPlate(0.4f, 60.0f);
  const RefinementResult r = p.refine();
  ASSERT_EQ(r.surfaces.size(), 1u);
  EXPECT_EQ(r.surfaces[0].normalSpreadDeg, 0.0f);
  EXPECT_EQ(r.surfaces[0].type, core::SurfaceType::Plane);
}

// The same kind of surface where plates hold most of the points: eight flat plates and three crossing at 60°
// (600 of 2,200 points). Its normals' spread is the crossing plates' angle, so as one surface it would be curved,
// though its median RMS alone would pass; but it holds a plane — the eight flat plates, 73 % of it — and a surface
// that holds a plane and something else is split (refinement's PlaneSplitter): a plane, and the crossing plates.
// Seen by a sensor 1 m above (the split needs the sensor's noise; a model's σ is a guess).
TEST(Refinement, ASurfaceHoldingMostlyOnePlaneIsSplitIntoThePlaneAndTheRest) {
  Patches p;
  p.cloud.viewpoint = Eigen::Vector3f(0.5f, 0.0f, 1.0f);
  for (int k = 0; k < 8; ++k) p.addPlate(0.1f * float(k), 0.0f);
  for (int k = 0; k < 3; ++k) p.addPlate(0.8f + 0.1f * float(k), 60.0f);
  const RefinementResult r = p.refine();
  ASSERT_EQ(r.surfaces.size(), 2u);
  EXPECT_EQ(r.surfaces[0].fit.count, 1600u);
  EXPECT_EQ(r.surfaces[0].type, core::SurfaceType::Plane);
  EXPECT_LT(r.surfaces[0].normalSpreadDeg, 1.0f);
  EXPECT_EQ(r.surfaces[1].fit.count, 600u);
}

}  // namespace
}  // namespace arsurf::segment
