// End-to-end tests of `arsurf place` that need no GL: a point off the surface refused, a broken model refused before
// any work, naming the file. Placing and drawing the built-in tower on the room's floor is in place_gl_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, PlaceRefusesAPointOffTheSurfaceAndABrokenModel) {
  const CliRun off = run({"place", kRoomInput, "--at", "0,-5,3"});
  EXPECT_EQ(off.exitCode, 1);
  EXPECT_TRUE(contains(off.err, "is not on surface")) << off.err;
  const fs::path bad = in_ / "broken.glb";
  writeFile(bad, "glTF\x02\x00\x00\x00 truncated");
  const CliRun broken = run({"place", kRoomInput, bad.string()});
  EXPECT_EQ(broken.exitCode, 1);
  EXPECT_TRUE(contains(broken.err, "broken.glb")) << broken.err;
  const CliRun unknown = run({"place", kRoomInput, "builtin:dragon"});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_TRUE(contains(unknown.err, "tower, walker")) << unknown.err;
}

TEST_F(CliTest, PlaceSnapsToACylindersAxisOnItsTopAndSaysWhenNoAxisMeetsTheSurface) {
  // The room's small plane facing up that a cylinder stands under is its top: placed there with --snap axis, the
  // model goes onto the axis of the detected cylinder (its accuracy against the exact axis is in
  // Placement.SnapAxis…). On the floor no cylinder's axis meets the plane near the point: an error that says so.
  const CliRun detect = run({"detect", kRoomInput, "--json", "-"});
  ASSERT_EQ(detect.exitCode, 0) << detect.err;
  const auto doc = nlohmann::json::parse(detect.out);
  int top = 0, cylinder = 0;
  for (const auto& s : doc["surfaces"]) {
    if (s.contains("primitive") && s["primitive"]["shape"] == "cylinder") cylinder = s["id"];
    if (s["orientation"] == "horizontal-up" && s["points"].get<int>() < 3000) top = s["id"];
  }
  ASSERT_GT(top, 0);
  ASSERT_GT(cylinder, 0);
  const CliRun on = run({"place", kRoomInput, "--surface", std::to_string(top), "--snap", "axis", "--json", "-"});
  ASSERT_EQ(on.exitCode, 0) << on.err;
  const auto placed = nlohmann::json::parse(on.out);
  EXPECT_EQ(placed["snapped_to"], cylinder);
  const CliRun floor = run({"place", kRoomInput, "--snap", "axis"});
  EXPECT_EQ(floor.exitCode, 1);
  EXPECT_TRUE(contains(floor.err, "--snap axis: no cylinder's axis meets surface #1")) << floor.err;
  const CliRun bad = run({"place", kRoomInput, "--snap", "centre"});
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
}

TEST_F(CliTest, PlaceUprightRefusesWhatContradictsItAndALevelSurfaceAndWritesNothing) {
  // --yaw and --snap axis each set the pose --upright sets: usage errors (exit 2) before any work. On the floor
  // (the default surface) there is no wall to stand against: exit 1 naming the surface. None writes an output.
  const fs::path glb = out_ / "scene.glb", json = out_ / "placed.json";
  const std::vector<std::string> outputs = {"--out", glb.string(), "--json", json.string()};
  const auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), outputs.begin(), outputs.end());
    return run(args);
  };
  const CliRun yaw = with({"place", kRoomInput, "--upright", "--yaw", "30"});
  EXPECT_EQ(yaw.exitCode, 2) << yaw.err;
  EXPECT_TRUE(contains(yaw.err, "--yaw")) << yaw.err;
  const CliRun snap = with({"place", kRoomInput, "--upright", "--snap", "axis"});
  EXPECT_EQ(snap.exitCode, 2) << snap.err;
  EXPECT_TRUE(contains(snap.err, "--snap axis")) << snap.err;
  const CliRun floor = with({"place", kRoomInput, "--upright"});
  EXPECT_EQ(floor.exitCode, 1) << floor.err;
  EXPECT_TRUE(contains(floor.err, "--upright: surface #1")) << floor.err;
  EXPECT_TRUE(contains(floor.err, "no wall to stand against")) << floor.err;
  EXPECT_TRUE(listFolder(out_).empty()) << "nothing written, no temporary left";
}

}  // namespace
