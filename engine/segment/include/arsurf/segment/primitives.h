// Primitives: what a curved surface is — a sphere, a cylinder, a cone, or free-form (docs/method.md §5.1).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "arsurf/core/cloud.h"
#include "arsurf/core/surface.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

// The points a fit may use: those of `supervoxels`, or of them only the ones whose entry in `labels` is `label`
// when `labels` is not empty (a surface edited by hand, whose points need not follow the supervoxels).
struct SurfacePoints {
  std::span<const std::uint32_t> supervoxels;
  std::span<const std::uint32_t> labels;
  std::uint32_t label = 0;
};

// Fits the surface as a plane, a sphere, a cylinder and a cone, and keeps the one a noise-aware criterion prefers:
// each model's χ² of its points' distances over σ (each capped at 3 σ, so that a few stray points cannot decide),
// plus 2 ln N for each of its parameters (twice the Bayesian information criterion's: the residuals of neighbouring
// points are not independent). A flat patch is a plane (returned as
// Shape::Plane: the caller types the surface a plane), a sphere is not taken for a cylinder nor a cylinder for a
// cone, since the simpler model wins when the richer one explains no more than the noise. When the preferred model
// leaves its points farther than the noise allows (RMS over 1.5 σ, or fewer than 80 % within 3 σ), the surface is
// free-form. The fits start from the supervoxels' centroids and normals (a linear solve each) and are refined by
// Levenberg–Marquardt on at most 192 of the points, so a surface costs the same whatever its size. `up` signs a
// cylinder's axis; `sigma` is the surface's noise (m).
core::Primitive fitPrimitive(const core::Cloud& cloud, const SupervoxelGraph& graph, const SurfacePoints& points,
                             float sigma, const Eigen::Vector3f& up);

// Whether one plane holds most (half or more) of the points of `supervoxels`: the plane of one of them, with the
// supervoxels whose centroid lies within 2 σ of it and whose normal is within 10° of its own. A plane that a strip
// of its neighbour widened (a book's top with a few rows of its side) passes; a strip of a drum or a cone that the
// refinement's plane test let through as a plane does not, since each of its tangent planes holds only the
// supervoxels about it.
bool onePlaneHoldsMost(const SupervoxelGraph& graph, std::span<const std::uint32_t> supervoxels, float sigma);

// The distance (m) of a point to a fitted primitive: signed, positive outside (away from the axis or centre);
// NaN for Shape::Plane and Shape::FreeForm.
float distanceToPrimitive(const core::Primitive& primitive, const Eigen::Vector3f& p);

}  // namespace arsurf::segment
