// readRgbd: a depth image (+ colour, + intrinsics) back-projected into an organized cloud, as PCL's grabber does.
#include <cmath>
#include <string>
#include <vector>

#include "arsurf/core/parse.h"
#include "arsurf/io/cloud_io.h"
#include "blob_to_cloud.h"
#include "file_access.h"
#include "image_io.h"
#include "intrinsics_file.h"

namespace arsurf::io {

namespace {

namespace fs = std::filesystem;

// Default depth unit: millimetres, as Kinect-style 16-bit depth images store it.
constexpr double kDefaultDepthScale = 0.001;

// The ranges of validate(). They hold every real camera with room to spare, and refuse the values that only a typo
// or a hostile file gives (1e-30 or 1e30 make points 1e30 m away, on which PCL's octree asserts):
// - Focal lengths f = W / (2 tan(fov / 2)) pixels for an image W pixels wide. Depth cameras see 30–120°: a
//   Kinect 525, a RealSense 380–1400, an 80-pixel-wide ToF sensor 40. 1 would be a 2-pixel image of a 90° field
//   (or a field of nearly 180°, where the pinhole model ends); 1e5 an 8K image of a 4.4° field, a telephoto lens.
// - The principal point lies inside the image or near it (a crop moves it out); real frames are at most some 10^4
//   pixels wide, so 1e5 pixels either way leaves a margin of ten.
// - The depth scale, metres per unit of the 16-bit depth: 1e-3 (millimetres) for Kinect, RealSense, Azure Kinect,
//   2e-4 for TUM RGB-D (1/5000), 1e-4 for 0.1 mm scanners. 1e-6 (micrometres, a 65 mm range) is finer than any;
//   1 (metres, a 65 km range) coarser than any.
struct Range {
  const char* name;
  double lo, hi;
  const char* unit;
};
constexpr Range kFocal[2] = {{"focal length fx", 1.0, 1e5, "pixels"}, {"focal length fy", 1.0, 1e5, "pixels"}};
constexpr Range kCentre[2] = {{"principal point cx", -1e5, 1e5, "pixels"}, {"principal point cy", -1e5, 1e5, "pixels"}};
constexpr Range kDepthScale = {"depth scale", 1e-6, 1.0, "m per unit"};

std::optional<std::string> outOf(const Range& r, double v) {
  if (v >= r.lo && v <= r.hi) return std::nullopt;  // NaN is in no range
  return std::string(r.name) + " must be in [" + core::formatNumber(r.lo) + ", " + core::formatNumber(r.hi) + "] " +
         r.unit + ", got " + core::formatNumber(v);
}

// The PCL grabber names a frame's files NAME_depth.EXT, NAME_rgb.EXT and NAME_intrinsics.xml; "NAME" here, or
// nullopt when the depth file does not follow that pattern.
std::optional<std::string> grabberPrefix(const fs::path& depth) {
  const std::string stem = depth.stem().string();
  const std::string suffix = "_depth";
  if (stem.size() <= suffix.size() || stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  return stem.substr(0, stem.size() - suffix.size());
}

// The first of `names` that is in `folder` (the depth image's), resolved there: a companion the depth file's name
// implies is read from beside it, never through a symbolic link out of that folder (an error naming it), as a
// file a frame list or a model names is not.
core::Result<std::optional<fs::path>> firstBeside(const fs::path& folder, const std::vector<std::string>& names,
                                                  const std::string& what) {
  for (const auto& n : names) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(folder / n, ec))) continue;
    auto p = detail::confinedPath(folder, n, what);
    if (!p) return p.error();
    return std::optional<fs::path>(p.value());
  }
  return std::optional<fs::path>();
}

}  // namespace

std::optional<std::string> validate(const RgbdOptions& options) {
  if (options.intrinsics) {
    const core::Intrinsics& k = *options.intrinsics;
    const double values[4] = {k.fx, k.fy, k.cx, k.cy};
    const Range* ranges[4] = {&kFocal[0], &kFocal[1], &kCentre[0], &kCentre[1]};
    for (int i = 0; i < 4; ++i)
      if (auto e = outOf(*ranges[i], values[i])) return e;
  }
  if (options.depthScale) return outOf(kDepthScale, *options.depthScale);
  return std::nullopt;
}

core::Result<core::Cloud> readRgbd(const fs::path& depthPath, const RgbdOptions& options) {
  const std::string name = detail::displayName(depthPath);
  if (auto e = validate(options)) return core::makeError(name + ": " + *e);
  auto depth = detail::readDepthImage(depthPath);
  if (!depth) return depth.error();
  const detail::DepthImage& d = depth.value();
  if (d.height < 2)
    return core::makeError(name + ": depth image is " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                           "; an RGB-D frame needs at least 2 rows");

  const auto prefix = grabberPrefix(depthPath);
  const fs::path folder = depthPath.parent_path();

  // Intrinsics file: the one given, else the grabber's NAME_intrinsics.xml beside the depth. Read only when it
  // has something to add to what the options already give.
  std::optional<detail::IntrinsicsFile> file;
  std::optional<fs::path> filePath = options.intrinsicsFile;
  if (!filePath && prefix) {
    auto beside = firstBeside(folder, {*prefix + "_intrinsics.xml"}, name);
    if (!beside) return beside.error();
    filePath = beside.value();
  }
  if (filePath && (!options.intrinsics || !options.depthScale)) {
    auto f = detail::readIntrinsicsFile(*filePath);
    if (!f) return core::makeError(name + ": " + f.error().message);  // the frame's file, then the faulty one
    file = f.value();
    if ((file->width && *file->width != d.width) || (file->height && *file->height != d.height))
      return core::makeError(detail::displayName(*filePath) + ": intrinsics are for a " +
                             std::to_string(file->width.value_or(d.width)) + "x" +
                             std::to_string(file->height.value_or(d.height)) + " image but " + name + " is " +
                             std::to_string(d.width) + "x" + std::to_string(d.height));
  }
  const core::Intrinsics k = options.intrinsics ? *options.intrinsics : file ? file->intrinsics : core::Intrinsics{};
  const double scale = options.depthScale           ? *options.depthScale
                       : (file && file->depthScale) ? *file->depthScale
                                                    : kDefaultDepthScale;
  // The options were valid, and so are the defaults: a value out of range now came from the file.
  RgbdOptions effective = options;
  effective.intrinsics = k;
  effective.depthScale = scale;
  if (auto e = validate(effective))
    return core::makeError(name + ": " + (file ? detail::displayName(*filePath) + ": " : std::string()) + *e);

  // Colour: the one given (must load), else the grabber's NAME_rgb beside the depth (when present).
  std::optional<detail::ColorImage> color;
  std::optional<fs::path> colorPath = options.color;
  if (!colorPath && prefix) {
    std::vector<std::string> candidates;
    for (const char* ext : {".tiff", ".tif", ".png", ".jpg", ".ppm"}) candidates.push_back(*prefix + "_rgb" + ext);
    auto beside = firstBeside(folder, candidates, name);
    if (!beside) return beside.error();
    colorPath = beside.value();
  }
  if (colorPath) {
    auto c = detail::readColorImage(*colorPath, {d.width, d.height});
    if (!c) return core::makeError(name + ": " + c.error().message);
    color = std::move(c.value());
  }

  core::Cloud cloud;
  cloud.width = d.width;
  cloud.height = d.height;
  cloud.intrinsics = k;
  cloud.viewpoint = Eigen::Vector3f::Zero();
  cloud.positions.resize(d.pixels.size());
  std::size_t valid = 0;
  for (std::uint32_t v = 0; v < d.height; ++v) {
    for (std::uint32_t u = 0; u < d.width; ++u) {
      const std::size_t i = std::size_t{v} * d.width + u;
      const std::uint16_t raw = d.pixels[i];
      if (raw == 0) {
        cloud.positions[i] = core::missingPoint();
        continue;
      }
      const double z = raw * scale;
      const double x = (u - k.cx) * z / k.fx, y = (v - k.cy) * z / k.fy;
      // Within validate()'s ranges a point can still be far out (fx 1 at the edge of a wide image): refused as a
      // cloud file's coordinate beyond 1e8 m is.
      if (std::abs(x) > detail::kMaxCoordinate || std::abs(y) > detail::kMaxCoordinate)
        return core::makeError(name + ": pixel (" + std::to_string(u) + ", " + std::to_string(v) + ") of depth " +
                               std::to_string(raw) + " makes the point (" + core::formatNumber(x) + ", " +
                               core::formatNumber(y) + ", " + core::formatNumber(z) +
                               ") m, beyond 1e8 m: are the intrinsics (fx " + core::formatNumber(k.fx) + ", fy " +
                               core::formatNumber(k.fy) + ", cx " + core::formatNumber(k.cx) + ", cy " +
                               core::formatNumber(k.cy) + ") right?");
      cloud.positions[i] = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
      ++valid;
    }
  }
  if (valid == 0) return core::makeError(name + ": no valid points (every depth pixel is 0)");
  if (color) cloud.colors = std::move(color->pixels);
  return cloud;
}

}  // namespace arsurf::io
