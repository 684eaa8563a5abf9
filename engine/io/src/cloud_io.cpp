// readCloud: the choice of reader by file extension, and a frame stored unorganized put back on its image grid.
#include "arsurf/io/cloud_io.h"

#include "file_access.h"
#include "pcl_readers.h"

namespace arsurf::io {

core::Result<core::Cloud> readCloud(const std::filesystem::path& path, const RgbdOptions& rgbd) {
  if (auto s = detail::checkReadableFile(path); !s) return s.error();
  const std::string ext = detail::lowerExtension(path);
  if (ext == ".pcd" || ext == ".ply") {
    auto file = ext == ".pcd" ? detail::readPcdFile(path) : detail::readPlyFile(path);
    if (!file) return file.error();
    return onImageGrid(std::move(file->cloud), file->camera);
  }
  if (ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".pgm") return readRgbd(path, rgbd);
  return core::makeError(detail::displayName(path) + ": unknown extension '" + ext +
                         "' (expected .pcd, .ply, or a 16-bit depth image .png, .tif, .tiff, .pgm)");
}

}  // namespace arsurf::io
