// The JSON record of a detection: per-surface records, the parameters used, statistics and per-stage timings.
#pragma once

#include <filesystem>
#include <string>

#include "arsurf/core/params.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/io/json_style.h"

namespace arsurf::io {

struct DetectionInfo {
  std::string input;        // the input as the user named it
  std::string supervoxels;  // the supervoxel builder's name
  std::size_t points = 0;       // cloud points, missing ones included
  std::size_t validPoints = 0;
};

// One surface's record: {"id", "type", "points", "supervoxels", "centroid_m", "normal", "plane_offset_m" (planes:
// normal·x + plane_offset_m = 0; null for curved surfaces), "rms_m", "noise_sigma_m", "curvature_per_m",
// "area_m2", "extent_m", "orientation", and "kind" when a user set one}.
Json surfaceJson(const core::Surface& s);

// The detection's document (docs/json.md, "detect"): the header and frame (json_style.h), "supervoxel_builder",
// "points", "valid_points", "seed", "parameters", "stats", "timings_ms" and "surfaces" (surfaceJson).
Json surfacesDocument(const DetectionInfo& info, const core::DetectParams& params, const core::Segmentation& seg);

// surfacesDocument as text.
std::string surfacesJson(const DetectionInfo& info, const core::DetectParams& params, const core::Segmentation& seg);

// Writes surfacesJson atomically.
core::Status writeSurfacesJson(const std::filesystem::path& path, const DetectionInfo& info,
                               const core::DetectParams& params, const core::Segmentation& seg);

}  // namespace arsurf::io
