// Surface: one detected surface and what a user (or the AR and navigation modules) needs to know about it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

namespace arsurf::core {

enum class SurfaceType { Plane, Curved };
enum class Orientation { HorizontalUp, HorizontalDown, Vertical, Sloped };
// What a surface is for a user (docs/method.md §5.2): the description judges it from gravity, size and height
// (Unset only before that); a user's choice in the viewer's editor overrides it (Surface::kindByUser).
enum class SurfaceKind { Unset, Floor, Wall, Ceiling, Table, Seat, Other };
// The shape a surface was fitted as (docs/method.md §5.1): planes are planes; a curved surface is a sphere, a
// cylinder or a cone, or free-form when none of them fits it within its noise.
enum class Shape { Plane, Sphere, Cylinder, Cone, FreeForm };

std::string_view toString(SurfaceType t);
std::string_view toString(Orientation o);
std::string_view toString(SurfaceKind k);  // "", "floor", "wall", "ceiling", "table", "seat", "other"
std::string_view toString(Shape s);        // "plane", "sphere", "cylinder", "cone", "free-form"

// A curved surface's fitted primitive, in the cloud's frame (m, unit vectors, degrees).
struct Primitive {
  Shape shape = Shape::Plane;
  // sphere: its centre; cylinder: the point of the axis at the middle of the points' height range; cone: the apex
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  // cylinder: unit, its sign toward "up" (toward the sensor's right for a level axis); cone: unit, from the apex
  // toward the opening
  Eigen::Vector3f axis = Eigen::Vector3f::Zero();
  // cylinder: unit, perpendicular to the axis, toward the middle of the points' angular range (where 0° is)
  Eigen::Vector3f reference = Eigen::Vector3f::Zero();
  float radius = 0.0f;        // sphere, cylinder (m)
  float halfAngleDeg = 0.0f;  // cone: between its axis and its side
  // cylinder: the points' range along the axis about `center` (−height/2, +height/2); cone: their distances from
  // the apex along the axis
  float axialMin = 0.0f, axialMax = 0.0f;
  // cylinder: the points' angular range about the axis from `reference`, counter-clockwise seen from the axis's tip
  float angleMinDeg = 0.0f, angleMaxDeg = 0.0f;
  float rms = 0.0f;          // m, RMS distance of the fitted points to the primitive (free-form: to the best one)
  float inlierShare = 0.0f;  // share of the fitted points within 3 σ of it
  // Where the points end on it, as line segments (each as its two end points in the cloud's frame, one after the
  // other): a cylinder's two rims over its angular range and, unless that is the full turn, its two sides at the
  // range's ends; a cone's two rims at its axial range, whole circles (its record has no angular range). Nothing
  // for a sphere, a plane or a free-form surface. Arcs in steps of at most kArcStepDeg.
  std::vector<Eigen::Vector3f> edgeEnds() const;
  static constexpr float kArcStepDeg = 10.0f;
};

// A plane's boundary in its own frame, as ARCore gives a plane's polygon (docs/method.md §5.3): the frame's origin
// on the plane, its x axis in the plane, its y axis the plane's normal and its z axis x × y; each polygon in the
// frame's x-z plane as (x, z) in metres, its outer ring of positive signed area in those coordinates (the shoelace
// sum of x_i z_{i+1} − x_{i+1} z_i) and its holes of negative. Concave where the surface is, with a hole where the plane is not seen (an object
// standing on a table); a surface seen in parts (a wall behind a pillar) has a polygon a part.
using Ring = std::vector<Eigen::Vector2f>;
struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};
struct PlaneBoundary {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // m, cloud frame: the surface's centroid
  Eigen::Vector3f xAxis = Eigen::Vector3f::UnitX();  // unit, in the plane: level for a wall, the cloud's x for a floor
  Eigen::Vector3f zAxis = Eigen::Vector3f::UnitZ();  // unit, xAxis × normal
  // Where the points lie in the frame: x in [xMin, xMax], z in [zMin, zMax] (m). The description sets the frame
  // and the span; the polygons are traced on demand (segment::outlinePlanes), since they cost about as much as
  // the rest of the description.
  float xMin = 0.0f, xMax = 0.0f, zMin = 0.0f, zMax = 0.0f;
  std::vector<Polygon> polygons;
  float area = 0.0f;  // m², of the polygons (outer rings less their holes)
  bool traced = false;
  // The point of the frame's x-z plane at (x, z), in the cloud's frame.
  Eigen::Vector3f at(const Eigen::Vector2f& xz) const { return origin + xz.x() * xAxis + xz.y() * zAxis; }
  // Every ring's edges, outer rings and holes, each as its two end points in the cloud's frame, one after the
  // other (what a line list draws: the outlines layer, the .glb's outline nodes).
  std::vector<Eigen::Vector3f> edgeEnds() const;
};

struct Surface;
// A surface's outline as line segments (end points one after the other, cloud frame): a plane's traced boundary
// (PlaneBoundary::edgeEnds; nothing until it is traced), a curved surface's primitive's (Primitive::edgeEnds).
// What the outlines layer draws and the .glb's outline nodes hold.
std::vector<Eigen::Vector3f> outlineEnds(const Surface& s);

struct Surface {
  std::uint32_t id = 0;  // the label of its points, 1..N (0 = no surface)
  // A stable identity: equal to id after detection; edits keep it when ids are renumbered (a merge keeps the
  // target's, a split part gets a new one), so colours do not jump. The renderer colours by it.
  std::uint32_t key = 0;
  SurfaceKind kind = SurfaceKind::Unset;
  float kindConfidence = 0.0f;  // 0..1, how clearly the description's rules chose `kind`; 1 for a user's
  bool kindByUser = false;      // set in the editor: kept over every later description
  SurfaceType type = SurfaceType::Plane;
  Primitive primitive;          // curved surfaces: what they were fitted as (planes: Shape::Plane)
  PlaneBoundary boundary;       // planes: their outline (empty for curved surfaces)
  std::uint32_t pointCount = 0;
  std::uint32_t supervoxelCount = 0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // m, cloud frame
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();   // unit, of the least-squares plane, toward the sensor
  Eigen::Vector4f plane = Eigen::Vector4f::Zero();     // (a, b, c, d), a·x + b·y + c·z + d = 0; planes only
  float rms = 0.0f;        // m, RMS distance of the points to the least-squares plane
  // m, the noise σ its plane test measured it against: its supervoxels' median σ, by points (the sensor's at their
  // range, the fixed σ, or the σ measured from the data; RefineParams::noiseSigma)
  float noiseSigma = 0.0f;
  float curvature = 0.0f;  // 1/m, |mean of (n_j − n_i)·(c_j − c_i)/|c_j − c_i|²| over its supervoxel adjacencies
  float area = 0.0f;       // m²
  Eigen::Vector3f extent = Eigen::Vector3f::Zero();  // m, along the principal axes, largest first
  Orientation orientation = Orientation::Sloped;     // relative to "up"
};

}  // namespace arsurf::core
