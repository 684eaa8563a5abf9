// The detector on the built-in scenes, whose ground truth is exact: what issue "surface detector" promises a user.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "arsurf/eval/metrics.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf::segment {
namespace {

struct DetectRun {
  scene::BuiltinScene scene;
  core::Segmentation seg;
  eval::EvalReport report;
};

DetectRun detect(const std::string& spec, const core::DetectParams& params = {}) {
  DetectRun r;
  auto s = scene::makeBuiltin(spec);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  if (!s.ok()) return r;
  r.scene = std::move(s).value();
  auto seg = detectSurfaces(r.scene.cloud, params);
  EXPECT_TRUE(seg.ok()) << (seg.ok() ? "" : seg.error().message);
  if (!seg.ok()) return r;
  r.seg = std::move(seg).value();
  r.report = eval::evaluate(r.scene.cloud.labels, r.seg.labels);
  return r;
}

const scene::GroundTruthSurface* find(const scene::BuiltinScene& s, const std::string& name) {
  for (const auto& g : s.surfaces)
    if (g.name == name) return &g;
  return nullptr;
}

const eval::RegionScore* regionOf(const eval::EvalReport& r, std::uint32_t label) {
  for (const auto& g : r.regions)
    if (g.label == label) return &g;
  return nullptr;
}

// The ground-truth regions holding at least 1 % of the valid points: the surfaces a user would call "the surfaces".
std::vector<std::uint32_t> mainRegions(const DetectRun& r) {
  std::vector<std::uint32_t> out;
  const double valid = static_cast<double>(r.scene.cloud.validCount());
  for (const auto& g : r.report.regions)
    if (g.points >= 0.01 * valid) out.push_back(g.label);
  return out;
}

TEST(DetectBuiltin, MainSurfacesAreCorrectDetectionsOnMostRooms) {
  // Issue: at default parameters every ground-truth surface of at least ~1 % of the valid points is a Hoover
  // correct detection at T = 0.8 on most scenes. "Most" = at least 4 of 5 seeds; every scene must get at least
  // all but one of them.
  int perfect = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const DetectRun r = detect("room?seed=" + std::to_string(seed));
    int missed = 0;
    std::string which;
    for (std::uint32_t l : mainRegions(r)) {
      const auto* g = regionOf(r.report, l);
      ASSERT_NE(g, nullptr);
      if (!g->correct) {
        ++missed;
        for (const auto& s : r.scene.surfaces)
          if (s.label == l) which += " " + s.name + "(best IoU " + std::to_string(g->bestIou) + ")";
      }
    }
    EXPECT_LE(missed, 1) << "room seed " << seed << " missed:" << which;
    perfect += missed == 0;
    if (missed) std::cout << "room seed " << seed << " missed:" << which << "\n";
  }
  EXPECT_GE(perfect, 4);
}

TEST(DetectBuiltin, SphereAndCylinderAreOneCurvedSurfaceAtMu02) {
  core::DetectParams p;
  p.growing.mu = 0.2f;
  for (int seed = 1; seed <= 3; ++seed) {
    const DetectRun r = detect("room?seed=" + std::to_string(seed), p);
    for (const char* name : {"sphere", "cylinder"}) {
      const auto* gt = find(r.scene, name);
      ASSERT_NE(gt, nullptr) << name;
      const auto* g = regionOf(r.report, gt->label);
      ASSERT_NE(g, nullptr);
      EXPECT_TRUE(g->correct) << name << " seed " << seed << ": best IoU " << g->bestIou;
      ASSERT_GT(g->bestMachine, 0u);
      EXPECT_EQ(r.seg.surfaces[g->bestMachine - 1].type, core::SurfaceType::Curved) << name << " seed " << seed;
    }
  }
}

// The pieces of a ground-truth surface: how many detected surfaces hold at least 5 % of it, and the largest share.
struct Pieces {
  int count = 0;
  double largest = 0.0;
};
Pieces piecesOf(const DetectRun& r, const std::string& name) {
  const auto* gt = find(r.scene, name);
  std::map<std::uint32_t, int> pieces;
  int total = 0;
  for (std::size_t i = 0; i < r.seg.labels.size(); ++i)
    if (gt && r.scene.cloud.labels[i] == gt->label) {
      ++total;
      if (r.seg.labels[i] != 0) ++pieces[r.seg.labels[i]];
    }
  Pieces p;
  for (auto [label, n] : pieces) {
    p.count += n >= 0.05 * total;
    p.largest = std::max(p.largest, static_cast<double>(n) / std::max(total, 1));
  }
  return p;
}

TEST(DetectBuiltin, AtMuZeroTheSphereSplitsIntoPieces) {
  // μ = 0 is planar detection: the criterion compares with the mean normal of the cluster, so the growth stops
  // about `angle` away from it and the sphere comes out in several pieces; at μ = 0.2 the criterion follows the
  // edge and the largest piece grows. (At the default 60° the largest piece at μ = 0 still holds 70–85 % of the
  // sphere: a cap of ≈ 55° around its mean.)
  for (int seed = 1; seed <= 5; ++seed) {
    core::DetectParams planar, curved;
    planar.growing.mu = 0.0f;
    curved.growing.mu = 0.2f;
    const std::string spec = "room?seed=" + std::to_string(seed);
    const Pieces p0 = piecesOf(detect(spec, planar), "sphere");
    const Pieces p2 = piecesOf(detect(spec, curved), "sphere");
    EXPECT_GE(p0.count, 2) << spec;
    EXPECT_LT(p0.largest, p2.largest) << spec;
  }
}

// Issue "Detector v2": the ball of builtin:room is one curved surface, and the box's faces and the cylinder's cap
// each their own surface, on seeds 1–5 (at μ = 0.2 a ball is what the curved weighting is for).
TEST(DetectBuiltin, TheBallIsOneCurvedSurfaceAndEachFaceItsOwn) {
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string spec = "room?seed=" + std::to_string(seed);
    const DetectRun r = detect(spec);
    const Pieces ball = piecesOf(r, "sphere");
    EXPECT_EQ(ball.count, 1) << spec;
    EXPECT_GE(ball.largest, 0.8) << spec;
    std::map<std::uint32_t, std::string> machineOf;
    for (const char* name : {"box-top", "box-front", "box-side", "cylinder-top", "cylinder", "sphere"}) {
      const auto* gt = find(r.scene, name);
      if (!gt) continue;  // a face the camera does not see on this seed
      const auto* g = regionOf(r.report, gt->label);
      ASSERT_TRUE(g && g->bestMachine > 0) << spec << " " << name;
      const auto [it, fresh] = machineOf.emplace(g->bestMachine, name);
      EXPECT_TRUE(fresh) << spec << ": " << name << " and " << it->second << " are one surface";
    }
  }
}

// Issue "Detector v2": builtin:clutter, a table with books (one on another), a flat box, a plate, a bowl and a can
// seen by the simulated Kinect. On seeds 1–10: at least 90 % of the true surfaces holding 0.5 % of the points or
// more are Hoover correct detections (T = 0.8); the table is a plane every time; each book's top is a plane of its
// own, not the table's and not another book's. Books 1.5–2.8 cm thick at 1–1.4 m are 5–10 σ of the sensor's noise
// off the table.
TEST(DetectBuiltin, OnAClutteredTableTheTableAndEachBookTopAreTheirOwnPlanes) {
  int correct = 0, regions = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string spec = "clutter?seed=" + std::to_string(seed);
    auto s = scene::makeBuiltin(spec);
    ASSERT_TRUE(s.ok()) << s.error().message;
    auto seg = detectSurfaces(s->cloud, {});
    ASSERT_TRUE(seg.ok()) << seg.error().message;
    eval::EvalOptions opt;
    opt.minRegionPoints = static_cast<std::uint32_t>(0.005 * double(s->cloud.validCount()));
    const eval::EvalReport report = eval::evaluate(s->cloud.labels, seg->labels, opt);
    correct += report.hoover.correct;
    regions += report.hoover.groundTruthRegions;
    std::map<std::uint32_t, std::string> planeOf;
    for (const char* name : {"table-top", "book1-top", "book2-top", "book3-top"}) {
      const scene::GroundTruthSurface* gt = nullptr;
      for (const auto& g : s->surfaces)
        if (g.name == name) gt = &g;
      ASSERT_NE(gt, nullptr) << spec << " " << name;
      const eval::EvalReport all = eval::evaluate(s->cloud.labels, seg->labels);
      const auto* g = regionOf(all, gt->label);
      ASSERT_TRUE(g && g->bestMachine > 0) << spec << " " << name;
      EXPECT_EQ(seg->surfaces[g->bestMachine - 1].type, core::SurfaceType::Plane) << spec << " " << name;
      EXPECT_GE(g->bestIou, std::string(name) == "table-top" ? 0.95 : 0.5) << spec << " " << name;
      const auto [it, fresh] = planeOf.emplace(g->bestMachine, name);
      EXPECT_TRUE(fresh) << spec << ": " << name << " is in one plane with " << it->second;
    }
  }
  std::printf("builtin:clutter, seeds 1-10: %d of %d surfaces of 0.5 %% or more are Hoover correct\n", correct,
              regions);
  EXPECT_GE(correct, 0.9 * regions);
}

// Issue "Detector v2": planar recombination joins one plane cut in two by an occluder, not the tops of separate
// objects that stand at one height. builtin:twins: two equal boxes a metre apart and a cylinder as tall; between
// the tops the image shows the floor, behind their plane.
TEST(DetectBuiltin, TopsOfSeparateObjectsAtOneHeightStaySeparate) {
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string spec = "twins?seed=" + std::to_string(seed);
    const DetectRun r = detect(spec);
    std::map<std::uint32_t, std::string> machineOf;
    for (const char* name : {"box1-top", "box2-top"}) {
      const auto* gt = find(r.scene, name);
      ASSERT_NE(gt, nullptr) << name;
      const auto* g = regionOf(r.report, gt->label);
      ASSERT_TRUE(g && g->bestMachine > 0) << spec << " " << name;
      EXPECT_TRUE(g->correct) << spec << " " << name << ": best IoU " << g->bestIou;
      const auto [it, fresh] = machineOf.emplace(g->bestMachine, name);
      EXPECT_TRUE(fresh) << spec << ": " << name << " and " << it->second << " were recombined";
    }
  }
}

TEST(DetectBuiltin, AnOccludedPlaneIsRecombinedIntoOne) {
  // The split wall is seen as disjoint parts; planar recombination joins them into one plane.
  const DetectRun r = detect("occluded");
  const auto* gt = find(r.scene, "wall-split");
  ASSERT_NE(gt, nullptr);
  const auto* g = regionOf(r.report, gt->label);
  ASSERT_NE(g, nullptr);
  EXPECT_TRUE(g->correct) << "best IoU " << g->bestIou;
  EXPECT_GE(r.seg.stats.recombined, 1u);
  ASSERT_GT(g->bestMachine, 0u);
  EXPECT_EQ(r.seg.surfaces[g->bestMachine - 1].type, core::SurfaceType::Plane);

  // Without recombination (merge distance 0) the parts stay apart: the test above depends on it.
  core::DetectParams off;
  off.refine.mergeDistance = 0.0f;
  const DetectRun apart = detect("occluded", off);
  const auto* split = regionOf(apart.report, gt->label);
  ASSERT_NE(split, nullptr);
  EXPECT_FALSE(split->correct);
}

TEST(DetectBuiltin, GrowingWorkDoesNotDependOnMu) {
  // Run time independent of μ, counted rather than timed: the criterion is tested at most twice per adjacency
  // edge whatever μ is (each supervoxel is an edge of its cluster once).
  for (float mu : {0.0f, 0.2f, 0.5f, 1.0f}) {
    core::DetectParams p;
    p.growing.mu = mu;
    const DetectRun r = detect("room?seed=3", p);
    EXPECT_LE(r.seg.stats.criterionTests, 2ull * r.seg.stats.adjacencyEdges) << "mu " << mu;
    EXPECT_GT(r.seg.stats.criterionTests, 0u);
  }
}

TEST(DetectBuiltin, SphereCurvatureIsOneOverRadius) {
  // docs/method.md §5: a sphere of radius r reads ≈ 1/r. Issue: within 25 %.
  for (const char* spec : {"sphere", "sphere?radius=0.35"}) {
    const DetectRun r = detect(spec);
    const auto* gt = find(r.scene, "sphere");
    ASSERT_NE(gt, nullptr);
    const auto* g = regionOf(r.report, gt->label);
    ASSERT_NE(g, nullptr);
    ASSERT_GT(g->bestMachine, 0u);
    const float k = r.seg.surfaces[g->bestMachine - 1].curvature;
    EXPECT_NEAR(k, 1.0f / gt->radius, 0.25f / gt->radius) << spec;
  }
}

TEST(DetectBuiltin, PlanesReadNearZeroCurvatureAndFitTheirGroundTruth) {
  const DetectRun r = detect("room?seed=2");
  for (const char* name : {"floor", "wall-left", "wall-right", "table-top"}) {
    const auto* gt = find(r.scene, name);
    ASSERT_NE(gt, nullptr) << name;
    const auto* g = regionOf(r.report, gt->label);
    ASSERT_TRUE(g && g->bestMachine > 0) << name;
    const core::Surface& s = r.seg.surfaces[g->bestMachine - 1];
    EXPECT_EQ(s.type, core::SurfaceType::Plane) << name;
    // The normal of a least-squares fit to thousands of points: within 2° of the exact plane.
    EXPECT_GT(s.normal.dot(gt->normal), std::cos(2.0 * 3.14159265 / 180.0)) << name;
    // A plane reads 0 up to the noise of its supervoxel normals (docs/method.md §5); a tenth of the room sphere's 1/r.
    EXPECT_LT(s.curvature, 0.5f) << name;
  }
  // The floor faces up.
  const auto* floor = find(r.scene, "floor");
  ASSERT_NE(floor, nullptr);
  const auto* g = regionOf(r.report, floor->label);
  ASSERT_TRUE(g && g->bestMachine > 0);
  EXPECT_EQ(r.seg.surfaces[g->bestMachine - 1].orientation, core::Orientation::HorizontalUp);
}

TEST(DetectBuiltin, SameSeedSameLabels) {
  const DetectRun a = detect("room?seed=4");
  const DetectRun b = detect("room?seed=4");
  EXPECT_EQ(a.seg.labels, b.seg.labels);
  EXPECT_EQ(a.seg.surfaces.size(), b.seg.surfaces.size());
}

}  // namespace
}  // namespace arsurf::segment
