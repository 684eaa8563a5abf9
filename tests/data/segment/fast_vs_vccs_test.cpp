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
// measure. Two hold and are asserted here: as many ground-truth regions found whole (Hoover correct), and the
// table found as well. The third, the mean IoU F1, does not yet — the fast path still splits off more small
// surfaces (over seeds 1–10: 0.429 against 0.447 when this was written; 0.454 against 0.457 at seed 1 alone) — so
// it is printed, and VCCS stays the default.
TEST(FastSupervoxels, FindAsManyRegionsAndTheTableAsWellAsVccs) {
  ARSURF_REQUIRE_DATA(dir, "organized/mosd");
  Totals fast, vccs;
  for (int k = 0; k < 45; ++k) {
    auto cloud = io::readCloud(dir / ("learn" + std::to_string(k) + ".pcd"));
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    const auto truth = eval::mergeMosdParts(cloud->labels);
    score(cloud.value(), truth, true, Method::Fast, fast);
    score(cloud.value(), truth, true, Method::Vccs, vccs);
  }
  for (const char* spec : {"room", "room?seed=2", "room?seed=3", "occluded", "sphere", "cylinder"}) {
    auto scene = scene::makeBuiltin(spec);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    score(scene->cloud, scene->cloud.labels, false, Method::Fast, fast);
    score(scene->cloud, scene->cloud.labels, false, Method::Vccs, vccs);
  }
  for (const auto& [name, t] : {std::pair{"fast", fast}, std::pair{"VCCS", vccs}})
    std::printf("%-4s: Hoover correct %d of %d regions, mean IoU F1 %.3f, mean table IoU %.3f (%d runs)\n", name,
                t.correct, t.regions, t.f1 / t.frames, t.tableIou / t.tables, t.frames);
  EXPECT_EQ(fast.frames, 51 * kSeeds);
  EXPECT_GE(fast.correct, vccs.correct);
  EXPECT_GE(fast.tableIou / fast.tables, vccs.tableIou / vccs.tables);
}

}  // namespace
}  // namespace arsurf
