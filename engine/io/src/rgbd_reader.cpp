// readRgbd: a depth image (+ colour, + intrinsics) back-projected into an organized cloud, as PCL's grabber does.
#include <cmath>
#include <string>
#include <vector>

#include "arsurf/io/cloud_io.h"
#include "file_access.h"
#include "image_io.h"
#include "intrinsics_file.h"

namespace arsurf::io {

namespace {

namespace fs = std::filesystem;

// Default depth unit: millimetres, as Kinect-style 16-bit depth images store it.
constexpr double kDefaultDepthScale = 0.001;

// The PCL grabber names a frame's files NAME_depth.EXT, NAME_rgb.EXT and NAME_intrinsics.xml; "NAME" here, or
// nullopt when the depth file does not follow that pattern.
std::optional<std::string> grabberPrefix(const fs::path& depth) {
  const std::string stem = depth.stem().string();
  const std::string suffix = "_depth";
  if (stem.size() <= suffix.size() || stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  return stem.substr(0, stem.size() - suffix.size());
}

std::optional<fs::path> firstExisting(const std::vector<fs::path>& candidates) {
  for (const auto& p : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  return std::nullopt;
}

}  // namespace

core::Result<core::Cloud> readRgbd(const fs::path& depthPath, const RgbdOptions& options) {
  const std::string name = detail::displayName(depthPath);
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
  if (!filePath && prefix) filePath = firstExisting({folder / (*prefix + "_intrinsics.xml")});
  if (filePath && (!options.intrinsics || !options.depthScale)) {
    auto f = detail::readIntrinsicsFile(*filePath);
    if (!f) return f.error();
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
  if (!(std::isfinite(k.fx) && k.fx > 0 && std::isfinite(k.fy) && k.fy > 0 && std::isfinite(k.cx) &&
        std::isfinite(k.cy)))
    return core::makeError(name + ": RgbdOptions::intrinsics need positive focal lengths and a finite centre");
  if (!(std::isfinite(scale) && scale > 0))
    return core::makeError(name + ": RgbdOptions::depthScale must be positive (got " + std::to_string(scale) + ")");

  // Colour: the one given (must load), else the grabber's NAME_rgb beside the depth (when present).
  std::optional<detail::ColorImage> color;
  std::optional<fs::path> colorPath = options.color;
  if (!colorPath && prefix) {
    std::vector<fs::path> candidates;
    for (const char* ext : {".tiff", ".tif", ".png", ".jpg", ".ppm"})
      candidates.push_back(folder / (*prefix + "_rgb" + ext));
    colorPath = firstExisting(candidates);
  }
  if (colorPath) {
    auto c = detail::readColorImage(*colorPath);
    if (!c) return c.error();
    if (c.value().width != d.width || c.value().height != d.height)
      return core::makeError(detail::displayName(*colorPath) + ": colour image is " + std::to_string(c.value().width) +
                             "x" + std::to_string(c.value().height) + " but depth image " + name + " is " +
                             std::to_string(d.width) + "x" + std::to_string(d.height) +
                             " (they must match pixel for pixel)");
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
      cloud.positions[i] = {static_cast<float>((u - k.cx) * z / k.fx), static_cast<float>((v - k.cy) * z / k.fy),
                            static_cast<float>(z)};
      ++valid;
    }
  }
  if (valid == 0) return core::makeError(name + ": no valid points (every depth pixel is 0)");
  if (color) cloud.colors = std::move(color->pixels);
  return cloud;
}

}  // namespace arsurf::io
