// Unit tests of reportJson() and toText(): the written report carries the numbers of the EvalReport.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arsurf/eval/metrics.h"
#include "arsurf/eval/report_json.h"

namespace arsurf::eval {
namespace {

// Region 1 (20 points) split 10 / 10 into machine 5 and 6, region 2 (10 points) found exactly by machine 7. By
// the definitions (see metrics_test.cpp): at T = 0.8 region 1 is over-segmented into 2, region 2 correct; IoU
// 1/2, 1/2 and 1, so at 0.75 one match: P = 1/3, R = 1/2; covering = (20·1/2 + 10·1) / 30 = 2/3.
EvalReport sampleReport() {
  std::vector<std::uint32_t> gt(20, 1), machine(10, 5);
  gt.insert(gt.end(), 10, 2);
  machine.insert(machine.end(), 10, 6);
  machine.insert(machine.end(), 10, 7);
  return evaluate(gt, machine);
}

TEST(ReportJson, CarriesTheReportsNumbers) {
  const EvalReport r = sampleReport();
  const nlohmann::json j = nlohmann::json::parse(reportJson(r).dump());

  EXPECT_EQ(j.at("evaluated_points").get<int>(), 30);
  EXPECT_EQ(j.at("hoover").at("ground_truth_regions").get<int>(), 2);
  EXPECT_EQ(j.at("hoover").at("machine_regions").get<int>(), 3);
  EXPECT_EQ(j.at("hoover").at("correct").get<int>(), 1);
  EXPECT_EQ(j.at("hoover").at("over_segmented").get<int>(), 1);
  EXPECT_EQ(j.at("hoover").at("machine_in_over").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("hoover").at("tolerance").get<double>(), 0.8);
  EXPECT_EQ(j.at("match").at("matched").get<int>(), 1);
  EXPECT_DOUBLE_EQ(j.at("match").at("precision").get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(j.at("match").at("recall").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("weighted_overlap").get<double>(), 2.0 / 3.0);

  const nlohmann::json& regions = j.at("regions");
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].at("label").get<int>(), 1);
  EXPECT_EQ(regions[0].at("points").get<int>(), 20);
  EXPECT_FALSE(regions[0].at("correct").get<bool>());
  EXPECT_EQ(regions[1].at("label").get<int>(), 2);
  EXPECT_EQ(regions[1].at("best_machine").get<int>(), 7);
  EXPECT_DOUBLE_EQ(regions[1].at("best_iou").get<double>(), 1.0);
  EXPECT_TRUE(regions[1].at("correct").get<bool>());
}

// The summary states the same counts as the sample's definitions give (correct 1, over-segmented 1 into 2,
// missed 0, noise 0, P 1/3, R 1/2, covering 2/3), to three decimals.
TEST(ReportText, SummarisesTheCounts) {
  const std::string text = toText(sampleReport());
  for (const char* expected : {"T = 0.80", "correct 1", "over-segmented 1 (into 2)", "under-segmented 0",
                               "missed 0", "noise 0", "IoU >= 0.75", "matched 1", "precision 0.333",
                               "recall 0.500", "F1 0.400", "covering): 0.667"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing \"" << expected << "\" in:\n" << text;
  }
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace arsurf::eval
