// End-to-end tests of `arsurf live`, headless: a recording played through with every frame's tracked ids, which
// track subsumed which when two surfaces become one, a broken frame, recording, --frames, no device, no display.
// Recordings are made with io::SequenceRecorder from the small room's camera walk and from builtin:twins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "arsurf/io/sequence.h"
#include "arsurf/scene/builtin.h"
#include "arsurf_test/board.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomSpec, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

// Records frames 0..n-1 of the walk of the small room into `dir` at 30 fps.
void recordSmallWalk(const fs::path& dir, int n) {
  auto rec = arsurf::io::SequenceRecorder::create(dir);
  ASSERT_TRUE(rec) << rec.error().message;
  for (int k = 0; k < n; ++k) {
    auto s = arsurf::scene::makeBuiltin(std::string(kRoomSpec) + "&walk=" + std::to_string(2 * k));
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_TRUE(rec->write(s->cloud, k / 30.0));
  }
}

std::vector<fs::path> framesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".pcd") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST_F(CliTest, LiveHeadlessPlaysARecordingThroughWithEveryFramesSurfaceIds) {
  recordSmallWalk(in_ / "walk", 6);
  const fs::path json = out_ / "live.json";
  const CliRun r = run({"live", (in_ / "walk").string(), "--headless", "--rate", "max", "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "processed 6 frames")) << r.out;
  const auto j = nlohmann::json::parse(readAll(json));
  ASSERT_EQ(j["frames"].size(), 6u);
  std::set<std::uint32_t> floorIds;
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& f = j["frames"][k];
    EXPECT_EQ(f["index"].get<std::size_t>(), k);  // every frame, in order
    ASSERT_FALSE(f["surfaces"].empty());
    // The largest surface of this room is the floor: it keeps its id over the walk.
    const auto& largest = *std::max_element(f["surfaces"].begin(), f["surfaces"].end(), [](const auto& a, const auto& b) {
      return a["points"].template get<int>() < b["points"].template get<int>();
    });
    floorIds.insert(largest["track"].get<std::uint32_t>());
  }
  EXPECT_EQ(floorIds.size(), 1u);
  EXPECT_EQ(j["stats"]["processed"].get<int>(), 6);
  EXPECT_EQ(j["stats"]["dropped"].get<int>(), 0);
}

// Two box tops that a board then joins into one surface (arsurf_test/board.h): the frame in which the smaller
// top's track retires (the fifth after the join, maxMissedFrames) reports it subsumed by the larger's, once; no
// other frame reports anything. The tracks are those of the surfaces nearest each top's centre in the first frame.
TEST_F(CliTest, LiveJsonSaysWhichTrackSubsumedWhich) {
  auto twins = arsurf::scene::makeBuiltin("twins");
  ASSERT_TRUE(twins) << twins.error().message;
  const auto joined = arsurf::test::twinsWithABoard(twins.value());
  ASSERT_TRUE(joined);
  constexpr int kApart = 2, kJoined = 8;
  {
    auto rec = arsurf::io::SequenceRecorder::create(in_ / "board");
    ASSERT_TRUE(rec) << rec.error().message;
    for (int k = 0; k < kApart + kJoined; ++k) ASSERT_TRUE(rec->write(k < kApart ? twins->cloud : *joined, k / 30.0));
  }
  const fs::path json = out_ / "live.json";
  const CliRun r = run({"live", (in_ / "board").string(), "--headless", "--rate", "max", "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(readAll(json));
  ASSERT_EQ(j["frames"].size(), std::size_t(kApart + kJoined));

  // The first frame's surfaces nearest each top's centre, and their sizes.
  const auto nearest = [&](const Eigen::Vector3f& at) {
    const nlohmann::json* best = nullptr;
    float bestDistance = 0.0f;
    for (const auto& s : j["frames"][0]["surfaces"]) {
      const Eigen::Vector3f c(s["centroid_m"][0].get<float>(), s["centroid_m"][1].get<float>(),
                              s["centroid_m"][2].get<float>());
      if (!best || (c - at).norm() < bestDistance) best = &s, bestDistance = (c - at).norm();
    }
    return best;
  };
  const auto c1 = arsurf::test::truthCentroid(twins.value(), "box1-top");
  const auto c2 = arsurf::test::truthCentroid(twins.value(), "box2-top");
  ASSERT_TRUE(c1 && c2);
  const nlohmann::json *top1 = nearest(*c1), *top2 = nearest(*c2);
  ASSERT_TRUE(top1 && top2 && top1 != top2) << "two tops before the board";
  const bool oneSmaller = (*top1)["points"].get<int>() < (*top2)["points"].get<int>();
  const std::uint32_t small = (*(oneSmaller ? top1 : top2))["track"].get<std::uint32_t>();
  const std::uint32_t large = (*(oneSmaller ? top2 : top1))["track"].get<std::uint32_t>();

  int said = 0;
  for (int k = 0; k < kApart + kJoined; ++k) {
    const auto& subsumed = j["frames"][std::size_t(k)]["subsumed"];
    for (const auto& e : subsumed) {
      EXPECT_EQ(k, kApart + 5) << "when the smaller top's track retires";
      EXPECT_EQ(e["track"].get<std::uint32_t>(), small);
      EXPECT_EQ(e["by"].get<std::uint32_t>(), large);
      ++said;
    }
  }
  EXPECT_EQ(said, 1) << "said once";
}

TEST_F(CliTest, LiveWarnsOfABrokenFrameAndGoesOn) {
  recordSmallWalk(in_ / "walk", 4);
  const auto frames = framesIn(in_ / "walk");
  ASSERT_EQ(frames.size(), 4u);
  fs::resize_file(frames[1], 100);  // cut off inside its points
  const fs::path json = out_ / "live.json";
  const CliRun r = run({"live", (in_ / "walk").string(), "--headless", "--rate", "max", "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "arsurf: warning:")) << r.err;
  EXPECT_TRUE(contains(r.err, frames[1].filename().string())) << "the warning names the frame: " << r.err;
  const auto j = nlohmann::json::parse(readAll(json));
  EXPECT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["stats"]["skipped"].get<int>(), 1);
}

TEST_F(CliTest, LiveRecordsWhatItPlaysAndStopsAfterTheFramesAsked) {
  const fs::path rec = out_ / "rec";
  const CliRun r = run({"live", kRoomInput, "--headless", "--rate", "max", "--frames", "4", "--record", rec.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "processed 4 frames")) << r.out;
  // The reader may have given a frame or two more while the fourth was detected: at least the four, recorded.
  EXPECT_GE(framesIn(rec).size(), 4u);
  auto played = arsurf::io::openSequence(rec);
  ASSERT_TRUE(played) << played.error().message;
  auto first = played->load(0);
  ASSERT_TRUE(first) << first.error().message;
  auto want = arsurf::scene::makeBuiltin(std::string(kRoomSpec) + "&walk=0");
  ASSERT_TRUE(want);
  ASSERT_EQ(first->size(), want->cloud.size());
  EXPECT_EQ(first->validCount(), want->cloud.validCount());
  // Recording into the same folder again is refused before anything runs.
  const CliRun again = run({"live", kRoomInput, "--headless", "--frames", "1", "--record", rec.string()});
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_TRUE(contains(again.err, "already holds frames")) << again.err;
}

TEST_F(CliTest, LiveWithoutADeviceOrADisplaySaysWhatToDo) {
  const CliRun device = run({"live", "openni2", "--headless"});
  if (device.exitCode == 0) GTEST_SKIP() << "an OpenNI2 device is connected to this machine";
  EXPECT_EQ(device.exitCode, 1);
  EXPECT_TRUE(contains(device.err, "no device found")) << device.err;
  const CliRun missing = run({"live", (in_ / "nothing").string(), "--headless"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(contains(missing.err, "no such folder")) << missing.err;
  const CliRun window = run({"live", kRoomInput});  // no --headless, and no display (runArsurf unsets it)
  EXPECT_EQ(window.exitCode, 2);
  EXPECT_TRUE(contains(window.err, "--headless")) << window.err;
}

}  // namespace
