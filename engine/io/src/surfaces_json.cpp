// The JSON record of a detection, in the style of every output (json_style.h).
#include "arsurf/io/surfaces_json.h"

#include "arsurf/core/param_table.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::io {
namespace {

// The parameter block: one object per stage, its rows' JSON keys in the table's order (param_table.h).
Json paramsJson(const core::DetectParams& p) {
  Json out = Json::object();
  for (core::Stage stage : {core::Stage::Supervoxels, core::Stage::Growing, core::Stage::Refinement,
                            core::Stage::Description}) {
    Json block = Json::object();
    for (const core::ParamSpec& spec : core::detectParamTable()) {
      if (spec.stage != stage || spec.jsonKey.empty()) continue;
      auto& q = const_cast<core::DetectParams&>(p);  // the accessors only read here
      const std::string key(spec.jsonKey);
      if (spec.real) block[key] = jsonNumber(*spec.real(q));
      else if (spec.integer) block[key] = *spec.integer(q);
      else if (spec.count) block[key] = *spec.count(q);
      else if (spec.vector) block[key] = *spec.vector(q) ? jsonVector(**spec.vector(q)) : Json(nullptr);
      else if (spec.word) block[key] = std::string(spec.word(p));
    }
    out[std::string(core::toString(stage))] = std::move(block);
  }
  return out;
}

// A curved surface's primitive (docs/json.md): its shape, the parameters of that shape and the fit.
Json primitiveJson(const core::Primitive& p) {
  Json j = {{"shape", core::toString(p.shape)}};
  switch (p.shape) {
    case core::Shape::Sphere:
      j["center_m"] = jsonVector(p.center);
      j["radius_m"] = jsonNumber(p.radius);
      break;
    case core::Shape::Cylinder:
      j["center_m"] = jsonVector(p.center);
      j["axis"] = jsonVector(p.axis);
      j["radius_m"] = jsonNumber(p.radius);
      j["height_m"] = jsonNumber(p.axialMax - p.axialMin);
      j["reference"] = jsonVector(p.reference);
      j["angle_range_deg"] = {jsonNumber(p.angleMinDeg), jsonNumber(p.angleMaxDeg)};
      break;
    case core::Shape::Cone:
      j["apex_m"] = jsonVector(p.center);
      j["axis"] = jsonVector(p.axis);
      j["half_angle_deg"] = jsonNumber(p.halfAngleDeg);
      j["axial_range_m"] = {jsonNumber(p.axialMin), jsonNumber(p.axialMax)};
      break;
    case core::Shape::Plane:
    case core::Shape::FreeForm: break;
  }
  j["rms_m"] = jsonNumber(p.rms);
  j["inlier_share"] = jsonNumber(p.inlierShare);
  return j;
}

// A plane's boundary (docs/json.md): its frame and its polygons, each ring as [x, z] pairs in metres.
Json boundaryJson(const core::PlaneBoundary& b) {
  const auto ring = [](const core::Ring& r) {
    Json a = Json::array();
    for (const Eigen::Vector2f& p : r) a.push_back({jsonNumber(p.x()), jsonNumber(p.y())});
    return a;
  };
  Json polygons = Json::array();
  for (const core::Polygon& p : b.polygons) {
    Json holes = Json::array();
    for (const core::Ring& h : p.holes) holes.push_back(ring(h));
    polygons.push_back({{"outer_m", ring(p.outer)}, {"holes_m", holes}});
  }
  return {{"origin_m", jsonVector(b.origin)}, {"x_axis", jsonVector(b.xAxis)}, {"z_axis", jsonVector(b.zAxis)},
          {"area_m2", jsonNumber(b.area)}, {"polygons", polygons}};
}

}  // namespace

Json surfaceJson(const core::Surface& s) {
  const bool plane = s.type == core::SurfaceType::Plane;
  Json j = {{"id", s.id},
            {"type", core::toString(s.type)},
            {"points", s.pointCount},
            {"supervoxels", s.supervoxelCount},
            {"centroid_m", jsonVector(s.centroid)},
            {"normal", jsonVector(s.normal)},
            {"plane_offset_m", plane ? jsonNumber(s.plane(3)) : Json(nullptr)},
            {"rms_m", jsonNumber(s.rms)},
            {"noise_sigma_m", jsonNumber(s.noiseSigma)},
            {"curvature_per_m", jsonNumber(s.curvature)},
            {"area_m2", jsonNumber(s.area)},
            {"extent_m", jsonVector(s.extent)},
            {"orientation", core::toString(s.orientation)}};
  if (!plane) j["primitive"] = primitiveJson(s.primitive);
  if (plane && s.boundary.traced) j["boundary"] = boundaryJson(s.boundary);  // traced on demand
  if (s.kind != core::SurfaceKind::Unset) {  // set by the description's rules, or by a user in the viewer
    j["kind"] = core::toString(s.kind);
    j["kind_confidence"] = jsonNumber(s.kindConfidence);
    j["kind_source"] = s.kindByUser ? "user" : "rules";
  }
  return j;
}

Json surfacesDocument(const DetectionInfo& info, const core::DetectParams& params, const core::Segmentation& seg) {
  Json surfaces = Json::array();
  for (const core::Surface& s : seg.surfaces) surfaces.push_back(surfaceJson(s));
  Json cells = Json::array();
  for (const auto& [side, points] : seg.stats.cells)
    cells.push_back({{"side_m", jsonNumber(side)}, {"points", points}});
  Json timings = Json::object();
  for (const auto& t : seg.timings) timings[t.stage] = jsonNumber(t.ms);
  timings["total"] = jsonNumber(seg.totalMs());
  Json doc = jsonHeader("detect", info.input);
  addJsonFrame(doc, seg.up, seg.upSource, seg.normalsFace);
  doc["supervoxel_builder"] = info.supervoxels;
  doc["points"] = info.points;
  doc["valid_points"] = info.validPoints;
  doc["seed"] = seg.seed;
  doc["parameters"] = paramsJson(params);
  doc["stats"] = {{"supervoxels", seg.stats.supervoxels},
                  {"adjacency_edges", seg.stats.adjacencyEdges},
                  {"seeds", seg.stats.seeds},
                  {"noise_candidates", seg.stats.noiseCandidates},
                  {"recombined_planes", seg.stats.recombined},
                  {"criterion_tests", seg.stats.criterionTests},
                  {"noise",
                   {{"source", seg.stats.noise.source},
                    {"sigma_p10_m", jsonNumber(seg.stats.noise.p10)},
                    {"sigma_median_m", jsonNumber(seg.stats.noise.median)},
                    {"sigma_p90_m", jsonNumber(seg.stats.noise.p90)}}},
                  {"octree_cells", cells}};
  doc["timings_ms"] = timings;
  doc["surfaces"] = surfaces;
  return doc;
}

std::string surfacesJson(const DetectionInfo& info, const core::DetectParams& params, const core::Segmentation& seg) {
  return jsonText(surfacesDocument(info, params, seg));
}

core::Status writeSurfacesJson(const std::filesystem::path& path, const DetectionInfo& info,
                               const core::DetectParams& params, const core::Segmentation& seg) {
  return writeTextAtomically(path, surfacesJson(info, params, seg));
}

}  // namespace arsurf::io
