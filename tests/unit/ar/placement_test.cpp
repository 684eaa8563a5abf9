// Placement on the built-in room, whose planes and ball are known exactly (scene::GroundTruthSurface). The
// segmentation is the scene's ground-truth labelling, so these tests measure the placement alone.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "arsurf/ar/placement.h"
#include "arsurf/core/geometry.h"
#include "arsurf/core/sensor_noise.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::ar {
namespace {

struct Room {
  core::Cloud cloud;
  core::Segmentation seg;
  std::vector<scene::GroundTruthSurface> truth;
  const scene::GroundTruthSurface& named(const std::string& n) const {
    for (const auto& t : truth)
      if (t.name == n) return t;
    ADD_FAILURE() << "no " << n;
    return truth.front();
  }
};

const Room& room() {
  static const Room r = [] {
    Room x;
    auto s = scene::makeBuiltin("room");
    EXPECT_TRUE(s.ok());
    x.cloud = s->cloud;
    x.truth = s->surfaces;
    x.seg.labels = x.cloud.labels;
    std::uint32_t maxLabel = 0;
    for (const auto& t : x.truth) maxLabel = std::max(maxLabel, t.label);
    x.seg.surfaces.resize(maxLabel);
    std::vector<core::Moments> m(maxLabel + 1);
    for (std::size_t i = 0; i < x.cloud.size(); ++i)
      if (x.cloud.isValid(i) && x.seg.labels[i]) m[x.seg.labels[i]].add(x.cloud.positions[i]);
    for (std::uint32_t l = 1; l <= maxLabel; ++l) {
      x.seg.surfaces[l - 1].id = l;
      x.seg.surfaces[l - 1].centroid = m[l].empty() ? Eigen::Vector3f::Zero() : m[l].mean();
    }
    for (const auto& t : x.truth) {
      auto& s2 = x.seg.surfaces[t.label - 1];
      s2.type = t.primitive == scene::Primitive::Plane ? core::SurfaceType::Plane : core::SurfaceType::Curved;
      s2.orientation = t.name == "floor" ? core::Orientation::HorizontalUp : core::Orientation::Vertical;
      s2.normal = core::orientToward(t.normal, s2.centroid, Eigen::Vector3f::Zero());  // as the detector faces it
      s2.pointCount = static_cast<std::uint32_t>(m[t.label].weight());
    }
    return x;
  }();
  return r;
}

// A floor point seen by the sensor: the ray through pixel (320, 400) meets the floor plane n·x + d = 0 there.
Eigen::Vector3f floorPoint(const scene::GroundTruthSurface& floor) {
  const Eigen::Vector3f ray = Eigen::Vector3f((320 - 319.5f) / 525.0f, (400 - 239.5f) / 525.0f, 1.0f).normalized();
  return ray * (-floor.d / floor.normal.dot(ray));
}

// docs/method.md §6 / the issue: normal error < 1°, base height error below the depth noise at that distance.
TEST(Placement, OnTheFloorTheNormalIsWithinOneDegreeAndTheBaseWithinTheNoise) {
  const Room& r = room();
  const auto& floor = r.named("floor");
  const Eigen::Vector3f at = floorPoint(floor);
  auto p = placeOnSurface(r.cloud, r.seg, floor.label, at, Eigen::Vector3f::Zero());
  ASSERT_TRUE(p.ok()) << p.error().message;
  const double angle = core::radToDeg(core::angleBetween(p->normal, floor.normal));
  EXPECT_LT(angle, 1.0);
  const double height = std::abs(floor.normal.dot(p->position) + floor.d);
  EXPECT_LT(height, core::DepthNoise{}.sigma(at.norm())) << "base " << height << " m off the true floor";
  EXPECT_GT(p->inlierRatio, 0.9f);
  EXPECT_LT(double(p->rmsM), 2.5 * core::DepthNoise{}.sigma(at.norm()));
  EXPECT_FALSE(p->local);
  std::printf("floor: normal error %.3f deg, base error %.2f mm, inliers %.1f %%, rms %.2f mm\n", angle,
              1000 * height, 100.0 * double(p->inlierRatio), 1000.0 * double(p->rmsM));
}

TEST(Placement, TheFrameIsARCoresYUpXAcrossTheViewRay) {
  const Room& r = room();
  const auto& floor = r.named("floor");
  auto p = placeOnSurface(r.cloud, r.seg, floor.label, floorPoint(floor), Eigen::Vector3f::Zero());
  ASSERT_TRUE(p.ok());
  const Eigen::Matrix3f R = p->pose.topLeftCorner<3, 3>();
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-5f));
  EXPECT_NEAR(R.determinant(), 1.0f, 1e-5f);
  EXPECT_TRUE(R.col(1).isApprox(p->normal, 1e-6f));
  EXPECT_NEAR(R.col(0).dot(p->position.normalized()), 0.0f, 1e-5f) << "X is perpendicular to the view ray";
  EXPECT_GT(p->normal.dot(-p->position), 0.0f) << "the normal faces the eye";
}

// A prebuilt model has no sensor, and its viewer may look at the floor from anywhere, below it too: a floor's
// normal is its up (as the detector faced it), wherever the eye is; a wall's faces the eye.
TEST(Placement, AFloorSeenFromBelowStillFacesUpAndAWallFacesTheEye) {
  const Room& r = room();
  const auto& floor = r.named("floor");
  const Eigen::Vector3f up = r.seg.surfaces[floor.label - 1].normal;
  const Eigen::Vector3f below = floorPoint(floor) - 2.0f * up;
  auto p = placeOnSurface(r.cloud, r.seg, floor.label, floorPoint(floor), below);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_GT(p->normal.dot(up), 0.99f) << "the model stands on the floor, not under it";
  const auto& wall = r.named("wall-left");
  const Eigen::Vector3f c = r.seg.surfaces[wall.label - 1].centroid;
  for (const float side : {1.0f, -1.0f}) {
    const Eigen::Vector3f eye = c + side * wall.normal;
    auto w = placeOnSurface(r.cloud, r.seg, wall.label, std::nullopt, eye);
    ASSERT_TRUE(w.ok()) << w.error().message;
    EXPECT_GT(w->normal.dot(eye - w->position), 0.0f) << "the wall's normal faces the eye, on side " << side;
  }
}

TEST(Placement, WithoutAPointItGoesToTheCentreAndIsRepeatable) {
  const Room& r = room();
  const auto& floor = r.named("floor");
  auto a = placeOnSurface(r.cloud, r.seg, floor.label, std::nullopt, Eigen::Vector3f::Zero());
  auto b = placeOnSurface(r.cloud, r.seg, floor.label, std::nullopt, Eigen::Vector3f::Zero());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->pose, b->pose) << "seeded RANSAC: the same pose every run";
  EXPECT_LT((a->position - r.seg.surfaces[floor.label - 1].centroid).norm(), 0.05f);
}

TEST(Placement, APointOffTheSurfaceIsRefused) {
  const Room& r = room();
  const auto& floor = r.named("floor");
  const Eigen::Vector3f above = floorPoint(floor) + 0.5f * floor.normal;  // half a metre above the floor
  auto p = placeOnSurface(r.cloud, r.seg, floor.label, above, Eigen::Vector3f::Zero());
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("is not on surface"), std::string::npos) << p.error().message;
  EXPECT_FALSE(placeOnSurface(r.cloud, r.seg, 999, std::nullopt, Eigen::Vector3f::Zero()).ok());
}

// On the ball the plane is fitted around the hit point: its normal is the sphere's radial direction there (a cap
// of 15 cm on a ball of radius r tilts a least-squares plane by nothing, by symmetry; noise allows a few degrees).
TEST(Placement, OnTheBallTheLocalPlaneIsTangent) {
  const Room& r = room();
  const auto& ball = r.named("sphere");
  const Eigen::Vector3f toEye = (-ball.center).normalized();
  const Eigen::Vector3f at = ball.center + ball.radius * toEye;  // the point nearest the sensor
  auto p = placeOnSurface(r.cloud, r.seg, ball.label, at, Eigen::Vector3f::Zero());
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_TRUE(p->local);
  EXPECT_LT(core::radToDeg(core::angleBetween(p->normal, toEye)), 5.0);
}

// A model stands on the plane: after the pose, its lowest vertices lie on the plane, and it is as tall as asked.
TEST(Placement, TheModelsBaseSitsOnThePlaneAtTheAskedHeight) {
  const Room& r = room();
  const auto& floor = r.named("floor");
  auto p = placeOnSurface(r.cloud, r.seg, floor.label, floorPoint(floor), Eigen::Vector3f::Zero());
  ASSERT_TRUE(p.ok());
  core::Model m;
  core::MeshPart part;
  part.positions = {{-1, 5, -1}, {1, 5, -1}, {0, 9, 1}};  // a model 4 units tall with its base at y = 5
  part.indices = {0, 1, 2};
  m.parts.push_back(part);
  const Eigen::Matrix4f pose = modelPose(m, p.value(), 0.3f, 30.0f);
  const core::Plane plane{p->normal, -p->normal.dot(p->position)};
  const Eigen::Vector3f base = (pose * Eigen::Vector4f(-1, 5, -1, 1)).head<3>();
  const Eigen::Vector3f top = (pose * Eigen::Vector4f(0, 9, 1, 1)).head<3>();
  EXPECT_NEAR(plane.signedDistance(base), 0.0f, 1e-5f);
  EXPECT_NEAR(plane.signedDistance(top), 0.3f, 1e-5f) << "0.3 m tall, standing up along the normal";
}

}  // namespace
}  // namespace arsurf::ar
