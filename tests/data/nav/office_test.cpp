// Navigation on a real Kinect frame: PCL's office1.pcd (../shared/data/organized/pcl), an office seen from the door
// side with a chair, a bag and a box on a floor that runs from 2.3 m to 4.9 m away. Looked at (the README's picture):
// the walkable tiles cover the free floor between the chair and the bag, the desk and the box top; the path runs
// over the floor.
#include <gtest/gtest.h>

#include <cmath>

#include "arsurf/nav/navigation.h"
#include "arsurf_test/data.h"
#include "detected_map.h"

namespace arsurf::nav {
namespace {

TEST(OfficeFrame, APathOverTheFloorStaysOnTheDetectedFloor) {
  ARSURF_REQUIRE_DATA(file, "organized/pcl/office1.pcd");
  test::DetectedMap d;
  ASSERT_NO_FATAL_FAILURE(test::detectAndMap(file, d));
  const NavMap* map = &d.map;
  // The floor: the detected surface under the point (−0.35, 1.40, 3.30), between the chair and the bag.
  const auto s = map->nearestNode({-0.35f, 1.40f, 3.30f}, 0.3f), t = map->nearestNode({0.35f, 1.36f, 4.05f}, 0.3f);
  ASSERT_TRUE(s && t) << "walkable ground near both ends";
  const std::uint32_t floor = map->surface[map->nodeVoxel[*s]];
  ASSERT_NE(floor, 0u);
  EXPECT_EQ(map->surface[map->nodeVoxel[*t]], floor);
  const auto path = aStar(map->graph, *s, *t);
  ASSERT_TRUE(path.has_value());
  std::printf("office1: %zu walkable voxels, path %.2f m over %zu nodes, floor is surface #%u\n", map->graph.nodes(),
              path->lengthM, path->nodes.size(), floor);
  std::size_t onFloor = 0;
  for (std::uint32_t n : path->nodes) onFloor += map->surface[map->nodeVoxel[n]] == floor ? 1 : 0;
  EXPECT_EQ(onFloor, path->nodes.size()) << "every step on the floor";
  const double straight = double((map->graph.position[*t] - map->graph.position[*s]).norm());
  EXPECT_GE(path->lengthM, straight);
  EXPECT_LT(path->lengthM, 1.5 * straight) << "no detour on open floor";
  // Up: within 20° of the sensor's −y (the camera is held level, looking a little down).
  EXPECT_GT(map->up.direction.dot(-Eigen::Vector3f::UnitY()), std::cos(20.0f * 3.14159265f / 180.0f));
}

}  // namespace
}  // namespace arsurf::nav
