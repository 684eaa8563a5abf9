// The command-line commands. Each returns the process exit code: 0 success, 1 failure (after printing
// "arsurf: error: …"), 2 usage error (printed by the parser in main.cpp).
#pragma once

#include <optional>
#include <string>

#include "arsurf/core/params.h"
#include "arsurf/io/cloud_io.h"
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

struct EvalOptions {
  std::string groundTruth;
  std::string prediction;
  bool json = false;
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
int runRender(const RenderOptions& o);

struct PlaceOptions {
  DetectOptions detect;                 // input, RGB-D options and detection parameters
  std::string model = "builtin:tower";  // a .gltf/.glb file or builtin:tower / builtin:walker
  std::string surface = "largest-horizontal";  // a surface id or largest-horizontal
  std::string at;                       // "x,y,z" in the cloud's frame (m); empty = the surface's centre
  float heightM = 0.0f;                 // the model's height in metres; 0 = its own size
  float yawDeg = 0.0f;                  // turn about the surface normal, degrees
  std::string screenshot;               // PNG of the placed model over the cloud; empty = none
  std::string out;                      // .glb of the AR scene (cloud with labels + the placed model); empty = none
  std::string cloudOut;                 // .ply/.pcd of the augmented cloud; empty = none
  std::string mode = "auto";            // combine | reproject | auto (reproject organized clouds, else combine)
  std::string camera = "auto";
  int width = 1024, height = 768;
};
int runPlace(const PlaceOptions& o);

// Prints "arsurf: error: <message>" to stderr and returns 1.
int fail(const std::string& message);

// The camera a --camera option names for `cloud`: auto (the sensor's view for organized clouds, else fit), sensor,
// fit, or an explicit "eye=…;target=…" camera.
core::Result<render::Camera> chooseCamera(const std::string& spec, const core::Cloud& cloud);

// Runs the staged pipeline on `cloud` with `o`'s parameters: the scene's cloud, supervoxels and surfaces. Errors
// name o.input.
core::Result<render::Scene> detectScene(std::shared_ptr<const core::Cloud> cloud, const DetectOptions& o);

// Draws `scene` off screen (OSMesa) and writes the picture to `png`.
core::Status drawOffscreen(const render::Scene& scene, const render::Camera& camera, const render::ViewOptions& view,
                           int width, int height, const std::string& png);

}  // namespace arsurf::app
