// ViewOptions: what the renderer shows — the colouring of the points, the layers on top, and render-only values.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::render {

// How the cloud's points are coloured. One at a time; the layers below combine freely with any of them.
enum class ColorMode {
  Rgb,          // the sensor's colours (grey when the cloud has none)
  Supervoxels,  // each supervoxel its own colour
  Labels,       // each surface its stable colour (palette.h); curved surfaces hatched; unlabelled grey
  Curvature,    // lighter = flatter, with a colour bar in 1/m
};

std::string_view toString(ColorMode m);

inline constexpr std::size_t kMaxHighlights = 16;

// Everything here is cheap to change: a layer switch or a colouring change swaps or skips a program, a size or a
// range is a uniform — none of it re-uploads the cloud.
struct ViewOptions {
  ColorMode color = ColorMode::Labels;
  bool points = true;           // the cloud itself
  bool supervoxelGraph = false; // supervoxel centroids as dots and their adjacency as lines (paper Fig. 1b)
  bool normals = false;         // each supervoxel's normal as a short line from its centroid (colour = direction)
  bool outlines = false;        // the boundary points of each surface, darker and larger
  bool frames = false;          // each plane's frame: principal axes (red, green) and normal (blue) at its centroid
  bool legend = true;           // the legend (labels), the colour bar (curvature) and the scene's numbers
  bool overlays = true;         // models, paths and markers (Scene::overlays)
  float pointSizePx = 2.0f;     // diameter of a point's round splat, pixels
  std::uint32_t maxPoints = 0;  // level of detail: draw at most this many points, a uniform sample; 0 = all
  float lineWidthPx = 1.5f;     // adjacency and normal lines, pixels
  float normalLengthM = 0.04f;  // length of a normal line, metres
  float curvatureMaxPerM = 0.0f;   // top of the curvature colour bar, 1/m; 0 = automatic (layers.h)
  std::vector<std::uint32_t> highlight;  // surface ids drawn highlighted (up to kMaxHighlights), the others dimmed
  core::Rgb background{22, 24, 29};
  bool operator==(const ViewOptions&) const = default;
};

// Parses a comma-separated view list such as "labels,outlines,normals". Colourings: cloud (= RGB), supervoxels
// (also turns on the supervoxel graph), labels, curvature — at most one. Layers: graph, normals, outlines, frames,
// nolegend. An unknown or repeated colouring is an error that lists the valid names.
core::Result<ViewOptions> parseViews(std::string_view text, ViewOptions base = {});

// "cloud|supervoxels|labels|curvature[,graph,normals,outlines,frames,nolegend]" for help texts.
std::string viewHelp();

// True when the view shows something the detector computes (so the command line can skip detection otherwise).
bool needsDetection(const ViewOptions& v);

}  // namespace arsurf::render
