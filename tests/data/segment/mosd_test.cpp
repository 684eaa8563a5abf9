// The detector on the mOSD learn set (Richtsfeld et al.; 45 real Kinect frames with per-point ground truth).
#include <gtest/gtest.h>

#include <arsurf_test/data.h>

#include <cstdio>
#include <string>
#include <vector>

#include "arsurf/eval/metrics.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf {
namespace {

// The table is labels 1–9 in mOSD (README_mOSD.md); mergeMosdParts maps them all to 1 and each object to one label.
double tableIou(const eval::EvalReport& report) {
  for (const auto& r : report.regions)
    if (r.label == 1) return r.bestIou;
  return 0.0;
}

TEST(Mosd, TableIsOnePlaneOnNinetyFivePercentOfFrames) {
  // Issue "Detector v2": over the 45 learn frames and the 32 test frames here (the odd ones: mixed objects and
  // complex scenes, tables cluttered with books and boxes), at default parameters the table (labels 1–9) is one
  // plane with IoU >= 0.95 on at least 95 % of the frames, and its mean IoU is at least 0.97.
  ARSURF_REQUIRE_DATA(dir, "organized/mosd");
  const std::vector<std::string> frames = test::mosdFrames();
  int good = 0;
  double iouSum = 0.0, overlapSum = 0.0, objectCorrect = 0.0, objects = 0.0;
  for (const std::string& name : frames) {
    auto cloud = io::readCloud(dir / (name + ".pcd"));
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    auto seg = segment::detectSurfaces(cloud.value(), {});
    ASSERT_TRUE(seg.ok()) << seg.error().message;
    const auto truth = eval::mergeMosdParts(cloud->labels);
    const eval::EvalReport report = eval::evaluate(truth, seg->labels);
    const double iou = tableIou(report);
    bool plane = false;
    for (const auto& r : report.regions)
      if (r.label == 1 && r.bestMachine > 0) plane = seg->surfaces[r.bestMachine - 1].type == core::SurfaceType::Plane;
    iouSum += iou;
    good += (iou >= 0.95 && plane) ? 1 : 0;
    if (!(iou >= 0.95 && plane))
      std::printf("%s: table IoU %.3f, %s\n", name.c_str(), iou, plane ? "plane" : "not a plane");

    // The paper's "object-like" mode (μ = 0.5): how much of each object one surface covers (weighted overlap) and
    // how many come out whole. mOSD labels objects, and a surface detector splits a box into faces by design.
    core::DetectParams objectLike;
    objectLike.growing.mu = 0.5f;
    auto obj = segment::detectSurfaces(cloud.value(), objectLike);
    ASSERT_TRUE(obj.ok());
    const eval::EvalReport o = eval::evaluate(truth, obj->labels);
    overlapSum += o.weightedOverlap;
    objectCorrect += o.hoover.correct - (tableIou(o) >= 0.8 ? 1 : 0);
    objects += o.hoover.groundTruthRegions - 1;
  }
  const double n = double(frames.size());
  std::printf("mOSD (45 learn, 32 test frames): table one plane with IoU >= 0.95 on %d of %zu, mean table IoU %.3f\n",
              good, frames.size(), iouSum / n);
  std::printf("at mu = 0.5: weighted overlap %.3f, objects whole (Hoover correct, T = 0.8) %.0f of %.0f\n",
              overlapSum / n, objectCorrect, objects);
  ASSERT_EQ(frames.size(), 77u);
  EXPECT_GE(good, 74) << "95 % of 77 frames is 73.2";
  EXPECT_GE(iouSum / n, 0.97);
  // No lower than before the issue: the detector then (VCCS by default, recombination by distance alone) reached
  // 0.887 over these frames at μ = 0.5 (0.929 on the learn frames, 0.828 on the test frames; one run).
  EXPECT_GE(overlapSum / n, 0.887);
}

TEST(Mosd, TheTableIsATableOnNinetyFivePercentOfFrames) {
  // Issue "what the surfaces are": on the mOSD frames the table is of kind "table" on at least 95 %. mOSD's
  // frames carry no gravity: the description takes the table's own normal as up (the support, upSource
  // "support"), and with no floor in view (mOSD crops it), the largest support seen from 0.3-1.1 m above is a table.
  ARSURF_REQUIRE_DATA(dir, "organized/mosd");
  const std::vector<std::string> frames = test::mosdFrames();
  int tables = 0, supportUp = 0;
  for (const std::string& name : frames) {
    auto cloud = io::readCloud(dir / (name + ".pcd"));
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    auto seg = segment::detectSurfaces(cloud.value(), {});
    ASSERT_TRUE(seg.ok()) << seg.error().message;
    const eval::EvalReport report = eval::evaluate(eval::mergeMosdParts(cloud->labels), seg->labels);
    const core::Surface* table = nullptr;
    for (const auto& r : report.regions)
      if (r.label == 1 && r.bestMachine > 0) table = &seg->surfaces[r.bestMachine - 1];
    supportUp += seg->upSource == "support";
    const bool right = table && table->kind == core::SurfaceKind::Table;
    tables += right;
    if (!right)
      std::printf("%s: the table is %s\n", name.c_str(),
                  table ? std::string(core::toString(table->kind)).c_str() : "not found");
  }
  std::printf("mOSD: the table of kind \"table\" on %d of %zu frames; up from the support on %d\n", tables,
              frames.size(), supportUp);
  ASSERT_EQ(frames.size(), 77u);
  EXPECT_GE(tables, 74) << "95 % of 77 frames is 73.2";
}

}  // namespace
}  // namespace arsurf
