// Names of surface types and orientations, as the command line and JSON print them.
#include "arsurf/core/surface.h"

namespace arsurf::core {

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

}  // namespace arsurf::core
