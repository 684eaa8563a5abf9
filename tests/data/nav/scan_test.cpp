// Navigation on a laser scan: PCL's pcl_room_scan1.pcd (../shared/data/scenes), one terrestrial scan of a room
// whose floor's scan lines fall 10–20 cm apart a few metres from the scanner. At the 5 cm voxels of a depth frame
// that floor is in holes (39 walkable voxels on 2026-12-22); the voxel grows with the scan's spacing (NavParams::adaptVoxel,
// groundVoxel) until the floor is solid. The ceiling is no ground, though its voxels' normals, turned up where
// there is no sensor, face up (before that was known, 1,048 more voxels were walkable).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "arsurf/nav/navmap.h"
#include "arsurf_test/data.h"
#include "detected_map.h"

namespace arsurf::nav {
namespace {

// The walkable nodes reached from `start` over the graph's edges.
std::size_t reached(const WalkGraph& g, std::uint32_t start) {
  std::vector<std::uint8_t> seen(g.nodes(), 0);
  std::vector<std::uint32_t> todo{start};
  seen[start] = 1;
  std::size_t n = 0;
  while (!todo.empty()) {
    const std::uint32_t v = todo.back();
    todo.pop_back();
    ++n;
    for (const Edge& e : g.neighbours(v))
      if (!seen[e.to]) seen[e.to] = 1, todo.push_back(e.to);
  }
  return n;
}

// The floor (the largest horizontal-up plane) is ground: most of the area its points cover is walkable, in one
// connected piece. Area covered: the 20 cm cells, across up, that its points fall in; walkable: those holding a
// walkable voxel of the floor.
TEST(ScanFloor, IsWalkableAsOnePieceAtTheScansOwnScale) {
  ARSURF_REQUIRE_DATA(file, "scenes/pcl_room_scan1.pcd");
  test::DetectedMap d;
  ASSERT_NO_FATAL_FAILURE(test::detectAndMap(file, d));
  const NavMap* map = &d.map;
  const core::Cloud* cloud = &d.cloud;
  const core::Segmentation* seg = &d.seg;
  ASSERT_NE(map->up.floor, 0u) << "a floor was detected";
  EXPECT_GT(map->params.voxelM, 0.05f) << "the voxel grew with the scan's spacing";

  const Eigen::Matrix3f R = rotationTaking(map->up.direction);
  const auto cellOf = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f q = R * p / 0.2f;
    return std::pair{int(std::floor(q.x())), int(std::floor(q.y()))};
  };
  std::vector<std::pair<int, int>> covered, walked;
  for (std::size_t i = 0; i < cloud->size(); ++i)
    if (seg->labels[i] == map->up.floor) covered.push_back(cellOf(cloud->positions[i]));
  std::size_t onFloor = 0, largest = 0;
  for (std::uint32_t n = 0; n < map->graph.nodes(); ++n) {
    if (map->surface[map->nodeVoxel[n]] != map->up.floor) continue;
    ++onFloor;
    walked.push_back(cellOf(map->graph.position[n]));
    if (largest < map->graph.nodes() / 2) largest = std::max(largest, reached(map->graph, n));
  }
  for (auto* v : {&covered, &walked}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  std::size_t both = 0;
  for (const auto& c : walked) both += std::binary_search(covered.begin(), covered.end(), c) ? 1 : 0;
  const double share = double(both) / double(covered.size());
  std::printf("pcl_room_scan1: voxel %.0f mm, %zu walkable (%zu on the floor, surface #%u); %.1f %% of the floor's "
              "%zu cells of 20 cm walkable; the largest connected piece %zu nodes\n",
              1000.0 * double(map->params.voxelM), map->graph.nodes(), onFloor, map->up.floor, 100.0 * share,
              covered.size(), largest);
  EXPECT_GE(share, 0.5);
  EXPECT_GE(double(largest), 0.8 * double(onFloor)) << "one piece";

  NavParams fine;
  fine.adaptVoxel = false;
  auto at5 = buildNavMap(*cloud, seg, fine);
  ASSERT_TRUE(at5.ok());
  std::printf("at 5 cm: %zu walkable\n", at5->graph.nodes());
  EXPECT_LT(4 * at5->graph.nodes(), onFloor) << "at a depth frame's 5 cm the floor is holes";
}

}  // namespace
}  // namespace arsurf::nav
