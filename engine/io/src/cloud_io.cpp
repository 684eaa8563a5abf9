// readCloud: the choice of reader by file extension.
#include "arsurf/io/cloud_io.h"

#include "file_access.h"
#include "pcl_readers.h"

namespace arsurf::io {

core::Result<core::Cloud> readCloud(const std::filesystem::path& path, const RgbdOptions& rgbd) {
  if (auto s = detail::checkReadableFile(path); !s) return s.error();
  const std::string ext = detail::lowerExtension(path);
  if (ext == ".pcd") return detail::readPcdFile(path);
  if (ext == ".ply") return detail::readPlyFile(path);
  if (ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".pgm") return readRgbd(path, rgbd);
  return core::makeError(detail::displayName(path) + ": unknown extension '" + ext +
                         "' (expected .pcd, .ply, or a 16-bit depth image .png, .tif, .tiff, .pgm)");
}

}  // namespace arsurf::io
