// Converting PCL's untyped cloud (PCLPointCloud2, as its PCD and PLY readers produce) into a core::Cloud.
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <string>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::io::detail {

// Largest coordinate magnitude accepted, metres: beyond it a value is a corrupt file, not a measurement.
inline constexpr double kMaxCoordinate = 1e8;

// Copies x y z, rgb/rgba (packed float or uint, 0x00RRGGBB in the low 24 bits), normal_x/y/z and label (any integer
// or float type) into a Cloud. Organized blobs (height > 1) keep their NaN points; unorganized ones drop them,
// with their attributes. Errors, prefixed by `name`: no points, no valid point, a ±Inf or |value| > 1e8 coordinate,
// a point with some but not all coordinates NaN (each naming the point index and the value), except (0, 0, NaN),
// which some datasets (mOSD) write for a missing pixel and which is read as missing.
// Intrinsics and viewpoint are left for the caller.
core::Result<core::Cloud> blobToCloud(const pcl::PCLPointCloud2& blob, const std::string& name);

}  // namespace arsurf::io::detail
