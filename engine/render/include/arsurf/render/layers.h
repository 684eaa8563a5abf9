// The geometry of the views' layers, computed on the CPU without GL: outlines, supervoxel graph, normals, plane
// frames, the curvature range and the legend. The renderer uploads what these return; tests check them directly.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::render {

// Coloured points (dots) or coloured line segments (vertices 2k and 2k+1 form segment k). Metres, cloud frame.
struct PointSet {
  std::vector<Eigen::Vector3f> positions;
  std::vector<core::Rgb> colors;
};
struct LineSet {
  std::vector<Eigen::Vector3f> positions;
  std::vector<core::Rgb> colors;
  std::size_t segments() const { return positions.size() / 2; }
};

// Per point: 1 when the point is labelled and on its surface's boundary, else 0. Organized clouds (image space): a
// labelled pixel whose nearest valid pixel in one of the four directions has another label (or none within three
// pixels: the surface ends at a gap); dropouts of one or two pixels and the image's edge are not boundaries.
// Unorganized clouds: a labelled point whose grid cell borders (26-neighbourhood) a cell holding another label;
// the cell is sized so that occupied cells hold about eight points, which keeps the outline a cell or two wide.
std::vector<std::uint8_t> outlineMask(const core::Cloud& cloud, const std::vector<std::uint32_t>& labels);

// The outline points, each in its surface's colour darkened.
PointSet outlinePoints(const core::Cloud& cloud, const core::Segmentation& seg);

// Each surface's outline (core::outlineEnds) as line segments in its colour darkened: a plane's traced boundary
// (its outer rings and holes) 5 mm above the plane, a cylinder's or a cone's rims and sides on it; planes not
// traced yet have none.
LineSet boundaryLines(const core::Segmentation& seg);

// Supervoxel centroids (white) and their adjacency, each undirected edge once (near-black, like a mesh drawing).
PointSet supervoxelCentroids(const segment::SupervoxelGraph& graph);
LineSet supervoxelAdjacency(const segment::SupervoxelGraph& graph);

// Each supervoxel's normal as a segment of `lengthM` from its centroid, coloured by direction (|n| mapped to RGB).
LineSet normalLines(const segment::SupervoxelGraph& graph, float lengthM);

// For each plane: its principal axes (red = largest, green = second) and its normal (blue, toward the sensor) from
// the centroid of its points, each clamp(0.3·√area, 0.05, 0.5) m long.
LineSet planeFrames(const core::Cloud& cloud, const core::Segmentation& seg);

// The top of the curvature colour bar (1/m): the 98th percentile of the labelled points' curvature rounded up to
// 1, 2 or 5 × 10^k, so that a few extreme supervoxels do not wash the map out; 1 when nothing is curved.
float autoCurvatureMax(const core::Segmentation& seg);

// The label legend's lines: the number of planes and curved surfaces, then the largest surfaces first (up to
// `maxEntries`), each "#id kind, shape  N pts  A m²" (its kind when it has one; its shape: plane, sphere, cylinder,
// cone or free-form) with its colour.
struct LegendEntry {
  core::Rgb color;
  bool curved = false;  // drawn with the curved surfaces' hatching
  bool swatch = true;   // false for the heading and the "more" line
  std::string text;
};
std::vector<LegendEntry> labelLegend(const core::Segmentation& seg, std::size_t maxEntries = 10);

}  // namespace arsurf::render
