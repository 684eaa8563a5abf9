// What every supervoxel builder's graph must be, whatever the cloud: every valid point in at most one supervoxel
// and listed under it, each supervoxel of at least 3 points with a unit normal and the moments of its own points,
// adjacency symmetric, in range and without self loops.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment::test {

inline void expectWellFormed(const SupervoxelGraph& g, const core::Cloud& c, int trial) {
  ASSERT_EQ(g.pointToSupervoxel.size(), c.size());
  ASSERT_EQ(g.pointOffsets.size(), g.size() + 1);
  ASSERT_EQ(g.adjOffsets.size(), g.size() + 1);
  ASSERT_EQ(g.pointOffsets.back(), g.pointIndices.size());
  std::vector<int> listed(c.size(), 0);
  for (std::size_t s = 0; s < g.size(); ++s) {
    EXPECT_GE(g.pointCount(s), 3u);
    EXPECT_NEAR(g.normals[s].norm(), 1.0f, 1e-3f) << "trial " << trial;
    // The moments the builder gathered are those of the supervoxel's own points.
    core::Moments direct;
    for (std::uint32_t p : g.points(s)) direct.add(c.positions[p]);
    EXPECT_NEAR(g.moments[s].weight(), direct.weight(), 1e-9);
    EXPECT_LT((g.moments[s].mean() - direct.mean()).norm(), 1e-5f * (1.0f + direct.mean().norm())) << "trial " << trial;
    EXPECT_LT((g.moments[s].covariance() - direct.covariance()).norm(), 1e-7 + 1e-5 * direct.covariance().norm())
        << "trial " << trial;
    for (std::uint32_t p : g.points(s)) {
      ASSERT_LT(p, c.size());
      EXPECT_TRUE(c.isValid(p));
      EXPECT_EQ(g.pointToSupervoxel[p], std::int32_t(s));
      ++listed[p];
    }
    for (std::uint32_t t : g.neighbours(s)) {
      ASSERT_LT(t, g.size());
      EXPECT_NE(t, s);
      const auto back = g.neighbours(t);
      EXPECT_TRUE(std::find(back.begin(), back.end(), std::uint32_t(s)) != back.end());
    }
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_LE(listed[i], 1);
    EXPECT_EQ(listed[i] == 1, g.pointToSupervoxel[i] >= 0) << "trial " << trial << " point " << i;
  }
}

// The share of points whose ground-truth label is their supervoxel's most common one (1 − under-segmentation).
inline double purity(const SupervoxelGraph& g, const core::Cloud& c) {
  std::size_t agree = 0, total = 0;
  for (std::size_t s = 0; s < g.size(); ++s) {
    std::map<std::uint32_t, std::size_t> counts;
    for (std::uint32_t p : g.points(s)) ++counts[c.labels[p]];
    std::size_t best = 0;
    for (const auto& [label, n] : counts) best = std::max(best, n);
    agree += best, total += g.pointCount(s);
  }
  return total ? double(agree) / double(total) : 0.0;
}

}  // namespace arsurf::segment::test
