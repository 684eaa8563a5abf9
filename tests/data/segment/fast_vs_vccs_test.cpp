// The fast supervoxels against VCCS, end to end: the surfaces grown from each, scored against per-point ground
// truth on the 45 frames of the mOSD learn set and on the built-in scenes.
#include <gtest/gtest.h>

#include <arsurf_test/data.h>

#include <cstdio>
#include <string>
#include <vector>

#include "arsurf/eval/metrics.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf {
namespace {

using Method = core::SupervoxelParams::Method;

struct Totals {
  int correct = 0, regions = 0, frames = 0, tables = 0;
  double f1 = 0.0, tableIou = 0.0;
};

// The growing's seeds are drawn at random, and on frames of 3 to 5 regions one draw moves a cloud's F1 by up to
// ±0.4, so each cloud is scored at growing seeds 1 to kSeeds (the supervoxels are built once, the pipeline re-runs
// only the growing and what follows).
constexpr int kSeeds = 10;

// One cloud with its ground truth, detected with each builder at otherwise default parameters; scored as the
// benchmark scores it (Hoover T = 0.8, IoU-matched F1 at 0.75; mOSD's table = label 1 once its parts are merged).
void score(const core::Cloud& cloud, const std::vector<std::uint32_t>& truth, bool hasTable, Method method,
           Totals& t) {
  segment::Pipeline pipeline;
  pipeline.setCloud(std::shared_ptr<const core::Cloud>(std::shared_ptr<const core::Cloud>(), &cloud));
  for (int seed = 1; seed <= kSeeds; ++seed) {
    core::DetectParams params;
    params.supervoxels.method = method;
    params.growing.seed = std::uint64_t(seed);
    pipeline.setParams(params);
    const core::Status s = pipeline.update(core::Progress());
    ASSERT_TRUE(s.ok()) << s.error().message;
    const eval::EvalReport r = eval::evaluate(truth, pipeline.result()->labels, eval::EvalOptions{0.8, 0.75, 0});
    t.correct += r.hoover.correct;
    t.regions += r.hoover.groundTruthRegions;
    t.f1 += r.match.f1;
    ++t.frames;
    if (!hasTable) continue;
    for (const auto& g : r.regions)
      if (g.label == 1) t.tableIou += g.bestIou;
    ++t.tables;
  }
}

// Why the fast builder is the default (issue "Detector v2"): over the mOSD frames (the 45 of the learn set and the
// 32 of the test set here), and over the built-in scenes, each at growing seeds 1–10, it scores at least what VCCS
// scores on every measure the issue names: as many ground-truth regions found whole (Hoover correct, T = 0.8),
// the table found as well (mean IoU), and on the built-in scenes, whose truth is surfaces, a mean IoU F1 as high.
// mOSD's truth is whole objects, so its F1 is not a surface score: printed, not compared.
TEST(FastSupervoxels, ScoreAtLeastAsWellAsVccsOnEverySet) {
  ARSURF_REQUIRE_DATA(dir, "organized/mosd");
  Totals mosd[2], builtin[2];  // [0] fast, [1] VCCS
  const std::vector<std::string> frames = test::mosdFrames();
  for (const std::string& name : frames) {
    auto cloud = io::readCloud(dir / (name + ".pcd"));
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    const auto truth = eval::mergeMosdParts(cloud->labels);
    score(cloud.value(), truth, true, Method::Fast, mosd[0]);
    score(cloud.value(), truth, true, Method::Vccs, mosd[1]);
  }
  for (const char* spec : {"room", "room?seed=2", "room?seed=3", "clutter", "clutter?seed=2", "clutter?seed=3",
                           "occluded", "twins", "sphere", "cylinder"}) {
    auto scene = scene::makeBuiltin(spec);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    score(scene->cloud, scene->cloud.labels, false, Method::Fast, builtin[0]);
    score(scene->cloud, scene->cloud.labels, false, Method::Vccs, builtin[1]);
  }
  for (int m = 0; m < 2; ++m)
    std::printf("%-4s: mOSD Hoover correct %d of %d, mean IoU F1 %.3f, mean table IoU %.3f (%d runs); built-in "
                "Hoover correct %d of %d, mean IoU F1 %.3f (%d runs)\n",
                m == 0 ? "fast" : "VCCS", mosd[m].correct, mosd[m].regions, mosd[m].f1 / mosd[m].frames,
                mosd[m].tableIou / mosd[m].tables, mosd[m].frames, builtin[m].correct, builtin[m].regions,
                builtin[m].f1 / builtin[m].frames, builtin[m].frames);
  EXPECT_EQ(mosd[0].frames + builtin[0].frames, 87 * kSeeds);
  EXPECT_GE(mosd[0].correct, mosd[1].correct);
  EXPECT_GE(mosd[0].tableIou / mosd[0].tables, mosd[1].tableIou / mosd[1].tables);
  EXPECT_GE(builtin[0].correct, builtin[1].correct);
  EXPECT_GE(builtin[0].f1 / builtin[0].frames, builtin[1].f1 / builtin[1].frames);
}

}  // namespace
}  // namespace arsurf
