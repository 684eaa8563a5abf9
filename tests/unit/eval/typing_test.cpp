// eval::scoreTypes on hand-built labellings: each ground-truth surface is judged by the region holding most of its
// points, its shape first, then its parameters against the tolerances.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <vector>

#include "arsurf/eval/typing.h"

namespace arsurf::eval {
namespace {

using core::Shape;

TypedShape plane(std::uint32_t label, Eigen::Vector3f normal) {
  TypedShape t;
  t.label = label, t.shape = Shape::Plane, t.normal = normal;
  return t;
}

TypedShape cylinder(std::uint32_t label, float radius, Eigen::Vector3f axis) {
  TypedShape t;
  t.label = label, t.shape = Shape::Cylinder, t.radius = radius, t.axis = axis;
  return t;
}

// Truth: 3000 points of a floor (label 1), 2500 of a cylinder (label 2), 100 of a small face (label 3).
std::vector<std::uint32_t> truthLabels() {
  std::vector<std::uint32_t> gt(3000, 1);
  gt.insert(gt.end(), 2500, 2);
  gt.insert(gt.end(), 100, 3);
  gt.insert(gt.end(), 50, 0);
  return gt;
}

const std::vector<TypedShape> kTruth = {plane(1, Eigen::Vector3f::UnitY()),
                                        cylinder(2, 0.25f, Eigen::Vector3f::UnitY()),
                                        plane(3, Eigen::Vector3f::UnitX())};

TEST(TypeScore, TheMajorityRegionsShapeAndParametersDecide) {
  // The floor: 2000 points in machine region 7 (a plane 5° off: within 10°), 1000 in region 8. The cylinder: all
  // in region 9, a cylinder 4 % too wide and 2° off. The small face is under minPoints and not scored.
  std::vector<std::uint32_t> machine(truthLabels().size(), 0);
  for (std::size_t i = 0; i < 2000; ++i) machine[i] = 7;
  for (std::size_t i = 2000; i < 3000; ++i) machine[i] = 8;
  for (std::size_t i = 3000; i < 5500; ++i) machine[i] = 9;
  const Eigen::Vector3f tilted = Eigen::AngleAxisf(5.0f * 3.14159265f / 180.0f, Eigen::Vector3f::UnitZ()) *
                                 Eigen::Vector3f::UnitY();
  const Eigen::Vector3f leaning = Eigen::AngleAxisf(2.0f * 3.14159265f / 180.0f, Eigen::Vector3f::UnitX()) *
                                  Eigen::Vector3f::UnitY();
  const std::vector<TypedShape> found = {plane(7, -tilted), plane(8, Eigen::Vector3f::UnitX()),
                                         cylinder(9, 0.26f, leaning)};
  const TypeReport r = scoreTypes(truthLabels(), machine, kTruth, found);
  ASSERT_EQ(r.surfaces.size(), 2u);
  EXPECT_EQ(r.planes, 1);
  EXPECT_EQ(r.planesRight, 1);
  EXPECT_EQ(r.curved, 1);
  EXPECT_EQ(r.curvedRight, 1);
  EXPECT_EQ(r.surfaces[0].machineLabel, 7u);
  EXPECT_EQ(r.surfaces[0].truthPoints, 3000u);
  EXPECT_TRUE(r.surfaces[1].why.empty()) << r.surfaces[1].why;
}

TEST(TypeScore, AWrongShapeARadiusOrAnAxisOffIsWrongAndSaysWhy) {
  std::vector<std::uint32_t> machine(truthLabels().size(), 0);
  for (std::size_t i = 0; i < 3000; ++i) machine[i] = 1;
  for (std::size_t i = 3000; i < 5500; ++i) machine[i] = 2;
  const Eigen::Vector3f off = Eigen::AngleAxisf(4.0f * 3.14159265f / 180.0f, Eigen::Vector3f::UnitX()) *
                              Eigen::Vector3f::UnitY();
  struct Case {
    TypedShape floorAs, cylinderAs;
    const char *floorWhy, *cylinderWhy;
  };
  TypedShape cone;
  cone.label = 1, cone.shape = Shape::Cone, cone.axis = Eigen::Vector3f::UnitY(), cone.halfAngleDeg = 40.0f;
  const Case cases[] = {
      {cone, cylinder(2, 0.30f, Eigen::Vector3f::UnitY()), "a cone of half-angle 40 deg", "radius 0.300 m for 0.250"},
      {plane(1, Eigen::Vector3f::UnitX()), cylinder(2, 0.25f, off), "normal 90.0 deg off", "axis 4.0 deg off"},
  };
  for (const Case& c : cases) {
    TypedShape f = c.floorAs, g = c.cylinderAs;
    f.label = 1, g.label = 2;
    const std::vector<TypedShape> found = {f, g};
    const TypeReport r = scoreTypes(truthLabels(), machine, kTruth, found);
    ASSERT_EQ(r.surfaces.size(), 2u);
    EXPECT_EQ(r.planesRight + r.curvedRight, 0);
    EXPECT_EQ(r.surfaces[0].why, c.floorWhy);
    EXPECT_EQ(r.surfaces[1].why, c.cylinderWhy);
  }
}

TEST(TypeScore, ASurfaceInNoRegionIsNotFoundAndARegionWithoutAShapeIsFreeForm) {
  std::vector<std::uint32_t> machine(truthLabels().size(), 0);
  for (std::size_t i = 3000; i < 5500; ++i) machine[i] = 5;  // region 5 has no entry in `found`
  const TypeReport r = scoreTypes(truthLabels(), machine, kTruth, std::vector<TypedShape>{});
  ASSERT_EQ(r.surfaces.size(), 2u);
  EXPECT_EQ(r.surfaces[0].why, "not found");
  EXPECT_EQ(r.surfaces[1].foundShape, Shape::FreeForm);
  EXPECT_EQ(r.surfaces[1].why, "a free-form");
}

}  // namespace
}  // namespace arsurf::eval
