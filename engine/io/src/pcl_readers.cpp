// PCD and PLY through PCL's readers, once pcd_header / ply_header have checked the file is what its header says.
#include "pcl_readers.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <exception>
#include <new>

#include "arsurf/core/limits.h"
#include "arsurf/core/parse.h"
#include "blob_to_cloud.h"
#include "file_access.h"
#include "pcd_header.h"
#include "ply_header.h"

namespace arsurf::io::detail {

namespace {

// Cloud::viewpoint is only the sensor's position; a pose other than the identity at 0 says the writer knew where
// the sensor was, so we keep its position (its orientation has no place in Cloud).
void setViewpoint(core::Cloud& cloud, const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation) {
  const bool identity =
      orientation.w() == 1.0f && orientation.x() == 0.0f && orientation.y() == 0.0f && orientation.z() == 0.0f;
  const bool atZero = origin.head<3>().isZero(0.0f);
  if (!identity || !atZero) cloud.viewpoint = origin.head<3>();
}

// What a point of arsurf's Cloud takes at most: position and normal (12 bytes each), colour (3) and label (4).
constexpr std::uint64_t kCloudBytesPerPoint = 31;

// PCD and PLY go the same way once arsurf's own check of the header against the file passed: the allocation
// asked for (what PCL's reader will allocate, `pclBytes`, and the Cloud of `points`), then PCL's reader, then the
// conversion to a core::Cloud. Nothing PCL throws escapes (std::bad_alloc, pcl::PCLException, anything).
template <class Reader>
core::Result<core::Cloud> readChecked(const std::filesystem::path& path, std::uint64_t points, std::uint64_t pclBytes,
                                      const char* format) {
  const std::string name = displayName(path);
  const auto cloudBytes = core::checkedMul(points, kCloudBytesPerPoint);
  const auto bytes = cloudBytes ? core::checkedAdd(pclBytes, *cloudBytes) : std::nullopt;
  if (auto s = core::checkAllocation(bytes.value_or(~std::uint64_t{0}),
                                     name + ": reading " + std::to_string(points) + " points");
      !s)
    return s.error();
  // PCL's warnings (a PLY camera element's properties it does not handle, extra data it skips) are not the user's
  // business: arsurf checked the file itself and names what is wrong; PCL's errors still print.
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
    return true;
  }();
  (void)quiet;
  try {
    pcl::PCLPointCloud2 blob;
    Eigen::Vector4f origin = Eigen::Vector4f::Zero();
    Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
    int version = 0;
    Reader reader;
    if (reader.read(path.string(), blob, origin, orientation, version) < 0)
      return core::makeError(name + ": PCL's " + format + " reader could not read the file (corrupt data?)");
    auto cloud = blobToCloud(blob, name);
    if (!cloud) return cloud.error();
    setViewpoint(cloud.value(), origin, orientation);
    return cloud;
  } catch (const std::bad_alloc&) {
    return core::makeError(name + ": out of memory while PCL's " + format + " reader read the file");
  } catch (const std::exception& e) {
    return core::makeError(name + ": PCL's " + format + " reader failed: " + core::quoted(e.what(), 200));
  } catch (...) {
    return core::makeError(name + ": PCL's " + format + " reader failed (an unknown exception)");
  }
}

}  // namespace

core::Result<FileCloud> readPcdFile(const std::filesystem::path& path) {
  auto header = readPcdHeader(path);
  if (!header) return header.error();
  if (auto s = checkPcdBody(path, header.value()); !s) return s.error();
  auto cloud = readChecked<pcl::PCDReader>(path, header->points, pclPcdBytes(header.value()), "PCD");
  if (!cloud) return cloud.error();
  if (header->up) cloud->up = Eigen::Vector3f((*header->up)[0], (*header->up)[1], (*header->up)[2]).normalized();
  return FileCloud{std::move(cloud).value(), std::nullopt};
}

core::Result<FileCloud> readPlyFile(const std::filesystem::path& path) {
  auto header = readPlyHeader(path);
  if (!header) return header.error();
  if (auto s = checkPlyBody(path, header.value()); !s) return s.error();
  auto cloud = readChecked<pcl::PLYReader>(path, header->points(), pclPlyBytes(header.value()), "PLY");
  if (!cloud) return cloud.error();
  return FileCloud{std::move(cloud).value(), header->camera};
}

}  // namespace arsurf::io::detail
