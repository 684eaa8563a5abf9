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

enum class Primitive { Plane, Sphere, Cylinder, Cone };

// One ground-truth surface of a built-in scene: its label in Cloud::labels and its exact geometry.
struct GroundTruthSurface {
  std::uint32_t label = 0;      // 1..N, as in Cloud::labels (0 = no surface: background, missing)
  std::string name;             // "floor", "wall-left", "table-top", "box-top", "cylinder", "sphere", ...
  Primitive primitive = Primitive::Plane;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // planes: unit normal toward the sensor, camera frame
  float d = 0.0f;                                    // planes: normal·x + d = 0
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  // spheres; cylinders: a point on the axis; cones: the apex
  Eigen::Vector3f axis = Eigen::Vector3f::Zero();    // cylinders: unit axis; cones: unit, from the apex to the base
  float radius = 0.0f;                               // spheres, cylinders (m)
  float halfAngle = 0.0f;                            // cones: the angle between the axis and the side (radians)
};

struct BuiltinScene {
  core::Cloud cloud;  // organized, camera frame (+y down, +z ahead), colours, labels = ground truth, up, intrinsics
  std::vector<GroundTruthSurface> surfaces;
};

struct SceneInfo {
  std::string name;         // "room"
  std::string description;  // one line
};

// The scenes there are, for --help and the viewer's menu:
//   room      floor, wall-left, wall-right, table-top, box-top, box-front, box-side, cylinder (side),
//             cylinder-top, sphere — a room corner from eye height (1.5 m), camera pitched down ~27°.
//   clutter   floor, wall, table-top and on the table book1 (under book2), book2, book3, box1 (each NAME-top,
//             NAME-front, NAME-side), plate-top, plate-rim (cylinder), bowl (a sphere cut by the table), can
//             (cylinder, lying on its side), can-end — a cluttered table as in the mOSD table-top dataset, from a
//             camera 0.68 m above it and 1.1 m from its centre, pitched down ~40°. The books and the box are 1.5 to
//             4.7 cm thick, the stack 4.4 to 4.8 cm high; the noise's sigma there is about 2 mm.
//   occluded  floor, wall-split, pillar-front, pillar-side — "wall-split" is ONE plane that a pillar in front of it
//             cuts into a left and a right part, disjoint in the image and in 3-D.
//   twins     floor, wall, box1-top, box1-front, box1-side, box2-top, box2-front, box2-side, cylinder,
//             cylinder-top — two equal boxes 1 m apart and a cylinder behind them, all 0.5 m tall, from eye height:
//             three tops in ONE plane that are three surfaces, with floor between them.
//   shapes    floor, wall, sphere, cone, cylinder (lying on its side), cylinder-end, box-top, box-front, box-side —
//             one of each primitive arsurf types (a ball, a traffic cone, a drum, a box) on a floor 1.5-2 m from a
//             camera 1.4 m high, pitched down ~30°.
//   sphere    wall, sphere (radius key, default 0.25 m, 1.7 m ahead, 0.8 m before the wall).
//   cylinder  wall, cylinder (radius key, default 0.15 m; upright, spanning the image's height; same layout).
// Every frame has Kinect noise (Nguyen et al. 2012, core::DepthNoise, along each ray, truncated at 3 sigma) and
// sparse dropouts; noise=0 gives an ideal sensor (exact depth, no dropouts); laser=SIGMA a laser scanner's noise
// instead, SIGMA metres along each ray at every range (0.0005 to 0.05, truncated at 3 sigma), without dropouts: with
// `model:` in the bench, a laser-scanned model with exact truth. Always missing: depth outside [0.5, 5] m and
// incidence beyond 80°. Surfaces with no valid point are left out and the labels renumbered.
std::vector<SceneInfo> builtinScenes();

// Makes a scene from a spec "NAME[?key=value&...]" (without the "builtin:" prefix), e.g. "room", "room?seed=3",
// "room?seed=2&noise=0". Keys: seed (jitters the layout and the noise), noise (1 = Kinect noise, 0 = none), laser
// (a laser's σ in m in place of the Kinect's noise),
// width/height (image size), walk (frame K of the camera walk that `arsurf live builtin:NAME` plays: the same scene
// seen from a camera that sweeps sideways and back every 120 frames, with each frame's own noise; 0 = the still
// view). An unknown name, key or a bad value is an error that names it.
core::Result<BuiltinScene> makeBuiltin(std::string_view spec);

// True for "builtin:..." inputs.
inline bool isBuiltinSpec(std::string_view input) { return input.rfind("builtin:", 0) == 0; }

// A frame as a prebuilt model would give it (a scan or a reconstruction with exact truth): its valid points only,
// in one row, with their colours and labels and the cloud's "up", and no camera (no intrinsics, no viewpoint).
core::Cloud asModel(const core::Cloud& frame);

}  // namespace arsurf::scene
