// Description: curvature per supervoxel and surface (1/m), and the per-surface record a user reads
// (docs/method.md §5).
#pragma once

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/segment/refinement.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

// Curvature of supervoxel i in 1/m: |mean over its neighbours j in the same surface (all its neighbours when it is
// in none or has none there) of (n_j − n_i)·(c_j − c_i) / |c_j − c_i|²| — the normal curvature along each
// adjacency edge. A sphere of radius r reads 1/r, a cylinder 1/(2r) on average, a plane 0 (docs/method.md §5).
std::vector<float> supervoxelCurvature(const SupervoxelGraph& graph, const std::vector<std::uint32_t>& labelOf);

// Fills labels, curvature and surfaces of a Segmentation (not its stats or timings).
void describeSurfaces(const core::Cloud& cloud, const SupervoxelGraph& graph, const RefinementResult& refined,
                      const core::DescribeParams& params, core::Segmentation& out);

// What the caller knows of a surface whose points were relabelled by hand (segment/edits.h).
struct LabelledSurface {
  core::SurfaceType type = core::SurfaceType::Plane;
  std::uint32_t key = 0;
  core::SurfaceKind kind = core::SurfaceKind::Unset;  // a user's (Surface::kindByUser); Unset: the rules decide
  float noiseSigma = 0.0f;  // m, as detected (Surface::noiseSigma); a merge keeps the target's
};

// Surface records for point labels that need not follow the supervoxels (after a user's edits): out.labels holds
// 1..given.size() (0 = none), given[l − 1] the type, key and kind of label l. Fills out.surfaces with ids 1..m from
// the points themselves (fit, area, extent, orientation); a surface's curvature is |mean edge curvature| over the
// adjacencies of the supervoxels whose points are mostly its own, as describeSurfaces defines it. Keeps out.labels
// and out.curvature.
void describeLabelledPoints(const core::Cloud& cloud, const SupervoxelGraph& graph,
                            const std::vector<LabelledSurface>& given, const core::DescribeParams& params,
                            core::Segmentation& out);

}  // namespace arsurf::segment
