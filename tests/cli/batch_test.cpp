// End-to-end tests of `arsurf detect` on many inputs (app/commands.h, runDetectBatch): files, built-in scenes and
// folders of clouds, each input's outputs in --out-dir, a bad input said and passed over, the exit code 1 when any
// failed, and outputs that would overwrite each other refused before any work.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, runArsurf, ... (cli_fixture.h)

namespace {

// The surfaces one input's JSON lists.
std::size_t surfacesIn(const fs::path& json) {
  const auto j = nlohmann::json::parse(readAll(json), nullptr, false);
  return j.is_discarded() ? 0 : j["surfaces"].size();
}

TEST_F(CliTest, ABatchWritesEveryInputsOutputsGoesOnPastABadOneAndExitsOne) {
  // A folder: two clouds arsurf wrote, a broken PCD and a file that is not a cloud; and a built-in scene besides.
  const fs::path scans = in_ / "scans";
  fs::create_directories(scans);
  ASSERT_EQ(run({"detect", kRoomInput, "-o", (scans / "room.pcd").string()}).exitCode, 0);
  ASSERT_EQ(run({"detect", "builtin:sphere?width=160&height=120", "-o", (scans / "sphere.ply").string()}).exitCode, 0);
  writeFile(scans / "broken.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n");
  writeFile(scans / "notes.txt", "not a cloud");
  const std::string clutter = "builtin:clutter?width=160&height=120";

  const fs::path results = out_ / "results";  // made by the batch
  const CliRun r = run({"detect", scans.string(), clutter, "--out-dir", results.string(), "--format", "pcd"});
  EXPECT_EQ(r.exitCode, 1) << "an input failed: " << r.err;
  EXPECT_TRUE(contains(r.err, "arsurf: error: " + (scans / "broken.pcd").string())) << r.err;
  EXPECT_TRUE(contains(r.out, "detect: 4 inputs in ")) << r.out;
  EXPECT_TRUE(contains(r.out, ": 3 done (")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 failed: " + (scans / "broken.pcd").string())) << r.out;
  // The folder's clouds by name, then the scene; notes.txt is no input, and the broken one leaves nothing.
  EXPECT_EQ(listFolder(results), (std::set<std::string>{"room.pcd", "room.json", "sphere.pcd", "sphere.json",
                                                        "clutter_width_160_height_120.pcd",
                                                        "clutter_width_160_height_120.json"}));

  // Each input's outputs are what `arsurf detect` makes of it alone.
  const fs::path alone = out_ / "alone.json";
  ASSERT_EQ(run({"detect", clutter, "--json", alone.string()}).exitCode, 0);
  EXPECT_EQ(surfacesIn(results / "clutter_width_160_height_120.json"), surfacesIn(alone));
  EXPECT_GT(surfacesIn(alone), 3u);
  const auto room = nlohmann::json::parse(readAll(results / "room.json"));
  EXPECT_EQ(room["input"], (scans / "room.pcd").string());
  EXPECT_TRUE(contains(r.out, (scans / "room.pcd").string() + ": " + std::to_string(room["surfaces"].size()) +
                                  " surfaces"))
      << r.out;
}

TEST_F(CliTest, ABatchOfGoodInputsExitsZeroAndOneInputTakesOutDirToo) {
  const CliRun r = run({"detect", kRoomInput, "--out-dir", out_.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "detect: 1 input in ")) << r.out;
  EXPECT_TRUE(fs::exists(out_ / "room_width_160_height_120.ply"));
  EXPECT_TRUE(fs::exists(out_ / "room_width_160_height_120.json"));
}

TEST_F(CliTest, ABatchRefusesOutputsThatWouldOverwriteEachOtherAndOneInputsOptions) {
  fs::create_directories(in_ / "a");
  fs::create_directories(in_ / "b");
  ASSERT_EQ(run({"detect", kRoomInput, "-o", (in_ / "a" / "x.pcd").string()}).exitCode, 0);
  fs::copy_file(in_ / "a" / "x.pcd", in_ / "b" / "x.pcd");
  const fs::path results = out_ / "results";
  const CliRun twice = run({"detect", (in_ / "a").string(), (in_ / "b").string(), "--out-dir", results.string()});
  EXPECT_EQ(twice.exitCode, 1);
  EXPECT_TRUE(contains(twice.err, "would both write x.*")) << twice.err;
  EXPECT_FALSE(fs::exists(results)) << "refused before any work";

  const CliRun oneOutput = run({"detect", (in_ / "a").string(), "-o", (out_ / "x.ply").string()});
  EXPECT_EQ(oneOutput.exitCode, 1) << "a folder where one cloud was meant";
  EXPECT_TRUE(contains(oneOutput.err, "is a directory") && contains(oneOutput.err, "--out-dir")) << oneOutput.err;
  const CliRun twoOutputs =
      run({"detect", kRoomInput, (in_ / "a" / "x.pcd").string(), "--json", (out_ / "x.json").string()});
  EXPECT_EQ(twoOutputs.exitCode, 2);
  EXPECT_TRUE(contains(twoOutputs.err, "--out-dir")) << twoOutputs.err;

  // An --out-dir that is a file: refused by name, the file left as it was.
  writeFile(out_ / "taken", "mine");
  const CliRun file = run({"detect", kRoomInput, "--out-dir", (out_ / "taken").string()});
  EXPECT_EQ(file.exitCode, 1);
  EXPECT_TRUE(contains(file.err, (out_ / "taken").string() + ": the output folder cannot be made")) << file.err;
  EXPECT_EQ(readAll(out_ / "taken"), "mine");

  fs::create_directories(in_ / "empty");
  const CliRun empty = run({"detect", (in_ / "empty").string(), "--out-dir", results.string()});
  EXPECT_EQ(empty.exitCode, 1);
  EXPECT_TRUE(contains(empty.err, "a directory with no .pcd or .ply file")) << empty.err;
}

}  // namespace
