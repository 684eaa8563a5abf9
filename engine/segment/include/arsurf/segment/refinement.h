// Refinement: noise removal, plane/curved classification and planar recombination (docs/method.md §4).
#pragma once

#include <cstdint>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/geometry.h"
#include "arsurf/core/params.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/core/surface.h"
#include "arsurf/segment/growing.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

struct RefinedSurface {
  core::SurfaceType type = core::SurfaceType::Plane;
  core::PcaFit fit;                      // least-squares plane of the surface's points
  float normalizedRms = 0.0f;            // point-weighted median over supervoxels of RMS distance to the plane / σ
  float normalSpreadDeg = 0.0f;          // point-weighted 90th percentile angle, supervoxel normals to the plane normal
  float sigma = 0.0f;                    // m, its supervoxels' median noise σ, by points
  std::vector<std::uint32_t> supervoxels;
};

struct RefinementResult {
  std::vector<std::uint32_t> labelOf;     // per supervoxel: 0 = noise, else 1 + index into surfaces
  std::vector<RefinedSurface> surfaces;   // largest (most points) first
  std::uint32_t noiseCandidates = 0;
  std::uint32_t recombined = 0;           // planes merged into another plane
  core::NoiseStats noise;                 // the noise it measured against
  std::vector<float> sigmaOf;             // per supervoxel: the noise σ along the view ray at it (m)
};

RefinementResult refineSurfaces(const core::Cloud& cloud, const SupervoxelGraph& graph, const GrowingResult& grown,
                                const core::RefineParams& params);

}  // namespace arsurf::segment
