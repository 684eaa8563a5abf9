// The supervoxel stage behind an interface, so that VCCS (the paper's choice) and faster builders are swappable.
#pragma once

#include <memory>
#include <string_view>

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/progress.h"
#include "arsurf/core/result.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

class SupervoxelBuilder {
 public:
  virtual ~SupervoxelBuilder() = default;
  virtual std::string_view name() const = 0;
  // Over-segments the valid points of `cloud`. Fails (with a message) on a cloud with no valid points or when
  // cancelled.
  virtual core::Result<SupervoxelGraph> build(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                              const core::Progress& progress) const = 0;
};

// Whether VCCS works in its single-camera space (x/z, y/z, ln z) for this cloud: as the params say, and for Auto
// when the cloud is a depth camera's (organized, or with intrinsics).
bool usesCameraTransform(const core::Cloud& cloud, const core::SupervoxelParams& params);

// VCCS (Papon et al. 2013) through pcl::SupervoxelClustering — the paper's supervoxels.
std::unique_ptr<SupervoxelBuilder> makeVccsBuilder();

// No PCL, two designs by the kind of cloud.
// Organized clouds: quadtree cells over the image (a cell, 16 px at the default seed resolution, is split in four
// down to 4 px unless its points are within 2 σ of the sensor's noise of one plane and its 4×4 blocks' centroids
// lie on one plane as their noise allows), a leaf crossed by a depth break or a line of holes cut into its
// connected pieces, pieces under a quarter cell absorbed by the neighbour whose plane they fit within 3 σ;
// neighbours where they touch across continuous depth. Four passes over the pixels. The graph's nominalPoints is
// a full cell's pixels.
// Unorganized clouds: cubic cells of seedResolution in a hash table, each kept whole if its points are within a
// tolerance of one plane (2 σ of the sensor's noise at their range when the cloud has a sensor, else half of
// voxelResolution), else split into octants; each node cut into its 26-connected groups of occupied subcubes (a
// quarter of a cell a side), and those under a quarter of a typical whole cell absorbed as above; neighbours where
// their subcubes touch. The graph's nominalPoints is the median whole cell's points.
std::unique_ptr<SupervoxelBuilder> makeFastBuilder();

// The builder that SupervoxelParams::method names, chosen at each build.
std::unique_ptr<SupervoxelBuilder> makeSupervoxelBuilder();

}  // namespace arsurf::segment
