// The command-line commands. Each returns the process exit code: 0 success, 1 failure (after printing
// "arsurf: error: …"), 2 usage error (printed by the parser in main.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arsurf/core/params.h"
#include "arsurf/core/progress.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/nav/navmap.h"
#include "arsurf/render/camera.h"
#include "arsurf/render/scene.h"
#include "arsurf/render/view.h"

namespace arsurf::app {

struct DetectOptions {
  std::string input = "builtin:room";
  io::RgbdOptions rgbd;
  std::string out;   // .ply or .pcd; empty = none
  std::string json;  // empty = none
  bool timings = false;
  core::DetectParams params;
};
int runDetect(const DetectOptions& o);

struct BatchOptions {
  std::string outDir;          // each input's NAME.<format> and NAME.json go here; empty = none written
  std::string format = "ply";  // ply or pcd
};
// `arsurf detect` on many inputs (files, built-in scenes, folders of .pcd/.ply): each detected with o's parameters
// and its outputs written, all or none, into b.outDir; an input that fails is said and the batch goes on. Prints
// a line per input and a summary; exit 0 when every input was done, 1 when any failed.
int runDetectBatch(const DetectOptions& o, const std::vector<std::string>& inputs, const BatchOptions& b);

struct EvalOptions {
  std::string groundTruth;
  std::string prediction;
  std::string json;  // the scores as JSON; "-" = standard output; empty = none
  bool mergeParts = false;
  double tolerance = 0.8;
  double iou = 0.75;
  unsigned minRegionPoints = 0;
};
int runEval(const EvalOptions& o);

struct RenderOptions {
  DetectOptions detect;            // input, RGB-D options and detection parameters (as `arsurf detect`)
  std::string view = "labels";     // render::parseViews syntax
  std::string out = "render.png";
  int width = 1024, height = 768;  // pixels
  std::string camera = "auto";     // auto (sensor for organized clouds, else fit), sensor, fit, or explicit
  float pointSize = 2.0f;          // pixels
};
namespace cli {
struct ExpectOptions;
}
// Exit kExitMismatch when the picture differs from expect's golden (cli/expect.h).
int runRender(const RenderOptions& o, const cli::ExpectOptions& expect);

struct PlaceOptions {
  DetectOptions detect;                 // input, RGB-D options and detection parameters
  std::string model = "builtin:tower";  // a .gltf/.glb file or builtin:tower / builtin:walker
  std::string surface = "largest-horizontal";  // a surface id or largest-horizontal
  std::string at;                       // "x,y,z" in the cloud's frame (m); empty = the surface's centre
  float heightM = 0.0f;                 // the model's height in metres; 0 = its own size
  float yawDeg = 0.0f;                  // turn about the surface normal, degrees
  std::string snap = "none";            // none | axis: onto the axis of the cylinder whose top it stands on
  bool upright = false;                 // stand upright against the surface (a wall), its back to it
  std::string screenshot;               // PNG of the placed model over the cloud; empty = none
  std::string out;                      // .glb of the AR scene (cloud with labels + the placed model); empty = none
  std::string cloudOut;                 // .ply/.pcd of the augmented cloud; empty = none
  std::string json;                     // the placement as JSON; "-" = standard output; empty = none
  std::string mode = "auto";            // combine | reproject | auto (reproject organized clouds, else combine)
  std::string camera = "auto";
  int width = 1024, height = 768;
};
int runPlace(const PlaceOptions& o);

struct PathOptions {
  DetectOptions detect;                // input, RGB-D options and detection parameters (the floor gives "up")
  std::string from, to;                // "x,y,z" in the cloud's frame (m), snapped to the nearest walkable voxel
  std::vector<std::string> obstacles;  // "x,y,z,r": towers standing at x,y,z blocking r metres around
  float snapM = 0.5f;                  // --from/--to farther than this from walkable ground are refused
  nav::NavParams nav;
  std::string json;                    // the path as JSON; empty = none
  std::string screenshot;              // PNG: the walkable ground, the path, the obstacles; empty = none
  std::string camera = "auto";
  int width = 1024, height = 768;
};
// Exit 0 with a path, kExitNoPath when there is none, 1 on an error.
int runPath(const PathOptions& o);

struct LiveCommandOptions {
  DetectOptions detect;          // input = the SOURCE (a folder, builtin:NAME, openni2[:URI]); fast supervoxels
  long frames = 0;               // stop after this many processed frames; 0 = at the source's end (or Ctrl-C)
  bool headless = false;         // no window: print the rates, write --json
  std::string record;            // record every received frame into this folder; empty = none
  std::string json;              // every processed frame's surface ids, and the rates; empty = none
  std::string rate = "realtime"; // realtime (the recording's own pace; newest frame wins) or max (every frame)
  bool loop = false;             // start a recording over at its end
  double fps = 30.0;             // the pace of recordings without times (and of the built-in walk)
};
// Exit 0 when frames were processed; 1 on an error (no device, a bad folder) or when none could be.
int runLive(const LiveCommandOptions& o);

// The exit codes of every command, as `arsurf --help` and the README list them.
inline constexpr int kExitDone = 0;    // done
inline constexpr int kExitError = 1;   // an error: a bad input, a failed write, ... (the message names it)
inline constexpr int kExitUsage = 2;   // a usage error: an unknown option or command, a value out of range
inline constexpr int kExitNoPath = 3;  // arsurf path: the ground holds no path between the two points
inline constexpr int kExitMismatch = 4;  // --expect: the picture differs from the golden

// Prints "arsurf: error: <message>" to stderr and returns kExitError.
int fail(const std::string& message);

// Prints "wrote <path>" for an output the run wrote: not for none (empty) or standard output ("-").
void printWrote(const std::string& path);

// Nothing when `path` (a labelled cloud to write) is empty or names a .ply or .pcd; else the message refusing it.
std::optional<std::string> cloudOutputError(const std::string& path);

// The camera a --camera option names for `cloud`: auto (the sensor's view for organized clouds, else fit), sensor,
// fit, or an explicit "eye=…;target=…" camera.
core::Result<render::Camera> chooseCamera(const std::string& spec, const core::Cloud& cloud);

// Runs the staged pipeline on `cloud` with `o`'s parameters: the scene's cloud, supervoxels and surfaces. Errors
// name o.input.
core::Result<render::Scene> detectScene(std::shared_ptr<const core::Cloud> cloud, const DetectOptions& o,
                                        const core::Progress& progress = core::Progress());

// Loads o.input, picks the camera `cameraSpec` names for it and detects its surfaces: what `place` and `path` start
// from. Errors name the input.
struct LoadedScene {
  render::Scene scene;  // cloud, supervoxels, segmentation
  render::Camera camera;
};
core::Result<LoadedScene> loadAndDetect(const DetectOptions& o, const std::string& cameraSpec);

// Draws `scene` off screen (OSMesa): the picture, to be written with the command's other outputs.
core::Result<core::Image> drawOffscreen(const render::Scene& scene, const render::Camera& camera,
                                        const render::ViewOptions& view, int width, int height);

// An AR screenshot: `scene` with `overlays` on top, in the cloud's colours (labels when it has none), no legend.
core::Result<core::Image> drawAugmented(render::Scene scene, std::shared_ptr<const render::Overlays> overlays,
                                        const render::Camera& camera, int width, int height);

}  // namespace arsurf::app
