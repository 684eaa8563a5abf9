// What a surface is, scored against ground truth: for each ground-truth surface, the machine region that holds most
// of its points, and whether that region's shape (plane, sphere, cylinder, cone) and parameters are the truth's.
// The same score for arsurf's typed surfaces and for another detector's shapes (CGAL's Efficient RANSAC in the
// benchmark), so that the two are counted alike.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "arsurf/core/surface.h"

namespace arsurf::eval {

// A shape with the parameters the score compares. Machine regions may be free-form (never right).
struct TypedShape {
  std::uint32_t label = 0;  // its label in the ground-truth or machine labelling (not 0)
  core::Shape shape = core::Shape::Plane;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // plane: unit normal (either sign)
  Eigen::Vector3f axis = Eigen::Vector3f::Zero();    // cylinder, cone: unit axis (either sign)
  float radius = 0.0f;                               // sphere, cylinder (m)
  float halfAngleDeg = 0.0f;                         // cone
};

// The curved primitives' tolerances are the targets ("what the surfaces are": radius within 5 %, axis within
// 3°). A plane is asked to be that plane, not a neighbour's: its normal within 10°, since the question is its type
// (a book's top seen with a strip of its side is 3° off and still a plane).
struct TypeTolerance {
  double radius = 0.05;            // relative, spheres and cylinders
  double axisDeg = 3.0;            // cylinders' and cones' axes
  double normalDeg = 10.0;         // planes' normals
  double halfAngle = 0.05;         // relative, cones
  std::uint32_t minPoints = 2000;  // smaller ground-truth surfaces are not scored (too few to tell a shape by)
};

struct TypeVerdict {
  std::uint32_t truthLabel = 0, truthPoints = 0;
  core::Shape truthShape = core::Shape::Plane;
  std::uint32_t machineLabel = 0;            // the region holding most of its points; 0 = none holds any
  core::Shape foundShape = core::Shape::FreeForm;
  bool right = false;
  std::string why;                           // empty when right: "a cylinder", "radius 0.31 for 0.25", ...
};

struct TypeReport {
  int planes = 0, planesRight = 0;  // ground-truth planes scored, and typed right
  int curved = 0, curvedRight = 0;  // ground-truth spheres, cylinders and cones
  std::vector<TypeVerdict> surfaces;  // one per scored ground-truth surface, in `truth`'s order
};

// Scores `machine` (labels per point, 0 = no region) against `groundTruth` (0 = no surface) over the same points.
// `truth` and `found` describe their regions by label; a machine label missing from `found` counts as free-form.
// A region's verdict: the shape must match, then the radius, the axis (or a plane's normal) and a cone's
// half-angle be within `tolerance` of the truth's. Precondition: the two spans have the same length.
TypeReport scoreTypes(std::span<const std::uint32_t> groundTruth, std::span<const std::uint32_t> machine,
                      std::span<const TypedShape> truth, std::span<const TypedShape> found,
                      const TypeTolerance& tolerance = {});

}  // namespace arsurf::eval
