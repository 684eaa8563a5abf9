// Surfaces' outlines as line segments, and the names of surface types, orientations and kinds, as the command
// line and JSON print them.
#include "arsurf/core/surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace arsurf::core {

std::vector<Eigen::Vector3f> PlaneBoundary::edgeEnds() const {
  std::vector<Eigen::Vector3f> ends;
  const auto ring = [&](const Ring& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      ends.push_back(at(r[k]));
      ends.push_back(at(r[(k + 1) % r.size()]));
    }
  };
  for (const Polygon& p : polygons) {
    ring(p.outer);
    for (const Ring& h : p.holes) ring(h);
  }
  return ends;
}

std::vector<Eigen::Vector3f> Primitive::edgeEnds() const {
  std::vector<Eigen::Vector3f> ends;
  if (shape != Shape::Cylinder && shape != Shape::Cone) return ends;
  const Eigen::Vector3f a = axis.normalized();
  // A frame about the axis: the cylinder's reference; for a cone any perpendicular (its rims are whole circles).
  const Eigen::Vector3f ref = shape == Shape::Cylinder && reference.squaredNorm() > 0.0f
                                  ? Eigen::Vector3f(reference.normalized())
                                  : Eigen::Vector3f(a.unitOrthogonal());
  const Eigen::Vector3f side = a.cross(ref);
  const float degToRad = 3.14159265358979f / 180.0f;
  const bool cone = shape == Shape::Cone;
  const float from = cone ? 0.0f : angleMinDeg, to = cone ? 360.0f : angleMaxDeg;
  const bool finite = center.allFinite() && a.allFinite() && ref.allFinite() && std::isfinite(from) &&
                      std::isfinite(to) && std::isfinite(axialMin) && std::isfinite(axialMax) &&
                      std::isfinite(cone ? halfAngleDeg : radius);
  if (!finite || to < from) return ends;
  const float span = std::min(to - from, 360.0f);  // a range past a whole turn is a whole turn
  const bool whole = span >= 360.0f - kArcStepDeg / 2.0f;
  const int steps = std::max(1, int(std::ceil(span / kArcStepDeg)));
  const float tanHalf = std::tan(halfAngleDeg * degToRad);
  // The point at height h along the axis (from the centre, or from a cone's apex) and angle θ about it.
  const auto at = [&](float h, float deg) {
    const float r = cone ? h * tanHalf : radius;
    const float t = deg * degToRad;
    return Eigen::Vector3f(center + h * a + r * (std::cos(t) * ref + std::sin(t) * side));
  };
  for (const float h : {axialMin, axialMax})
    for (int k = 0; k < steps; ++k) {
      ends.push_back(at(h, from + span * float(k) / float(steps)));
      ends.push_back(at(h, from + span * float(k + 1) / float(steps)));
    }
  if (!whole)
    for (const float deg : {from, from + span}) {
      ends.push_back(at(axialMin, deg));
      ends.push_back(at(axialMax, deg));
    }
  return ends;
}

std::vector<Eigen::Vector3f> outlineEnds(const Surface& s) {
  if (s.type == SurfaceType::Plane) return s.boundary.traced ? s.boundary.edgeEnds() : std::vector<Eigen::Vector3f>{};
  return s.primitive.edgeEnds();
}

std::string_view toString(SurfaceType t) { return t == SurfaceType::Plane ? "plane" : "curved"; }

std::string_view toString(Orientation o) {
  switch (o) {
    case Orientation::HorizontalUp: return "horizontal-up";
    case Orientation::HorizontalDown: return "horizontal-down";
    case Orientation::Vertical: return "vertical";
    case Orientation::Sloped: return "sloped";
  }
  return "sloped";
}

std::string_view toString(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::Unset: return "";
    case SurfaceKind::Floor: return "floor";
    case SurfaceKind::Wall: return "wall";
    case SurfaceKind::Ceiling: return "ceiling";
    case SurfaceKind::Table: return "table";
    case SurfaceKind::Seat: return "seat";
    case SurfaceKind::Other: return "other";
  }
  return "";
}

std::string_view toString(Shape s) {
  switch (s) {
    case Shape::Plane: return "plane";
    case Shape::Sphere: return "sphere";
    case Shape::Cylinder: return "cylinder";
    case Shape::Cone: return "cone";
    case Shape::FreeForm: return "free-form";
  }
  return "free-form";
}

}  // namespace arsurf::core
