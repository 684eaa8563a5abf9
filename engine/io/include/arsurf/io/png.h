// PNG files: screenshots, renders and golden images (stb's reader and writer behind arsurf's checked, atomic I/O).
#pragma once

#include <filesystem>

#include "arsurf/core/image.h"
#include "arsurf/core/result.h"
#include "arsurf/io/outputs.h"

namespace arsurf::io {

// `image` as an 8-bit RGBA PNG, for an OutputSet (the image must outlive the write).
Writer pngWriter(const core::Image& image);
// Writes `image` as an 8-bit RGBA PNG, atomically: a failure leaves any previous file at `path` as it was.
core::Status writePng(const std::filesystem::path& path, const core::Image& image);

// Reads any 8- or 16-bit PNG as 8-bit RGBA (grey and RGB are expanded, 16-bit is reduced). Errors name the file.
core::Result<core::Image> readPng(const std::filesystem::path& path);

}  // namespace arsurf::io
