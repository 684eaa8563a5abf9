// Built-in scenes: the list, spec parsing and dispatch to the scene builders and the ray caster.
#include "arsurf/scene/builtin.h"

#include "ray_caster.h"
#include "scene_spec.h"
#include "scenes.h"

namespace arsurf::scene {

namespace {

constexpr int kMinSize = 16, kMaxSize = 4096;
constexpr double kMinRadius = 0.02, kMaxRadius = 0.7;  // m: the fixtures' object stays clear of camera and wall

// The keys every scene takes: seed, noise, width, height.
core::Result<SensorOptions> readSensor(const SceneSpec& spec, std::uint64_t& seed) {
  auto s = spec.getUint64("seed", 1);
  if (!s) return s.error();
  seed = s.value();
  auto noise = spec.getFlag("noise", true);
  if (!noise) return noise.error();
  auto width = spec.getInt("width", 640, kMinSize, kMaxSize);
  if (!width) return width.error();
  auto height = spec.getInt("height", 480, kMinSize, kMaxSize);
  if (!height) return height.error();
  SensorOptions o;
  o.width = width.value();
  o.height = height.value();
  o.noise = noise.value();
  o.seed = streamSeed(seed, 2);
  return o;
}

}  // namespace

std::vector<SceneInfo> builtinScenes() {
  return {
      {"room", "a room corner from eye height: floor, two walls, a table, a box, a cylinder and a ball (default)"},
      {"occluded", "a back wall ('wall-split') cut into a left and a right part by a pillar in front of it; floor"},
      {"sphere", "one sphere (radius key, default 0.25 m) 1.7 m away, in front of a wall"},
      {"cylinder", "one upright cylinder (radius key, default 0.15 m) 1.7 m away, in front of a wall"},
  };
}

core::Result<BuiltinScene> makeBuiltin(std::string_view specText) {
  auto parsed = SceneSpec::parse(specText);
  if (!parsed) return parsed.error();
  const SceneSpec& spec = parsed.value();
  const std::string& name = spec.name();

  const bool hasRadius = name == "sphere" || name == "cylinder";
  if (name != "room" && name != "occluded" && !hasRadius) {
    std::string list;
    for (const auto& s : builtinScenes()) list += (list.empty() ? "" : ", ") + s.name;
    return core::makeError(spec.where() + ": unknown scene '" + name + "' (scenes: " + list + ")");
  }
  const core::Status keys = hasRadius ? spec.checkKeys({"seed", "noise", "width", "height", "radius"})
                                      : spec.checkKeys({"seed", "noise", "width", "height"});
  if (!keys) return keys.error();

  std::uint64_t seed = 1;
  auto sensor = readSensor(spec, seed);
  if (!sensor) return sensor.error();

  World world;
  if (name == "room") {
    world = makeRoomWorld(seed);
  } else if (name == "occluded") {
    world = makeOccludedWorld(seed);
  } else {
    auto radius = spec.getDouble("radius", name == "sphere" ? 0.25 : 0.15, kMinRadius, kMaxRadius);
    if (!radius) return radius.error();
    world = name == "sphere" ? makeSphereWorld(seed, radius.value()) : makeCylinderWorld(seed, radius.value());
  }
  return render(world, sensor.value());
}

}  // namespace arsurf::scene
