// A curved surface's outline (Primitive::edgeEnds): a cylinder's rims and sides, a cone's rims, on the primitive and
// over the ranges its record gives. The truth is the primitive's own geometry.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "arsurf/core/surface.h"

namespace arsurf::core {
namespace {

constexpr float kDeg = 3.14159265f / 180.0f;

TEST(PrimitiveOutline, ACylindersRimsAndSidesLieOnItOverItsRanges) {
  Primitive c;
  c.shape = Shape::Cylinder;
  c.center = {0.2f, -0.1f, 2.0f};
  c.axis = Eigen::Vector3f(0.0f, -1.0f, 0.2f).normalized();
  c.reference = c.axis.unitOrthogonal();
  c.radius = 0.15f;
  c.axialMin = -0.3f, c.axialMax = 0.3f;
  c.angleMinDeg = -70.0f, c.angleMaxDeg = 80.0f;
  const std::vector<Eigen::Vector3f> ends = c.edgeEnds();
  // 150° in steps of at most 10°: 15 segments a rim, and the two sides.
  ASSERT_EQ(ends.size(), 2u * (2u * 15u + 2u));
  const Eigen::Vector3f side = c.axis.cross(c.reference);
  for (const Eigen::Vector3f& p : ends) {
    const Eigen::Vector3f q = p - c.center;
    const float h = q.dot(c.axis);
    const Eigen::Vector3f radial = q - h * c.axis;
    EXPECT_NEAR(radial.norm(), c.radius, 1e-5f) << "on the cylinder";
    EXPECT_GE(h, c.axialMin - 1e-5f);
    EXPECT_LE(h, c.axialMax + 1e-5f);
    const float angle = std::atan2(radial.dot(side), radial.dot(c.reference)) / kDeg;
    EXPECT_GE(angle, c.angleMinDeg - 1e-3f);
    EXPECT_LE(angle, c.angleMaxDeg + 1e-3f);
  }
  // The rims' segments: chords of 10° (150° in 15 steps).
  for (std::size_t k = 0; k < 2 * 2 * 15; k += 2)
    EXPECT_NEAR((ends[k + 1] - ends[k]).norm(), 2.0f * c.radius * std::sin(5.0f * kDeg), 1e-5f);
  // The sides: the last two segments run along the axis, the full height, at the range's ends.
  const Eigen::Vector3f s1 = ends[ends.size() - 3] - ends[ends.size() - 4];
  EXPECT_NEAR(std::abs(s1.dot(c.axis)), c.axialMax - c.axialMin, 1e-5f);
}

TEST(PrimitiveOutline, AWholeCylinderHasNoSidesAConeHasTwoWholeRimsAndASphereNone) {
  Primitive c;
  c.shape = Shape::Cylinder;
  c.axis = Eigen::Vector3f::UnitY();
  c.reference = Eigen::Vector3f::UnitX();
  c.radius = 0.1f;
  c.axialMin = -0.2f, c.axialMax = 0.2f;
  c.angleMinDeg = -180.0f, c.angleMaxDeg = 180.0f;
  EXPECT_EQ(c.edgeEnds().size(), 2u * 2u * 36u) << "two rims of 36 segments, no sides";

  Primitive cone;
  cone.shape = Shape::Cone;
  cone.center = {0.0f, 0.5f, 2.0f};  // the apex
  cone.axis = Eigen::Vector3f(0.0f, 1.0f, 0.0f);
  cone.halfAngleDeg = 20.0f;
  cone.axialMin = 0.1f, cone.axialMax = 0.4f;
  const std::vector<Eigen::Vector3f> ends = cone.edgeEnds();
  ASSERT_EQ(ends.size(), 2u * 2u * 36u);
  for (const Eigen::Vector3f& p : ends) {
    const Eigen::Vector3f q = p - cone.center;
    const float h = q.dot(cone.axis);
    EXPECT_TRUE(std::abs(h - cone.axialMin) < 1e-5f || std::abs(h - cone.axialMax) < 1e-5f) << h;
    EXPECT_NEAR((q - h * cone.axis).norm(), h * std::tan(cone.halfAngleDeg * kDeg), 1e-5f) << "on the cone";
  }

  Primitive broken = c;  // a record no fit gives: nothing drawn rather than garbage
  broken.angleMaxDeg = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(broken.edgeEnds().empty());
  broken = c;
  broken.angleMinDeg = -1e30f;
  EXPECT_LE(broken.edgeEnds().size(), 2u * 2u * 36u + 4u) << "a range past a whole turn is a whole turn";

  Primitive sphere;
  sphere.shape = Shape::Sphere;
  sphere.radius = 0.2f;
  EXPECT_TRUE(sphere.edgeEnds().empty());
  Surface freeForm;
  freeForm.type = SurfaceType::Curved;
  freeForm.primitive.shape = Shape::FreeForm;
  EXPECT_TRUE(outlineEnds(freeForm).empty());
  Surface plane;  // not traced yet
  EXPECT_TRUE(outlineEnds(plane).empty());
}

}  // namespace
}  // namespace arsurf::core
