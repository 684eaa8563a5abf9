// The shapes eval::scoreTypes compares: a built-in scene's exact geometry, and arsurf's typed surfaces. Shared by
// the primitive tests and the typing benchmark, so both count a right type alike.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "arsurf/core/segmentation.h"
#include "arsurf/eval/typing.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::test {

inline core::Shape shapeOf(scene::Primitive p) {
  switch (p) {
    case scene::Primitive::Plane: return core::Shape::Plane;
    case scene::Primitive::Sphere: return core::Shape::Sphere;
    case scene::Primitive::Cylinder: return core::Shape::Cylinder;
    case scene::Primitive::Cone: return core::Shape::Cone;
  }
  return core::Shape::FreeForm;
}

inline std::vector<eval::TypedShape> truthShapes(const scene::BuiltinScene& s) {
  std::vector<eval::TypedShape> out;
  for (const auto& g : s.surfaces) {
    eval::TypedShape t;
    t.label = g.label;
    t.shape = shapeOf(g.primitive);
    t.normal = g.normal;
    t.axis = g.axis;
    t.radius = g.radius;
    t.halfAngleDeg = float(double(g.halfAngle) * 180.0 / std::numbers::pi);
    out.push_back(t);
  }
  return out;
}

inline std::vector<eval::TypedShape> surfaceShapes(const core::Segmentation& seg) {
  std::vector<eval::TypedShape> out;
  for (const auto& s : seg.surfaces) {
    eval::TypedShape t;
    t.label = s.id;
    t.shape = s.primitive.shape;
    t.normal = s.normal;
    t.axis = s.primitive.axis;
    t.radius = s.primitive.radius;
    t.halfAngleDeg = s.primitive.halfAngleDeg;
    out.push_back(t);
  }
  return out;
}

}  // namespace arsurf::test
