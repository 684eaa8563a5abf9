// glTF 2.0 models (.gltf with external or embedded buffers and images, .glb) read into core::Model with tinygltf.
#pragma once

#include <filesystem>

#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"

namespace arsurf::io {

// The default scene (else the first) flattened into triangle parts, each with its node's world matrix; base colour
// factors and textures (RGBA8), KHR_materials_unlit. Skinned meshes load in their rest pose: the vertices as
// stored, without the skinned node's own transform (the glTF spec ignores it; the skeleton poses the vertices).
// Points, lines and strips are skipped. Every accessor is checked against its buffer before it is read, so a broken
// model — bad JSON, a missing or short buffer, an accessor or index out of range — is an error naming the file and
// the part, never a crash; nothing is returned half-read.
core::Result<core::Model> readGltf(const std::filesystem::path& path);

}  // namespace arsurf::io
