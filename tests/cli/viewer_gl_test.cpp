// End-to-end tests of `arsurf` with no command (the viewer) that draw with OpenGL, off screen (OSMesa) and without a
// display: a screenshot of the full app, scripted clicks and a shift+drag (labelled `render`: cli_render_tests).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "arsurf/io/png.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, ViewerScreenshotWorksWithoutADisplay) {
  const fs::path png = out_ / "app.png";
  const CliRun r = run({kRoomInput, "--screenshot", png.string(), "--frames", "2", "--width", "640", "--height", "400"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto img = arsurf::io::readPng(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 640u);
  EXPECT_EQ(img->height, 400u);
}

// A scripted click on the floor in the full app: the floor is highlighted (mixed toward white) and every other
// surface dims to 35 % (cloud.vert), so the floor pixel gets lighter and a wall pixel darker than without a click.
// Pixels: the 1280×800 window's scene starts right of the 400-pixel panel; in the sensor's view of the room the
// floor fills the bottom and the right wall the top right.
TEST_F(CliTest, ClickingASurfaceInTheAppHighlightsIt) {
  const fs::path plain = out_ / "plain.png", clicked = out_ / "clicked.png";
  ASSERT_EQ(run({"--screenshot", plain.string(), "--offscreen"}).exitCode, 0);
  const CliRun r = run({"--screenshot", clicked.string(), "--click", "840,700"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto a = arsurf::io::readPng(plain), b = arsurf::io::readPng(clicked);
  ASSERT_TRUE(a.ok() && b.ok());
  auto sum = [](const arsurf::core::Image& img, std::uint32_t x, std::uint32_t y) {
    const std::uint8_t* p = img.pixel(x, y);
    return p[0] + p[1] + p[2];
  };
  EXPECT_GT(sum(b.value(), 840, 700), sum(a.value(), 840, 700) + 20) << "the clicked floor is highlighted";
  EXPECT_LT(sum(b.value(), 1200, 100), sum(a.value(), 1200, 100) / 2) << "the wall is dimmed";
  EXPECT_EQ(run({"--screenshot", clicked.string(), "--click", "840"}).exitCode, 2) << "X,Y or a usage error";
}

// Placing a model by clicking in the app: the tower stands where the floor was clicked, so the pixels just above the
// click (its body, 0.4 m tall at about 2 m: some 100 pixels high here) are the tower's, not the floor's.
TEST_F(CliTest, ClickingTheFloorInPlaceModeStandsTheTowerThere) {
  const fs::path plain = out_ / "plain.png", placed = out_ / "placed.png";
  ASSERT_EQ(run({"--screenshot", plain.string(), "--offscreen"}).exitCode, 0);
  const CliRun r = run({"--screenshot", placed.string(), "--place", "builtin:tower", "--click", "840,700"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto a = arsurf::io::readPng(plain), b = arsurf::io::readPng(placed);
  ASSERT_TRUE(a.ok() && b.ok());
  const std::uint8_t* floor = a->pixel(840, 660);
  const std::uint8_t* tower = b->pixel(840, 660);
  const int diff = std::abs(floor[0] - tower[0]) + std::abs(floor[1] - tower[1]) + std::abs(floor[2] - tower[2]);
  EXPECT_GT(diff, 60) << "the tower hides the floor above the click";
  const std::uint8_t* far = b->pixel(1200, 100);
  const std::uint8_t* farPlain = a->pixel(1200, 100);
  EXPECT_EQ(std::memcmp(far, farPlain, 3), 0) << "the rest of the scene is as it was";
}

// Shift+drag slides the selected model along its surface: after placing at (840, 700) and dragging to
// (1000, 720), the tower is drawn above the new spot and the floor shows again above the old one.
TEST_F(CliTest, ShiftDraggingSlidesThePlacedModelAlongTheFloor) {
  const fs::path plain = out_ / "plain.png", slid = out_ / "slid.png";
  ASSERT_EQ(run({"--screenshot", plain.string(), "--offscreen"}).exitCode, 0);
  const CliRun r = run({"--screenshot", slid.string(), "--place", "builtin:tower", "--click", "840,700",
                        "--shift-drag", "840,700,1000,720"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto a = arsurf::io::readPng(plain), b = arsurf::io::readPng(slid);
  ASSERT_TRUE(a.ok() && b.ok());
  auto differs = [&](std::uint32_t x, std::uint32_t y) {
    const std::uint8_t *p = a->pixel(x, y), *q = b->pixel(x, y);
    return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 60;
  };
  EXPECT_TRUE(differs(1000, 680)) << "the tower stands at the new spot";
  EXPECT_FALSE(differs(840, 660)) << "and no longer at the old one";
  EXPECT_EQ(run({"--screenshot", slid.string(), "--shift-drag", "1,2,3"}).exitCode, 2);
}

// A screenshot of an input that cannot be opened is no picture: the input's error, exit 1, nothing written.
TEST_F(CliTest, AScreenshotOfABadInputIsAnErrorAndWritesNothing) {
  const fs::path png = out_ / "missing.png";
  const CliRun r = run({(out_ / "missing.pcd").string(), "--screenshot", png.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "missing.pcd: no such file")) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

// The app's screenshot takes --expect as render does: the demo drawn twice is the same picture; with another
// input it is a mismatch (exit 4).
TEST_F(CliTest, AppScreenshotExpectMatchesItselfAndNotAnotherScene) {
  const fs::path png = out_ / "app.png", golden = in_ / "app_golden.png";
  const std::vector<std::string> shot = {"--screenshot", png.string(), "--width", "480", "--height", "320",
                                         "--expect", golden.string()};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), shot.begin(), shot.end());
    return run(args);
  };
  ASSERT_EQ(with({"--update"}).exitCode, 0);
  const CliRun same = with({});
  EXPECT_EQ(same.exitCode, 0) << same.err;
  EXPECT_TRUE(contains(same.out, "matches ")) << same.out;
  const CliRun other = with({"builtin:sphere"});
  EXPECT_EQ(other.exitCode, 4) << other.err;
  EXPECT_TRUE(fs::exists(out_ / "app.diff.png"));
}

}  // namespace
