// Reading clouds (PCD, PLY, RGB-D pairs) and writing labelled results (PLY, PCD, JSON), chosen by file extension.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::io {

// How to turn a depth image into a cloud. Whatever is not given is looked for beside the depth file (PCL grabber
// layout: NAME_depth.tiff, NAME_rgb.tiff, NAME_intrinsics.xml), else the defaults below are used.
struct RgbdOptions {
  std::optional<std::filesystem::path> color;    // colour image (PNG, JPG, TIFF, PPM), same size as the depth
  std::optional<core::Intrinsics> intrinsics;    // default fx = fy = 525, cx = 319.5, cy = 239.5 (Kinect v1)
  std::optional<std::filesystem::path> intrinsicsFile;  // PCL grabber XML or Open3D/Redwood JSON
  std::optional<double> depthScale;              // metres per depth unit; default 0.001 (millimetres)
  bool operator==(const RgbdOptions&) const = default;
};

// Reads a cloud by extension: .pcd, .ply (points, or a mesh's vertices), or a 16-bit depth image (.png, .tif,
// .tiff, .pgm) as an RGB-D frame. Fields: x y z, rgb/rgba (packed float or uint), normal_x/y/z, label.
// Missing points (NaN) are kept in organized clouds and dropped from unorganized ones. Errors name the file and
// what is wrong: missing file, truncated or lying header, no points, no valid point, non-finite or absurd (|x| >
// 1e8 m) coordinates, a point with some but not all coordinates NaN (except (0, 0, NaN), which mOSD writes for a
// missing pixel: it is read as a missing point).
core::Result<core::Cloud> readCloud(const std::filesystem::path& path, const RgbdOptions& rgbd = {});

// An RGB-D frame as an organized cloud: z = depth * scale, x = (u − cx) z / fx, y = (v − cy) z / fy; depth 0 is
// missing. Reproduces PCL's grabber clouds from the frames PCL's grabber writes.
core::Result<core::Cloud> readRgbd(const std::filesystem::path& depth, const RgbdOptions& options = {});

// Writes `write`'s output to a temporary file beside `path` and renames it into place only when everything was
// written, so that a failure never leaves a half-written file (and a previous file at `path` stays as it was).
core::Status writeAtomically(const std::filesystem::path& path,
                             const std::function<core::Status(std::ostream&)>& write, bool binary = true);
// writeAtomically for text already in memory (JSON files): written as text, checked as writeAtomically checks.
core::Status writeTextAtomically(const std::filesystem::path& path, const std::string& text);

// PLY, binary little-endian: `x y z red green blue label curvature` per valid point, in the input's order.
core::Status writeLabelledPly(const std::filesystem::path& path, const core::Cloud& cloud,
                              const core::Segmentation& seg);

// PCD, binary: the input's points (organized structure and NaNs kept) with x y z [rgb] label curvature.
core::Status writeLabelledPcd(const std::filesystem::path& path, const core::Cloud& cloud,
                              const core::Segmentation& seg);

// Writes PLY or PCD by the extension of `path`; any other extension is an error naming it.
core::Status writeLabelled(const std::filesystem::path& path, const core::Cloud& cloud,
                           const core::Segmentation& seg);

}  // namespace arsurf::io
