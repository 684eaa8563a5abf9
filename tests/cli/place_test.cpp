// End-to-end tests of `arsurf place` that need no GL: a point off the surface refused, a broken model refused before
// any work, naming the file. Placing and drawing the built-in tower on the room's floor is in place_gl_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace
