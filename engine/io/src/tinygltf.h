// tinygltf with arsurf's options, included the same way by every file that uses it (its inline code depends on
// them): no file access and no image decoding of its own — the reader installs its callbacks for both, so a model
// reaches only files in its own folder and only the images arsurf decodes itself; images are never written through
// tinygltf either (the writer embeds its own PNGs).
#pragma once

#include <fstream>  // tinygltf's file writers use it, but leave it out with TINYGLTF_NO_FS

#define TINYGLTF_NO_FS
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
