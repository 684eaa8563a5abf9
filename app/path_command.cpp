// `arsurf path`: detect, build the walkable map, find the path between two points around the obstacles (A*), print
// it, and write it as JSON and as a picture.
#include <cstdio>

#include "arsurf/core/parse.h"
#include "arsurf/io/json_style.h"
#include "arsurf/io/outputs.h"
#include "arsurf/io/png.h"
#include "arsurf/nav/display.h"
#include "arsurf/scene/models.h"
#include "cli/command_line.h"
#include "cli/progress.h"
#include "commands.h"
#include "input.h"

namespace arsurf::app {

int runPath(const PathOptions& o) {
  io::OutputSet outputs;  // both outputs claimed first: written together or not at all
  for (const std::string& out : {o.json, o.screenshot})
    if (auto st = outputs.claim(out); !st) return fail(st.error().message);
  auto point = [](const std::string& text, const char* what) -> core::Result<Eigen::Vector3f> {
    const auto v = core::parseVector3(text);
    if (!v) return core::Error{std::string(what) + " takes x,y,z in metres, got '" + text + "'"};
    return *v;
  };
  auto from = point(o.from, "--from");
  if (!from) return fail(from.error().message);
  auto to = point(o.to, "--to");
  if (!to) return fail(to.error().message);
  std::vector<nav::Obstacle> obstacles;
  for (const std::string& text : o.obstacles) {
    const auto v = core::parseNumbers(text, 4);
    if (!v || !((*v)[3] > 0.0))
      return fail("--obstacle takes x,y,z,r in metres with r > 0, got '" + text + "'");
    obstacles.push_back({Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]).cast<float>(), float((*v)[3])});
  }
  nav::NavParams params = o.nav;
  if (o.detect.params.describe.up) params.up = o.detect.params.describe.up;
  if (auto st = nav::validate(params); !st) return fail(st.error().message);

  auto loaded = loadAndDetect(o.detect, o.camera);
  if (!loaded) return fail(loaded.error().message);
  const auto cloud = loaded->scene.cloud;
  const render::Camera& camera = loaded->camera;
  const render::Scene& detected = loaded->scene;
  cli::TerminalProgress bar(o.detect.input);  // on a terminal, for work over a second
  bar.report("walkable map (voxels, normals, graph)");
  auto built = nav::buildNavMap(*cloud, detected.segmentation.get(), params);
  bar.done();
  if (!built) return fail(o.detect.input + ": " + built.error().message);
  const nav::NavMap& map = built.value();
  const nav::NavStats& counts = map.stats;
  const bool grown = map.params.voxelM != params.voxelM;  // NavParams::adaptVoxel on a model's sparse floor
  std::printf("%s: %zu voxels of %.0f mm%s: %zu with a normal, %zu facing up, %zu with headroom, %zu walkable; up "
              "from %s\n", o.detect.input.c_str(), counts.voxels, 1000.0 * double(map.params.voxelM),
              grown ? " (grown until the model's floor is solid)" : "", counts.withNormal, counts.ground,
              counts.standable, counts.walkable, map.up.source.c_str());

  auto snap = [&](const Eigen::Vector3f& p, const char* what) -> core::Result<std::uint32_t> {
    if (auto n = map.nearestNode(p, o.snapM)) return *n;
    return core::Error{std::string(what) + " " + core::formatVector(p) + ": no walkable ground within " +
                       core::formatNumber(o.snapM) + " m (the agent is " + core::formatNumber(params.agentHeightM) +
                       " m tall, " + core::formatNumber(params.agentRadiusM) + " m in radius)"};
  };
  auto start = snap(*from, "--from");
  if (!start) return fail(start.error().message);
  auto goal = snap(*to, "--to");
  if (!goal) return fail(goal.error().message);
  const std::vector<std::uint8_t> blocked = nav::blockedMask(map, obstacles);
  const bool startBlocked = blocked[*start] != 0, goalBlocked = blocked[*goal] != 0;
  const auto path = nav::aStar(map.graph, *start, *goal, blocked);
  const std::optional<nav::Path> smooth = path ? std::optional(nav::smoothPath(map, *path, blocked)) : std::nullopt;

  if (path) {
    std::printf("path: %zu points, %.3f m; pulled straight: %zu corners, %.3f m\n", path->nodes.size(), path->lengthM,
                smooth->nodes.size(), smooth->lengthM);
  } else {
    std::printf("no path from %s to %s%s\n", core::formatVector(*from).c_str(), core::formatVector(*to).c_str(),
                startBlocked ? ": an obstacle stands on the start"
                : goalBlocked ? ": an obstacle stands on the goal"
                              : obstacles.empty() ? ": they are on ground that is not connected"
                                                  : ": the obstacles block every way");
  }
  if (!o.json.empty()) {
    auto where = [&](std::uint32_t node) { return io::jsonVector(map.graph.position[node]); };
    io::Json j = io::jsonHeader("path", o.detect.input);
    io::addJsonFrame(j, map.up.direction, map.up.word, detected.segmentation->normalsFace);
    j["found"] = path.has_value();
    j["from_m"] = io::jsonVector(*from), j["to_m"] = io::jsonVector(*to);
    j["start_m"] = where(*start), j["goal_m"] = where(*goal);
    j["length_m"] = path ? io::jsonNumber(path->lengthM) : io::Json(nullptr);
    j["smooth_length_m"] = smooth ? io::jsonNumber(smooth->lengthM) : io::Json(nullptr);
    j["points_m"] = io::Json::array();
    j["smooth_points_m"] = io::Json::array();
    if (path) {
      for (std::uint32_t n : path->nodes) j["points_m"].push_back(where(n));
      for (std::uint32_t n : smooth->nodes) j["smooth_points_m"].push_back(where(n));
    }
    j["obstacles"] = io::Json::array();
    for (const auto& ob : obstacles)
      j["obstacles"].push_back({{"base_m", io::jsonVector(ob.base)}, {"radius_m", io::jsonNumber(ob.radiusM)}});
    j["walkable_voxels"] = map.graph.nodes();
    j["parameters"] = {{"voxel_m", io::jsonNumber(map.params.voxelM)},
                       {"voxel_grown", grown},
                       {"max_slope_deg", io::jsonNumber(params.maxSlopeDeg)},
                       {"agent_height_m", io::jsonNumber(params.agentHeightM)},
                       {"agent_radius_m", io::jsonNumber(params.agentRadiusM)},
                       {"step_height_m", io::jsonNumber(params.stepHeightM)},
                       {"slope_penalty", io::jsonNumber(params.slopePenalty)}};
    if (auto st = outputs.write(o.json, io::textWriter(io::jsonText(j))); !st) return fail(st.error().message);
  }
  if (!o.screenshot.empty()) {
    auto overlays = std::make_shared<render::Overlays>();
    overlays->models.push_back(
        {std::make_shared<const core::Model>(nav::walkableTiles(map, blocked)), Eigen::Matrix4f::Identity()});
    if (!obstacles.empty()) {
      auto tower = std::make_shared<const core::Model>(scene::builtinModel("tower").value());
      for (const auto& ob : obstacles)
        overlays->models.push_back({tower, nav::obstaclePose(*tower, ob, map.up.direction)});
    }
    if (smooth) overlays->paths.push_back({nav::pathPoints(map, *smooth), {255, 196, 36}, 5.0f});
    overlays->markers.push_back({map.graph.position[*start], {80, 220, 255}, 16.0f});
    overlays->markers.push_back({map.graph.position[*goal], path ? core::Rgb{255, 90, 60} : core::Rgb{255, 0, 0}, 16.0f});
    auto picture = drawAugmented(detected, overlays, camera, o.width, o.height);
    if (!picture) return fail(picture.error().message);
    if (auto st = outputs.write(o.screenshot, io::pngWriter(picture.value())); !st) return fail(st.error().message);
  }
  if (auto st = outputs.commit(); !st) return fail(st.error().message);
  for (const std::string& out : {o.json, o.screenshot}) printWrote(out);
  return path ? kExitDone : kExitNoPath;
}


cli::Command cli::addPathCommand(CLI::App& app) {
  struct State {
    PathOptions o;
    DetectArgs args;
    CLI::Option* navVoxel = nullptr;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "path", "detect, find the walkable ground and the path between two points around obstacles (A*)");
  addDetectOptions(*cmd, st->o.detect, st->args);
  cmd->add_option("--from", st->o.from, "start, x,y,z in metres in the cloud's frame")->required();
  cmd->add_option("--to", st->o.to, "goal, x,y,z in metres")->required();
  cmd->add_option("--obstacle", st->o.obstacles, "a tower at x,y,z blocking r metres around it: x,y,z,r (repeatable)");
  cmd->add_option("--snap", st->o.snapM, "--from/--to must be within this of walkable ground, m")
      ->capture_default_str();
  st->navVoxel = cmd->add_option("--nav-voxel", st->o.nav.voxelM,
                                 "navigation voxel size, m (by default, on a prebuilt model: enlarged until its "
                                 "floor is solid; given: exactly this)")
                     ->capture_default_str();
  cmd->add_option("--max-slope", st->o.nav.maxSlopeDeg, "steepest walkable ground, degrees")->capture_default_str();
  cmd->add_option("--agent-height", st->o.nav.agentHeightM, "free space the walker needs above the ground, m")
      ->capture_default_str();
  cmd->add_option("--agent-radius", st->o.nav.agentRadiusM, "clearance the walker needs around it, m")
      ->capture_default_str();
  cmd->add_option("--step-height", st->o.nav.stepHeightM, "largest step up or down between neighbours, m")
      ->capture_default_str();
  cmd->add_option("--slope-penalty", st->o.nav.slopePenalty, "extra cost of climbing: length × (1 + k·sin slope)")
      ->capture_default_str();
  cmd->add_option("--json", st->o.json,
                  "the path as JSON (docs/json.md): points, length, obstacles, parameters; - for standard output");
  cmd->add_option("--screenshot", st->o.screenshot, "draw the walkable ground, the path and the obstacles (PNG)");
  cmd->add_option("--camera", st->o.camera, "as for render")->capture_default_str();
  cmd->add_option("--width", st->o.width, "screenshot pixels")->capture_default_str();
  cmd->add_option("--height", st->o.height, "screenshot pixels")->capture_default_str();
  cmd->footer(builtinList());
  return {cmd, [st] {
            PathOptions& o = st->o;
            if (auto bad = applyDetectArgs(st->args, o.detect)) return usage(*bad);
            if (auto bad = sizeError(o.width, o.height, 1)) return usage(*bad);
            if (!(o.snapM > 0.0f && o.snapM <= 100.0f)) return usage("--snap must be in (0, 100] m");
            o.nav.adaptVoxel = st->navVoxel->count() == 0;
            if (auto v = nav::validate(o.nav); !v) return usage(v.error().message);
            return runPath(o);
          }};
}

}  // namespace arsurf::app
