// The fast builder on unorganized clouds (the octree over hashed cells): well-formed graphs on random clouds, the
// adjacency it promises, whole cells on a plane, purity on the built-in room taken as a model, and clear errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "arsurf/core/rng.h"
#include "arsurf/eval/metrics.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/supervoxels.h"
#include "graph_checks.h"

namespace arsurf::segment {
namespace {

core::Cloud unorganized(std::vector<Eigen::Vector3f> points) {
  core::Cloud c;
  c.positions = std::move(points);
  c.width = std::uint32_t(c.positions.size());
  c.height = 1;
  return c;
}

// Random clouds: planes at any angle, sphere caps, uniform fog, clusters of identical points; with missing points,
// sometimes far from the origin, sometimes with a sensor. Beyond being well-formed, the graph keeps the builder's
// promise about adjacency: two assigned points closer than a subcube (seedResolution / 4) on every axis lie in
// subcubes that touch, so their supervoxels are the same or neighbours.
TEST(OctreeSupervoxels, GraphsAreWellFormedOnRandomClouds) {
  core::Rng rng(11);
  const core::SupervoxelParams params;
  const float sub = params.seedResolution / 4.0f;
  int built = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector3f> pts;
    const int n = 1 + int(rng.uniform() * 1500.0);
    const int kind = trial % 4;
    const Eigen::Vector3f offset = rng.uniform() < 0.2 ? Eigen::Vector3f(1e4f, -3e3f, 50.0f) : Eigen::Vector3f::Zero();
    const Eigen::Vector3f normal = Eigen::Vector3f(float(rng.normal()), float(rng.normal()), float(rng.normal())).normalized();
    const Eigen::Vector3f u = normal.unitOrthogonal(), v = normal.cross(u);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3f p;
      if (kind == 0) {  // a plane with a little noise
        p = u * float(rng.uniform(-0.3, 0.3)) + v * float(rng.uniform(-0.3, 0.3)) + normal * float(0.002 * rng.normal());
      } else if (kind == 1) {  // a sphere of 6 cm
        p = Eigen::Vector3f(float(rng.normal()), float(rng.normal()), float(rng.normal())).normalized() * 0.06f;
      } else if (kind == 2) {  // fog
        p = Eigen::Vector3f(float(rng.uniform()), float(rng.uniform()), float(rng.uniform())) * 0.3f;
      } else {  // a few clusters of identical points
        p = Eigen::Vector3f(float(int(rng.uniform() * 4.0)), 0.0f, 0.0f) * 0.05f;
      }
      pts.push_back(rng.uniform() < 0.05 ? core::missingPoint() : Eigen::Vector3f(p + offset));
    }
    core::Cloud c = unorganized(std::move(pts));
    if (rng.uniform() < 0.3) c.viewpoint = offset + Eigen::Vector3f(0.0f, 0.0f, -2.0f);
    auto r = makeFastBuilder()->build(c, params, core::Progress());
    if (!r.ok()) {
      EXPECT_EQ(c.validCount(), 0u) << "only a cloud without valid points is refused: " << r.error().message;
      continue;
    }
    ++built;
    const SupervoxelGraph& g = r.value();
    test::expectWellFormed(g, c, trial);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const std::int32_t si = g.pointToSupervoxel[i];
      if (si < 0) continue;
      for (std::size_t j = i + 1; j < c.size(); ++j) {
        const std::int32_t sj = g.pointToSupervoxel[j];
        if (sj < 0 || sj == si) continue;
        if (((c.positions[i] - c.positions[j]).cwiseAbs().array() < 0.999f * sub).all()) {
          const auto nb = g.neighbours(std::size_t(si));
          EXPECT_TRUE(std::find(nb.begin(), nb.end(), std::uint32_t(sj)) != nb.end())
              << "trial " << trial << ": points " << i << " and " << j << " touch but their supervoxels are not neighbours";
        }
      }
    }
  }
  EXPECT_GT(built, 150);
}

// A flat, noise-free square of 40 × 40 cm sampled every millimetre, axis-aligned from the cloud's lower corner: it
// fills exactly 5 × 5 cells of the default 8 cm, each one plane, so each cell is one supervoxel of 80 × 80 points,
// and the 25 are neighbours as the squares of a 5 × 5 grid are (8-connected: 72 edges).
TEST(OctreeSupervoxels, KeepAPlanesCellsWhole) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 400; ++j) pts.emplace_back(0.001f * float(i) + 0.0005f, 0.001f * float(j) + 0.0005f, 1.0f);
  const core::Cloud c = unorganized(std::move(pts));
  auto r = makeFastBuilder()->build(c, {}, core::Progress());
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 25u);
  for (std::size_t s = 0; s < r->size(); ++s) {
    EXPECT_EQ(r->pointCount(s), 6400u);
    EXPECT_GT(std::abs(r->normals[s].z()), 0.9999f);
  }
  EXPECT_EQ(r->edgeCount(), 72u);
  EXPECT_DOUBLE_EQ(r->nominalPoints, 6400.0);
}

// The built-in room (ground-truth labels) as a prebuilt model would come: its valid points, unorganized, no camera.
TEST(OctreeSupervoxels, OnTheRoomModelAreAsPureAsVccs) {
  auto room = scene::makeBuiltin("room");
  ASSERT_TRUE(room.ok());
  const core::Cloud c = scene::asModel(room->cloud);
  core::SupervoxelParams params;
  auto fast = makeFastBuilder()->build(c, params, core::Progress());
  auto vccs = makeVccsBuilder()->build(c, params, core::Progress());
  ASSERT_TRUE(fast.ok()) << fast.error().message;
  ASSERT_TRUE(vccs.ok()) << vccs.error().message;
  test::expectWellFormed(fast.value(), c, 0);
  std::size_t assigned = 0;
  for (std::int32_t a : fast->pointToSupervoxel) assigned += a >= 0 ? 1 : 0;
  const double pf = test::purity(fast.value(), c), pv = test::purity(vccs.value(), c);
  std::printf("fast: %zu supervoxels, purity %.4f, %.1f %% of points; VCCS: %zu, purity %.4f\n", fast->size(), pf,
              100.0 * double(assigned) / double(c.size()), vccs->size(), pv);
  EXPECT_GE(pf, pv - 0.005) << "as pure as VCCS's, to half a percent";
  EXPECT_GT(double(assigned), 0.99 * double(c.size())) << "nearly every point in a supervoxel";
}

// The fast path on unorganized clouds against VCCS: the surfaces grown from its supervoxels and from VCCS's, scored
// against the ground truth (Hoover T = 0.8, IoU-matched F1 at 0.75, as the benchmark scores), here on the built-in
// scenes taken as models, their Kinect noise measured from the data (a far wall's fog of 3–4 cm). The F1 is above
// VCCS's (0.499 against 0.477 when this was written). The Hoover count is not: VCCS's supervoxels, large and
// round, read the far walls' fog as it is and find all 38 regions whole, while the fast builder's 4 cm octants
// read it thinner and leave the two far walls in two pieces each (32 of 38; 31 with the fixed σ of 5 mm before the
// noise was measured, which the fast path must not fall below). Which scene loses a region swings with small
// changes, so the sums over six scenes are what is asserted.
TEST(OctreeSupervoxels, OnBuiltinModelsScoreAsVccsAndKeepTheirRegions) {
  int correct[2] = {0, 0}, regions = 0;
  double f1[2] = {0.0, 0.0};
  int scenes = 0;
  for (const char* spec : {"room", "room?seed=2", "room?seed=3", "occluded", "sphere", "cylinder"}) {
    auto scene = scene::makeBuiltin(spec);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    const core::Cloud model = scene::asModel(scene->cloud);
    for (int k = 0; k < 2; ++k) {
      core::DetectParams params;
      params.supervoxels.method = k == 0 ? core::SupervoxelParams::Method::Fast : core::SupervoxelParams::Method::Vccs;
      auto seg = detectSurfaces(model, params);
      ASSERT_TRUE(seg.ok()) << seg.error().message;
      const eval::EvalReport r = eval::evaluate(model.labels, seg->labels, eval::EvalOptions{0.8, 0.75, 0});
      correct[k] += r.hoover.correct;
      f1[k] += r.match.f1;
      if (k == 0) regions += r.hoover.groundTruthRegions;
      std::printf("%-12s %-4s Hoover %d/%d, F1 %.3f\n", spec, k == 0 ? "fast" : "VCCS", r.hoover.correct,
                  r.hoover.groundTruthRegions, r.match.f1);
    }
    ++scenes;
  }
  std::printf("models: fast Hoover %d of %d, mean F1 %.3f; VCCS Hoover %d, mean F1 %.3f\n", correct[0], regions,
              f1[0] / scenes, correct[1], f1[1] / scenes);
  EXPECT_GE(correct[0], 31);
  EXPECT_GE(f1[0], f1[1]);
}

// A lidar's floor far from it: scan lines 6 cm apart, a point every 5 mm along each, 2 mm of noise, beside a wall
// sampled densely (1 cm). Lines 6 cm apart share no 2 cm subcube with their neighbours, so with 8 cm cells alone
// every line was a row of supervoxels touching nothing else, and the floor no surface; the octree's second level
// takes the sparse region in cells of 32 cm (8 cm subcubes, which the lines cross). The wall is one plane, whole;
// the floor one plane, but for the band of it that shares 32 cm regions with the wall (Build::deferSparse: those
// stay at the first level), 0.37 m of its 3 m: its IoU at least 1 − 0.37 / 3 = 0.877, less a little. VCCS, the
// reference, takes the same sparse region (fast::sparsePoints) in a second run at four times its resolutions, joined
// to the first where their points meet: with one voxel size (1.5 cm) the floor was no surface.
TEST(OctreeSupervoxels, ScanLinesFarApartStillMakeOneFloor) {
  core::Rng rng(5);
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::uint32_t> truth;
  for (double y = 0.0; y <= 3.0; y += 0.06)
    for (double x = 0.0; x <= 3.0; x += 0.005)
      pts.emplace_back(float(x), float(y), float(0.002 * rng.normal())), truth.push_back(1);
  for (double y = 0.0; y <= 3.0; y += 0.01)
    for (double z = 0.05; z <= 2.0; z += 0.01)
      pts.emplace_back(float(-0.05 + 0.002 * rng.normal()), float(y), float(z)), truth.push_back(2);
  core::Cloud c = unorganized(std::move(pts));
  for (const auto method : {core::SupervoxelParams::Method::Fast, core::SupervoxelParams::Method::Vccs}) {
    const std::string name(core::toString(method));
    core::DetectParams params;
    params.supervoxels.method = method;
    auto seg = detectSurfaces(c, params);
    ASSERT_TRUE(seg.ok()) << seg.error().message;
    const eval::EvalReport r = eval::evaluate(truth, seg->labels, eval::EvalOptions{0.8, 0.75, 0});
    ASSERT_EQ(r.regions.size(), 2u);
    for (const auto& g : r.regions) {
      std::printf("%s: truth %u: best IoU %.3f\n", name.c_str(), g.label, g.bestIou);
      ASSERT_GT(g.bestMachine, 0u) << name;
      EXPECT_EQ(seg->surfaces[g.bestMachine - 1].type, core::SurfaceType::Plane) << name << ", truth " << g.label;
      EXPECT_GE(g.bestIou, g.label == 1 ? 0.85 : 0.99) << name << ", truth " << g.label;
    }
    // Two surfaces, not one bent over the seam.
    EXPECT_NE(r.regions[0].bestMachine, r.regions[1].bestMachine) << name;
    ASSERT_EQ(seg->stats.cells.size(), 2u) << name << ": both scales reported";
    EXPECT_FLOAT_EQ(seg->stats.cells[1].first, 4.0f * params.supervoxels.seedResolution) << name;
  }
}

TEST(OctreeSupervoxels, SayWhatIsWrong) {
  auto none = makeFastBuilder()->build(unorganized({core::missingPoint(), core::missingPoint()}), {}, core::Progress());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no valid points"), std::string::npos) << none.error().message;
  // 2²¹ subcubes of 2 cm a side: 42 km.
  auto wide = makeFastBuilder()->build(unorganized({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5e4f, 0, 0}}), {}, core::Progress());
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.error().message.find("spans"), std::string::npos) << wide.error().message;
  // Three points in three cells: no supervoxel, which the pipeline reports.
  core::DetectParams fast;
  fast.supervoxels.method = core::SupervoxelParams::Method::Fast;
  auto sparse = detectSurfaces(unorganized({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), fast);
  ASSERT_FALSE(sparse.ok());
  EXPECT_NE(sparse.error().message.find("no supervoxel"), std::string::npos) << sparse.error().message;
  core::Progress cancelled;
  cancelled.cancel();
  auto stopped = makeFastBuilder()->build(scene::asModel(scene::makeBuiltin("room?width=160&height=120")->cloud), {}, cancelled);
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.error().message, "cancelled");
}

}  // namespace
}  // namespace arsurf::segment
