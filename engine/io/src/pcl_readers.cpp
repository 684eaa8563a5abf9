// PCD and PLY through PCL's readers, once pcd_header / ply_header have checked the file is what its header says.
#include "pcl_readers.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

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

}  // namespace

core::Result<core::Cloud> readPcdFile(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  auto header = readPcdHeader(path);
  if (!header) return header.error();
  if (auto body = checkPcdBody(path, header.value()); !body) return body.error();

  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  pcl::PCDReader reader;
  if (reader.read(path.string(), blob, origin, orientation, version) < 0)
    return core::makeError(name + ": PCL's PCD reader could not read the file (corrupt data?)");

  auto cloud = blobToCloud(blob, name);
  if (!cloud) return cloud.error();
  setViewpoint(cloud.value(), origin, orientation);
  return cloud;
}

core::Result<core::Cloud> readPlyFile(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  auto header = readPlyHeader(path);
  if (!header) return header.error();
  if (auto body = checkPlyBody(path, header.value()); !body) return body.error();

  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  pcl::PLYReader reader;
  if (reader.read(path.string(), blob, origin, orientation, version) < 0)
    return core::makeError(name + ": PCL's PLY reader could not read the file (corrupt data?)");

  auto cloud = blobToCloud(blob, name);
  if (!cloud) return cloud.error();
  setViewpoint(cloud.value(), origin, orientation);
  return cloud;
}

}  // namespace arsurf::io::detail
