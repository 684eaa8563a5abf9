// Reading clouds (PCD, PLY, RGB-D pairs) and writing labelled results (PLY, PCD, JSON), chosen by file extension.
#pragma once

#include <cstdint>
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

// The extension of `path` in lower case with its dot (".pcd"), "" when there is none (".ply" alone is a name):
// what the readers, the writers and the command line dispatch on.
std::string lowerExtension(const std::filesystem::path& path);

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
// any spelling of it: nan, NaN, -nan, +nan) are kept in organized clouds and dropped from unorganized ones. A PCD
// or PLY file that comes out unorganized but holds one depth camera's frame (written without its grid: a frame's
// valid points, as arsurf's own PLY writes them) is put back on its image grid, intrinsics set (onImageGrid: with
// the grid a PLY file's `comment arsurf camera` records, else the one its points lie on); any other cloud (merged
// scans, models, a frame moved by a pose) stays unorganized, as it was read. Errors
// name the file and what is wrong: missing file, truncated or lying header (a count or size the file's bytes
// cannot hold: an ascii value takes 2 bytes, an LZF block expands 88-fold at most), more than
// core::limits::kMaxPoints points, more memory than the machine can give (asked before PCL allocates), no points,
// no valid point, non-finite or absurd (|x| > 1e8 m) coordinates, a point with some but not all coordinates NaN
// (except (0, 0, NaN), which mOSD writes for a missing pixel: it is read as a missing point). Text quoted from the
// file is cut and masked (core::quoted).
core::Result<core::Cloud> readCloud(const std::filesystem::path& path, const RgbdOptions& rgbd = {});

// The image grid of a camera: its size in pixels and its intrinsics (core::Intrinsics: u = fx x/z + cx, ...).
struct CameraGrid {
  std::uint32_t width = 0, height = 0;
  core::Intrinsics intrinsics;
  bool operator==(const CameraGrid&) const = default;
};

// `cloud` on the image grid of the depth camera that measured it, when it is one camera's frame stored unorganized;
// else `cloud` as it is. readCloud applies it to the PCD and PLY files it reads; a cloud made in memory (a prebuilt
// model) is its maker's to put on a grid or not. A frame's points lie on one pinhole grid in the camera's frame,
// x/z = (u − cx)/fx and y/z = (v − cy)/fy for whole pixels u, v, whatever the depth noise (it moves a point along
// its ray). The grid is `recorded` when that is given and the points fit it, else estimated from the points: the
// step between the columns' x/z values is 1/fx, each column a whole number of steps from the one before, fx and cx
// fitted to every point by least squares (fy and cy from y/z likewise), and the grid is the box of the occupied
// pixels (a crop of the camera's image; cx and cy are the crop's). The cloud is put on the grid only when all of
// these hold: it is unorganized; its viewpoint is unset or the origin; every valid point has z > 0 and projects
// within 0.05 px of its pixel's centre in both axes (a frame's own points are within 1e-3 px: float rounding); no
// two points share a pixel; the grid has 2 rows or more, at most core::limits::kMaxImagePixels pixels and at most
// 64 per point, intrinsics that validate() accepts, and the memory it needs; and, when estimated, the cloud has
// 1024 valid points or more (fewer gain nothing from a grid, and hand-made clouds with round coordinates lie on a
// lattice by design). The result is then organized (width, height, intrinsics; every attribute at its point's pixel,
// the other pixels missing: NaN position and normal, label 0, colour black) and holds every valid point. The cost
// is linear in the points (a radix sort of their x/z and y/z: 0.07 s to refuse 4 M points that are not a frame),
// and nothing is sized by the grid before its bounds are checked.
core::Cloud onImageGrid(core::Cloud cloud, const std::optional<CameraGrid>& recorded = std::nullopt);

// An RGB-D frame as an organized cloud: z = depth * scale, x = (u − cx) z / fx, y = (v − cy) z / fy; depth 0 is
// missing. Reproduces PCL's grabber clouds from the frames PCL's grabber writes. Refused, with a message naming the
// file: intrinsics or a depth scale outside validate()'s ranges (from `options` or the intrinsics file), a depth
// or colour image of more than core::limits::kMaxImagePixels pixels (from its header, before it is decoded), a
// colour image of another size than the depth (likewise), a point beyond 1e8 m.
core::Result<core::Cloud> readRgbd(const std::filesystem::path& depth, const RgbdOptions& options = {});

// The labelled cloud's content for an OutputSet (the cloud and the segmentation must outlive the write).
// PLY, binary little-endian, per valid point in the input's order: `x y z red green blue [nx ny nz] label
// scalar_label scalar_curvature_per_m` (the label also as a float scalar field, which CloudCompare loads; the
// curvature in 1/m; the input's normals when it has them: docs/formats.md). An
// organized cloud with intrinsics records its grid in a comment, `comment arsurf camera WIDTH HEIGHT fx fy cx cy`,
// so that readCloud puts the points back on it exactly (other readers skip comments).
Writer labelledPly(const core::Cloud& cloud, const core::Segmentation& seg);
// PCD, binary: the input's points (organized structure and NaNs kept) with x y z [rgb] [normal_x normal_y normal_z]
// label curvature_per_m (1/m; not PCL's unitless `curvature`).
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
