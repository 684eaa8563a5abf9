// tinygltf with arsurf's options, included the same way by every file that uses it (its inline code depends on
// them): images decoded by Debian's libstb, never written through tinygltf (the writer embeds its own PNGs).
#pragma once

#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
