// The PCD and PLY readers: our own header and size checks, then PCL's reader, then conversion to core::Cloud.
#pragma once

#include <filesystem>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::io::detail {

// A cloud as its file holds it (readCloud puts it on its image grid), and the camera grid the file records for it
// (a PLY file of arsurf's: `comment arsurf camera`).
struct FileCloud {
  core::Cloud cloud;
  std::optional<CameraGrid> camera;
};

// A PCD file (ascii, binary or binary_compressed). Viewpoint set from VIEWPOINT unless it is the identity at 0.
// PCL's reader runs only once the header is checked against the file (pcd_header.h) and the memory reading takes
// (what PCL allocates and the Cloud) is asked for (core::checkAllocation); nothing it throws escapes: an error
// naming the file.
core::Result<FileCloud> readPcdFile(const std::filesystem::path& path);

// A PLY file (ascii or binary; a point cloud or a mesh, whose vertices are read and faces ignored), with the same
// checks before PCL's reader (ply_header.h), and the camera grid its header records.
core::Result<FileCloud> readPlyFile(const std::filesystem::path& path);

}  // namespace arsurf::io::detail
