// End-to-end tests of `arsurf eval`. Expected: app/eval_command.cpp's contract — a prediction written by detect from
// the same scene aligns with its ground truth (exit 0, Hoover and F1 scores); a prediction of other points is
// refused with exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, ... (cli_fixture.h)

namespace {

TEST_F(CliTest, EvalScoresADetectOutputAgainstItsScene) {
  const fs::path ply = out_ / "X.ply";
  ASSERT_EQ(run({"detect", kRoomInput, "-o", ply.string()}).exitCode, 0);

  const CliRun text = run({"eval", "--gt", kRoomInput, ply.string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "Hoover")) << text.out;
  EXPECT_TRUE(contains(text.out, "F1")) << text.out;

  // --json - (docs/json.md): standard output holds the document alone, with the same scores the text gives; the
  // text goes to standard error.
  const CliRun json = run({"eval", "--gt", kRoomInput, ply.string(), "--json", "-"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  nlohmann::json j = nlohmann::json::parse(json.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << json.out;
  EXPECT_EQ(j["command"], "eval");
  EXPECT_EQ(j["ground_truth"], kRoomInput);
  const std::string correct = "correct " + std::to_string(j["hoover"]["correct"].get<int>()) + ",";
  EXPECT_TRUE(contains(json.err, correct)) << correct << " in " << json.err;
  EXPECT_EQ(json.err, text.out);
}

TEST_F(CliTest, EvalRefusesAPredictionOfOtherPoints) {
  // The 160 x 120 room's valid points are not the 80 x 60 room's (nor as many): they cannot be aligned.
  const fs::path ply = out_ / "X.ply";
  ASSERT_EQ(run({"detect", kRoomInput, "-o", ply.string()}).exitCode, 0);
  const CliRun r = run({"eval", "--gt", "builtin:room?width=80&height=60", ply.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "not the same points")) << r.err;
  EXPECT_TRUE(contains(r.err, ply.string())) << r.err;
}

}  // namespace
