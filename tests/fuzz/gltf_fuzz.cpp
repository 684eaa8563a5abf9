// libFuzzer target: readGltf on any bytes, as .glb when they start with its magic, else as .gltf JSON — an error or
// a model whose every index is in range and whose textures are within the limit, never a crash or a hang.
#include <cstring>

#include "arsurf/core/limits.h"
#include "arsurf/io/gltf.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  auto model = arsurf::io::readGltf(arsurf::fuzz::inputFile(data, size, binary ? ".glb" : ".gltf"));
  if (!model) return 0;
  // What the reader promises the renderer: indices and materials in range, attributes one per position.
  for (const auto& part : model->parts) {
    for (const std::uint32_t i : part.indices)
      if (i >= part.positions.size()) __builtin_trap();
    if (part.indices.size() % 3 != 0) __builtin_trap();
    if (part.material >= int(model->materials.size())) __builtin_trap();
    if (!part.normals.empty() && part.normals.size() != part.positions.size()) __builtin_trap();
    if (!part.uvs.empty() && part.uvs.size() != part.positions.size()) __builtin_trap();
  }
  // Textures: RGBA8 of their size, within the limit; a material's texture one of them.
  for (const auto& t : model->textures)
    if (t.rgba.size() != std::size_t(t.width) * t.height * 4 ||
        std::uint64_t(t.width) * t.height > arsurf::core::limits::kMaxTexturePixels)
      __builtin_trap();
  for (const auto& m : model->materials)
    if (m.texture >= int(model->textures.size())) __builtin_trap();
  return 0;
}
