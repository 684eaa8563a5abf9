// Moments::remove, which the description uses to refit a plane without the points it gave to a neighbour: taking
// out points merged before gives the moments of the rest, as if they had never been added.
#include <gtest/gtest.h>

#include <vector>

#include "arsurf/core/geometry.h"

namespace arsurf::core {
namespace {

TEST(Moments, RemovingPointsLeavesTheMomentsOfTheRest) {
  // A tilted plane's points, about a reference far from the origin (as a frame's are), and a few off it.
  std::vector<Eigen::Vector3f> kept, taken;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const float x = 0.01f * float(i), y = 0.01f * float(j);
      kept.emplace_back(1.0f + x, -0.5f + y, 2.0f + 0.3f * x - 0.1f * y);
    }
  for (int i = 0; i < 7; ++i) taken.emplace_back(1.05f + 0.01f * float(i), -0.4f, 1.97f);
  Moments rest, out, all;
  for (const auto& p : kept) rest.add(p), all.add(p);
  for (const auto& p : taken) out.add(p);
  all.merge(out);  // as a plane's supervoxels' moments hold them
  all.remove(out);
  const PcaFit a = all.pca(), b = rest.pca();
  EXPECT_EQ(a.count, kept.size());
  EXPECT_LT((a.centroid - b.centroid).norm(), 1e-5f);
  EXPECT_GT(std::abs(a.normal.dot(b.normal)), 1.0f - 1e-5f);
  EXPECT_NEAR(a.rms(), b.rms(), 1e-5f);
  // Everything taken out: empty.
  Moments none = out;
  none.remove(out);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace arsurf::core
