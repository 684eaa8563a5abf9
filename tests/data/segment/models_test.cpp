// Prebuilt models and scans (data/scenes/): what the detector finds on clouds that are not one camera's frame.
#include <gtest/gtest.h>

#include <arsurf_test/data.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "arsurf/io/cloud_io.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf {
namespace {

// The model at `path`, read and detected at default parameters.
void detect(const std::filesystem::path& path, core::Cloud& cloud, core::Segmentation& seg) {
  auto c = io::readCloud(path);
  ASSERT_TRUE(c.ok()) << c.error().message;
  cloud = std::move(c).value();
  auto s = segment::detectSurfaces(cloud, core::DetectParams{});
  ASSERT_TRUE(s.ok()) << s.error().message;
  seg = std::move(s).value();
}

// PCL's room scan: one terrestrial scan of a hall whose scan lines fall centimetres apart a few metres out. With
// cells of one size (8 cm) its far floor and walls were lines of supervoxels that touched nothing, and 42.5 % of
// the points ended on a surface; the octree's second level (cells of 32 cm where the first is too sparse) put
// 90.2 % on one, and the fragments left between its lines joining their neighbour 93.1 % (arsurf_score, the prebuilt
// models' table, 2026-12-22). The bar is the one set for such scans: 90 %.
TEST(Models, AScanWhoseDensityFallsWithRangeIsSurfacesNotNoise) {
  ARSURF_REQUIRE_DATA(path, "scenes/pcl_room_scan1.pcd");
  core::Cloud cloud;
  core::Segmentation seg;
  ASSERT_NO_FATAL_FAILURE(detect(path, cloud, seg));
  std::size_t on = 0, valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    ++valid;
    on += seg.labels[i] != 0 ? 1 : 0;
  }
  const double share = double(on) / double(valid);
  std::printf("pcl_room_scan1: %.1f %% of %zu points on %zu surfaces\n", 100.0 * share, valid, seg.surfaces.size());
  EXPECT_GE(share, 0.90);
  EXPECT_EQ(seg.stats.noise.source, "measured");  // a model without a sensor
  EXPECT_GE(seg.stats.noise.median, 0.005f);       // never under the default's least σ
}

// Open3D's redwood living-room fragment: a fused RGB-D reconstruction, smooth at the millimetre and warped at the
// centimetre scale (its σ measured alone is under 1 mm; its wall lies within an RMS of 7 mm of its plane). It was
// typed curved against the fixed σ of 5 mm; against the measured noise, with a model's surface a plane when it is
// flat to 1 % of its width, the wall (in `arsurf render`, the one surface behind the furniture, 58 % of the points
// on 2026-12-22) is one plane. Asserted: the largest surface is a plane and holds at least half of the points.
TEST(Models, AFusedReconstructionsWallIsOnePlane) {
  ARSURF_REQUIRE_DATA(path, "scenes/open3d_redwood_livingroom1_fragment.pcd");
  core::Cloud cloud;
  core::Segmentation seg;
  ASSERT_NO_FATAL_FAILURE(detect(path, cloud, seg));
  ASSERT_FALSE(seg.surfaces.empty());
  const core::Surface& wall = seg.surfaces[0];  // largest first
  std::printf("redwood: largest surface %s, %u of %zu points, rms %.1f mm, sigma %.2f mm\n",
              std::string(core::toString(wall.type)).c_str(), wall.pointCount, cloud.validCount(),
              1000.0 * double(wall.rms), 1000.0 * double(wall.noiseSigma));
  EXPECT_EQ(wall.type, core::SurfaceType::Plane);
  EXPECT_GE(double(wall.pointCount), 0.5 * double(cloud.validCount()));
}

// The same scan's floor is one plane, and its area is what its points span. The floor: the largest horizontal-up
// plane. Of the points within 5 cm of its plane that are on a surface, at least 90 % on it (92.2 % on 2026-12-22:
// the rest are the feet of furniture). Its area at least 70 % of the area of the 10 cm cells its points occupy, an
// independent count (which itself misses the cells between the farthest scan lines): counted in 1 cm cells, as
// before a sparse supervoxel's area was, it came to 0.6 m² of about 14 (12.2 m² now).
TEST(Models, AScansFloorIsOnePlaneAndItsAreaIsWhatItsPointsSpan) {
  ARSURF_REQUIRE_DATA(path, "scenes/pcl_room_scan1.pcd");
  core::Cloud cloud;
  core::Segmentation seg;
  ASSERT_NO_FATAL_FAILURE(detect(path, cloud, seg));
  const core::Surface* floor = nullptr;
  for (const core::Surface& s : seg.surfaces)
    if (s.type == core::SurfaceType::Plane && s.orientation == core::Orientation::HorizontalUp &&
        (!floor || s.pointCount > floor->pointCount))
      floor = &s;
  ASSERT_NE(floor, nullptr);
  const core::Plane plane{floor->normal, -floor->normal.dot(floor->centroid)};
  const Eigen::Vector3f a = floor->normal.unitOrthogonal(), b = floor->normal.cross(a);
  std::size_t near = 0, onFloor = 0;
  std::vector<std::pair<int, int>> cells;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector3f& p = cloud.positions[i];
    if (seg.labels[i] != 0 && std::abs(plane.signedDistance(p)) <= 0.05f) ++near, onFloor += seg.labels[i] == floor->id;
    if (seg.labels[i] == floor->id)
      cells.emplace_back(int(std::floor(a.dot(p) / 0.1f)), int(std::floor(b.dot(p) / 0.1f)));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const double occupied = 0.01 * double(cells.size());
  std::printf("pcl_room_scan1: floor #%u, %.1f %% of the %zu surface points within 5 cm of its plane; area %.2f m², "
              "its 10 cm cells %.2f m²\n", floor->id, 100.0 * double(onFloor) / double(near), near,
              double(floor->area), occupied);
  EXPECT_GE(double(onFloor), 0.9 * double(near));
  EXPECT_GE(double(floor->area), 0.7 * occupied);
  EXPECT_LE(double(floor->area), 1.2 * occupied);
}

}  // namespace
}  // namespace arsurf
