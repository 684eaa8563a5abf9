// Hostile inputs whose runs draw with OpenGL (off screen, OSMesa): outputs written all or nothing when a
// screenshot cannot be written — a folder that does not exist, /dev/full after the .glb was made (labelled
// `render`: hostile_render_tests). The rest of the hostile inputs are in hostile_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "hostile_fixture.h"

using namespace arsurf::test::hostile;  // Hostile, kRoom, expectRefused, ... (hostile_fixture.h)

namespace {

// ---- Outputs: all or nothing -------------------------------------------------------------------------------------

TEST_F(Hostile, OutputsAreWrittenAllOrNothing) {
  const fs::path ply = out_ / "out.ply", glb = out_ / "scene.glb", json = out_ / "path.json";
  fs::create_directory(out_ / "folder.json");
  // An output that is a folder: refused before any work, and the other output not written.
  expectRefused(run({"detect", kRoom, "-o", ply.string(), "--json", (out_ / "folder.json").string()}), 1,
                {"folder.json", "directory"});
  // An output in a folder that does not exist.
  expectRefused(run({"place", kRoom, "--out", glb.string(), "--screenshot", (out_ / "no" / "s.png").string()}), 1,
                {"does not exist"});
  // A screenshot that fails as it is written (/dev/full: every write is ENOSPC), after the .glb was made.
  expectRefused(run({"place", kRoom, "--out", glb.string(), "--screenshot", "/dev/full"}), 1, {"/dev/full"});
  expectRefused(run({"path", "builtin:room", "--from", "0.88,0.578,2.03", "--to", "-0.89,-0.015,3.10", "--json",
                     json.string(), "--screenshot", "/dev/full"}),
                1, {"/dev/full"});
  // A live report that cannot be written stops the run before anything is recorded.
  expectRefused(run({"live", kRoom, "--headless", "--frames", "2", "--record", (out_ / "rec").string(), "--json",
                     (out_ / "folder.json").string()}),
                1, {"directory"});
  EXPECT_EQ(listFolder(out_), std::set<std::string>{"folder.json"}) << "no output, no temporary file, no recording";
}

}  // namespace
