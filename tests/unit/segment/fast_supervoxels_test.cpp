// The fast supervoxel builder on the built-in room (ground-truth labels per point): a well-formed graph, supervoxels
// as pure as VCCS's (each supervoxel's points on one true surface), about as many, and clear refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "arsurf/core/rng.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/supervoxels.h"
#include "graph_checks.h"

namespace arsurf::segment {
namespace {

using test::purity;

TEST(FastSupervoxels, OnTheRoomAreWellFormedAndAsPureAsVccs) {
  auto room = scene::makeBuiltin("room");
  ASSERT_TRUE(room.ok());
  const core::Cloud& c = room->cloud;
  core::SupervoxelParams params;
  auto fast = makeFastBuilder()->build(c, params, core::Progress());
  auto vccs = makeVccsBuilder()->build(c, params, core::Progress());
  ASSERT_TRUE(fast.ok()) << fast.error().message;
  ASSERT_TRUE(vccs.ok());
  const SupervoxelGraph& g = fast.value();
  for (std::size_t s = 0; s < g.size(); ++s) {
    EXPECT_GE(g.pointCount(s), 3u);
    EXPECT_NEAR(g.normals[s].norm(), 1.0f, 1e-4f);
    for (std::uint32_t t : g.neighbours(s)) {
      EXPECT_NE(t, s) << "no self loops";
      const auto back = g.neighbours(t);
      EXPECT_TRUE(std::find(back.begin(), back.end(), std::uint32_t(s)) != back.end()) << "symmetric";
    }
  }
  std::size_t assigned = 0;
  for (std::int32_t a : g.pointToSupervoxel) assigned += a >= 0 ? 1 : 0;
  const double pf = purity(g, c), pv = purity(vccs.value(), c);
  std::printf("fast: %zu supervoxels, purity %.4f, %.1f %% of valid points; VCCS: %zu, purity %.4f\n", g.size(), pf,
              100.0 * double(assigned) / double(c.validCount()), vccs->size(), pv);
  EXPECT_GE(pf, pv - 0.005) << "as pure as VCCS's, to half a percent";
  EXPECT_GT(double(assigned), 0.99 * double(c.validCount())) << "nearly every valid point in a supervoxel";
  EXPECT_GT(g.size(), vccs->size() / 2);
  EXPECT_LT(g.size(), vccs->size() * 2);
}

TEST(FastSupervoxels, StopWhenCancelled) {
  auto room = scene::makeBuiltin("room?width=160&height=120");
  ASSERT_TRUE(room.ok());
  core::Progress cancelled;
  cancelled.cancel();
  auto c = makeFastBuilder()->build(room->cloud, {}, cancelled);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "cancelled");
}

}  // namespace
}  // namespace arsurf::segment

namespace arsurf::segment {
namespace {

// DescribeParams::threads splits the per-point pass; the answer must not depend on it (areas are summed per range
// and then added, so they may differ in the last bits of a double).
TEST(Description, TheSameWithTwoThreads) {
  auto room = scene::makeBuiltin("room");
  ASSERT_TRUE(room.ok());
  core::DetectParams one, two;
  one.supervoxels.method = two.supervoxels.method = core::SupervoxelParams::Method::Fast;
  two.describe.threads = 2;
  auto a = detectSurfaces(room->cloud, one), b = detectSurfaces(room->cloud, two);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->labels, b->labels);
  ASSERT_EQ(a->curvature.size(), b->curvature.size());
  for (std::size_t i = 0; i < a->curvature.size(); ++i)
    ASSERT_TRUE(a->curvature[i] == b->curvature[i] || (std::isnan(a->curvature[i]) && std::isnan(b->curvature[i])));
  ASSERT_EQ(a->surfaces.size(), b->surfaces.size());
  for (std::size_t k = 0; k < a->surfaces.size(); ++k) {
    EXPECT_EQ(a->surfaces[k].extent, b->surfaces[k].extent) << k;
    EXPECT_NEAR(a->surfaces[k].area, b->surfaces[k].area, 1e-6f * a->surfaces[k].area) << k;
  }
  core::DetectParams bad;
  bad.describe.threads = 0;
  auto r = detectSurfaces(room->cloud, bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("threads"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace arsurf::segment

namespace arsurf::segment {
namespace {

// Random small depth images — odd sizes that do not divide into blocks, holes, depth steps, points behind the
// camera — must give well-formed graphs: every valid point in at most one supervoxel and listed under it, each
// supervoxel of at least 3 points with a unit normal, adjacency symmetric and in range.
TEST(FastSupervoxels, GraphsAreWellFormedOnRandomSmallImages) {
  core::Rng rng(7);
  int built = 0;
  for (int trial = 0; trial < 300; ++trial) {
    core::Cloud c;
    c.width = 1 + std::uint32_t(rng.uniform() * 40.0);
    c.height = 2 + std::uint32_t(rng.uniform() * 40.0);
    c.intrinsics = core::Intrinsics{};
    const double holes = rng.uniform() * 0.6;
    for (std::uint32_t v = 0; v < c.height; ++v)
      for (std::uint32_t u = 0; u < c.width; ++u) {
        if (rng.uniform() < holes) {
          c.positions.push_back(core::missingPoint());
          continue;
        }
        // Depth: a tilted plane, with steps, and now and then a point behind the camera or at the origin.
        double z = 1.0 + 0.01 * u + (rng.uniform() < 0.1 ? 2.0 * rng.uniform() : 0.0) + 0.003 * rng.uniform();
        if (rng.uniform() < 0.02) z = -z;
        if (rng.uniform() < 0.01) z = 0.0;
        const double x = (u - 319.5) / 525.0 * z, y = (v - 239.5) / 525.0 * z;
        c.positions.emplace_back(float(x), float(y), float(z));
      }
    auto r = makeFastBuilder()->build(c, {}, core::Progress());
    if (!r.ok()) {
      EXPECT_EQ(c.validCount(), 0u) << "only an image without valid points is refused: " << r.error().message;
      continue;
    }
    ++built;
    test::expectWellFormed(r.value(), c, trial);
  }
  EXPECT_GT(built, 200);
}

}  // namespace
}  // namespace arsurf::segment
