// Reading camera intrinsics files: PCL grabber XML (its <depth> section) and Open3D / Redwood JSON.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::io::detail {

struct IntrinsicsFile {
  core::Intrinsics intrinsics;       // pixels
  std::optional<double> depthScale;  // metres per depth unit, when the file says (XML z_multiplication_factor)
  std::optional<std::uint32_t> width, height;  // image size, when the file says (JSON)
};

// By extension: .xml = PCL grabber (<depth> focal_length_x/y, principal_point_x/y, z_multiplication_factor),
// .json = Open3D PinholeCameraIntrinsic (width, height, intrinsic_matrix 3x3 column-major).
// The values must lie in the ranges of io::validate (cloud_io.h), as the command line's do; errors name the file.
core::Result<IntrinsicsFile> readIntrinsicsFile(const std::filesystem::path& path);

}  // namespace arsurf::io::detail
