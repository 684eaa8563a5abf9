// End-to-end tests of `arsurf path`: on the full-size built-in room (its floor is known exactly), a path between two
// floor points stays on the floor, goes around a tower put in its way, and an obstacle on the goal gives "no path"
// with exit code 1; on a scan's sparse floor the voxel grows; points off the ground and bad parameters are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "arsurf/core/rng.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, PathStaysOnTheFloorGoesAroundATowerAndSaysNoPath) {
  auto room = arsurf::scene::makeBuiltin("room");
  ASSERT_TRUE(room.ok());
  const arsurf::scene::GroundTruthSurface* floor = nullptr;
  for (const auto& t : room->surfaces)
    if (t.name == "floor") floor = &t;
  ASSERT_NE(floor, nullptr);
  auto readPath = [](const fs::path& p) { return nlohmann::json::parse(readAll(p)); };
  auto point = [](const nlohmann::json& v) {
    return Eigen::Vector3f(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
  };
  const std::vector<std::string> ends = {"path", "builtin:room", "--from", "0.88,0.578,2.03", "--to", "-0.89,-0.015,3.10"};

  const fs::path open = out_ / "open.json";
  auto args = ends;
  args.insert(args.end(), {"--json", open.string()});
  const CliRun r = run(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "path: ")) << r.out;
  const auto j = readPath(open);
  ASSERT_TRUE(j["found"].get<bool>());
  const auto& pts = j["points_m"];
  ASSERT_GE(pts.size(), 2u);
  const Eigen::Vector3f a = point(pts.front()), b = point(pts.back());
  EXPECT_EQ(a, point(j["start_m"]));
  EXPECT_EQ(b, point(j["goal_m"]));
  EXPECT_GE(j["length_m"].get<double>(), double((b - a).norm())) << "never shorter than the straight line";
  for (const auto& p : pts)  // on the floor: within the depth noise there (σ ≤ 2.5 cm at 3.5 m) of its plane
    EXPECT_LT(std::abs(floor->normal.dot(point(p)) + floor->d), 0.03f) << p;

  // A tower of 12 cm radius on the path, a third of the way along: the new path keeps the tower's radius plus the
  // walker's (10 cm) from its axis.
  const Eigen::Vector3f towerAt = point(pts[pts.size() / 3]);
  const fs::path around = out_ / "around.json";
  args = ends;
  args.insert(args.end(), {"--json", around.string(), "--obstacle",
                           std::to_string(towerAt.x()) + "," + std::to_string(towerAt.y()) + "," +
                               std::to_string(towerAt.z()) + ",0.12"});
  ASSERT_EQ(run(args).exitCode, 0);
  const auto k = readPath(around);
  ASSERT_TRUE(k["found"].get<bool>());
  EXPECT_GT(k["length_m"].get<double>(), j["length_m"].get<double>());
  for (const auto& p : k["points_m"]) {
    const Eigen::Vector3f d = point(p) - towerAt;
    const Eigen::Vector3f across = d - d.dot(floor->normal) * floor->normal;
    EXPECT_GE(across.norm(), 0.12f + 0.10f - 1e-3f) << p;
  }

  // A tower standing on the goal: no path, said plainly, with its own exit code (3: `arsurf --help`), and the JSON
  // says so too.
  const fs::path none = out_ / "none.json";
  args = ends;
  args.insert(args.end(), {"--json", none.string(), "--obstacle", "-0.89,-0.015,3.10,0.3"});
  const CliRun blocked = run(args);
  EXPECT_EQ(blocked.exitCode, 3) << "not 1, an error's";
  EXPECT_TRUE(contains(blocked.out, "no path")) << blocked.out;
  EXPECT_FALSE(readPath(none)["found"].get<bool>());
}

// A model that is a laser scan's floor, its scan lines 8 cm apart (a point every 5 mm along them, 2 mm of noise;
// set 13 mm off the 5 cm voxels' rows): at the 5 cm of a depth frame no path crosses it; by default the voxel
// grows until the floor is solid, the command says so, and the JSON gives the voxel used. A voxel the user gives is
// used as given. (NavMap.OnAScanTheVoxelGrowsUntilTheFloorBetweenItsLinesIsSolid tests the choice itself.)
TEST_F(CliTest, PathOnAScansSparseFloorGrowsTheVoxelAndSaysSo) {
  arsurf::core::Rng rng(3);
  arsurf::core::Cloud floor;
  for (int line = 0; line * 8 <= 300; ++line)
    for (int k = 0; k <= 600; ++k)
      floor.positions.emplace_back(0.005f * float(k), 0.013f + 0.08f * float(line), 0.002f * float(rng.normal()));
  floor.width = std::uint32_t(floor.positions.size());
  const fs::path model = in_ / "scan_floor.ply";
  arsurf::core::Segmentation none;  // written unlabelled: a model as a scanner exports it
  none.labels.assign(floor.size(), 0);
  none.curvature.assign(floor.size(), 0.0f);
  ASSERT_TRUE(arsurf::io::writeLabelledPly(model, floor, none).ok());
  const std::vector<std::string> ends = {"path", model.string(), "--from", "0.3,0.3,0", "--to", "2.7,2.7,0"};
  auto args = ends;
  const fs::path grown = out_ / "grown.json";
  args.insert(args.end(), {"--json", grown.string()});
  const CliRun r = run(args);
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  EXPECT_TRUE(contains(r.out, "(grown until the model's floor is solid)")) << r.out;
  const auto j = nlohmann::json::parse(readAll(grown));
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_TRUE(j["parameters"]["voxel_grown"].get<bool>());
  EXPECT_GT(j["parameters"]["voxel_m"].get<double>(), 0.05);
  args = ends;
  args.insert(args.end(), {"--nav-voxel", "0.05"});
  const CliRun given = run(args);
  EXPECT_NE(given.exitCode, 0) << "at 5 cm the floor is holes: " << given.out;
  EXPECT_FALSE(contains(given.out, "grown")) << given.out;
}

TEST_F(CliTest, PathRefusesPointsOffTheGroundAndBadParameters) {
  const CliRun off = run({"path", "builtin:room", "--from", "0,-3,2", "--to", "0.88,0.578,2.03"});
  EXPECT_EQ(off.exitCode, 1);
  EXPECT_TRUE(contains(off.err, "--from 0.00, -3.00, 2.00: no walkable ground within 0.5 m")) << off.err;
  const CliRun slope = run({"path", "builtin:room", "--from", "0,0,2", "--to", "0,0,3", "--max-slope", "95"});
  EXPECT_EQ(slope.exitCode, 2);
  EXPECT_TRUE(contains(slope.err, "max slope must be in [0, 90) degrees, got 95")) << slope.err;
  const CliRun obstacle = run({"path", "builtin:room", "--from", "0,0,2", "--to", "0,0,3", "--obstacle", "1,2,3"});
  EXPECT_EQ(obstacle.exitCode, 1);
  EXPECT_TRUE(contains(obstacle.err, "--obstacle takes x,y,z,r")) << obstacle.err;
}

}  // namespace
