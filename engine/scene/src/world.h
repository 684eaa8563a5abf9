// World: a built-in scene before rendering — shapes, materials, ground-truth surfaces, camera pose and light,
// all in a right-handed world frame with +z up (metres).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "arsurf/core/rng.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::scene {

enum class ShapeKind { Quad, Box, Cylinder, Sphere, Cap, Cone };

// How a part of a shape looks. Colours are sRGB 0..255 as a designer picks them; shading converts to linear.
enum class Pattern { Plain, FloorTiles, WallPaint, Wood };
struct Material {
  Pattern pattern = Pattern::Plain;
  Eigen::Vector3f color = Eigen::Vector3f(200.0f, 200.0f, 200.0f);
  float specular = 0.0f;  // strength of a Blinn-Phong highlight (plastic-like objects)
};

// What a part (a face of a box, the side of a cylinder, ...) is: its ground-truth surface and its material.
struct Part {
  int surface = -1;  // index into World::surfaces; -1 = no ground-truth surface (label 0: table edges, legs)
  int material = 0;  // index into World::materials
};

// One solid. `frame` columns are the shape's local axes (orthonormal, right-handed):
//   Quad:     corner `origin`, extends size.x along axis 0 and size.y along axis 1; faces +axis 2 (one part).
//   Box:      centre `origin`, half-extents `size`; parts 0..5 = faces +x, -x, +y, -y, +z, -z (local).
//   Cylinder: `origin` the centre of the bottom cap, axis 2 the axis, size.x the radius, size.z the height;
//             parts 0 = side, 1 = top cap (at +height), 2 = bottom cap.
//   Sphere:   centre `origin`, radius size.x (one part).
//   Cap:      the part of a sphere on one side of a plane, a solid dome: `origin` the centre of its base disc,
//             axis 2 toward its pole, size.x the sphere's radius, size.z the dome's height (at most the radius);
//             parts 0 = dome, 1 = base disc.
//   Cone:     `origin` the centre of its base disc, axis 2 toward its apex, size.x the base's radius, size.z the
//             height (apex at +height); parts 0 = side, 1 = base disc.
struct Shape {
  ShapeKind kind = ShapeKind::Quad;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::array<Part, 6> parts{};
  // A sphere around the shape (not for quads): rays that miss it skip the exact test.
  Eigen::Vector3d boundCenter = Eigen::Vector3d::Zero();
  double boundRadius = 0.0;
  // Shapes of one object (a table's top and legs) share an id >= 0, so that the shader can skip them together
  // when a shadow ray passes far from the object; -1 = an object of its own.
  int object = -1;
};

// A ground-truth surface before the camera transform (world frame, double precision).
struct SurfaceDef {
  std::string name;
  Primitive primitive = Primitive::Plane;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // planes: unit; its sign is fixed toward the sensor later
  double d = 0.0;                                    // planes: normal·x + d = 0
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double halfAngle = 0.0;  // cones: radians
};

struct World {
  // Camera pose: `cameraPosition` in the world, `cameraRotation` columns = the camera's +x (right), +y (down)
  // and +z (ahead) axes in the world frame, so x_world = R x_camera + position.
  Eigen::Vector3d cameraPosition = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cameraRotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d lightPosition = Eigen::Vector3d(0.0, 0.0, 3.0);  // a small ceiling lamp (soft shadows)
  double lightRadius = 0.2;                                        // m, its size: how soft the shadows are
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();

  std::vector<Shape> shapes;
  std::vector<Material> materials;
  std::vector<SurfaceDef> surfaces;

  int addMaterial(const Material& m) {
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }
  int addSurface(SurfaceDef s) {
    surfaces.push_back(std::move(s));
    return static_cast<int>(surfaces.size()) - 1;
  }
  int addPlaneSurface(std::string name, const Eigen::Vector3d& normal, const Eigen::Vector3d& point) {
    SurfaceDef s;
    s.name = std::move(name);
    s.normal = normal.normalized();
    s.d = -s.normal.dot(point);
    return addSurface(std::move(s));
  }
};

constexpr double kDeg = std::numbers::pi / 180.0;  // one degree in radians

// Camera rotation for a camera looking along heading `yaw` (radians, from world +x toward +y), tilted down by
// `pitch` and rolled about its viewing axis by `roll` (radians; positive turns its +x axis toward its +y axis).
Eigen::Matrix3d cameraLookRotation(double yaw, double pitch, double roll);

// Shape builders (world frame). Each returns the index of the new shape; parts start without surfaces.
int addQuad(World& w, const Eigen::Vector3d& corner, const Eigen::Vector3d& edge0, const Eigen::Vector3d& edge1,
            int material);
int addBox(World& w, const Eigen::Vector3d& center, double yaw, const Eigen::Vector3d& halfSize, int material);
int addCylinder(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
                int material);
int addSphere(World& w, const Eigen::Vector3d& center, double radius, int material);
int addCone(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
            int material);
int addCap(World& w, const Eigen::Vector3d& baseCenter, const Eigen::Vector3d& axis, double radius, double height,
           int material);

// The centre of a cap's sphere (below its base when the dome is less than a hemisphere), and its base's radius.
Eigen::Vector3d capSphereCenter(const Shape& cap);
double capBaseRadius(const Shape& cap);

// The plane of face `part` (0..5) of box `shape`, as a ground-truth surface named `name`, assigned to that face.
int addBoxFaceSurface(World& w, int shape, int part, std::string name);

// The curved surface of shape `shape` — a cylinder's or a cone's side, a sphere, a cap's dome — as a ground-truth surface named
// `name`, assigned to that part (0).
int addCurvedSurface(World& w, int shape, std::string name);

// The plane of cap `part` (1 = top, 2 = bottom) of cylinder `shape`, as a surface named `name`, assigned to it.
int addCylinderCapSurface(World& w, int shape, int part, std::string name);

// A table standing on the floor at `foot` (the centre of its footprint): a slab top, its upper face the surface
// "table-top" at `height`, on four thin legs, all one object for the shader.
void addTable(World& w, const Eigen::Vector3d& foot, double length, double depth, double height, int topMaterial,
              int legMaterial);

// The horizontal gap between two footprints given as circles (centre, radius); negative when they overlap.
double footprintGap(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb);

// A wall in the plane y = 0, facing +y, spanning x in [-half, half] and z in [0, height]; one plane surface.
void addBackWall(World& w, const char* name, double half, double height, int material);

// A camera on the line x = 0 at distance `distance` from the back wall, looking at it (toward -y) from `height`,
// pitched down by `pitchDeg`; its pose jittered by a few cm and degrees from `rng`.
void placeFacingCamera(World& w, core::Rng& rng, double distance, double height, double pitchDeg);

// Derives independent random streams (layout, noise) from a scene seed, so that noise=0 keeps the layout.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream);

// Names the two side faces (of parts 0..3) of box `shape` that face the camera: the more frontal one
// `frontName`, the other `sideName` (the faces turned away get no surface).
void addVisibleBoxSides(World& w, int shape, const char* frontName, const char* sideName);

}  // namespace arsurf::scene
