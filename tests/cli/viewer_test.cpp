// End-to-end tests of `arsurf` with no command (the viewer) that need no GL: without a display it says how to run
// headless, and its options out of range are usage errors. The ones that draw (--screenshot, --click,
// --shift-drag) are in viewer_gl_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

// Without a command arsurf is the viewer; without a display it says how to run it headless.
TEST_F(CliTest, NoCommandWithoutADisplaySaysHowToRunHeadless) {
  const CliRun r = run({});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "xvfb-run")) << r.err;
  EXPECT_TRUE(contains(r.err, "--screenshot")) << r.err;
}

TEST_F(CliTest, ViewerOptionsOutOfRangeAreUsageErrors) {
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--frames", "0"}).exitCode, 2);
  EXPECT_EQ(run({"--offscreen"}).exitCode, 2);
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--width", "10"}).exitCode, 2);
  // The scripted input: keys past 256, a double-click that is no X,Y, either without a screenshot.
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--keys", std::string(300, '+')}).exitCode, 2);
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--double-click", "nan,1"}).exitCode, 2);
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--double-click", "12"}).exitCode, 2);
  EXPECT_EQ(run({"--keys", "p"}).exitCode, 2);
  EXPECT_EQ(run({"--expect", (out_ / "g.png").string()}).exitCode, 2);
  EXPECT_FALSE(fs::exists(out_ / "a.png"));
}

// A command one or two letters off is a usage error naming the command meant, not an input the viewer cannot open;
// a word that could be an input (a path, a file that is there) is still one.
TEST_F(CliTest, AMistypedCommandIsAUsageErrorNamingTheNearestCommand) {
  const CliRun r = run({"detcet", "x.pcd"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "'detcet' is not a command; did you mean 'detect'?")) << r.err;
  EXPECT_TRUE(contains(run({"plcae"}).err, "did you mean 'place'?"));
  EXPECT_TRUE(contains(run({"--help"}).out, "Exit codes: 0 done, 1 error, 2 usage error, 3 no path"));
  writeFile(out_ / "detcet", "not a cloud");
  const CliRun file = run({(out_ / "detcet").string(), "--screenshot", (out_ / "a.png").string(), "--offscreen"});
  EXPECT_FALSE(contains(file.err, "not a command")) << "a path is an input: " << file.err;
}

}  // namespace
