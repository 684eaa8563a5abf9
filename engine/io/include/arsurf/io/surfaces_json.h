// The JSON record of a detection: per-surface records, the parameters used, statistics and per-stage timings.
#pragma once

#include <filesystem>
#include <string>

#include "arsurf/core/params.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::io {

struct DetectionInfo {
  std::string input;        // the input as the user named it
  std::string supervoxels;  // the supervoxel builder's name
  std::size_t points = 0;       // cloud points, missing ones included
  std::size_t validPoints = 0;
};

// The detection as JSON text (schema: {"arsurf": version, "input", "points", "valid_points", "seed", "parameters",
// "stats", "timings_ms", "surfaces": [{"id", "type", "points", "supervoxels", "centroid", "normal", "plane",
// "rms", "curvature", "area", "extent", "orientation"}]}; lengths in m, areas in m², curvature in 1/m).
std::string surfacesJson(const DetectionInfo& info, const core::DetectParams& params, const core::Segmentation& seg);

// Writes surfacesJson atomically.
core::Status writeSurfacesJson(const std::filesystem::path& path, const DetectionInfo& info,
                               const core::DetectParams& params, const core::Segmentation& seg);

}  // namespace arsurf::io
