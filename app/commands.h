// The command-line commands. Each returns the process exit code: 0 success, 1 failure (after printing
// "arsurf: error: …"), 2 usage error (printed by the parser in main.cpp).
#pragma once

#include <optional>
#include <string>

#include "arsurf/core/params.h"
#include "arsurf/io/cloud_io.h"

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

// Prints "arsurf: error: <message>" to stderr and returns 1.
int fail(const std::string& message);

}  // namespace arsurf::app
