// Prebuilt models and scans (data/scenes/): what the detector finds on clouds that are not one camera's frame.
#include <gtest/gtest.h>

#include <arsurf_test/data.h>

#include <cstdio>

#include "arsurf/io/cloud_io.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf {
namespace {

// PCL's room scan: one terrestrial scan of a hall whose scan lines fall centimetres apart a few metres out. With
// cells of one size (8 cm) its far floor and walls were lines of supervoxels that touched nothing, and 42.5 % of
// the points ended on a surface; the octree's second level (cells of 32 cm where the first is too sparse) puts
// 90.2 % on one (arsurf_score, the prebuilt models' table). The bar is the one set for such scans: 90 %.
TEST(Models, AScanWhoseDensityFallsWithRangeIsSurfacesNotNoise) {
  ARSURF_REQUIRE_DATA(path, "scenes/pcl_room_scan1.pcd");
  auto cloud = io::readCloud(path);
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  auto seg = segment::detectSurfaces(cloud.value(), core::DetectParams{});
  ASSERT_TRUE(seg.ok()) << seg.error().message;
  std::size_t on = 0, valid = 0;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    if (!cloud->isValid(i)) continue;
    ++valid;
    on += seg->labels[i] != 0 ? 1 : 0;
  }
  const double share = double(on) / double(valid);
  std::printf("pcl_room_scan1: %.1f %% of %zu points on %zu surfaces\n", 100.0 * share, valid, seg->surfaces.size());
  EXPECT_GE(share, 0.90);
  EXPECT_EQ(seg->stats.noise.source, "measured");  // a model without a sensor
  EXPECT_GE(seg->stats.noise.median, 0.005f);       // never under the default's least σ
}

}  // namespace
}  // namespace arsurf
