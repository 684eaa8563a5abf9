// glTF 2.0 models (.gltf with external or embedded buffers and images, .glb) read into core::Model with tinygltf.
#pragma once

#include <filesystem>

#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"

namespace arsurf::io {

// What is read: the default scene (else the first; without scenes, every node that has no parent) flattened into
// triangle parts, one per node and primitive, each with its node's world matrix; TRIANGLES, and TRIANGLE_STRIP and
// TRIANGLE_FAN turned into triangle lists in the winding the spec gives (points and lines are skipped). Positions
// float or quantized (KHR_mesh_quantization: byte or short, normalized or not; the node's transform dequantizes),
// normals and first texture coordinates likewise; sparse accessors, and accessors without a buffer view (zeros).
// Base colour factors and textures (PNG or JPEG, decoded to RGBA8; only the images that materials draw as base
// colour, each once), KHR_materials_unlit. Skinned meshes load in their rest pose: the vertices as stored, without
// the skinned node's own transform (the glTF spec ignores it; the skeleton poses the vertices).
//
// The files a model names (buffer and image URIs, after URL-decoding) are read only from the model's own folder:
// a name that is absolute, climbs out with "..", is a URL, leaves the folder through a symbolic link, is missing
// (no other folder is tried, the working directory least of all), or is not a regular file (a FIFO is refused at
// once, never waited on) refuses the whole model, naming the buffer or image and the name.
//
// Refused too, each with an error naming the file and what is wrong, never a crash, a hang or a model half-read:
// bad JSON, or JSON nested deeper than limits::kMaxJsonDepth (checked before it is parsed); an extension in
// extensionsRequired that arsurf does not implement (it implements KHR_materials_unlit and KHR_mesh_quantization;
// extensions only used are ignored); a missing or short buffer; an accessor, buffer view, sparse index or value,
// or index out of range; a node hierarchy that is not a set of trees (a node the child of two nodes or listed
// twice, a cycle) or is more than 256 levels deep, so that every node is visited once (a scene root that is also
// some node's child, which UniGLTF writes, is drawn once, as a root, as three.js draws it); a texture that
// materials draw of more than limits::kMaxTexturePixels (refused from its header, before it is decoded), or not
// PNG or JPEG.
// Limits: limits::kMaxWholeFileBytes for the model's own file, and as much for the files it names together; at most
// limits::kMaxPoints vertices and as many indices, counted for every node that draws a mesh (instancing), and as
// many elements in an accessor whose values take no bytes (sparse or without a buffer view); large allocations
// are checked against the memory the machine can give.
core::Result<core::Model> readGltf(const std::filesystem::path& path);

}  // namespace arsurf::io
