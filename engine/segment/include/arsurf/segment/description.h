// Description: curvature per supervoxel and surface (1/m), and the per-surface record a user reads (METHOD.md §5).
#pragma once

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/segment/refinement.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

// Curvature of supervoxel i: the mean of angle(n_i, n_j) / |c_i − c_j| over its neighbours j in the same surface
// (over all its neighbours when it is in none or has none there) — radians per metre, so a sphere of radius r reads
// about 1/r and a plane about 0 plus the noise of the normals.
std::vector<float> supervoxelCurvature(const SupervoxelGraph& graph, const std::vector<std::uint32_t>& labelOf);

// "Up" for orientations: the parameter, else the cloud's own, else the sensor's −y for camera clouds, else +z
// (prebuilt models and scans are usually z-up).
Eigen::Vector3f upDirection(const core::Cloud& cloud, const core::DescribeParams& params);

// Fills labels, curvature and surfaces of a Segmentation (not its stats or timings).
void describeSurfaces(const core::Cloud& cloud, const SupervoxelGraph& graph, const RefinementResult& refined,
                      const core::DescribeParams& params, core::Segmentation& out);

}  // namespace arsurf::segment
