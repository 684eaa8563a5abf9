// Built-in scenes: the list, spec parsing and dispatch to the scene builders and the ray caster.
#include "arsurf/scene/builtin.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "arsurf/core/limits.h"
#include "ray_caster.h"
#include "scene_spec.h"
#include "scenes.h"

namespace arsurf::scene {

namespace {

constexpr int kMinSize = 16, kMaxSize = 4096;
constexpr double kMinRadius = 0.02, kMaxRadius = 0.7;  // m: the fixtures' object stays clear of camera and wall
constexpr double kMinLaserSigma = 0.0005, kMaxLaserSigma = 0.05;  // m: survey scanners to a phone's lidar

// The camera walk (`walk=K`: frame K of it): a hand-held sweep at 30 fps that repeats every kWalkPeriod frames —
// the camera steps up to kWalkStrafe metres to its right and back to its left, turning up to kWalkTurnDeg the other
// way so the scene stays in view. Its fastest frame-to-frame motion, 2.1 cm and 0.42°, is a slow walk's.
constexpr int kWalkPeriod = 120, kMaxWalk = 1 << 20;
constexpr double kWalkStrafe = 0.4, kWalkTurnDeg = 8.0;

void applyWalk(World& w, int k) {
  const double phase = 2.0 * std::numbers::pi * double(k) / kWalkPeriod;
  Eigen::Vector3d right = w.cameraRotation.col(0);
  right = (right - right.dot(w.up) * w.up).normalized();
  w.cameraPosition += right * (kWalkStrafe * std::sin(phase));
  const double turn = kWalkTurnDeg * std::numbers::pi / 180.0 * std::sin(phase);
  w.cameraRotation = Eigen::AngleAxisd(turn, w.up).toRotationMatrix() * w.cameraRotation;
}

// The keys every scene takes: seed, noise, laser, width, height, walk.
core::Result<SensorOptions> readSensor(const SceneSpec& spec, std::uint64_t& seed, int& walk) {
  auto s = spec.getUint64("seed", 1);
  if (!s) return s.error();
  seed = s.value();
  auto noise = spec.getFlag("noise", true);
  if (!noise) return noise.error();
  auto laser = spec.getDouble("laser", 0.0, kMinLaserSigma, kMaxLaserSigma);
  if (!laser) return laser.error();
  if (laser.value() > 0.0 && !noise.value())
    return core::makeError(spec.where() + ": laser (a noise) and noise=0 (no noise) cannot both be given");
  auto width = spec.getInt("width", 640, kMinSize, kMaxSize);
  if (!width) return width.error();
  auto height = spec.getInt("height", 480, kMinSize, kMaxSize);
  if (!height) return height.error();
  auto k = spec.getInt("walk", 0, 0, kMaxWalk);
  if (!k) return k.error();
  walk = k.value();
  // The same bound as a depth image's (core::limits::kMaxImagePixels): each side may reach 4096, not both.
  if (std::uint64_t(width.value()) * std::uint64_t(height.value()) > core::limits::kMaxImagePixels)
    return core::makeError("width x height is " + std::to_string(width.value()) + " x " +
                           std::to_string(height.value()) + ", more than the " +
                           std::to_string(core::limits::kMaxImagePixels) + " pixels a frame may have");
  SensorOptions o;
  o.width = width.value();
  o.height = height.value();
  o.noise = noise.value();
  o.laserSigma = laser.value();
  o.seed = streamSeed(seed, 2 + 1000 * std::uint64_t(walk));  // each frame of a walk has noise of its own
  return o;
}

}  // namespace

std::vector<SceneInfo> builtinScenes() {
  return {
      {"room", "a room corner from eye height: floor, two walls, a table, a box, a cylinder and a ball (default)"},
      {"clutter", "a cluttered table top from 1.1 m: books (one on another), a flat box, a plate, a bowl, a can"},
      {"occluded", "a back wall ('wall-split') cut into a left and a right part by a pillar in front of it; floor"},
      {"twins", "two equal boxes and a cylinder on a floor, their tops separate surfaces in one plane"},
      {"shapes", "a ball, a traffic cone, a drum lying on its side and a box on a floor, before a wall"},
      {"sphere", "one sphere (radius key, default 0.25 m) 1.7 m away, in front of a wall"},
      {"cylinder", "one upright cylinder (radius key, default 0.15 m) 1.7 m away, in front of a wall"},
  };
}

core::Result<BuiltinScene> makeBuiltin(std::string_view specText) {
  auto parsed = SceneSpec::parse(specText);
  if (!parsed) return parsed.error();
  const SceneSpec& spec = parsed.value();
  const std::string& name = spec.name();

  const std::vector<SceneInfo> scenes = builtinScenes();
  if (std::none_of(scenes.begin(), scenes.end(), [&](const SceneInfo& s) { return s.name == name; })) {
    std::string list;
    for (const auto& s : scenes) list += (list.empty() ? "" : ", ") + s.name;
    return core::makeError(spec.where() + ": unknown scene '" + name + "' (scenes: " + list + ")");
  }
  const bool hasRadius = name == "sphere" || name == "cylinder";
  const core::Status keys = hasRadius ? spec.checkKeys({"seed", "noise", "laser", "width", "height", "walk", "radius"})
                                      : spec.checkKeys({"seed", "noise", "laser", "width", "height", "walk"});
  if (!keys) return keys.error();

  std::uint64_t seed = 1;
  int walk = 0;
  auto sensor = readSensor(spec, seed, walk);
  if (!sensor) return sensor.error();

  World world;
  if (name == "room") {
    world = makeRoomWorld(seed);
  } else if (name == "clutter") {
    world = makeClutterWorld(seed);
  } else if (name == "occluded") {
    world = makeOccludedWorld(seed);
  } else if (name == "twins") {
    world = makeTwinsWorld(seed);
  } else if (name == "shapes") {
    world = makeShapesWorld(seed);
  } else {
    auto radius = spec.getDouble("radius", name == "sphere" ? 0.25 : 0.15, kMinRadius, kMaxRadius);
    if (!radius) return radius.error();
    world = name == "sphere" ? makeSphereWorld(seed, radius.value()) : makeCylinderWorld(seed, radius.value());
  }
  if (walk > 0) applyWalk(world, walk);
  return render(world, sensor.value());
}

core::Cloud asModel(const core::Cloud& frame) {
  core::Cloud m;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.isValid(i)) continue;
    m.positions.push_back(frame.positions[i]);
    if (frame.hasColors()) m.colors.push_back(frame.colors[i]);
    if (frame.hasLabels()) m.labels.push_back(frame.labels[i]);
  }
  m.width = static_cast<std::uint32_t>(m.positions.size());
  m.height = 1;
  m.up = frame.up;
  return m;
}

}  // namespace arsurf::scene
