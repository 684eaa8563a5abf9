// Non-duplicated random seeds and agglomerative surface growing with the curved weighting μ
// (docs/method.md §2–3).
#pragma once

#include <cstdint>
#include <vector>

#include "arsurf/core/params.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

struct GrowingResult {
  std::vector<std::uint32_t> candidateOf;  // per supervoxel: the surface candidate it was seeded or included in
  std::vector<std::uint32_t> seeds;        // candidate k was grown from supervoxel seeds[k]
  std::uint64_t criterionTests = 0;        // evaluations of (1)/(2); at most the sum of degrees, whatever μ is
};

// Grows surface candidates over the supervoxel graph. Every supervoxel is seeded or included exactly once, so the
// cost is linear in supervoxels + edges and does not depend on μ. Deterministic for a given params.seed.
GrowingResult growSurfaces(const SupervoxelGraph& graph, const core::GrowingParams& params);

}  // namespace arsurf::segment
