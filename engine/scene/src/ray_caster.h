// The ray caster: turns a World into an organized Kinect-like frame with colours and ground-truth labels.
#pragma once

#include <cstdint>

#include "arsurf/scene/builtin.h"
#include "world.h"

namespace arsurf::scene {

// The simulated sensor. Intrinsics are Kinect v1's (fx = fy = 525, cx = 319.5, cy = 239.5 at 640x480) scaled to
// the image size, so any size sees the same field of view.
constexpr double kKinectFocal = 525.0, kKinectWidth = 640.0, kKinectHeight = 480.0;
struct SensorOptions {
  int width = 640;
  int height = 480;
  bool noise = true;       // false: an ideal sensor (exact depth, no random dropouts); range and angle limits stay
  // > 0: a laser scanner's noise instead of the Kinect's, this σ (m) along every ray at any range, and no dropouts
  // (a laser-scanned model's noise: a few millimetres whatever the distance).
  double laserSigma = 0.0;
  std::uint64_t seed = 1;  // the noise stream
  double minDepth = 0.5;   // m: nearer or farther measurements are missing
  double maxDepth = 5.0;   // m
  double maxIncidenceDeg = 80.0;  // grazing rays beyond this angle to the normal return nothing
};

// Renders `world` (ownership stays with the caller). Points are in the camera frame; surfaces that no valid pixel
// shows are dropped and the labels renumbered 1..N in World::surfaces order.
BuiltinScene render(const World& world, const SensorOptions& sensor);

// Whether a ball (world frame) lies wholly inside the sensor's field of view from the world's camera, at any image
// size: for the scene builders' asserts that their objects are in the picture.
bool ballInView(const World& world, const Eigen::Vector3d& center, double radius);

}  // namespace arsurf::scene
