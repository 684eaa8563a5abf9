// Where placed models stand and how they move (ar/spots.h), on hand-made geometry whose answers follow from it:
// a plane z = 0, a camera motion of known rotation and shift, a box model of known size.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "arsurf/ar/spots.h"

namespace arsurf::ar {
namespace {

// A 1 m × 1 m grid of points on z = 0 (1 cm apart) as surface 1, with a point off it (surface 0) and an invalid one.
struct Floor {
  core::Cloud cloud;
  core::Segmentation seg;
  Floor() {
    for (int y = 0; y <= 100; ++y)
      for (int x = 0; x <= 100; ++x) cloud.positions.emplace_back(0.01f * float(x), 0.01f * float(y), 0.0f);
    seg.labels.assign(cloud.positions.size(), 1);
    cloud.positions.emplace_back(5.0f, 5.0f, 1.0f);
    seg.labels.push_back(0);
    cloud.positions.emplace_back(std::nanf(""), 0.0f, 0.0f);
    seg.labels.push_back(0);
    core::Surface s;
    s.id = 1;
    s.type = core::SurfaceType::Plane;
    s.orientation = core::Orientation::HorizontalUp;
    s.centroid = {0.5f, 0.5f, 0.0f};
    s.plane = {0.0f, 0.0f, 1.0f, 0.0f};
    s.normal = {0.0f, 0.0f, 1.0f};
    s.pointCount = 101 * 101;
    seg.surfaces.push_back(s);
  }
};

Placement standingAt(const Eigen::Vector3f& at) {
  Placement p;
  p.position = at;
  p.normal = Eigen::Vector3f::UnitZ();
  p.pose.block<3, 1>(0, 3) = at;
  return p;
}

TEST(Spots, TheSpotInViewIsThePointNearestTheViewAxisPulledTowardTheCentre) {
  const Floor f;
  // Looking straight down at (0.9, 0.5): the nearest point of the grid is (0.9, 0.5), 40 cm from the centre
  // (0.5, 0.5); pulled 10 cm toward it, (0.8, 0.5).
  const Eigen::Vector3f spot = spotInView(f.cloud, f.seg, 1, {0.9f, 0.5f, 2.0f}, {0.0f, 0.0f, -1.0f});
  EXPECT_NEAR(spot.x(), 0.8f, 1e-4f);
  EXPECT_NEAR(spot.y(), 0.5f, 1e-4f);
  // Within 10 cm of the centre it goes to the centre, no farther.
  const Eigen::Vector3f near = spotInView(f.cloud, f.seg, 1, {0.55f, 0.5f, 2.0f}, {0.0f, 0.0f, -1.0f});
  EXPECT_NEAR((near - Eigen::Vector3f(0.5f, 0.5f, 0.0f)).norm(), 0.0f, 1e-4f);
}

TEST(Spots, TheNearestValidPointSkipsInvalidOnes) {
  const Floor f;
  const auto i = nearestValidPoint(f.cloud, {0.0f, 0.0f, -0.1f});  // the invalid point is NaN, never nearest
  ASSERT_TRUE(i);
  EXPECT_EQ(*i, 0u);
  EXPECT_EQ(*nearestValidPoint(f.cloud, {5.0f, 5.0f, 0.9f}), f.cloud.size() - 2) << "the point off the floor";
  EXPECT_FALSE(nearestValidPoint(core::Cloud{}, Eigen::Vector3f::Zero()));
}

TEST(Spots, TheRaisedSurfaceIsTheLargestPlaneFacingUpOtherThanTheFloor) {
  core::Segmentation seg;
  const auto add = [&](core::SurfaceType t, core::Orientation o, std::uint32_t points) {
    core::Surface s;
    s.id = std::uint32_t(seg.surfaces.size() + 1);
    s.type = t;
    s.orientation = o;
    s.pointCount = points;
    seg.surfaces.push_back(s);
  };
  add(core::SurfaceType::Plane, core::Orientation::HorizontalUp, 5000);   // 1: the floor
  add(core::SurfaceType::Plane, core::Orientation::Vertical, 4000);       // 2: a wall
  add(core::SurfaceType::Plane, core::Orientation::HorizontalUp, 900);    // 3: a table
  add(core::SurfaceType::Curved, core::Orientation::HorizontalUp, 2000);  // 4: a ball's top: not a support
  add(core::SurfaceType::Plane, core::Orientation::HorizontalUp, 300);    // 5: a box top
  EXPECT_EQ(largestRaisedSurface(seg, 1), 3u);
  EXPECT_EQ(largestRaisedSurface(seg, 3), 1u);
  seg.surfaces.resize(2);
  EXPECT_EQ(largestRaisedSurface(seg, 1), 0u) << "none";
}

TEST(Spots, FollowingASurfaceMovesWithTheCameraAndSettlesBackOntoThePlane) {
  const Floor f;
  const Placement start = standingAt({0.3f, 0.4f, 0.0f});
  // The camera turned 10 degrees about x and shifted: the model, moved by the motion, lands off the plane as the
  // new frame sees it (the plane itself has not moved: the same plane, z = 0), and is set back onto it.
  Eigen::Isometry3f motion = Eigen::Isometry3f::Identity();
  motion.linear() = Eigen::AngleAxisf(10.0f * 3.14159265f / 180.0f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  motion.translation() = Eigen::Vector3f(0.05f, 0.0f, 0.02f);
  const Placement moved = followSurface(start, motion, &f.seg.surfaces[0]);
  EXPECT_NEAR(moved.position.z(), 0.0f, 1e-5f) << "on the plane";
  EXPECT_NEAR(moved.normal.dot(Eigen::Vector3f::UnitZ()), 1.0f, 1e-5f) << "its up is the plane's normal";
  EXPECT_NEAR((moved.pose.block<3, 1>(0, 3) - moved.position).norm(), 0.0f, 1e-5f) << "pose and position agree";
  const Eigen::Vector3f up = moved.pose.block<3, 3>(0, 0) * Eigen::Vector3f::UnitZ();
  EXPECT_NEAR(up.dot(Eigen::Vector3f::UnitZ()), 1.0f, 1e-5f) << "the pose turned with it";
  // A frame that does not show its surface: the motion alone.
  const Placement lost = followSurface(start, motion, nullptr);
  EXPECT_NEAR((lost.position - motion * start.position).norm(), 0.0f, 1e-6f);
}

TEST(Spots, ARayMeetsThePlaneAheadAndSlidingMovesPoseAndPositionTogether) {
  const Placement p = standingAt({0.3f, 0.4f, 0.0f});
  const auto hit = rayOnPlane(p, {1.0f, 1.0f, 2.0f}, {1.0f, 1.0f, 1.0f});
  ASSERT_TRUE(hit);
  EXPECT_NEAR((*hit - Eigen::Vector3f(1.0f, 1.0f, 0.0f)).norm(), 0.0f, 1e-6f);
  EXPECT_FALSE(rayOnPlane(p, {1.0f, 1.0f, 2.0f}, {2.0f, 1.0f, 2.0f})) << "along the plane";
  EXPECT_FALSE(rayOnPlane(p, {1.0f, 1.0f, 2.0f}, {1.0f, 1.0f, 3.0f})) << "pointing away";
  const Placement slid = slidTo(p, *hit);
  EXPECT_EQ(slid.position, *hit);
  EXPECT_NEAR((slid.pose.block<3, 1>(0, 3) - *hit).norm(), 0.0f, 1e-6f);
}

TEST(Spots, AFootprintIsHalfTheLargerWidthScaledToTheDrawnHeight) {
  core::Model box;
  core::MeshPart part;
  part.positions = {{-0.2f, 0.0f, -0.1f}, {0.2f, 0.5f, 0.1f}, {0.0f, 0.25f, 0.0f}};
  part.indices = {0, 1, 2};
  box.parts.push_back(part);
  EXPECT_NEAR(footprintRadius(box, 0.0f), 0.2f, 1e-6f) << "its own size: 0.4 m wide";
  EXPECT_NEAR(footprintRadius(box, 1.0f), 0.4f, 1e-6f) << "drawn twice as tall";
}

}  // namespace
}  // namespace arsurf::ar
