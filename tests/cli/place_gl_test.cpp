// End-to-end tests of `arsurf place` that draw with OpenGL (off screen, OSMesa): the built-in tower on the room's
// floor (its largest surface facing up), exported, combined, reprojected and drawn (labelled `render`:
// cli_render_tests).
#include <gtest/gtest.h>

#include <filesystem>

#include "arsurf/io/cloud_io.h"
#include "arsurf/io/gltf.h"
#include "arsurf/io/png.h"
#include "arsurf/scene/builtin.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, PlaceStandsTheTowerOnTheFloorAndDrawsIt) {
  const fs::path png = out_ / "placed.png";
  const fs::path glb = out_ / "scene.glb";
  const CliRun r = run({"place", kRoomInput, "--screenshot", png.string(), "--width", "320", "--height", "240",
                        "--out", glb.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto scene = arsurf::io::readGltf(glb);  // the exported scene's model comes back (the cloud is a point primitive)
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FALSE(scene->parts.empty());

  // Combining adds the model's samples to the real points; reprojecting keeps the points and recolours some.
  const fs::path combined = out_ / "combined.ply", reprojected = out_ / "reprojected.pcd";
  ASSERT_EQ(run({"place", kRoomInput, "--cloud-out", combined.string(), "--mode", "combine"}).exitCode, 0);
  ASSERT_EQ(run({"place", kRoomInput, "--cloud-out", reprojected.string(), "--mode", "reproject"}).exitCode, 0);
  auto room = arsurf::scene::makeBuiltin(kRoomSpec);
  ASSERT_TRUE(room.ok());
  auto c = arsurf::io::readCloud(combined);
  auto rp = arsurf::io::readCloud(reprojected);
  ASSERT_TRUE(c.ok() && rp.ok());
  EXPECT_GT(c->size(), room->cloud.validCount());
  EXPECT_EQ(rp->size(), room->cloud.size());
  EXPECT_EQ(rp->width, room->cloud.width) << "reprojection keeps the layout";
  EXPECT_TRUE(contains(r.out, "horizontal-up")) << r.out;
  EXPECT_TRUE(contains(r.out, "RANSAC inliers")) << r.out;
  auto img = arsurf::io::readPng(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 320u);
}

}  // namespace
