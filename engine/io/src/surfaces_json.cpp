// JSON export of a detection with nlohmann::json (kept out of the public header).
#include "arsurf/io/surfaces_json.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arsurf/io/cloud_io.h"

namespace arsurf::io {
namespace {

// ordered_json: keys in the order written, so the file reads top-down (input, parameters, ..., surfaces).
using json = nlohmann::ordered_json;

// Floats as the shortest decimal that reads back to the same float (0.2f prints 0.2, not 0.20000000298...).
double num(float v) {
  if (!std::isfinite(v)) return static_cast<double>(v);  // written as null
  char buf[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::strtod(buf, nullptr);
}

template <int N>
json vec(const Eigen::Matrix<float, N, 1>& v) {
  json a = json::array();
  for (int i = 0; i < N; ++i) a.push_back(num(v(i)));
  return a;
}

std::string_view cameraTransformName(core::SupervoxelParams::CameraTransform t) {
  switch (t) {
    case core::SupervoxelParams::CameraTransform::On: return "on";
    case core::SupervoxelParams::CameraTransform::Off: return "off";
    case core::SupervoxelParams::CameraTransform::Auto: return "auto";
  }
  return "auto";
}

json paramsJson(const core::DetectParams& p) {
  json up = p.describe.up ? vec<3>(*p.describe.up) : json(nullptr);
  return {
      {"supervoxels",
       {{"voxel_resolution", num(p.supervoxels.voxelResolution)},
        {"seed_resolution", num(p.supervoxels.seedResolution)},
        {"color_weight", num(p.supervoxels.colorWeight)},
        {"spatial_weight", num(p.supervoxels.spatialWeight)},
        {"normal_weight", num(p.supervoxels.normalWeight)},
        {"camera_transform", cameraTransformName(p.supervoxels.cameraTransform)}}},
      {"growing", {{"mu", num(p.growing.mu)}, {"angle_deg", num(p.growing.angleDeg)}, {"seed", p.growing.seed}}},
      {"refinement",
       {{"min_supervoxels", p.refine.minSupervoxels},
        {"merge_angle_deg", num(p.refine.mergeAngleDeg)},
        {"merge_distance", num(p.refine.mergeDistance)},
        {"plane_rms_sigmas", num(p.refine.planeRmsSigmas)},
        {"plane_normal_spread_deg", num(p.refine.planeNormalSpreadDeg)},
        {"noise_sigma", num(p.refine.noiseSigma)}}},
      {"description", {{"up", up}, {"orientation_tolerance_deg", num(p.describe.orientationToleranceDeg)}}},
  };
}

}  // namespace

std::string surfacesJson(const DetectionInfo& info, const core::DetectParams& params, const core::Segmentation& seg) {
  json surfaces = json::array();
  for (const core::Surface& s : seg.surfaces) {
    json j = {{"id", s.id},
              {"type", core::toString(s.type)},
              {"points", s.pointCount},
              {"supervoxels", s.supervoxelCount},
              {"centroid", vec<3>(s.centroid)},
              {"normal", vec<3>(s.normal)},
              {"plane", s.type == core::SurfaceType::Plane ? vec<4>(s.plane) : json(nullptr)},
              {"rms", num(s.rms)},
              {"noise_sigma", num(s.noiseSigma)},
              {"curvature", num(s.curvature)},
              {"area", num(s.area)},
              {"extent", vec<3>(s.extent)},
              {"orientation", core::toString(s.orientation)}};
    if (s.kind != core::SurfaceKind::Unset) j["kind"] = core::toString(s.kind);  // set by a user in the viewer
    surfaces.push_back(std::move(j));
  }
  json cells = json::array();
  for (const auto& [side, points] : seg.stats.cells) cells.push_back({{"side_m", num(side)}, {"points", points}});
  json timings = json::object();
  for (const auto& t : seg.timings) timings[t.stage] = t.ms;
  timings["total"] = seg.totalMs();
  const json doc = {
      {"arsurf", ARSURF_VERSION},
      {"input", info.input},
      {"supervoxel_builder", info.supervoxels},
      {"points", info.points},
      {"valid_points", info.validPoints},
      {"seed", seg.seed},
      {"parameters", paramsJson(params)},
      {"stats",
       {{"supervoxels", seg.stats.supervoxels},
        {"adjacency_edges", seg.stats.adjacencyEdges},
        {"seeds", seg.stats.seeds},
        {"noise_candidates", seg.stats.noiseCandidates},
        {"recombined_planes", seg.stats.recombined},
        {"criterion_tests", seg.stats.criterionTests},
        {"noise",
         {{"source", seg.stats.noise.source},
          {"sigma_p10_m", num(seg.stats.noise.p10)},
          {"sigma_median_m", num(seg.stats.noise.median)},
          {"sigma_p90_m", num(seg.stats.noise.p90)}}},
        {"octree_cells", cells}}},
      {"timings_ms", timings},
      {"surfaces", surfaces},
  };
  // NaN is not JSON: dump() would write null for it, which is what a reader should see for "unknown".
  return doc.dump(2) + "\n";
}

core::Status writeSurfacesJson(const std::filesystem::path& path, const DetectionInfo& info,
                               const core::DetectParams& params, const core::Segmentation& seg) {
  return writeTextAtomically(path, surfacesJson(info, params, seg));
}

}  // namespace arsurf::io
