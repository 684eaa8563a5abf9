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

// The bar for making the fast builder the default is that its scores are at least VCCS's on every
// measure. Two hold over all 510 runs and are asserted here: as many ground-truth regions found whole (Hoover
// correct), and the table found as well. The rest do not yet, so they are printed, and VCCS stays the default. When
// this was written, over seeds 1–10: on mOSD, Hoover 605 against 540 and F1 0.364 against 0.383 — mOSD's truth is
// whole objects, and the fast path finds a can as its lid and its side where VCCS's coarser cells leave it whole or
// fold it into the table; on the built-in scenes, whose truth is surfaces, Hoover 373 against 376 and F1 0.921
// against 0.926 — the fast path finds the table's legs (unlabelled in the truth) as slivers holding wall points.
TEST(FastSupervoxels, FindAsManyRegionsAndTheTableAsWellAsVccs) {
  ARSURF_REQUIRE_DATA(dir, "organized/mosd");
  Totals mosd[2], builtin[2];  // [0] fast, [1] VCCS
  for (int k = 0; k < 45; ++k) {
    auto cloud = io::readCloud(dir / ("learn" + std::to_string(k) + ".pcd"));
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    const auto truth = eval::mergeMosdParts(cloud->labels);
    score(cloud.value(), truth, true, Method::Fast, mosd[0]);
    score(cloud.value(), truth, true, Method::Vccs, mosd[1]);
  }
  for (const char* spec : {"room", "room?seed=2", "room?seed=3", "occluded", "sphere", "cylinder"}) {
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
  EXPECT_EQ(mosd[0].frames + builtin[0].frames, 51 * kSeeds);
  EXPECT_GE(mosd[0].correct + builtin[0].correct, mosd[1].correct + builtin[1].correct);
  EXPECT_GE(mosd[0].tableIou / mosd[0].tables, mosd[1].tableIou / mosd[1].tables);
}

}  // namespace
}  // namespace arsurf
