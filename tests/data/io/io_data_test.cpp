// arsurf_io on real third-party data (../shared/data, see its MANIFEST.md): PCL grabber frames, Redwood, mOSD, scans.
#include <gtest/gtest.h>
#include <png.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"

namespace arsurf::io {
namespace {

// rgbd/README.md: back-projecting the grabber's depth TIFF with its XML intrinsics gives the grabber's own PCD
// "to within 1.3e-7 m, and both have 271,575 valid pixels". We allow 1e-5 m.
TEST(IoData, GrabberFrameReproducesPclsCloud) {
  ARSURF_REQUIRE_DATA(depth, "rgbd/pcl_grabber/frame_20121214T142255.814212_depth.tiff");
  ARSURF_REQUIRE_DATA(pcd, "organized/pcl/grabber_frame_20121214T142255.814212.pcd");
  auto fromRgbd = readCloud(depth);  // colour and intrinsics found beside it (PCL grabber naming)
  ASSERT_TRUE(fromRgbd.ok()) << fromRgbd.error().message;
  auto fromPcd = readCloud(pcd);
  ASSERT_TRUE(fromPcd.ok()) << fromPcd.error().message;
  const core::Cloud& a = fromRgbd.value();
  const core::Cloud& b = fromPcd.value();

  ASSERT_EQ(a.width, 640u);
  ASSERT_EQ(a.height, 480u);
  ASSERT_EQ(b.width, 640u);
  ASSERT_EQ(b.height, 480u);
  EXPECT_EQ(a.validCount(), 271575u);
  EXPECT_EQ(b.validCount(), 271575u);
  // The XML's <depth> section: fx = fy = 525, cx = 320, cy = 240.
  ASSERT_TRUE(a.intrinsics.has_value());
  EXPECT_EQ(*a.intrinsics, (core::Intrinsics{525, 525, 320, 240}));
  EXPECT_TRUE(a.hasColors());  // frame_..._rgb.tiff was found beside the depth

  std::size_t validityMismatch = 0, farOff = 0;
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.isValid(i) != b.isValid(i)) {
      ++validityMismatch;
      continue;
    }
    if (!a.isValid(i)) continue;
    const double d = (a.positions[i] - b.positions[i]).cwiseAbs().maxCoeff();
    worst = std::max(worst, d);
    farOff += d > 1e-5 ? 1 : 0;
  }
  EXPECT_EQ(validityMismatch, 0u);
  EXPECT_EQ(farOff, 0u) << "largest coordinate difference " << worst << " m";
}

// Counts non-zero samples of a 16-bit grey PNG with libpng: a decoder independent of the reader's (stb).
std::size_t nonZeroDepthPixels(const std::filesystem::path& p, std::uint32_t* w, std::uint32_t* h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, p.c_str())) return 0;
  *w = img.width;
  *h = img.height;
  // Zero stays zero under libpng's linear conversion, so the count does not depend on gamma handling.
  img.format = PNG_FORMAT_LINEAR_Y;
  std::vector<std::uint16_t> px(std::size_t{img.width} * img.height);
  if (!png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) return 0;
  std::size_t n = 0;
  for (auto v : px) n += v != 0 ? 1 : 0;
  return n;
}

// MANIFEST.md: redwood depth/00000.png has 267129 valid depth pixels; camera_primesense.json gives fx = fy = 525,
// cx = 319.5, cy = 239.5 (column-major).
TEST(IoData, RedwoodDepthWithOpen3dJsonIntrinsics) {
  ARSURF_REQUIRE_DATA(depth, "rgbd/redwood_livingroom1/depth/00000.png");
  ARSURF_REQUIRE_DATA(json, "rgbd/redwood_livingroom1/camera_primesense.json");
  ARSURF_REQUIRE_DATA(color, "rgbd/redwood_livingroom1/color/00000.jpg");
  RgbdOptions opt;
  opt.intrinsicsFile = json;
  opt.color = color;
  auto r = readRgbd(depth, opt);
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::uint32_t w = 0, h = 0;
  const std::size_t nonZero = nonZeroDepthPixels(depth, &w, &h);
  EXPECT_EQ(nonZero, 267129u);
  EXPECT_EQ(r->validCount(), nonZero);
  EXPECT_EQ(r->width, w);
  EXPECT_EQ(r->height, h);
  ASSERT_TRUE(r->intrinsics.has_value());
  EXPECT_EQ(*r->intrinsics, (core::Intrinsics{525, 525, 319.5, 239.5}));
  EXPECT_EQ(r->colors.size(), r->size());
  // MANIFEST.md: raw depth min/max 955/2702 mm, so every valid z lies in [0.955, 2.702] m.
  for (std::size_t i = 0; i < r->size(); ++i)
    if (r->isValid(i)) {
      ASSERT_GE(r->positions[i].z(), 0.955f - 1e-6f) << i;
      ASSERT_LE(r->positions[i].z(), 2.702f + 1e-6f) << i;
    }
}

// MANIFEST.md: all 45 mOSD learn frames are 640x480 organized, FIELDS label x y z rgba; valid counts stated for
// six of them; label 0 marks the NaN points, so every valid point has a label >= 1.
TEST(IoData, MosdLearnFramesLoadWithLabelsAndColours) {
  ARSURF_REQUIRE_DATA(first, "organized/mosd/learn0.pcd");
  const std::map<int, std::size_t> manifestValid = {{0, 182292},  {10, 208763}, {20, 194137},
                                                    {28, 197656}, {36, 171863}, {42, 172189}};
  for (int k = 0; k < 45; ++k) {
    const auto path = first.parent_path() / ("learn" + std::to_string(k) + ".pcd");
    auto r = readCloud(path);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const core::Cloud& c = r.value();
    EXPECT_EQ(c.width, 640u) << path;
    EXPECT_EQ(c.height, 480u) << path;
    ASSERT_EQ(c.size(), 307200u) << path;
    ASSERT_EQ(c.labels.size(), c.size()) << path;
    ASSERT_EQ(c.colors.size(), c.size()) << path;
    std::size_t unlabelledValid = 0;
    for (std::size_t i = 0; i < c.size(); ++i) unlabelledValid += c.isValid(i) && c.labels[i] == 0 ? 1 : 0;
    EXPECT_EQ(unlabelledValid, 0u) << path;
    if (auto it = manifestValid.find(k); it != manifestValid.end()) {
      EXPECT_EQ(c.validCount(), it->second) << path;
    }
  }
}

// Unorganized scans in each PCD encoding; point counts and label-id counts from MANIFEST.md.
TEST(IoData, UnorganizedScansInEachEncoding) {
  ARSURF_REQUIRE_DATA(ascii, "scenes/bobkov_room2_gt_coarse.pcd");                 // ascii, x y z label
  ARSURF_REQUIRE_DATA(binary, "scenes/bobkov_room1_gt_fine.pcd");                  // binary, x y z label
  ARSURF_REQUIRE_DATA(compressed, "scenes/pcl_room_scan1.pcd");                    // binary_compressed, x y z
  ARSURF_REQUIRE_DATA(normals, "scenes/open3d_redwood_livingroom1_fragment.pcd");  // binary, rgb + normals

  auto countIds = [](const core::Cloud& c) { return std::set<std::uint32_t>(c.labels.begin(), c.labels.end()).size(); };
  auto a = readCloud(ascii);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->size(), 123692u);
  EXPECT_EQ(countIds(a.value()), 14u);
  auto b = readCloud(binary);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->size(), 237907u);
  EXPECT_EQ(countIds(b.value()), 45u);
  auto c = readCloud(compressed);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->size(), 112586u);
  EXPECT_FALSE(c->hasLabels());
  auto n = readCloud(normals);
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_EQ(n->size(), 113662u);
  EXPECT_EQ(n->normals.size(), n->size());
  EXPECT_EQ(n->colors.size(), n->size());
  for (const auto& cloud : {&a.value(), &b.value(), &c.value(), &n.value()}) {
    EXPECT_FALSE(cloud->organized());
    EXPECT_EQ(cloud->validCount(), cloud->size());  // MANIFEST: all points valid
  }
}

// mOSD's test43 is a Kinect frame stored unorganized (WIDTH 170986 HEIGHT 1: its valid points, the NaNs removed).
// readCloud puts it back on its camera's grid: organized, with a Kinect's focal length (525 px), every point kept at
// a pixel of its own with its label and colour. The file's points as they are come from the same bytes with the
// VIEWPOINT moved off the origin (a line of the same length), which readCloud leaves unorganized.
TEST(IoData, MosdFrameStoredUnorganizedReadsBackOnItsGrid) {
  ARSURF_REQUIRE_DATA(path, "organized/mosd/test43.pcd");
  const auto seconds = [](const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  core::Result<core::Cloud> r = core::makeError("");
  const double readTime = seconds([&] { r = readCloud(path); });
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->organized());
  ASSERT_TRUE(r->intrinsics.has_value());
  const core::Intrinsics& k = *r->intrinsics;
  EXPECT_NEAR(k.fx, 525.0, 5.0);
  EXPECT_NEAR(k.fy, 525.0, 5.0);
  EXPECT_EQ(r->validCount(), 170986u);
  ASSERT_EQ(r->labels.size(), r->size());
  ASSERT_EQ(r->colors.size(), r->size());

  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const std::string origin = "\nVIEWPOINT 0 0 0 1 0 0 0\n";
  const std::size_t at = bytes.find(origin);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, origin.size(), "\nVIEWPOINT 1 0 0 1 0 0 0\n");
  const auto moved = test::scratchDir("io_data_test43") / "test43_elsewhere.pcd";
  std::ofstream(moved, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  auto raw = readCloud(moved);
  ASSERT_TRUE(raw.ok()) << raw.error().message;
  ASSERT_FALSE(raw->organized()) << "a viewpoint off the origin is not the camera's frame";
  ASSERT_EQ(raw->size(), 170986u);

  // Each of the file's points is at its own pixel of the grid, with its label and colour (the file is in no
  // order a test can rely on: mostly row by row, some objects' points after the rest). As many valid pixels as
  // points, so no point is lost.
  std::size_t wrong = 0, unlabelled = 0;
  for (std::size_t j = 0; j < raw->size(); ++j) {
    const Eigen::Vector3d p = raw->positions[j].cast<double>();
    const double u = std::round(k.fx * p.x() / p.z() + k.cx), v = std::round(k.fy * p.y() / p.z() + k.cy);
    ASSERT_TRUE(u >= 0 && v >= 0 && u < r->width && v < r->height) << "point " << j;
    const std::size_t i = static_cast<std::size_t>(v) * r->width + static_cast<std::size_t>(u);
    if (r->positions[i] != raw->positions[j] || r->labels[i] != raw->labels[j] || r->colors[i] != raw->colors[j])
      ++wrong;
    unlabelled += raw->labels[j] == 0 ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(unlabelled, 0u);  // as in every mOSD frame: label 0 marks the missing points only

  core::Cloud points = std::move(raw).value();
  points.viewpoint.reset();
  core::Cloud grid;
  const double gridTime = seconds([&] { grid = onImageGrid(std::move(points)); });
  EXPECT_EQ(grid.width, r->width);
  EXPECT_EQ(grid.intrinsics, r->intrinsics);
  std::printf(
      "test43: %ux%u grid, fx %.6f fy %.6f cx %.6f cy %.6f (of the crop); read in %.3f s, of which %.3f s "
      "putting it on its grid\n",
      r->width, r->height, k.fx, k.fy, k.cx, k.cy, readTime, gridTime);
}

}  // namespace
}  // namespace arsurf::io
