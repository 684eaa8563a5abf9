// The worlds of the built-in scenes, before rendering. `seed` jitters each layout a little (a few cm, degrees).
#pragma once

#include <cstdint>

#include "world.h"

namespace arsurf::scene {

World makeRoomWorld(std::uint64_t seed);
World makeOccludedWorld(std::uint64_t seed);
World makeTwinsWorld(std::uint64_t seed);
World makeShapesWorld(std::uint64_t seed);
World makeClutterWorld(std::uint64_t seed);
World makeSphereWorld(std::uint64_t seed, double radius);    // radius in m
World makeCylinderWorld(std::uint64_t seed, double radius);  // radius in m

}  // namespace arsurf::scene
