// End-to-end tests of `arsurf render` that draw with OpenGL: the picture is written off screen (OSMesa) with no
// display (labelled `render`: cli_render_tests).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "arsurf/io/png.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, RenderWritesAPngOfTheAskedSize) {
  const fs::path png = out_ / "room.png";
  const CliRun r = run({"render", kRoomInput, "--view", "labels,outlines", "--width", "200", "--height", "150",
                        "--out", png.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto img = arsurf::io::readPng(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 200u);
  EXPECT_EQ(img->height, 150u);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4)
    colours.insert(img->rgba[i] | (img->rgba[i + 1] << 8) | (img->rgba[i + 2] << 16));
  EXPECT_GT(colours.size(), 20u) << "a picture of surfaces, not a blank";
  EXPECT_TRUE(contains(r.out, "surfaces")) << r.out;
}

// Screenshot regression for users (app/cli/expect.h): --update writes the golden; the same picture then matches it;
// another detection (μ 0.6, seed 3 merges and splits surfaces, so the legend and colours move) differs, exits 4 and
// leaves the expected picture and the diff beside the actual one; a budget of 100 % lets it through; a golden of
// another size is a mismatch too; a missing golden is an error naming it, and the options are checked.
TEST_F(CliTest, RenderExpectComparesWithAGoldenAndSaysWhereItDiffers) {
  const fs::path png = out_ / "room.png", golden = in_ / "golden.png";
  const std::vector<std::string> draw = {"render", kRoomInput, "--width", "160", "--height", "120", "--out",
                                         png.string(), "--expect", golden.string()};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> args = draw;
    args.insert(args.end(), more.begin(), more.end());
    return run(args);
  };
  const CliRun missing = with({});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(contains(missing.err, golden.string()) && contains(missing.err, "--update")) << missing.err;

  const CliRun update = with({"--update"});
  ASSERT_EQ(update.exitCode, 0) << update.err;
  EXPECT_TRUE(contains(update.out, "updated " + golden.string())) << update.out;
  EXPECT_EQ(readAll(golden), readAll(png));

  const CliRun same = with({});
  EXPECT_EQ(same.exitCode, 0) << same.err;
  EXPECT_TRUE(contains(same.out, "matches " + golden.string() + ": 0 of 19200 pixels")) << same.out;

  const CliRun other = with({"--mu", "0.6", "--seed", "3"});
  EXPECT_EQ(other.exitCode, 4) << other.err;
  EXPECT_TRUE(contains(other.err, "arsurf: mismatch: " + png.string() + " differs from " + golden.string()))
      << other.err;
  EXPECT_EQ(listFolder(out_), (std::set<std::string>{"room.png", "room.expected.png", "room.diff.png"}));
  EXPECT_EQ(readAll(out_ / "room.expected.png"), readAll(golden));
  auto diff = arsurf::io::readPng(out_ / "room.diff.png");
  ASSERT_TRUE(diff.ok());
  std::size_t red = 0;
  for (std::size_t i = 0; i < diff->rgba.size(); i += 4)
    red += diff->rgba[i] == 255 && diff->rgba[i + 1] == 0 && diff->rgba[i + 2] == 0;
  EXPECT_GT(red, 19200u / 500) << "more than the 0.2 % budget of the pixels are marked as failing";
  EXPECT_EQ(with({"--mu", "0.6", "--seed", "3", "--pixel-budget", "100"}).exitCode, 0);

  const CliRun smaller = run({"render", kRoomInput, "--width", "150", "--height", "120", "--out", png.string(),
                              "--expect", golden.string()});
  EXPECT_EQ(smaller.exitCode, 4);
  EXPECT_TRUE(contains(smaller.err, "is 150x120 but")) << smaller.err;

  // A golden that is no picture (a folder, a text file named .png) is an error naming it; nothing else is written.
  fs::remove(out_ / "room.expected.png");
  fs::remove(out_ / "room.diff.png");
  writeFile(in_ / "notes.png", "not a picture");
  for (const fs::path& bad : {in_, in_ / "notes.png"}) {
    const CliRun r = run({"render", kRoomInput, "--width", "160", "--height", "120", "--out", png.string(),
                          "--expect", bad.string()});
    EXPECT_EQ(r.exitCode, 1) << bad;
    EXPECT_TRUE(contains(r.err, "arsurf: error: " + bad.string())) << r.err;
    EXPECT_EQ(listFolder(out_), (std::set<std::string>{"room.png"}));
  }
  EXPECT_EQ(readAll(in_ / "notes.png"), "not a picture");

  EXPECT_EQ(run({"render", kRoomInput, "--out", png.string(), "--update"}).exitCode, 2);
  EXPECT_EQ(with({"--channel-tolerance", "300"}).exitCode, 2);
  EXPECT_EQ(with({"--pixel-budget", "-1"}).exitCode, 2);
  EXPECT_EQ(run({"render", kRoomInput, "--out", png.string(), "--expect", png.string()}).exitCode, 2);
}

}  // namespace
