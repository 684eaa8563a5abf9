// Names of surface types, orientations and kinds, as the command line and JSON print them.
#include "arsurf/core/surface.h"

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
