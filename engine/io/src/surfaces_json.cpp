// JSON export of a detection with nlohmann::json (kept out of the public header).
#include "arsurf/io/surfaces_json.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arsurf/core/param_table.h"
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

// The parameter block: one object per stage, its rows' JSON keys in the table's order (param_table.h).
json paramsJson(const core::DetectParams& p) {
  json out = json::object();
  for (core::Stage stage : {core::Stage::Supervoxels, core::Stage::Growing, core::Stage::Refinement,
                            core::Stage::Description}) {
    json block = json::object();
    for (const core::ParamSpec& spec : core::detectParamTable()) {
      if (spec.stage != stage || spec.jsonKey.empty()) continue;
      auto& q = const_cast<core::DetectParams&>(p);  // the accessors only read here
      const std::string key(spec.jsonKey);
      if (spec.real) block[key] = num(*spec.real(q));
      else if (spec.integer) block[key] = *spec.integer(q);
      else if (spec.count) block[key] = *spec.count(q);
      else if (spec.vector) block[key] = *spec.vector(q) ? vec<3>(**spec.vector(q)) : json(nullptr);
      else if (spec.word) block[key] = std::string(spec.word(p));
    }
    out[std::string(core::toString(stage))] = std::move(block);
  }
  return out;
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
