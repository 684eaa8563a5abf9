// The product's own AR models, built in code (no files): a tower to defend and a walker to walk the paths. The
// same models are exported to assets/*.glb by tools/make_assets for other glTF viewers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"

namespace arsurf::scene {

// "tower": a round stone tower with battlements and a red conical roof, 0.40 m tall, 0.17 m across.
// "walker": a small two-legged robot, 0.30 m tall, 0.14 m across the arms, facing +Z. Both stand on y = 0 with +Y up (glTF's convention).
core::Result<core::Model> builtinModel(std::string_view name);
std::vector<std::string> builtinModelNames();

}  // namespace arsurf::scene
