// The detector on the mOSD learn set (Richtsfeld et al.; 45 real Kinect frames with per-point ground truth).
#include <gtest/gtest.h>

#include <arsurf_test/data.h>

#include <cstdio>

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

TEST(Mosd, TableIsOnePlaneOnNinetyPercentOfFrames) {
  // Issue: the table (labels 1–9) is detected as one plane with IoU >= 0.9 on at least 90 % of the frames.
  ARSURF_REQUIRE_DATA(dir, "organized/mosd");
  int frames = 0, good = 0;
  double objectF1 = 0.0, objectCorrect = 0.0, objects = 0.0;
  for (int k = 0; k < 45; ++k) {
    const auto path = dir / ("learn" + std::to_string(k) + ".pcd");
    auto cloud = io::readCloud(path);
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    auto seg = segment::detectSurfaces(cloud.value(), {});
    ASSERT_TRUE(seg.ok()) << seg.error().message;
    const auto truth = eval::mergeMosdParts(cloud->labels);
    const eval::EvalReport report = eval::evaluate(truth, seg->labels);
    const double iou = tableIou(report);
    bool plane = false;
    for (const auto& r : report.regions)
      if (r.label == 1 && r.bestMachine > 0) plane = seg->surfaces[r.bestMachine - 1].type == core::SurfaceType::Plane;
    ++frames;
    good += (iou >= 0.9 && plane) ? 1 : 0;
    if (!(iou >= 0.9 && plane)) std::printf("learn%d: table IoU %.3f, %s\n", k, iou, plane ? "plane" : "not a plane");

    // The paper's "object-like" mode (μ = 0.5): how many objects come out whole. Reported, not asserted: mOSD
    // labels objects, and a surface detector splits a box into faces by design.
    core::DetectParams objectLike;
    objectLike.growing.mu = 0.5f;
    auto obj = segment::detectSurfaces(cloud.value(), objectLike);
    ASSERT_TRUE(obj.ok());
    const eval::EvalReport o = eval::evaluate(truth, obj->labels);
    objectF1 += o.match.f1;
    objectCorrect += o.hoover.correct - (tableIou(o) >= 0.8 ? 1 : 0);
    objects += o.hoover.groundTruthRegions - 1;
  }
  std::printf("mOSD learn set: table one plane with IoU >= 0.9 on %d of %d frames\n", good, frames);
  std::printf("mOSD learn set at mu = 0.5: objects whole (Hoover correct, T = 0.8) %.0f of %.0f, mean IoU F1 %.3f\n",
              objectCorrect, objects, objectF1 / frames);
  EXPECT_EQ(frames, 45);
  EXPECT_GE(good, 41) << "90 % of 45 frames is 40.5";
}

}  // namespace
}  // namespace arsurf
