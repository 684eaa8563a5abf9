// End-to-end tests of `arsurf render` that draw with OpenGL: the picture is written off screen (OSMesa) with no
// display (labelled `render`: cli_render_tests).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <set>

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

}  // namespace
