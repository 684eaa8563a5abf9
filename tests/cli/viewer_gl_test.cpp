// End-to-end tests of `arsurf` with no command (the viewer) that draw with OpenGL, off screen (OSMesa) and without a
// display: a screenshot of the full app, scripted clicks and a shift+drag (labelled `render`: cli_render_tests).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "arsurf/io/cloud_io.h"
#include "arsurf/io/png.h"
#include "arsurf/scene/builtin.h"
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

// The keys and the double-click the Help lists, as scripted input (--keys, --double-click) types them: + and −
// change the points by 25 % a press (three presses: × or ÷ 1.25³ = 1.953125), within 1..16 px; a double-click
// makes the point under the mouse the orbit's pivot, the eye staying where it was; P writes the view as the next
// free arsurf-shot-N.png.
class ViewerKeys : public CliTest {
 protected:
  // The viewer run in out_, where relative names go.
  CliRun inOut(std::vector<std::string> args) {
    arsurf::test::RunOptions o;
    o.cwd = out_;
    args.insert(args.begin(), kRoomInput);
    args.insert(args.end(), {"--width", "960", "--height", "600"});
    return arsurf::test::runArsurf(args, log_, o);
  }
};

TEST_F(ViewerKeys, PointSizeKeysDoubleClickPivotAndScreenshotKey) {
  // The points' size the run ended with ("points X px"); the sensor's view starts at the size that closes the image.
  auto pointSize = [](const CliRun& r) {
    const std::size_t at = r.out.find("points ");
    float px = 0;
    return at != std::string::npos && std::sscanf(r.out.c_str() + at, "points %f px", &px) == 1 ? px : -1.0f;
  };
  const float start = pointSize(inOut({"--screenshot", (out_ / "a.png").string()}));
  ASSERT_GT(start, 0.0f);
  const CliRun bigger = inOut({"--screenshot", (out_ / "a.png").string(), "--keys", "+++"});
  ASSERT_EQ(bigger.exitCode, 0) << bigger.err;
  // The line prints 3 significant digits: within 0.5 % of the size.
  const float big = std::min(16.0f, start * 1.953125f), small = std::max(1.0f, start / 1.953125f);
  EXPECT_NEAR(pointSize(bigger), big, 0.005f * big) << bigger.out;
  const CliRun smaller = inOut({"--screenshot", (out_ / "a.png").string(), "--keys", "---"});
  EXPECT_NEAR(pointSize(smaller), small, 0.005f * small) << smaller.out;

  // The middle of the scene region (right of the 400-pixel panel), low: the floor of the room.
  const CliRun pivot = inOut({"--screenshot", (out_ / "a.png").string(), "--double-click", "680,520"});
  ASSERT_EQ(pivot.exitCode, 0) << pivot.err;
  const std::size_t at = pivot.out.find("target=");
  ASSERT_NE(at, std::string::npos) << pivot.out;
  float x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(pivot.out.c_str() + at, "target=%f,%f,%f", &x, &y, &z), 3) << pivot.out;
  EXPECT_TRUE(contains(pivot.out, "camera eye=0,0,0;")) << "the eye stays: " << pivot.out;
  auto room = arsurf::scene::makeBuiltin(kRoomSpec);
  ASSERT_TRUE(room.ok());
  float nearest = 1e9f;
  for (std::size_t i = 0; i < room->cloud.size(); ++i)
    if (room->cloud.isValid(i))
      nearest = std::min(nearest, (room->cloud.positions[i] - Eigen::Vector3f(x, y, z)).norm());
  EXPECT_LT(nearest, 1e-4f) << "the pivot is a point of the cloud, the one double-clicked";

  ASSERT_EQ(inOut({"--screenshot", (out_ / "a.png").string(), "--keys", "pp"}).exitCode, 0);
  EXPECT_TRUE(fs::is_regular_file(out_ / "arsurf-shot-1.png"));
  EXPECT_TRUE(fs::is_regular_file(out_ / "arsurf-shot-2.png")) << "the second never replaces the first";
}

// Ctrl+S opens the export dialog on the working folder with its name box ready: a name typed and Enter write that
// file in the format its extension names. A file that is there already is not replaced: the viewer asks first,
// and the file stays as it was. Ctrl+O opens a file the same way.
TEST_F(ViewerKeys, CtrlSExportsToTheNamedFileAskingBeforeReplacingAndCtrlOOpens) {
  const CliRun saved = inOut({"--screenshot", (out_ / "a.png").string(), "--keys", "^Sroom.ply\\n"});
  ASSERT_EQ(saved.exitCode, 0) << saved.err;
  auto back = arsurf::io::readCloud(out_ / "room.ply");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->hasLabels());

  writeFile(out_ / "mine.glb", "the user's own file");
  ASSERT_EQ(inOut({"--screenshot", (out_ / "a.png").string(), "--keys", "^Smine.glb\\n"}).exitCode, 0);
  EXPECT_EQ(readAll(out_ / "mine.glb"), "the user's own file");

  const CliRun opened = inOut({"--screenshot", (out_ / "a.png").string(), "--keys", "^Oroom.ply\\n"});
  ASSERT_EQ(opened.exitCode, 0) << opened.err;
  EXPECT_TRUE(contains(opened.out, "showing " + (out_ / "room.ply").string() + ";")) << opened.out;
}

}  // namespace
