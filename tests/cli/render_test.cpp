// End-to-end tests of `arsurf render` that need no GL: bad views and cameras are usage errors (exit 2) that write
// nothing. The picture itself (drawn off screen) is tested in render_gl_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, RenderRefusesAnUnknownViewAndABadCamera) {
  const fs::path png = out_ / "x.png";
  const CliRun view = run({"render", kRoomInput, "--view", "labels,wireframe", "--out", png.string()});
  EXPECT_EQ(view.exitCode, 2);
  EXPECT_TRUE(contains(view.err, "wireframe")) << view.err;
  const CliRun camera = run({"render", kRoomInput, "--camera", "eye=1,2;target=0,0,1", "--out", png.string()});
  EXPECT_EQ(camera.exitCode, 2);
  EXPECT_TRUE(contains(camera.err, "eye")) << camera.err;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
