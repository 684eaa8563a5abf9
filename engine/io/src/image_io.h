// Decoding the images of an RGB-D frame: 16-bit depth (PNG, TIFF, PGM) and 8-bit colour (PNG, JPG, TIFF, PPM).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::io::detail {

// Row-major pixels, (u, v) at v * width + u, first row at the top of the image.
template <class Pixel>
struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<Pixel> pixels;
};
using DepthImage = Image<std::uint16_t>;  // raw sensor units; 0 = no measurement
using ColorImage = Image<core::Rgb>;

// A single-channel 16-bit image: PNG (stb), TIFF (libtiff, any compression it knows, e.g. PackBits) or binary PGM
// (P5, maxval > 255, big-endian samples as the format defines). Errors name the file and say what is wrong. An
// image of more than core::limits::kMaxImagePixels pixels is refused from its header, before it is decoded.
core::Result<DepthImage> readDepthImage(const std::filesystem::path& path);

// The size of the depth image a colour image must match.
struct FrameSize {
  std::uint32_t width = 0, height = 0;
};

// The colour image of an RGB-D frame, converted to 8-bit RGB: PNG, JPG, BMP, PPM/PGM (stb) or TIFF (libtiff). Its
// header's size must be `depth`'s (and within core::limits::kMaxImagePixels), checked before it is decoded.
core::Result<ColorImage> readColorImage(const std::filesystem::path& path, const FrameSize& depth);

}  // namespace arsurf::io::detail
