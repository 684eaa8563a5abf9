// Built-in scenes: synthetic Kinect-like frames the project generates itself, each with a ground-truth label per
// point. `builtin:room` is the product's default scene; the others are test fixtures.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::scene {

enum class Primitive { Plane, Sphere, Cylinder };

// One ground-truth surface of a built-in scene: its label in Cloud::labels and its exact geometry.
struct GroundTruthSurface {
  std::uint32_t label = 0;      // 1..N, as in Cloud::labels (0 = no surface: background, missing)
  std::string name;             // "floor", "wall-left", "table-top", "box-top", "cylinder", "sphere", ...
  Primitive primitive = Primitive::Plane;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // planes: unit normal toward the sensor, camera frame
  float d = 0.0f;                                    // planes: normal·x + d = 0
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  // spheres, cylinders (cylinder: a point on the axis)
  Eigen::Vector3f axis = Eigen::Vector3f::Zero();    // cylinders: unit axis
  float radius = 0.0f;                               // spheres, cylinders (m)
};

struct BuiltinScene {
  core::Cloud cloud;  // organized, camera frame (+y down, +z ahead), colours, labels = ground truth, up, intrinsics
  std::vector<GroundTruthSurface> surfaces;
};

struct SceneInfo {
  std::string name;         // "room"
  std::string description;  // one line
};

// The scenes there are, for --help and the viewer's menu.
std::vector<SceneInfo> builtinScenes();

// Makes a scene from a spec "NAME[?key=value&...]" (without the "builtin:" prefix), e.g. "room", "room?seed=3",
// "room?seed=2&noise=0". Keys: seed (jitters the layout and the noise), noise (1 = Kinect noise, 0 = none),
// width/height (image size). An unknown name, key or a bad value is an error that names it.
core::Result<BuiltinScene> makeBuiltin(std::string_view spec);

// True for "builtin:..." inputs.
inline bool isBuiltinSpec(std::string_view input) { return input.rfind("builtin:", 0) == 0; }

}  // namespace arsurf::scene
