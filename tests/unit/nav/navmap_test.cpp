// The walkable map on synthetic scenes whose geometry is exact (nav_fixtures.h: a floor at z = 0, up = +z), and on
// the built-in room with the real detector: where an agent of the given height and radius may stand, and how the
// ground is joined.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "arsurf/nav/navigation.h"
#include "arsurf/nav/navmap.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "nav_fixtures.h"

namespace arsurf::nav {
namespace {

// A 3 × 2 m floor, 1 cm spacing, σ = 2 mm, with a 40 cm cube at (1.3..1.7, 0.8..1.2) and a 1 m wall along y = 2.
core::Cloud floorWithBoxAndWall() {
  core::Rng rng(7);
  core::Cloud c;
  test::addRect(c, Eigen::Vector3f::Zero(), {3, 0, 0}, {0, 2, 0}, 0.01f, 0.002f, rng);
  std::erase_if(c.positions, [](const Eigen::Vector3f& p) {  // no floor is seen inside the box
    return p.x() > 1.3f && p.x() < 1.7f && p.y() > 0.8f && p.y() < 1.2f;
  });
  test::addBox(c, {1.3f, 0.8f, 0.0f}, {1.7f, 1.2f, 0.4f}, 0.01f, 0.002f, rng);
  test::addRect(c, Eigen::Vector3f(0, 2, 0), {3, 0, 0}, {0, 0, 1}, 0.01f, 0.002f, rng);
  c.up = Eigen::Vector3f::UnitZ();
  return c;
}

// Horizontal distance from p to the box's footprint (0 inside).
float toBox(const Eigen::Vector3f& p) {
  const float dx = std::max({1.3f - p.x(), 0.0f, p.x() - 1.7f}), dy = std::max({0.8f - p.y(), 0.0f, p.y() - 1.2f});
  return std::hypot(dx, dy);
}

TEST(NavMap, KeepsTheAgentsRadiusFromTheBoxAndTheWallAndCoversTheFreeFloor) {
  const core::Cloud c = floorWithBoxAndWall();
  NavParams p;  // 5 cm voxels, 30°, agent 0.30 m tall, 0.10 m radius, 5 cm steps
  auto map = buildNavMap(c, nullptr, p);
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->up.source, "the cloud's own");
  std::size_t floorNodes = 0, boxTop = 0;
  // A node's position is the mean of its voxel's points, up to half a voxel diagonal (3.5 cm) from the voxel's
  // centre; the footprint test works on voxel centres. So the clearance holds to within that.
  const float slack = 0.5f * std::sqrt(2.0f) * p.voxelM;
  for (const Eigen::Vector3f& x : map->graph.position) {
    if (x.z() > 0.3f) {
      ++boxTop;
      EXPECT_NEAR(x.z(), 0.4f, 0.01f);
      continue;
    }
    ++floorNodes;
    EXPECT_NEAR(x.z(), 0.0f, 0.01f);
    EXPECT_GE(toBox(x), p.agentRadiusM - slack) << x.transpose();
    EXPECT_LE(x.y(), 2.0f - p.agentRadiusM + slack) << "clear of the wall: " << x.transpose();
  }
  // The free floor: 3 × 2 m less the box grown by the radius and the strip along the wall (and the 10 cm the
  // footprint needs at the open edges, where the floor ends).
  const float free = (3.0f - 2 * p.agentRadiusM) * (2.0f - 2 * p.agentRadiusM) -
                     (0.4f + 2 * p.agentRadiusM) * (0.4f + 2 * p.agentRadiusM);
  const float covered = float(floorNodes) * p.voxelM * p.voxelM;
  std::printf("floor nodes %zu (%.2f m² of %.2f m² free), box-top nodes %zu\n", floorNodes, double(covered),
              double(free), boxTop);
  EXPECT_GT(covered, 0.85f * free);
  EXPECT_LT(covered, 1.15f * free);
  EXPECT_GT(boxTop, 0u) << "the cube's top is ground too, 40 cm up";
  // The box top is not joined to the floor: 40 cm is far more than a step.
  for (std::uint32_t n = 0; n < map->graph.nodes(); ++n)
    for (const Edge& e : map->graph.neighbours(n))
      EXPECT_LT(std::abs(map->graph.position[n].z() - map->graph.position[e.to].z()), p.stepHeightM + 0.5f * p.voxelM);
}

TEST(NavMap, NeedsHeadroomForTheAgentsHeight) {
  core::Rng rng(8);
  core::Cloud c;
  test::addRect(c, Eigen::Vector3f::Zero(), {2, 0, 0}, {0, 1, 0}, 0.01f, 0.002f, rng);
  test::addRect(c, Eigen::Vector3f(0.8f, 0.2f, 0.2f), {0.4f, 0, 0}, {0, 0.6f, 0}, 0.01f, 0.002f, rng);  // a shelf 20 cm up
  c.up = Eigen::Vector3f::UnitZ();
  auto under = [&](float agentHeight) {
    NavParams p;
    p.agentHeightM = agentHeight;
    auto map = buildNavMap(c, nullptr, p);
    EXPECT_TRUE(map.ok());
    std::size_t n = 0;
    for (const auto& x : map->graph.position)
      n += (x.z() < 0.1f && x.x() > 0.9f && x.x() < 1.1f && x.y() > 0.3f && x.y() < 0.7f) ? 1 : 0;
    return n;
  };
  EXPECT_EQ(under(0.30f), 0u) << "a 30 cm agent does not fit under a 20 cm shelf";
  EXPECT_GT(under(0.15f), 10u) << "a 15 cm one does";
}

TEST(NavMap, StepsUpToTheStepHeightAndNoHigherAndSlopesUpToTheMaxSlope) {
  auto connected = [](const core::Cloud& c, const NavParams& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    auto map = buildNavMap(c, nullptr, p);
    EXPECT_TRUE(map.ok());
    const auto s = map->nearestNode(a, 0.1f), t = map->nearestNode(b, 0.1f);
    EXPECT_TRUE(s && t);
    return s && t && aStar(map->graph, *s, *t).has_value();
  };
  for (const float rise : {0.04f, 0.20f}) {  // a platform beside the floor, 4 cm or 20 cm up
    core::Rng rng(9);
    core::Cloud c;
    test::addRect(c, Eigen::Vector3f::Zero(), {1, 0, 0}, {0, 1, 0}, 0.01f, 0.002f, rng);
    test::addRect(c, Eigen::Vector3f(1, 0, rise), {1, 0, 0}, {0, 1, 0}, 0.01f, 0.002f, rng);
    test::addRect(c, Eigen::Vector3f(1, 0, 0), {0, 1, 0}, {0, 0, rise}, 0.01f, 0.002f, rng);  // its side
    c.up = Eigen::Vector3f::UnitZ();
    EXPECT_EQ(connected(c, NavParams{}, {0.5f, 0.5f, 0}, {1.5f, 0.5f, rise}), rise <= 0.05f) << rise;
  }
  for (const float slopeDeg : {20.0f, 40.0f}) {  // a ramp from the floor up to a landing
    core::Rng rng(10);
    core::Cloud c;
    const float t = std::tan(slopeDeg * 3.14159265f / 180.0f);
    test::addRect(c, Eigen::Vector3f::Zero(), {1, 0, 0}, {0, 1, 0}, 0.01f, 0.002f, rng);
    test::addRect(c, Eigen::Vector3f(1, 0, 0), {1, 0, t}, {0, 1, 0}, 0.01f, 0.002f, rng);
    test::addRect(c, Eigen::Vector3f(2, 0, t), {1, 0, 0}, {0, 1, 0}, 0.01f, 0.002f, rng);
    c.up = Eigen::Vector3f::UnitZ();
    EXPECT_EQ(connected(c, NavParams{}, {0.5f, 0.5f, 0}, {2.5f, 0.5f, t}), slopeDeg <= 30.0f) << slopeDeg;
  }
}

TEST(NavMap, UpComesFromTheFloorTheCloudOrTheSensorAndCanBeGiven) {
  core::Cloud c;
  c.positions = {{0, 0, 1}};
  c.width = 1;
  NavParams p;
  EXPECT_EQ(chooseUp(c, nullptr, p).source, "the sensor's -y");
  EXPECT_EQ(chooseUp(c, nullptr, p).direction, -Eigen::Vector3f::UnitY());
  c.up = Eigen::Vector3f(0, 0, 2);
  EXPECT_EQ(chooseUp(c, nullptr, p).direction, Eigen::Vector3f::UnitZ());
  core::Segmentation seg;
  seg.surfaces.resize(3);
  for (std::uint32_t k = 0; k < 3; ++k) seg.surfaces[k].id = k + 1;
  seg.surfaces[0].orientation = core::Orientation::Vertical, seg.surfaces[0].pointCount = 900;
  seg.surfaces[1].orientation = core::Orientation::HorizontalUp, seg.surfaces[1].pointCount = 500;
  seg.surfaces[1].normal = Eigen::Vector3f(0, -0.8f, -0.6f);
  seg.surfaces[2].orientation = core::Orientation::HorizontalUp, seg.surfaces[2].pointCount = 100;
  const Up u = chooseUp(c, &seg, p);
  EXPECT_EQ(u.source, "floor (surface #2)") << "the largest horizontal-up plane";
  EXPECT_TRUE(u.direction.isApprox(Eigen::Vector3f(0, -0.8f, -0.6f)));
  p.up = Eigen::Vector3f(1, 0, 0);
  EXPECT_EQ(chooseUp(c, &seg, p).source, "given");
}

TEST(NavMap, RefusesParametersOutOfRangeNamingThem) {
  auto message = [](auto change) {
    NavParams p;
    change(p);
    const auto st = validate(p);
    return st ? std::string() : st.error().message;
  };
  EXPECT_EQ(message([](NavParams&) {}), "");
  EXPECT_NE(message([](NavParams& p) { p.voxelM = 0; }).find("voxel size"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.voxelM = std::nanf(""); }).find("voxel size"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.maxSlopeDeg = 95; }).find("max slope must be in [0, 90) degrees, got 95"),
            std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.agentHeightM = -1; }).find("agent height"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.agentRadiusM = std::nanf(""); }).find("agent radius"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.stepHeightM = -0.1f; }).find("step height"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.supportRatio = 0; }).find("support ratio"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.hough.minPoints = 2; }).find("Hough min points"), std::string::npos);
  EXPECT_NE(message([](NavParams& p) { p.up = Eigen::Vector3f::Zero(); }).find("up"), std::string::npos);
  core::Cloud empty;
  EXPECT_FALSE(buildNavMap(empty, nullptr, NavParams{}).ok());
}

// A viewer cancels a build when a newer scene arrives: cancelled at the normals' first progress report (1,024
// voxels in, of about 3,500), the build stops there — no further normals report, no later stage — with
// "cancelled".
TEST(NavMap, ACancelledBuildStopsInTheNormals) {
  const core::Cloud c = floorWithBoxAndWall();
  std::vector<std::pair<std::string, float>> reports;
  core::Progress* self = nullptr;
  core::Progress progress([&](std::string_view stage, float fraction) {
    reports.emplace_back(stage, fraction);
    if (stage == "normals" && fraction > 0.0f) self->cancel();
  });
  self = &progress;
  auto map = buildNavMap(c, nullptr, NavParams{}, &progress);
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().message, "cancelled");
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().first, "normals");
  EXPECT_GT(reports.back().second, 0.0f);
  EXPECT_LT(reports.back().second, 0.5f) << "the normals stopped at the first report after the cancel";
}

// The built-in room (a simulated Kinect, its depth noise growing with z²) through the real detector: "up" comes from
// the detected floor, within 2° of the scene's true up, and the walkable ground is the floor — each walkable voxel
// knows its surface.
TEST(NavMap, OnTheBuiltinRoomTheGroundIsTheDetectedFloor) {
  auto s = scene::makeBuiltin("room");
  ASSERT_TRUE(s.ok());
  auto seg = segment::detectSurfaces(s->cloud, core::DetectParams{});
  ASSERT_TRUE(seg.ok());
  auto map = buildNavMap(s->cloud, &seg.value(), NavParams{});
  ASSERT_TRUE(map.ok()) << map.error().message;
  ASSERT_EQ(map->up.source.rfind("floor (surface #", 0), 0u) << map->up.source;
  EXPECT_EQ(map->params.voxelM, 0.05f) << "a frame's voxel is the one given (NavParams::adaptVoxel: models only)";
  const float upError = std::acos(std::min(1.0f, map->up.direction.dot(*s->cloud.up))) * 57.29578f;
  EXPECT_LT(upError, 2.0f);
  const std::uint32_t floor = static_cast<std::uint32_t>(std::stoul(map->up.source.substr(16)));
  std::size_t onFloor = 0, facingUp = 0;
  std::map<std::uint32_t, std::size_t> bySurface;
  for (std::uint32_t v : map->nodeVoxel) {
    const std::uint32_t id = map->surface[v];
    ++bySurface[id];
    onFloor += id == floor ? 1 : 0;
    facingUp += id && seg->surfaces[id - 1].orientation == core::Orientation::HorizontalUp ? 1 : 0;
  }
  std::printf("room: %zu walkable voxels, %.1f %% on the floor (surface #%u), %.1f %% on horizontal-up surfaces, up "
              "%.2f° off\n", map->graph.nodes(), 100.0 * double(onFloor) / double(map->graph.nodes()), floor,
              100.0 * double(facingUp) / double(map->graph.nodes()), double(upError));
  for (const auto& [id, n] : bySurface)
    std::printf("  surface #%u (%s): %zu\n", id, id ? std::string(core::toString(seg->surfaces[id - 1].orientation)).c_str() : "none", n);
  EXPECT_GT(map->graph.nodes(), 1000u);
  EXPECT_GT(double(onFloor), 0.6 * double(map->graph.nodes())) << "the floor is most of the ground";
  EXPECT_GT(double(facingUp), 0.98 * double(map->graph.nodes())) << "the rest is the table and the box tops";
}

// A laser scan's floor a few metres out: scan lines 8 cm apart, a point every 5 mm along them (the detector's octree
// takes such a floor in 32 cm cells whose 8 cm subcubes the lines cross: OctreeSupervoxels.ScanLinesFarApart...).
// At 5 cm voxels about one row in three falls between two lines: holes beyond what the agent's footprint tolerates
// (1 − supportRatio = 25 %), and rows of them that cut the walkable graph. On a model (no sensor) the voxel grows,
// by √2 at a time, until the floor is solid (groundVoxel): at 7.1 cm one row in about nine still falls between two
// lines, at 10 cm none does. The floor is then walkable from corner to corner; a voxel the user gives is kept. (The
// lines are set 13 mm off the voxels' boundaries: where one lay on a boundary, rows 16 and 24, its two halves' rows
// held no walkable voxel, a case this test does not study.)
TEST(NavMap, OnAScanTheVoxelGrowsUntilTheFloorBetweenItsLinesIsSolid) {
  core::Rng rng(3);
  core::Cloud c;
  for (int line = 0; line * 8 <= 300; ++line)
    for (int k = 0; k <= 600; ++k)
      c.positions.emplace_back(0.005f * float(k), 0.013f + 0.08f * float(line), 0.002f * float(rng.normal()));
  c.width = std::uint32_t(c.positions.size());
  c.up = Eigen::Vector3f::UnitZ();
  auto seg = segment::detectSurfaces(c, core::DetectParams{});
  ASSERT_TRUE(seg.ok()) << seg.error().message;
  ASSERT_FALSE(seg->surfaces.empty());
  ASSERT_EQ(seg->surfaces[0].orientation, core::Orientation::HorizontalUp) << "the floor is found";
  auto map = buildNavMap(c, &seg.value(), NavParams{});
  ASSERT_TRUE(map.ok()) << map.error().message;
  std::printf("scan lines 8 cm apart: voxel %.1f mm, %zu walkable\n", 1000.0 * double(map->params.voxelM),
              map->graph.nodes());
  EXPECT_NEAR(map->params.voxelM, 0.1f, 1e-4f);
  const auto a = map->nearestNode({0.3f, 0.3f, 0}, 0.3f), b = map->nearestNode({2.7f, 2.7f, 0}, 0.3f);
  ASSERT_TRUE(a && b) << "walkable near both corners";
  EXPECT_TRUE(aStar(map->graph, *a, *b).has_value()) << "and joined";

  NavParams given;
  given.adaptVoxel = false;
  auto fine = buildNavMap(c, &seg.value(), given);
  ASSERT_TRUE(fine.ok());
  EXPECT_EQ(fine->params.voxelM, 0.05f);
  EXPECT_LT(fine->graph.nodes(), map->graph.nodes() / 10) << "5 cm voxels leave the floor in holes";

  // A floor sampled every centimetre is solid at 5 cm: the voxel stays.
  const core::Cloud dense = floorWithBoxAndWall();
  auto denseSeg = segment::detectSurfaces(dense, core::DetectParams{});
  ASSERT_TRUE(denseSeg.ok());
  auto denseMap = buildNavMap(dense, &denseSeg.value(), NavParams{});
  ASSERT_TRUE(denseMap.ok());
  EXPECT_EQ(denseMap->params.voxelM, 0.05f);
}

}  // namespace
}  // namespace arsurf::nav
