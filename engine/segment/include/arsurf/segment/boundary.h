// Boundaries: each plane's outline as polygons in its own frame (docs/method.md §5.3).
#pragma once

#include <cstdint>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::segment {

// Where a surface's points lie: principal axes (columns: largest, middle, smallest spread) about a point near
// their centroid, and the points' least and greatest coordinates along them (the description's extents).
struct PointSpan {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = Eigen::Vector3f::Zero();
};

// Sets the frame and span of every plane's boundary (spans: one per surface, by id − 1), without its polygons:
// the origin at the span's, x along the longest principal axis, z = x × normal (± the middle axis).
void setPlaneFrames(const std::vector<PointSpan>& spans, core::Segmentation& seg);

// Traces the polygons of every plane of `seg` whose boundary is not traced yet, from its points (seg.labels).
// Projected onto the plane, the points mark the cells of a grid over their span (the side 1.2 times their mean
// spacing, sqrt(area / points)); a closing of two cells fills the gaps of the sensor's dropouts and of oblique
// views; each group of cells' outline is traced along the cells' edges, its holes of less than 5 × 5 cm (and 25
// cells) left out, and simplified (Douglas–Peucker) to within half a cell, or the surface's noise σ if that is
// less. Parts of fewer than 4 cells (stray points) are left out. One pass over the points; 0.35-0.6 ms a 640 × 480
// frame in all: the commands and the viewer ask for it where the polygons are used (JSON, .glb, the outlines layer).
void outlinePlanes(const core::Cloud& cloud, core::Segmentation& seg);

// Whether every plane of `seg` with points has its polygons traced.
bool planesOutlined(const core::Segmentation& seg);

// Whether (x, z) lies inside a plane's boundary: inside an outer ring and in none of its holes (even-odd rule).
bool insideBoundary(const core::PlaneBoundary& b, const Eigen::Vector2f& xz);

// A point's (x, z) in a plane's frame: its orthogonal projection onto the plane.
inline Eigen::Vector2f boundaryCoordinates(const core::PlaneBoundary& b, const Eigen::Vector3f& p) {
  const Eigen::Vector3f d = p - b.origin;
  return {b.xAxis.dot(d), b.zAxis.dot(d)};
}

}  // namespace arsurf::segment
