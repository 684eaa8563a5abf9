// World: camera orientation and shape builders for the built-in scenes.
#include "world.h"

#include "arsurf/core/rng.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <utility>

namespace arsurf::scene {

namespace {

// A right-handed frame whose axis 2 is `axis` (normalized); axes 0 and 1 are any perpendicular pair.
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d helper = std::abs(a.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  Eigen::Matrix3d f;
  f.col(0) = helper.cross(a).normalized();
  f.col(1) = a.cross(f.col(0));
  f.col(2) = a;
  return f;
}

}  // namespace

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

// A shape about an axis (a cylinder, a cone): `origin` the centre of its base, axis 2 along `axis`, size (radius,
// radius, height), bounded by the sphere about its middle.
static int addAxialShape(World& w, ShapeKind kind, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis,
                  double radius, double height, int material) {
  Shape s;
  s.kind = kind;
  s.origin = baseCenter;
  s.frame = frameAlong(axis);
  s.size = Eigen::Vector3d(radius, radius, height);
  s.boundCenter = baseCenter + 0.5 * height * s.frame.col(2);
  s.boundRadius = std::hypot(radius, 0.5 * height);
  s.parts.fill(Part{-1, material});
  w.shapes.push_back(s);
  return static_cast<int>(w.shapes.size()) - 1;
}

int addCylinder(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
                int material) {
  return addAxialShape(w, ShapeKind::Cylinder, baseCenter, axis, radius, height, material);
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

int addCone(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
            int material) {
  return addAxialShape(w, ShapeKind::Cone, baseCenter, axis, radius, height, material);
}

int addCap(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
           int material) {
  assert(height > 0.0 && height <= radius && "addCap: a dome of at most a hemisphere");
  Shape s;
  s.kind = ShapeKind::Cap;
  s.origin = baseCenter;
  s.frame = frameAlong(axis);
  s.size = Eigen::Vector3d(radius, radius, height);
  // Up to a hemisphere, the pole is no farther from the base's centre than the base's rim.
  s.boundCenter = baseCenter;
  s.boundRadius = capBaseRadius(s);
  s.parts.fill(Part{-1, material});
  w.shapes.push_back(s);
  return static_cast<int>(w.shapes.size()) - 1;
}

Eigen::Vector3d capSphereCenter(const Shape& cap) {
  return cap.origin + (cap.size.z() - cap.size.x()) * cap.frame.col(2);
}

double capBaseRadius(const Shape& cap) {
  return std::sqrt(cap.size.z() * (2.0 * cap.size.x() - cap.size.z()));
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

int addCurvedSurface(World& w, int shape, std::string name) {
  Shape& s = w.shapes[static_cast<std::size_t>(shape)];
  assert(s.kind != ShapeKind::Quad && s.kind != ShapeKind::Box && "addCurvedSurface: a cylinder, sphere or cap");
  SurfaceDef def;
  def.name = std::move(name);
  def.radius = s.size.x();
  if (s.kind == ShapeKind::Cylinder) {
    def.primitive = Primitive::Cylinder;
    def.center = s.origin;
    def.axis = s.frame.col(2);
  } else if (s.kind == ShapeKind::Cone) {
    def.primitive = Primitive::Cone;
    def.center = s.origin + s.size.z() * s.frame.col(2);  // the apex
    def.axis = -s.frame.col(2);
    def.radius = 0.0;
    def.halfAngle = std::atan2(s.size.x(), s.size.z());
  } else {
    def.primitive = Primitive::Sphere;
    def.center = s.kind == ShapeKind::Cap ? capSphereCenter(s) : s.origin;
  }
  const int id = w.addSurface(std::move(def));
  s.parts[0].surface = id;
  return id;
}

int addCylinderCapSurface(World& w, int shape, int part, std::string name) {
  Shape& s = w.shapes[static_cast<std::size_t>(shape)];
  assert(s.kind == ShapeKind::Cylinder && (part == 1 || part == 2) && "addCylinderCapSurface: a cap of a cylinder");
  const Eigen::Vector3d a = s.frame.col(2);
  const int id = part == 1 ? w.addPlaneSurface(std::move(name), a, s.origin + s.size.z() * a)
                           : w.addPlaneSurface(std::move(name), -a, s.origin);
  s.parts[static_cast<std::size_t>(part)].surface = id;
  return id;
}

void addTable(World& w, const Eigen::Vector3d& foot, double length, double depth, double height, int topMaterial,
              int legMaterial) {
  constexpr double kSlab = 0.035, kLeg = 0.025, kLegInset = 0.06;
  // An object id of its own: after those of the shapes so far.
  int object = 0;
  for (const Shape& s : w.shapes) object = std::max(object, s.object + 1);
  const int top = addBox(w, foot + Eigen::Vector3d(0, 0, height - 0.5 * kSlab), 0.0,
                         {0.5 * length, 0.5 * depth, 0.5 * kSlab}, topMaterial);
  addBoxFaceSurface(w, top, 4, "table-top");
  w.shapes[static_cast<std::size_t>(top)].object = object;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const double legHeight = height - kSlab;
      const int leg = addBox(
          w, foot + Eigen::Vector3d(sx * (0.5 * length - kLegInset), sy * (0.5 * depth - kLegInset), 0.5 * legHeight),
          0.0, {kLeg, kLeg, 0.5 * legHeight}, legMaterial);
      w.shapes[static_cast<std::size_t>(leg)].object = object;
    }
  }
}

double footprintGap(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb) {
  return (a - b).head<2>().norm() - ra - rb;
}

void addBackWall(World& w, const char* name, double half, double height, int material) {
  const int s = addQuad(w, {half, 0, 0}, {-2.0 * half, 0, 0}, {0, 0, height}, material);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addPlaneSurface(name, {0, 1, 0}, {0, 0, 0});
}

void placeFacingCamera(World& w, core::Rng& rng, double distance, double height, double pitchDeg) {
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  w.cameraPosition = {jitter(0.03), distance + jitter(0.05), height + jitter(0.03)};
  w.cameraRotation = cameraLookRotation(-0.5 * std::numbers::pi + jitter(2.0) * kDeg, (pitchDeg + jitter(2.0)) * kDeg,
                                        jitter(0.5) * kDeg);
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
