// World: camera orientation and shape builders for the built-in scenes.
#include "world.h"

#include "arsurf/core/rng.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace arsurf::scene {

Eigen::Matrix3d cameraLookRotation(double yaw, double pitch, double roll) {
  const Eigen::Vector3d ahead(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const Eigen::Vector3d levelRight(std::sin(yaw), -std::cos(yaw), 0.0);  // ahead × up, before the roll
  const Eigen::Vector3d levelDown = ahead.cross(levelRight);             // right × down = ahead (right-handed)
  // Rolling the camera clockwise (as it sees it) turns its right axis toward its down axis.
  const Eigen::Vector3d right = std::cos(roll) * levelRight + std::sin(roll) * levelDown;
  const Eigen::Vector3d down = ahead.cross(right);
  Eigen::Matrix3d r;
  r.col(0) = right;
  r.col(1) = down;
  r.col(2) = ahead;
  return r;
}

int addQuad(World& w, const Eigen::Vector3d& corner, const Eigen::Vector3d& edge0, const Eigen::Vector3d& edge1,
            int material) {
  assert(std::abs(edge0.dot(edge1)) < 1e-9 && "addQuad: the edges must be orthogonal");
  Shape s;
  s.kind = ShapeKind::Quad;
  s.origin = corner;
  s.frame.col(0) = edge0.normalized();
  s.frame.col(1) = edge1.normalized();
  s.frame.col(2) = s.frame.col(0).cross(s.frame.col(1));
  s.size = Eigen::Vector3d(edge0.norm(), edge1.norm(), 0.0);
  s.parts.fill(Part{-1, material});
  w.shapes.push_back(s);
  return static_cast<int>(w.shapes.size()) - 1;
}

int addBox(World& w, const Eigen::Vector3d& center, double yaw, const Eigen::Vector3d& halfSize, int material) {
  Shape s;
  s.kind = ShapeKind::Box;
  s.origin = center;
  s.frame = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.size = halfSize;
  s.boundCenter = center;
  s.boundRadius = halfSize.norm();
  s.parts.fill(Part{-1, material});
  w.shapes.push_back(s);
  return static_cast<int>(w.shapes.size()) - 1;
}

int addCylinder(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
                int material) {
  Shape s;
  s.kind = ShapeKind::Cylinder;
  s.origin = baseCenter;
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d helper = std::abs(a.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  s.frame.col(0) = helper.cross(a).normalized();
  s.frame.col(1) = a.cross(s.frame.col(0));
  s.frame.col(2) = a;
  s.size = Eigen::Vector3d(radius, radius, height);
  s.boundCenter = baseCenter + 0.5 * height * a;
  s.boundRadius = std::hypot(radius, 0.5 * height);
  s.parts.fill(Part{-1, material});
  w.shapes.push_back(s);
  return static_cast<int>(w.shapes.size()) - 1;
}

int addSphere(World& w, const Eigen::Vector3d& center, double radius, int material) {
  Shape s;
  s.kind = ShapeKind::Sphere;
  s.origin = center;
  s.size = Eigen::Vector3d::Constant(radius);
  s.boundCenter = center;
  s.boundRadius = radius;
  s.parts.fill(Part{-1, material});
  w.shapes.push_back(s);
  return static_cast<int>(w.shapes.size()) - 1;
}

int addBoxFaceSurface(World& w, int shape, int part, std::string name) {
  Shape& s = w.shapes[static_cast<std::size_t>(shape)];
  assert(s.kind == ShapeKind::Box && part >= 0 && part < 6 && "addBoxFaceSurface: a face of a box");
  const int axis = part / 2;
  const double sign = part % 2 == 0 ? 1.0 : -1.0;
  const Eigen::Vector3d normal = sign * s.frame.col(axis);
  const int id = w.addPlaneSurface(std::move(name), normal, s.origin + s.size[axis] * normal);
  s.parts[static_cast<std::size_t>(part)].surface = id;
  return id;
}

std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  core::Rng r(seed ^ (0xA0761D6478BD642Full * (stream + 1)));
  return r.next();
}

void addVisibleBoxSides(World& w, int shape, const char* frontName, const char* sideName) {
  const Shape& s = w.shapes[static_cast<std::size_t>(shape)];
  std::array<std::pair<double, int>, 4> facing{};
  for (int part = 0; part < 4; ++part) {
    const int axis = part / 2;
    const Eigen::Vector3d n = (part % 2 == 0 ? 1.0 : -1.0) * s.frame.col(axis);
    const Eigen::Vector3d faceCenter = s.origin + s.size[axis] * n;
    facing[static_cast<std::size_t>(part)] = {n.dot((w.cameraPosition - faceCenter).normalized()), part};
  }
  std::sort(facing.begin(), facing.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (facing[0].first > 0.0) addBoxFaceSurface(w, shape, facing[0].second, frontName);
  if (facing[1].first > 0.0) addBoxFaceSurface(w, shape, facing[1].second, sideName);
}

}  // namespace arsurf::scene
