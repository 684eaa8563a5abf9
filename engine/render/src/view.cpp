// View lists: "labels,outlines" → ViewOptions.
#include "arsurf/render/view.h"

#include <optional>

namespace arsurf::render {

std::string_view toString(ColorMode m) {
  switch (m) {
    case ColorMode::Rgb: return "cloud";
    case ColorMode::Supervoxels: return "supervoxels";
    case ColorMode::Labels: return "labels";
    case ColorMode::Curvature: return "curvature";
  }
  return "?";
}

std::string viewHelp() { return "cloud|supervoxels|labels|curvature[,graph,normals,outlines,frames,nolegend]"; }

core::Result<ViewOptions> parseViews(std::string_view text, ViewOptions base) {
  ViewOptions v = base;
  std::optional<ColorMode> color;
  const auto bad = [&](std::string_view part, std::string_view why) {
    return core::makeError("view '" + std::string(part) + "' " + std::string(why) + " (views: " + viewHelp() + ")");
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string_view part = text.substr(start, end - start);
    start = end + 1;
    std::optional<ColorMode> mode;
    if (part == "cloud" || part == "rgb") mode = ColorMode::Rgb;
    else if (part == "supervoxels") mode = ColorMode::Supervoxels;
    else if (part == "labels") mode = ColorMode::Labels;
    else if (part == "curvature") mode = ColorMode::Curvature;
    else if (part == "graph") v.supervoxelGraph = true;
    else if (part == "normals") v.normals = true;
    else if (part == "outlines") v.outlines = true;
    else if (part == "frames") v.frames = true;
    else if (part == "nolegend") v.legend = false;
    else if (part.empty()) return bad(part, "is empty");
    else return bad(part, "is unknown");
    if (mode) {
      if (color) return bad(part, "is a second colouring; give one of cloud, supervoxels, labels, curvature");
      color = mode;
      v.color = *mode;
      if (*mode == ColorMode::Supervoxels) v.supervoxelGraph = true;
    }
    if (end == text.size()) break;
  }
  return v;
}

bool needsDetection(const ViewOptions& v) {
  return v.color != ColorMode::Rgb || v.supervoxelGraph || v.normals || v.outlines || v.frames;
}

}  // namespace arsurf::render
