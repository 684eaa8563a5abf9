// Reading clouds (PCD, PLY, RGB-D pairs) and writing labelled results (PLY, PCD, JSON), chosen by file extension.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/io/outputs.h"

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

// The ranges RgbdOptions' values must lie in, given on the command line or read from an intrinsics file alike
// (the reasons are in rgbd_reader.cpp): focal lengths fx, fy in [1, 1e5] pixels, the principal point cx, cy in
// [-1e5, 1e5] pixels, the depth scale in [1e-6, 1] m per unit. Nothing when every value `options` gives is in its
// range (what it leaves unset is not checked), else a message naming the first that is not, its range and its
// value: "depth scale must be in [1e-06, 1] m per unit, got 1e+30".
std::optional<std::string> validate(const RgbdOptions& options);

// Reads a cloud by extension: .pcd, .ply (points, or a mesh's vertices), or a 16-bit depth image (.png, .tif,
// .tiff, .pgm) as an RGB-D frame. Fields: x y z, rgb/rgba (packed float or uint), normal_x/y/z, label. A PCD or
// PLY file is read as PCL's reader reads it, once its header was checked against the file (PCD v0.5 headers
// without WIDTH/HEIGHT and comments of any length, 8 MiB in all, included). Missing points (NaN; in an ascii file
// any spelling of it: nan, NaN, -nan, +nan) are kept in organized clouds and dropped from unorganized ones. Errors
// name the file and what is wrong: missing file, truncated or lying header (a count or size the file's bytes
// cannot hold: an ascii value takes 2 bytes, an LZF block expands 88-fold at most), more than
// core::limits::kMaxPoints points, more memory than the machine can give (asked before PCL allocates), no points,
// no valid point, non-finite or absurd (|x| > 1e8 m) coordinates, a point with some but not all coordinates NaN
// (except (0, 0, NaN), which mOSD writes for a missing pixel: it is read as a missing point). Text quoted from the
// file is cut and masked (core::quoted).
core::Result<core::Cloud> readCloud(const std::filesystem::path& path, const RgbdOptions& rgbd = {});

// An RGB-D frame as an organized cloud: z = depth * scale, x = (u − cx) z / fx, y = (v − cy) z / fy; depth 0 is
// missing. Reproduces PCL's grabber clouds from the frames PCL's grabber writes. Refused, with a message naming the
// file: intrinsics or a depth scale outside validate()'s ranges (from `options` or the intrinsics file), a depth
// or colour image of more than core::limits::kMaxImagePixels pixels (from its header, before it is decoded), a
// colour image of another size than the depth (likewise), a point beyond 1e8 m.
core::Result<core::Cloud> readRgbd(const std::filesystem::path& depth, const RgbdOptions& options = {});

// The labelled cloud's content for an OutputSet (the cloud and the segmentation must outlive the write).
// PLY, binary little-endian: `x y z red green blue label curvature` per valid point, in the input's order.
Writer labelledPly(const core::Cloud& cloud, const core::Segmentation& seg);
// PCD, binary: the input's points (organized structure and NaNs kept) with x y z [rgb] label curvature.
Writer labelledPcd(const core::Cloud& cloud, const core::Segmentation& seg);
// PLY or PCD by the extension of `path`; any other extension is an error naming it.
core::Result<Writer> labelledCloud(const std::filesystem::path& path, const core::Cloud& cloud,
                                   const core::Segmentation& seg);

// The same, each written on its own (atomically).
core::Status writeLabelledPly(const std::filesystem::path& path, const core::Cloud& cloud,
                              const core::Segmentation& seg);

core::Status writeLabelledPcd(const std::filesystem::path& path, const core::Cloud& cloud,
                              const core::Segmentation& seg);

core::Status writeLabelled(const std::filesystem::path& path, const core::Cloud& cloud,
                           const core::Segmentation& seg);

}  // namespace arsurf::io
