// The surface record (area, extent, plane, orientation, curvature) on a noise-free frame whose answers are known
// in closed form: a camera looking at a wall 2 m away over a floor 0.3 m below it.
#include <gtest/gtest.h>

#include "arsurf/segment/pipeline.h"
#include "tile_builder.h"

namespace arsurf::segment {
namespace {

constexpr std::uint32_t kW = 200, kH = 100;
constexpr double kF = 200.0, kCx = 99.5, kCy = 49.5;
constexpr float kWallZ = 2.0f, kFloorY = 0.3f;  // camera frame: +y down, so the floor is the plane y = 0.3

// Each pixel's ray hits the nearer of the wall z = 2 and the floor y = 0.3: rows v <= 79 see the wall
// ((v − cy)/f <= 0.15), rows 80..99 the floor, so the boundary falls between two rows of 5×5 tiles.
core::Cloud wallAndFloor() {
  core::Cloud c;
  c.width = kW;
  c.height = kH;
  c.intrinsics = core::Intrinsics{kF, kF, kCx, kCy};
  for (std::uint32_t v = 0; v < kH; ++v)
    for (std::uint32_t u = 0; u < kW; ++u) {
      const Eigen::Vector3f d(static_cast<float>((u - kCx) / kF), static_cast<float>((v - kCy) / kF), 1.0f);
      const float tWall = kWallZ;
      const float tFloor = d.y() > 0.0f ? kFloorY / d.y() : 1e9f;
      c.positions.push_back(d * std::min(tWall, tFloor));
    }
  return c;
}

class DescriptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cloud_ = std::make_shared<const core::Cloud>(wallAndFloor());
    Pipeline p(std::make_unique<testing::TileBuilder>(5, 0.1f));
    p.setCloud(cloud_);
    ASSERT_TRUE(p.update().ok());
    seg_ = p.result();
    ASSERT_EQ(seg_->surfaces.size(), 2u);
    // Surfaces are numbered largest first: the wall has 80 rows, the floor 20.
    wall_ = &seg_->surfaces[0];
    floor_ = &seg_->surfaces[1];
  }
  std::shared_ptr<const core::Cloud> cloud_;
  std::shared_ptr<const core::Segmentation> seg_;
  const core::Surface* wall_ = nullptr;
  const core::Surface* floor_ = nullptr;
};

TEST_F(DescriptionTest, PointsAndTypes) {
  EXPECT_EQ(wall_->pointCount, 80u * kW);
  EXPECT_EQ(floor_->pointCount, 20u * kW);
  EXPECT_EQ(wall_->type, core::SurfaceType::Plane);
  EXPECT_EQ(floor_->type, core::SurfaceType::Plane);
  for (std::size_t i = 0; i < cloud_->size(); ++i) EXPECT_EQ(seg_->labels[i], i < 80u * kW ? 1u : 2u) << i;
}

TEST_F(DescriptionTest, PlanesFaceTheSensor) {
  // Wall −z + 2 = 0 and floor −y + 0.3 = 0, normals toward the camera at the origin.
  EXPECT_TRUE(wall_->plane.isApprox(Eigen::Vector4f(0, 0, -1, kWallZ), 1e-4f)) << wall_->plane.transpose();
  EXPECT_TRUE(floor_->plane.isApprox(Eigen::Vector4f(0, -1, 0, kFloorY), 1e-4f)) << floor_->plane.transpose();
  EXPECT_LT(wall_->rms, 1e-5f);
}

TEST_F(DescriptionTest, AreaIsTheCoveredPartOfThePlane) {
  // What the camera sees of each plane: the union of its pixels' footprints. Wall: 200 × 80 pixels facing the
  // camera, each (2/200 m)² — 1.6 m². Floor y = 0.3: rows 80..99 span, between their outer pixel edges
  // (v − cy)/f = 30/200 and 50/200, depths z = 0.3·200/30 = 2 down to 0.3·200/50 = 1.2, over a width of 200 pixels
  // of z/200 m = z: area = ∫ z dz from 1.2 to 2 = 1.28 m². (Summed at the pixel centres, the footprints give
  // 1.2795: within 0.05 %.)
  EXPECT_NEAR(wall_->area, 1.6, 1e-4);
  EXPECT_NEAR(floor_->area, 1.28, 1e-3);
}

TEST_F(DescriptionTest, ExtentAlongThePrincipalAxes) {
  // The wall's points span x ∈ ±(99.5/200)·2 and y from −49.5/200·2 to 29.5/200·2: 1.99 m by 0.79 m, flat.
  EXPECT_NEAR(wall_->extent.x(), 1.99f, 1e-3f);
  EXPECT_NEAR(wall_->extent.y(), 0.79f, 1e-3f);
  EXPECT_NEAR(wall_->extent.z(), 0.0f, 1e-4f);
}

TEST_F(DescriptionTest, OrientationAgainstTheSensorsUp) {
  // No "up" in the cloud: the sensor's −y. The floor faces up, the wall is vertical; a given up overrides it.
  EXPECT_EQ(floor_->orientation, core::Orientation::HorizontalUp);
  EXPECT_EQ(wall_->orientation, core::Orientation::Vertical);
  Pipeline p(std::make_unique<testing::TileBuilder>(5, 0.1f));
  p.setCloud(cloud_);
  core::DetectParams params;
  params.describe.up = Eigen::Vector3f(0, 0, -1);  // as if the camera looked straight down at the "wall"
  p.setParams(params);
  ASSERT_TRUE(p.update().ok());
  EXPECT_EQ(p.result()->surfaces[0].orientation, core::Orientation::HorizontalUp);
  EXPECT_EQ(p.result()->surfaces[1].orientation, core::Orientation::Vertical);
}

TEST_F(DescriptionTest, FlatSurfacesReadZeroCurvature) {
  // Noise-free planes: every supervoxel normal is exact, so every edge reads 0 (docs/method.md §5).
  EXPECT_LT(wall_->curvature, 1e-3f);
  EXPECT_LT(floor_->curvature, 1e-3f);
}

}  // namespace
}  // namespace arsurf::segment
