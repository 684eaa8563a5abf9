// Layer geometry on small clouds whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "arsurf/render/layers.h"
#include "arsurf/render/palette.h"
#include "arsurf/render/picking.h"

namespace arsurf::render {
namespace {

// A w × h organized grid on the plane z = 1 at 1 cm spacing; labels: left half 1, right half 2.
core::Cloud grid(std::uint32_t w, std::uint32_t h, std::vector<std::uint32_t>& labels) {
  core::Cloud c;
  c.width = w;
  c.height = h;
  labels.assign(std::size_t(w) * h, 0);
  for (std::uint32_t v = 0; v < h; ++v)
    for (std::uint32_t u = 0; u < w; ++u) {
      c.positions.emplace_back(0.01f * u, 0.01f * v, 1.0f);
      labels[std::size_t(v) * w + u] = u < w / 2 ? 1 : 2;
    }
  return c;
}

TEST(Outline, OrganizedBoundaryIsWhereTheLabelChanges) {
  std::vector<std::uint32_t> labels;
  const core::Cloud c = grid(20, 10, labels);
  const auto mask = outlineMask(c, labels);
  for (std::uint32_t v = 0; v < 10; ++v)
    for (std::uint32_t u = 0; u < 20; ++u) {
      const bool expected = u == 9 || u == 10;  // the two columns either side of the label change
      EXPECT_EQ(mask[v * 20 + u], expected ? 1 : 0) << u << "," << v << " (the image edge is no boundary)";
    }
}

TEST(Outline, SingleDropoutsAreNotBoundariesButWideGapsAre) {
  std::vector<std::uint32_t> labels;
  core::Cloud c = grid(20, 10, labels);
  std::fill(labels.begin(), labels.end(), 1u);
  c.positions[5 * 20 + 4] = core::missingPoint();  // one missing pixel inside the surface
  for (std::uint32_t v = 0; v < 10; ++v)          // a 4-pixel-wide gap, columns 12..15
    for (std::uint32_t u = 12; u < 16; ++u) c.positions[v * 20 + u] = core::missingPoint();
  const auto mask = outlineMask(c, labels);
  EXPECT_EQ(mask[5 * 20 + 3], 0) << "a neighbour of a single dropout";
  EXPECT_EQ(mask[5 * 20 + 11], 1) << "the surface ends at the wide gap";
  EXPECT_EQ(mask[5 * 20 + 16], 1);
  EXPECT_EQ(mask[5 * 20 + 4], 0) << "missing points are never outline points";
}

TEST(Outline, UnorganizedBoundaryStaysNearTheLabelChange) {
  std::vector<std::uint32_t> labels;
  core::Cloud c = grid(100, 100, labels);
  c.height = 1;
  c.width = static_cast<std::uint32_t>(c.positions.size());
  const auto mask = outlineMask(c, labels);
  std::size_t marked = 0, far = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    ++marked;
    far += std::abs(c.positions[i].x() - 0.495f) > 0.08f;  // more than 8 point spacings from the change
  }
  EXPECT_GT(marked, 200u) << "both sides of the 100-point-long boundary are marked";
  EXPECT_EQ(far, 0u);
}

TEST(SupervoxelGraphLayers, EachEdgeOnceAndOneDotPerSupervoxel) {
  segment::SupervoxelGraph g;
  g.centroids = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  g.normals = {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}};
  g.adjOffsets = {0, 2, 3, 4};
  g.adjIndices = {1, 2, 0, 0};  // 0-1, 0-2, both directions
  EXPECT_EQ(supervoxelAdjacency(g).segments(), 2u);
  EXPECT_EQ(supervoxelCentroids(g).positions.size(), 3u);
  const LineSet n = normalLines(g, 0.05f);
  ASSERT_EQ(n.segments(), 3u);
  EXPECT_NEAR((n.positions[1] - n.positions[0]).norm(), 0.05f, 1e-6f);
  EXPECT_EQ(n.colors[0], (core::Rgb{0, 0, 255})) << "a normal along z is blue";
}

TEST(PlaneFrames, AxesLieInThePlaneAndTheNormalPointsAlongIt) {
  std::vector<std::uint32_t> labels;
  const core::Cloud c = grid(40, 20, labels);
  core::Segmentation seg;
  seg.labels.assign(c.size(), 1);
  seg.curvature.assign(c.size(), 0.0f);
  core::Surface s;
  s.id = 1;
  s.normal = {0, 0, -1};
  s.area = 0.4f * 0.2f;
  seg.surfaces.push_back(s);
  const LineSet f = planeFrames(c, seg);
  ASSERT_EQ(f.segments(), 3u);
  const Eigen::Vector3f major = f.positions[1] - f.positions[0], normal = f.positions[5] - f.positions[4];
  EXPECT_NEAR(std::abs(major.normalized().x()), 1.0f, 1e-3f) << "the largest axis runs along the grid's width";
  EXPECT_NEAR(normal.normalized().z(), -1.0f, 1e-5f);
  EXPECT_NEAR(major.norm(), std::clamp(0.3f * std::sqrt(s.area), 0.05f, 0.5f), 1e-5f);
}

TEST(CurvatureRange, NinetyEighthPercentileRoundedUpToOneTwoFive) {
  core::Segmentation seg;
  for (int i = 0; i < 1000; ++i) {
    seg.labels.push_back(1);
    seg.curvature.push_back(i < 985 ? 3.1f : 400.0f);  // 1.5 % outliers do not set the range
  }
  EXPECT_FLOAT_EQ(autoCurvatureMax(seg), 5.0f);
  std::fill(seg.curvature.begin(), seg.curvature.end(), 0.0f);
  EXPECT_FLOAT_EQ(autoCurvatureMax(seg), 1.0f) << "nothing curved";
  std::fill(seg.curvature.begin(), seg.curvature.end(), 0.15f);
  EXPECT_FLOAT_EQ(autoCurvatureMax(seg), 0.2f);
}

TEST(Legend, CountsByTypeAndListsTheLargestFirst) {
  core::Segmentation seg;
  for (std::uint32_t id = 1; id <= 5; ++id) {
    core::Surface s;
    s.id = id;
    s.pointCount = id * 100;
    s.type = id == 2 ? core::SurfaceType::Curved : core::SurfaceType::Plane;
    if (id == 4) s.type = core::SurfaceType::Curved, s.primitive.shape = core::Shape::Cylinder;
    if (id == 5) s.kind = core::SurfaceKind::Floor;
    seg.surfaces.push_back(s);
  }
  const auto l = labelLegend(seg, 3);
  ASSERT_EQ(l.size(), 5u);  // heading, three surfaces, "and 2 more"
  EXPECT_EQ(l[0].text, "5 surfaces: 3 planes, 2 curved");
  EXPECT_FALSE(l[0].swatch);
  EXPECT_EQ(l[1].text.rfind("#5 floor, plane  500 pts", 0), 0u) << l[1].text;
  EXPECT_EQ(l[2].text.rfind("#4 cylinder  400 pts", 0), 0u) << l[2].text;
  EXPECT_EQ(l[1].color, labelColor(5));
  EXPECT_EQ(l[4].text, "... and 2 more");
}

}  // namespace
}  // namespace arsurf::render

namespace arsurf::render {
namespace {

// In the sensor's own view the point at pixel (u, v) of an organized cloud projects to (u + 0.5, v + 0.5) of a
// window of the cloud's size (pinhole model, see camera_test), so picking there finds it — and finds the nearer of
// two points on the same ray.
TEST(Picking, FindsThePointAtItsPixelAndTheNearestOnARay) {
  core::Cloud c;
  c.width = 64;
  c.height = 48;
  c.intrinsics = core::Intrinsics{50.0, 50.0, 31.5, 23.5};
  for (std::uint32_t v = 0; v < c.height; ++v)
    for (std::uint32_t u = 0; u < c.width; ++u) {
      const float z = 2.0f;
      c.positions.emplace_back((float(u) - 31.5f) * z / 50.0f, (float(v) - 23.5f) * z / 50.0f, z);
    }
  const Camera cam = Camera::sensorView(c);
  auto p = pickPoint(c, cam, 64, 48, 10.5f, 20.5f, 0.4f);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, 20u * 64u + 10u);

  c.positions.push_back(c.positions[20 * 64 + 10] * 0.5f);  // same ray, half as far
  c.width = static_cast<std::uint32_t>(c.positions.size());
  c.height = 1;
  p = pickPoint(c, cam, 64, 48, 10.5f, 20.5f, 0.4f);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, c.positions.size() - 1);
  EXPECT_FALSE(pickPoint(c, cam, 64, 48, -50.0f, -50.0f).has_value()) << "nothing outside the view";
}

}  // namespace
}  // namespace arsurf::render
