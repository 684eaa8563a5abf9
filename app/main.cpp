// arsurf: the command line — `arsurf detect`, `arsurf eval`, `arsurf render` — parsed with CLI11.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arsurf/core/limits.h"
#include "arsurf/core/memory.h"
#include "arsurf/core/parse.h"
#include "arsurf/render/camera.h"
#include "arsurf/render/view.h"
#include "arsurf/scene/builtin.h"
#include "commands.h"
#include "input.h"
#include "viewer/window.h"

namespace {

using arsurf::app::DetectOptions;
using arsurf::app::EvalOptions;
using arsurf::app::RenderOptions;

// The detection options' text forms, turned into parameters by applyDetectArgs once parsing is done.
struct DetectArgs {
  std::string up, intrinsics, cameraTransform = "auto", supervoxels = "fast";
};

std::string builtinList() {
  std::string s = "Built-in scenes (INPUT = builtin:NAME[?seed=N&noise=0|1&laser=SIGMA_M]):\n";
  for (const auto& b : arsurf::scene::builtinScenes()) s += "  builtin:" + b.name + "  " + b.description + "\n";
  return s;
}

void addDetectOptions(CLI::App& cmd, DetectOptions& o, DetectArgs& args,
                      const char* inputHelp = "cloud (.pcd .ply), depth image (.png .tif .tiff .pgm) or builtin:NAME") {
  std::string& up = args.up;
  std::string& intrinsics = args.intrinsics;
  std::string& cameraTransform = args.cameraTransform;
  auto& sv = o.params.supervoxels;
  auto& g = o.params.growing;
  auto& r = o.params.refine;
  cmd.add_option("INPUT", o.input, inputHelp)->capture_default_str();
  cmd.add_option("--mu", g.mu, "curved weighting μ in [0, 1]: 0 planar, higher lets surfaces bend")->capture_default_str();
  cmd.add_option("--angle", g.angleDeg, "growing threshold angle, degrees (t = cos angle)")->capture_default_str();
  cmd.add_option("--seed", g.seed, "random seed of the seed picking")->capture_default_str();
  cmd.add_option("--voxel", sv.voxelResolution, "VCCS voxel resolution, m")->capture_default_str();
  cmd.add_option("--seed-resolution", sv.seedResolution, "VCCS seed resolution, m")->capture_default_str();
  cmd.add_option("--color-weight", sv.colorWeight, "VCCS colour weight")->capture_default_str();
  cmd.add_option("--spatial-weight", sv.spatialWeight, "VCCS spatial weight")->capture_default_str();
  cmd.add_option("--normal-weight", sv.normalWeight, "VCCS normal weight")->capture_default_str();
  cmd.add_option("--supervoxels", args.supervoxels,
                 "supervoxel builder: fast (image cells for depth frames, an octree for other clouds; the default) or vccs (PCL's VCCS, the paper's reference)")
      ->check(CLI::IsMember({"vccs", "fast"}))
      ->capture_default_str();
  cmd.add_option("--camera-transform", cameraTransform,
                 "VCCS single-camera transform: auto (on for organized clouds), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd.add_option("--min-supervoxels", r.minSupervoxels, "candidates with fewer supervoxels are noise")
      ->capture_default_str();
  cmd.add_option("--merge-angle", r.mergeAngleDeg, "planar recombination: max angle between normals, degrees")
      ->capture_default_str();
  cmd.add_option("--merge-distance", r.mergeDistance, "planar recombination: max plane distance, m")
      ->capture_default_str();
  cmd.add_option("--plane-rms", r.planeRmsSigmas, "plane test: max RMS distance to the plane, in sensor σ")
      ->capture_default_str();
  cmd.add_option("--plane-spread", r.planeNormalSpreadDeg, "plane test: max spread of supervoxel normals, degrees")
      ->capture_default_str();
  cmd.add_option("--noise-sigma", r.noiseSigma, "least σ (m) for clouds without a sensor (prebuilt models), whose σ is measured from the data; 0: as measured")
      ->capture_default_str();
  cmd.add_option("--up", up, "\"up\" as x,y,z (default: the cloud's own, else the sensor's -y, else +z)");
  cmd.add_option("--threads", o.params.describe.threads,
                 "threads for the description's per-point pass, 1..8 (the result is the same with any)")
      ->capture_default_str();
  cmd.add_option("--color", o.rgbd.color, "RGB-D: colour image for a depth-image INPUT");
  cmd.add_option("--intrinsics", intrinsics, "RGB-D: fx,fy,cx,cy in pixels, or an intrinsics file (.xml, .json)");
  cmd.add_option("--depth-scale", o.rgbd.depthScale, "RGB-D: metres per depth unit (default 0.001)");
}

// The option that sets each parameter core::validate names (the viewer's panel uses the same names), so that the
// command line's message says which option to change.
constexpr std::pair<std::string_view, std::string_view> kParamOptions[] = {
    {"voxel resolution", "--voxel"},     {"seed resolution", "--seed-resolution"},
    {"colour weight", "--color-weight"}, {"spatial weight", "--spatial-weight"},
    {"normal weight", "--normal-weight"}, {"mu", "--mu"},
    {"angle", "--angle"},                {"min supervoxels", "--min-supervoxels"},
    {"merge angle", "--merge-angle"},    {"merge distance", "--merge-distance"},
    {"plane RMS sigmas", "--plane-rms"}, {"plane normal spread", "--plane-spread"},
    {"noise sigma", "--noise-sigma"},    {"threads", "--threads"},
};

std::string withOption(const std::string& message) {
  for (const auto& [name, option] : kParamOptions)
    if (message.size() > name.size() && message.compare(0, name.size(), name) == 0 && message[name.size()] == ' ')
      return std::string(option) + ": " + message;
  return message;
}

// Applies the text forms of the detection options and validates the parameters; an error message for the user, or
// nothing when all is well.
std::optional<std::string> applyDetectArgs(const DetectArgs& args, DetectOptions& o) {
  if (!args.up.empty()) {
    const auto v = arsurf::core::parseVector3(args.up);
    if (!v) return "--up takes x,y,z (three numbers), got '" + args.up + "'";
    o.params.describe.up = *v;
  }
  if (!args.intrinsics.empty()) {
    if (const auto v = arsurf::core::parseNumbers(args.intrinsics, 4))
      o.rgbd.intrinsics = arsurf::core::Intrinsics{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    else if (args.intrinsics.find(',') == std::string::npos)
      o.rgbd.intrinsicsFile = args.intrinsics;
    else
      return "--intrinsics takes fx,fy,cx,cy or a file, got '" + args.intrinsics + "'";
  }
  // The camera's values in the ranges every real camera lies in (io::validate: a focal length of 10^-30 px or a depth
  // unit of 10^30 m puts points where no octree can hold them), named by the option that set them.
  if (auto bad = arsurf::io::validate(o.rgbd))
    return (bad->rfind("depth scale", 0) == 0 ? "--depth-scale: " : "--intrinsics: ") + *bad;
  using CT = arsurf::core::SupervoxelParams::CameraTransform;
  o.params.supervoxels.cameraTransform =
      args.cameraTransform == "on" ? CT::On : args.cameraTransform == "off" ? CT::Off : CT::Auto;
  using M = arsurf::core::SupervoxelParams::Method;
  o.params.supervoxels.method = args.supervoxels == "fast" ? M::Fast : M::Vccs;
  if (auto bad = arsurf::core::validate(o.params)) return withOption(*bad);
  return std::nullopt;
}

// --width/--height of a picture: each in min..16384 pixels, and 2^25 pixels in all (core::limits).
std::optional<std::string> sizeError(int width, int height, int min) {
  using namespace arsurf::core::limits;
  if (!(width >= min && height >= min && width <= kMaxPictureSide && height <= kMaxPictureSide))
    return "--width and --height must be in " + std::to_string(min) + ".." + std::to_string(kMaxPictureSide) +
           " pixels";
  if (std::uint64_t(width) * std::uint64_t(height) > kMaxPicturePixels)
    return "--width x --height is " + std::to_string(std::uint64_t(width) * std::uint64_t(height)) +
           " pixels, more than the " + std::to_string(kMaxPicturePixels) + " (8192 x 4096) a picture may have";
  return std::nullopt;
}

// Every number option of `cmd` and its subcommands refuses what its type would silently take: NaN and infinities
// for the real ones (`--yaw nan` made a placement of NaNs), and a minus sign for the unsigned ones (strtoull reads
// "-1" as 2^64 - 1, so `--seed -1` became 18446744073709551615). Each parameter's own range is checked later.
void refuseSilentNumbers(CLI::App& cmd) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && !std::isfinite(v)) return "'" + text + "' is not a finite number";
        return {};
      },
      "");
  const CLI::Validator unsignedNumber(
      [](std::string& text) -> std::string {
        const auto first = text.find_first_not_of(" \t");
        if (first != std::string::npos && text[first] == '-') return "'" + text + "' is negative; a count or seed is >= 0";
        return {};
      },
      "");
  for (CLI::Option* opt : cmd.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.rfind("FLOAT", 0) == 0) opt->check(finite);
    if (type.rfind("UINT", 0) == 0) opt->check(unsignedNumber);
  }
  for (CLI::App* sub : cmd.get_subcommands([](CLI::App*) { return true; })) refuseSilentNumbers(*sub);
}

// The command line itself; main() below only turns what escapes it into a message.
int runCommandLine(int argc, char** argv) {
  CLI::App app{"arsurf — finds the planar and curved surfaces of the real world in 3-D point clouds.", "arsurf"};
  app.set_version_flag("--version", std::string(ARSURF_VERSION));
  app.require_subcommand(0, 1);

  // Without a command: the viewer, on INPUT or the built-in room.
  std::string viewerInput = arsurf::app::kDefaultInput;
  arsurf::app::ScreenshotOptions shot;
  bool offscreen = false;
  CLI::Option* inputOpt =
      app.add_option("INPUT", viewerInput, "the viewer opens this cloud, depth image or builtin:NAME (without one: "
                                           "the AR demo, builtin:room with a tower and a walker placed)")
          ->capture_default_str();
  app.add_option("--screenshot", shot.path, "draw the whole app (panels included) and write it as PNG, then exit");
  app.add_option("--frames", shot.frames, "frames drawn before the screenshot")->capture_default_str();
  app.add_option("--width", shot.width, "window width, pixels")->capture_default_str();
  app.add_option("--height", shot.height, "window height, pixels")->capture_default_str();
  app.add_flag("--offscreen", offscreen, "with --screenshot: draw off screen (OSMesa) even when a display exists");
  std::vector<std::string> clicks;
  app.add_option("--click", clicks, "with --screenshot: click at window pixel X,Y first (repeatable; off screen)");
  app.add_flag("--ctrl", shot.ctrlClicks, "hold Ctrl for the --click clicks (select several surfaces)");
  std::vector<std::string> drags;
  app.add_option("--shift-drag", drags, "with --screenshot: Shift+drag X0,Y0,X1,Y1 after the clicks (slides the "
                                        "selected AR model; repeatable; off screen)");
  std::string placeModel;
  app.add_option("--place", placeModel, "start placing this model (builtin:tower, builtin:walker, a .glb): the first "
                                        "click on a surface places it");
  bool walkable = false;
  std::string spawn, goal;
  app.add_flag("--walkable", walkable, "start with the navigation on, the walkable ground shown");
  app.add_option("--spawn", spawn, "start with the enemies' spawn here, x,y,z in metres (navigation on)");
  app.add_option("--goal", goal, "start with the enemies' goal here, x,y,z in metres (navigation on)");
  app.footer(builtinList());

  DetectOptions detect;
  DetectArgs detectArgs;
  CLI::App* detectCmd = app.add_subcommand("detect", "detect the surfaces of a cloud and export them");
  addDetectOptions(*detectCmd, detect, detectArgs);
  detectCmd->add_option("-o,--out", detect.out, "labelled cloud: .ply (x y z rgb label curvature) or .pcd");
  detectCmd->add_option("--json", detect.json, "per-surface records, parameters and timings as JSON");
  detectCmd->add_flag("--timings", detect.timings, "print a per-stage timing table");
  detectCmd->footer(builtinList());

  EvalOptions eval;
  CLI::App* evalCmd = app.add_subcommand("eval", "score a labelled prediction against a labelled ground truth");
  evalCmd->add_option("--gt", eval.groundTruth, "ground truth: a cloud with a label field, or builtin:NAME")->required();
  evalCmd->add_option("PRED", eval.prediction, "prediction: a cloud with a label field (e.g. arsurf detect -o)")
      ->required();
  evalCmd->add_flag("--json", eval.json, "print the scores as JSON");
  evalCmd->add_flag("--gt-merge-parts", eval.mergeParts, "mOSD: merge the parts of the table and of each object");
  evalCmd->add_option("--tolerance", eval.tolerance, "Hoover tolerance T in (0.5, 1]")->capture_default_str();
  evalCmd->add_option("--iou", eval.iou, "IoU threshold of a match, in (0.5, 1]")->capture_default_str();
  evalCmd->add_option("--min-region-points", eval.minRegionPoints, "ignore smaller ground-truth regions")
      ->capture_default_str();

  RenderOptions render;
  DetectArgs renderArgs;
  CLI::App* renderCmd =
      app.add_subcommand("render", "detect, then draw a view off screen (no display needed) and write it as PNG");
  addDetectOptions(*renderCmd, render.detect, renderArgs);
  renderCmd->add_option("--view", render.view, "what to draw: " + arsurf::render::viewHelp())->capture_default_str();
  renderCmd->add_option("--out", render.out, "the picture, .png")->capture_default_str();
  renderCmd->add_option("--width", render.width, "pixels")->capture_default_str();
  renderCmd->add_option("--height", render.height, "pixels")->capture_default_str();
  renderCmd->add_option("--camera", render.camera,
                        "auto (the sensor's view for organized clouds, else fit), sensor, fit, or "
                        "\"eye=x,y,z;target=x,y,z;up=x,y,z;fov=deg\"")
      ->capture_default_str();
  renderCmd->add_option("--point-size", render.pointSize, "point diameter, pixels")->capture_default_str();
  renderCmd->footer(builtinList());

  arsurf::app::PlaceOptions place;
  DetectArgs placeArgs;
  CLI::App* placeCmd = app.add_subcommand("place", "detect, then stand a glTF model on a surface and report the fit");
  addDetectOptions(*placeCmd, place.detect, placeArgs);
  placeCmd->add_option("MODEL", place.model, "a .gltf/.glb model, or builtin:tower, builtin:walker")
      ->capture_default_str();
  placeCmd->add_option("--surface", place.surface, "surface id, or largest-horizontal (the floor)")
      ->capture_default_str();
  placeCmd->add_option("--at", place.at, "x,y,z on the surface, metres in the cloud's frame (default: its centre)");
  placeCmd->add_option("--scale", place.heightM, "the model's height in metres (default: its own size)");
  placeCmd->add_option("--yaw", place.yawDeg, "turn about the surface normal, degrees")->capture_default_str();
  placeCmd->add_option("--screenshot", place.screenshot, "draw the placed model over the cloud into this PNG");
  placeCmd->add_option("--out", place.out, "the AR scene as glTF binary (.glb): the cloud with labels, the model");
  placeCmd->add_option("--cloud-out", place.cloudOut, "the augmented cloud (.ply or .pcd)");
  placeCmd->add_option("--mode", place.mode, "augmentation: combine (add model points), reproject (recolour real points "
                                             "within 2 cm), auto (reproject organized clouds, else combine)")
      ->check(CLI::IsMember({"auto", "combine", "reproject"}))
      ->capture_default_str();
  placeCmd->add_option("--camera", place.camera, "as for render")->capture_default_str();
  placeCmd->add_option("--width", place.width, "screenshot pixels")->capture_default_str();
  placeCmd->add_option("--height", place.height, "screenshot pixels")->capture_default_str();
  placeCmd->footer(builtinList());

  arsurf::app::PathOptions path;
  DetectArgs pathArgs;
  CLI::App* pathCmd = app.add_subcommand(
      "path", "detect, find the walkable ground and the path between two points around obstacles (A*)");
  addDetectOptions(*pathCmd, path.detect, pathArgs);
  pathCmd->add_option("--from", path.from, "start, x,y,z in metres in the cloud's frame")->required();
  pathCmd->add_option("--to", path.to, "goal, x,y,z in metres")->required();
  pathCmd->add_option("--obstacle", path.obstacles, "a tower at x,y,z blocking r metres around it: x,y,z,r "
                                                    "(repeatable)");
  pathCmd->add_option("--snap", path.snapM, "--from/--to must be within this of walkable ground, m")
      ->capture_default_str();
  auto* navVoxel = pathCmd->add_option("--nav-voxel", path.nav.voxelM,
                                       "navigation voxel size, m (by default, on a prebuilt model: enlarged until its "
                                       "floor is solid; given: exactly this)")
                       ->capture_default_str();
  pathCmd->add_option("--max-slope", path.nav.maxSlopeDeg, "steepest walkable ground, degrees")->capture_default_str();
  pathCmd->add_option("--agent-height", path.nav.agentHeightM, "free space the walker needs above the ground, m")
      ->capture_default_str();
  pathCmd->add_option("--agent-radius", path.nav.agentRadiusM, "clearance the walker needs around it, m")
      ->capture_default_str();
  pathCmd->add_option("--step-height", path.nav.stepHeightM, "largest step up or down between neighbours, m")
      ->capture_default_str();
  pathCmd->add_option("--slope-penalty", path.nav.slopePenalty, "extra cost of climbing: length × (1 + k·sin slope)")
      ->capture_default_str();
  pathCmd->add_option("--json", path.json, "the path as JSON: points, length, obstacles, parameters");
  pathCmd->add_option("--screenshot", path.screenshot, "draw the walkable ground, the path and the obstacles (PNG)");
  pathCmd->add_option("--camera", path.camera, "as for render")->capture_default_str();
  pathCmd->add_option("--width", path.width, "screenshot pixels")->capture_default_str();
  pathCmd->add_option("--height", path.height, "screenshot pixels")->capture_default_str();
  pathCmd->footer(builtinList());

  arsurf::app::LiveCommandOptions live;
  DetectArgs liveArgs;
  liveArgs.supervoxels = "fast";  // a live stream needs the fast path's few milliseconds a frame
  CLI::App* liveCmd = app.add_subcommand(
      "live", "detect a recorded sequence, a built-in camera walk or a depth camera frame after frame, with stable "
              "surface ids");
  addDetectOptions(*liveCmd, live.detect, liveArgs,
                   "a folder of frames (PCD/PLY files, NAME_depth images, or RGB-D pairs with rgbd.match / "
                   "associations.txt), builtin:NAME (its camera walk), or openni2[:URI] (a depth camera)");
  liveCmd->add_option("--frames", live.frames, "stop after N processed frames (default: at the end of the source)");
  liveCmd->add_flag("--headless", live.headless, "no window: print the rates, write --json");
  liveCmd->add_option("--record", live.record, "record every frame the source gives into this (new or empty) folder");
  liveCmd->add_option("--json", live.json, "each processed frame's surface ids and timings, and the rates, as JSON");
  liveCmd->add_option("--rate", live.rate, "realtime: play recordings at their own pace (the newest frame wins); "
                                           "max: every frame, as fast as possible")
      ->check(CLI::IsMember({"realtime", "max"}))
      ->capture_default_str();
  liveCmd->add_flag("--loop", live.loop, "play a recording over and over (the built-in walk always loops)");
  liveCmd->add_option("--fps", live.fps, "the pace of recordings without times, frames per second")
      ->capture_default_str();
  liveCmd->footer(builtinList());

  refuseSilentNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "arsurf: error: %s\nRun 'arsurf --help' (or 'arsurf COMMAND --help') for usage.\n", e.what());
    return 2;
  }

  auto usage = [](const std::string& m) {
    std::fprintf(stderr, "arsurf: error: %s\n", m.c_str());
    return 2;
  };
  if (detectCmd->parsed()) {
    if (auto bad = applyDetectArgs(detectArgs, detect)) return usage(*bad);
    return arsurf::app::runDetect(detect);
  }
  if (renderCmd->parsed()) {
    if (auto bad = applyDetectArgs(renderArgs, render.detect)) return usage(*bad);
    if (auto bad = sizeError(render.width, render.height, 1)) return usage(*bad);
    if (!(render.pointSize > 0.0f && render.pointSize <= 64.0f)) return usage("--point-size must be in (0, 64] pixels");
    if (auto v = arsurf::render::parseViews(render.view); !v) return usage("--view: " + v.error().message);
    if (render.camera != "auto" && render.camera != "sensor" && render.camera != "fit")
      if (auto c = arsurf::render::Camera::parse(render.camera); !c) return usage("--camera: " + c.error().message);
    return arsurf::app::runRender(render);
  }
  if (app.get_subcommands().empty()) {
    if (auto bad = sizeError(shot.width, shot.height, 64)) return usage(*bad);
    if (shot.frames < 1 || shot.frames > 600) return usage("--frames must be in 1..600");
    if (offscreen && shot.path.empty()) return usage("--offscreen needs --screenshot PNG");
    for (const auto& c : clicks) {
      const auto xy = arsurf::core::parseNumbers(c, 2);
      if (!xy) return usage("--click takes X,Y in window pixels, got '" + c + "'");
      shot.clicks.emplace_back(static_cast<float>((*xy)[0]), static_cast<float>((*xy)[1]));
    }
    for (const auto& d : drags) {
      const auto v = arsurf::core::parseNumbers(d, 4);
      if (!v) return usage("--shift-drag takes X0,Y0,X1,Y1 in window pixels, got '" + d + "'");
      shot.shiftDrags.push_back({float((*v)[0]), float((*v)[1]), float((*v)[2]), float((*v)[3])});
    }
    const bool scripted = !shot.clicks.empty() || !shot.shiftDrags.empty();
    if (scripted && shot.path.empty()) return usage("--click and --shift-drag need --screenshot PNG");
    if (scripted) offscreen = true;  // scripted input is for the off-screen app
    arsurf::app::ViewerOptions vo;
    vo.start.input = viewerInput;
    // Screenshots are for documentation and tests: the same picture whatever the user's saved layout.
    vo.configDir = shot.path.empty() ? arsurf::app::defaultConfigDir() : std::string();
    vo.ignoreMouse = !shot.path.empty() && !scripted;
    vo.placeModel = placeModel;
    vo.demo = inputOpt->count() == 0 && placeModel.empty();
    vo.walkable = walkable;
    for (const auto& [text, slot, name] :
         {std::tuple{&spawn, &vo.spawn, "--spawn"}, std::tuple{&goal, &vo.goal, "--goal"}}) {
      if (text->empty()) continue;
      *slot = arsurf::core::parseVector3(*text);
      if (!*slot) return usage(std::string(name) + " takes x,y,z in metres, got '" + *text + "'");
    }
    const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
    if (!shot.path.empty() && (offscreen || !display)) return arsurf::app::runOffscreen(vo, shot);
    return arsurf::app::runWindow(vo, shot);
  }
  if (placeCmd->parsed()) {
    if (auto bad = applyDetectArgs(placeArgs, place.detect)) return usage(*bad);
    if (!(place.heightM >= 0.0f && place.heightM <= 100.0f)) return usage("--scale must be a height in (0, 100] m");
    if (auto bad = sizeError(place.width, place.height, 1)) return usage(*bad);
    return arsurf::app::runPlace(place);
  }
  if (pathCmd->parsed()) {
    if (auto bad = applyDetectArgs(pathArgs, path.detect)) return usage(*bad);
    if (auto bad = sizeError(path.width, path.height, 1)) return usage(*bad);
    if (!(path.snapM > 0.0f && path.snapM <= 100.0f)) return usage("--snap must be in (0, 100] m");
    path.nav.adaptVoxel = navVoxel->count() == 0;
    if (auto st = arsurf::nav::validate(path.nav); !st) return usage(st.error().message);
    return arsurf::app::runPath(path);
  }
  if (liveCmd->parsed()) {
    if (auto bad = applyDetectArgs(liveArgs, live.detect)) return usage(*bad);
    if (live.frames < 0) return usage("--frames must be 0 (all) or more");
    if (!(live.fps > 0.0 && live.fps <= 1000.0)) return usage("--fps must be in (0, 1000] frames per second");
    if (!live.headless) {
      const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
      if (!display)
        return usage("no display to open the viewer on: run 'arsurf live " + live.detect.input +
                     " --headless' (add --frames N, --json FILE), or start it under xvfb-run");
      arsurf::app::ViewerOptions vo;
      vo.start.input = live.detect.input;
      vo.start.params = live.detect.params;
      vo.configDir = arsurf::app::defaultConfigDir();
      arsurf::app::SourceOptions so;
      so.rgbd = live.detect.rgbd;
      so.fps = live.fps;
      so.pace = live.rate == "max" ? arsurf::app::SequencePlayer::Pace::AsFastAsPossible
                                   : arsurf::app::SequencePlayer::Pace::RealTime;
      so.loop = live.loop;
      vo.live = arsurf::app::ViewerOptions::Live{live.detect.input, so, live.record, false};
      return arsurf::app::runWindow(vo, arsurf::app::ScreenshotOptions{});
    }
    return arsurf::app::runLive(live);
  }
  if (evalCmd->parsed()) {
    if (!(eval.tolerance > 0.5 && eval.tolerance <= 1.0)) return usage("--tolerance must be in (0.5, 1]");
    if (!(eval.iou > 0.5 && eval.iou <= 1.0)) return usage("--iou must be in (0.5, 1]");
    return arsurf::app::runEval(eval);
  }
  return 2;
}

}  // namespace

// Every exception that escapes a command — out of memory above all, or one from a library that its caller did not
// expect — is an "arsurf: error:" and exit 1, never an abort. The commands catch what they can name (the file,
// the stage) themselves; this is the last net.
int main(int argc, char** argv) {
  arsurf::core::keepFreedMemory();
  try {
    return runCommandLine(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "arsurf: error: out of memory (the input asks for more than this machine can give)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arsurf: error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "arsurf: error: an unknown exception stopped the run\n");
  }
  return 1;
}
