// Opening what the user named: a built-in scene ("builtin:room?seed=3") or a file (PCD, PLY, RGB-D depth image),
// and AR models (built in, or glTF files).
#pragma once

#include <string>

#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::app {

// The default input when none is given: the product's own scene.
inline constexpr const char* kDefaultInput = "builtin:room";

core::Result<core::Cloud> loadInput(const std::string& input, const io::RgbdOptions& rgbd = {});

// An AR model: builtin:tower / builtin:walker (built in code) or a .gltf / .glb file.
core::Result<core::Model> loadModel(const std::string& spec);

}  // namespace arsurf::app
