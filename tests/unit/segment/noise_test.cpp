// Noise measured from the data (noise.h) for clouds without a sensor: what each region reads, and the built-in
// scenes taken as laser-scanned models, detected against it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "arsurf/core/rng.h"
#include "arsurf/eval/metrics.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/noise.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/supervoxels.h"

namespace arsurf::segment {
namespace {

// Two 1 m squares, 3 m apart, sampled every 1 cm, one with σ = 1 mm of Gaussian noise across it and one with
// σ = 6 mm: each supervoxel reads its own square's σ. A supervoxel's RMS about its own plane, corrected for the
// three degrees of freedom of the fit, estimates σ; with 60 points and more each, its spread is a few per cent, so
// the lower quartile lies within 15 % of σ.
TEST(MeasuredNoise, EachRegionReadsItsOwnSigma) {
  core::Rng rng(3);
  core::Cloud c;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 100; ++j)
        c.positions.emplace_back(float(3.0 * k + 0.01 * i), float(0.01 * j), float((k == 0 ? 0.001 : 0.006) * rng.normal()));
  c.width = std::uint32_t(c.positions.size());
  auto g = makeFastBuilder()->build(c, core::SupervoxelParams{}, core::Progress());
  ASSERT_TRUE(g.ok()) << g.error().message;
  const MeasuredNoise noise = measureNoise(*g, 0.32);
  ASSERT_EQ(noise.sigma.size(), g->size());
  for (std::size_t i = 0; i < g->size(); ++i) {
    const double truth = g->centroids[i].x() < 1.5f ? 0.001 : 0.006;
    EXPECT_NEAR(noise.sigma[i], truth, 0.15 * truth) << "supervoxel " << i << " at x " << g->centroids[i].x();
  }
  EXPECT_LE(noise.p10, noise.median);
  EXPECT_LE(noise.median, noise.p90);
}

// The built-in room, occluded wall and twins seen by a laser (constant σ along the ray, density falling with the
// square of the range) and taken as models: valid points only, no camera. Against the measured noise, over the
// surfaces holding at least 0.5 % of the points, Hoover correct detections (T = 0.8) are at least 90 % of them,
// every plane of the scenes is typed plane and the ball and cylinder curved (their exact geometry says which is
// which). The σ read is at most the laser's (noise along a ray is σ·|cos| along a surface's normal) and at least
// half of it (the scenes' surfaces face the sensor within 60° on most of their points).
TEST(MeasuredNoise, LaserModelsOfTheBuiltinScenes) {
  int correct = 0, regions = 0, planes = 0, planesRight = 0, curved = 0, curvedRight = 0;
  for (const char* name : {"room", "occluded", "twins"})
    for (int seed = 1; seed <= 3; ++seed) {
      const std::string spec = std::string(name) + "?seed=" + std::to_string(seed) + "&laser=0.004";
      auto scene = scene::makeBuiltin(spec);
      ASSERT_TRUE(scene.ok()) << scene.error().message;
      const core::Cloud model = scene::asModel(scene->cloud);
      core::DetectParams params;
      params.refine.noiseSigma = 0.0f;  // measured
      auto seg = detectSurfaces(model, params);
      ASSERT_TRUE(seg.ok()) << seg.error().message;
      EXPECT_EQ(seg->stats.noise.source, "measured");
      EXPECT_LE(seg->stats.noise.median, 0.004f) << spec;
      EXPECT_GE(seg->stats.noise.median, 0.002f) << spec;
      eval::EvalOptions opt;
      opt.minRegionPoints = std::uint32_t(0.005 * double(model.size()));
      const eval::EvalReport r = eval::evaluate(model.labels, seg->labels, opt);
      correct += r.hoover.correct;
      regions += r.hoover.groundTruthRegions;
      for (const auto& g : r.regions)
        for (const auto& t : scene->surfaces) {
          if (t.label != g.label) continue;
          const bool isPlane = t.primitive == scene::Primitive::Plane;
          const bool typed = g.bestMachine > 0 && (seg->surfaces[g.bestMachine - 1].type == core::SurfaceType::Plane) == isPlane;
          (isPlane ? planes : curved) += 1;
          (isPlane ? planesRight : curvedRight) += typed ? 1 : 0;
          if (!typed) std::printf("%s: %s typed wrong\n", spec.c_str(), t.name.c_str());
        }
      std::printf("%s: Hoover %d of %d, median sigma %.2f mm\n", spec.c_str(), r.hoover.correct,
                  r.hoover.groundTruthRegions, 1000.0 * double(seg->stats.noise.median));
    }
  EXPECT_GE(correct, 0.9 * regions) << correct << " of " << regions;
  EXPECT_EQ(planesRight, planes);
  EXPECT_EQ(curvedRight, curved);
}

}  // namespace
}  // namespace arsurf::segment
