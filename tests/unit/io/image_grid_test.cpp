// onImageGrid and readCloud's use of it: a depth camera's frame stored unorganized (its valid points, in any order)
// comes back on its image grid, with every attribute at its pixel; arsurf's own PLY records the grid exactly; clouds
// that are not one camera's frame (merged, moved by a pose, two points in a pixel, a hostile spread) stay as they are.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>

#include "arsurf/core/limits.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

// PCL's own reader, to show that a PLY file with arsurf's camera record reads there as before (see
// pcd_reader_test.cpp for why its headers may be absent).
#if __has_include(<pcl/io/ply_io.h>)
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/ply_io.h>
#define ARSURF_TEST_HAS_PCL 1
#endif

namespace arsurf::test {
// Defined in pcd_reader_test.cpp: a read in a process with little memory left.
std::string errorWithMemoryLeft(std::uint64_t extra, const std::function<std::string()>& read);
}  // namespace arsurf::test

namespace arsurf::io {
namespace {

namespace fs = std::filesystem;

// The built-in room (640 x 480, intrinsics, labels, colours), made once for every test here.
const core::Cloud& room() {
  static const core::Cloud cloud = [] {
    auto s = scene::makeBuiltin("room");
    return s ? std::move(s->cloud) : core::Cloud{};
  }();
  return cloud;
}

// A frame's valid points as a file without its grid holds them: one row, every attribute, no camera; in the
// frame's row-major order, and the pixel each came from in `pixels`.
core::Cloud validPoints(const core::Cloud& frame, std::vector<std::size_t>* pixels = nullptr) {
  if (pixels)
    for (std::size_t i = 0; i < frame.size(); ++i)
      if (frame.isValid(i)) pixels->push_back(i);
  return scene::asModel(frame);
}

// The cloud's own labels as a segmentation, for the labelled writers (curvature 0).
core::Segmentation labelsOf(const core::Cloud& c) {
  core::Segmentation s;
  s.labels = c.labels;
  s.curvature.assign(c.size(), 0.0f);
  return s;
}

// `c` moved by a rotation of `degrees` about the axis (1, 1, 0) and a translation of `t` metres.
core::Cloud moved(core::Cloud c, double degrees, const Eigen::Vector3f& t) {
  const Eigen::Matrix3f r =
      Eigen::AngleAxisf(static_cast<float>(degrees * std::numbers::pi / 180.0), Eigen::Vector3f(1, 1, 0).normalized())
          .toRotationMatrix();
  for (auto& p : c.positions) p = r * p + t;
  return c;
}

// Every point of `flat` (point k from pixel pixels[k] of `frame`) is at that pixel of `grid`, moved by the crop's
// offset (du, dv), with its colour and label; and `grid` holds no other point.
void expectAtTheirPixels(const core::Cloud& grid, const core::Cloud& frame, const core::Cloud& flat,
                         const std::vector<std::size_t>& pixels, std::uint32_t du, std::uint32_t dv) {
  ASSERT_EQ(grid.positions.size(), std::size_t{grid.width} * grid.height);
  ASSERT_EQ(grid.labels.size(), grid.size());
  ASSERT_EQ(grid.colors.size(), grid.size());
  std::size_t wrong = 0;
  for (std::size_t k = 0; k < flat.size(); ++k) {
    const std::size_t u = pixels[k] % frame.width - du, v = pixels[k] / frame.width - dv;
    ASSERT_LT(u, grid.width);
    ASSERT_LT(v, grid.height);
    const std::size_t p = v * grid.width + u;
    if (grid.positions[p] != flat.positions[k] || grid.labels[p] != flat.labels[k] || grid.colors[p] != flat.colors[k])
      ++wrong;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(grid.validCount(), flat.size());
}

// The box of the frame's valid pixels: its first column and row, and its size.
struct Box {
  std::uint32_t u0, v0, width, height;
};
Box validBox(const core::Cloud& frame) {
  std::uint32_t u0 = frame.width, v0 = frame.height, u1 = 0, v1 = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.isValid(i)) continue;
    const auto u = static_cast<std::uint32_t>(i % frame.width), v = static_cast<std::uint32_t>(i / frame.width);
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  return {u0, v0, u1 - u0 + 1, v1 - v0 + 1};
}

// The room's valid points written as an unorganized PCD read back on the room's grid (cropped to the box of its
// valid pixels), each point at its pixel, with its colour and label; the intrinsics estimated within 1e-3 of the
// truth (the crop's offset added back to cx, cy).
TEST(ImageGrid, AFramesValidPointsInAPcdReadBackOnTheirGrid) {
  const core::Cloud& frame = room();
  ASSERT_TRUE(frame.intrinsics.has_value());
  std::vector<std::size_t> pixels;
  const core::Cloud flat = validPoints(frame, &pixels);
  const auto dir = test::scratchDir("io_grid_pcd");
  ASSERT_TRUE(writeLabelledPcd(dir / "flat.pcd", flat, labelsOf(flat)).ok());
  EXPECT_NE(test::readFile(dir / "flat.pcd").find("\nHEIGHT 1\n"), std::string::npos);

  auto r = readCloud(dir / "flat.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->organized());
  ASSERT_TRUE(r->intrinsics.has_value());
  const Box box = validBox(frame);
  EXPECT_EQ(r->width, box.width);
  EXPECT_EQ(r->height, box.height);
  const core::Intrinsics& truth = *frame.intrinsics;
  const core::Intrinsics& k = *r->intrinsics;
  std::printf(
      "room %ux%u, valid box %ux%u at (%u, %u); estimated fx %.6f fy %.6f cx %.6f cy %.6f (crop), truth "
      "fx %.6f fy %.6f cx %.6f cy %.6f\n",
      frame.width, frame.height, box.width, box.height, box.u0, box.v0, k.fx, k.fy, k.cx, k.cy, truth.fx, truth.fy,
      truth.cx - box.u0, truth.cy - box.v0);
  EXPECT_NEAR(k.fx, truth.fx, 1e-3 * truth.fx);
  EXPECT_NEAR(k.fy, truth.fy, 1e-3 * truth.fy);
  EXPECT_NEAR(k.cx + box.u0, truth.cx, 1e-3 * truth.cx);
  EXPECT_NEAR(k.cy + box.v0, truth.cy, 1e-3 * truth.cy);
  expectAtTheirPixels(r.value(), frame, flat, pixels, box.u0, box.v0);
  EXPECT_EQ(r->up, frame.up);
}

// A frame whose valid points cover part of its image (here the room cut to columns 100..539, rows 60..419) comes
// back as that crop: 440 x 360, its principal point moved by the crop's offset, each point at its pixel there.
TEST(ImageGrid, AFrameCutToPartOfItsImageComesBackAsTheCrop) {
  core::Cloud frame = room();
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const std::size_t u = i % frame.width, v = i / frame.width;
    if (u < 100 || u >= 540 || v < 60 || v >= 420) frame.positions[i] = core::missingPoint();
  }
  std::vector<std::size_t> pixels;
  const core::Cloud flat = validPoints(frame, &pixels);
  const Box box = validBox(frame);
  ASSERT_EQ(box.u0, 100u);
  ASSERT_EQ(box.v0, 60u);
  const core::Cloud c = onImageGrid(flat);
  ASSERT_TRUE(c.organized());
  EXPECT_EQ(c.width, 440u);
  EXPECT_EQ(c.height, 360u);
  ASSERT_TRUE(c.intrinsics.has_value());
  EXPECT_NEAR(c.intrinsics->cx, frame.intrinsics->cx - 100, 1e-3);
  EXPECT_NEAR(c.intrinsics->cy, frame.intrinsics->cy - 60, 1e-3);
  expectAtTheirPixels(c, frame, flat, pixels, box.u0, box.v0);
}

// arsurf's PLY of an organized frame records its grid: read back, the frame's own grid exactly (sides, intrinsics to
// the bit), every point at its pixel with its label and colour. PCL's reader reads the file as it did (the record
// is a comment): the valid points in one row.
TEST(ImageGrid, ArsurfsPlyOfAFrameReadsBackOnItsExactGrid) {
  const core::Cloud& frame = room();
  const auto dir = test::scratchDir("io_grid_ply");
  ASSERT_TRUE(writeLabelledPly(dir / "room.ply", frame, labelsOf(frame)).ok());
  const std::string bytes = test::readFile(dir / "room.ply");
  EXPECT_NE(bytes.find("\ncomment arsurf camera 640 480 525 525 319.5 239.5\nelement vertex "), std::string::npos)
      << bytes.substr(0, 300);

  auto r = readCloud(dir / "room.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->width, frame.width);
  EXPECT_EQ(r->height, frame.height);
  EXPECT_EQ(r->intrinsics, frame.intrinsics);
  ASSERT_EQ(r->size(), frame.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (r->isValid(i) != frame.isValid(i)) {
      ++wrong;
      continue;
    }
    if (frame.isValid(i) &&
        (r->positions[i] != frame.positions[i] || r->labels[i] != frame.labels[i] || r->colors[i] != frame.colors[i]))
      ++wrong;
  }
  EXPECT_EQ(wrong, 0u);

#ifdef ARSURF_TEST_HAS_PCL
  pcl::PCLPointCloud2 blob;
  ASSERT_GE(pcl::PLYReader().read((dir / "room.ply").string(), blob), 0);
  EXPECT_EQ(blob.width, frame.validCount());
  EXPECT_EQ(blob.height, 1u);
#endif
}

// Intrinsics that are not a double's shortest form survive the record to the bit.
TEST(ImageGrid, TheRecordKeepsEveryBitOfTheIntrinsics) {
  auto s = scene::makeBuiltin("room?width=200&height=150&noise=0");
  ASSERT_TRUE(s.ok()) << s.error().message;
  core::Cloud frame = std::move(s->cloud);
  frame.intrinsics->fx = std::nextafter(frame.intrinsics->fx, 1e9);  // no point moves by a pixel's 1e-13
  const auto dir = test::scratchDir("io_grid_ply_bits");
  ASSERT_TRUE(writeLabelledPly(dir / "room.ply", frame, labelsOf(frame)).ok());
  auto r = readCloud(dir / "room.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->intrinsics, frame.intrinsics);
  EXPECT_EQ(r->width, frame.width);
}

// A record the points do not fit (a grid one pixel narrower, another focal length) is not trusted: the grid is
// estimated, as without the record.
TEST(ImageGrid, ARecordThePointsDoNotFitFallsBackToTheEstimate) {
  const core::Cloud& frame = room();
  const core::Cloud flat = validPoints(frame);
  const core::Cloud estimated = onImageGrid(flat);
  ASSERT_TRUE(estimated.organized());
  for (const CameraGrid& wrong : {CameraGrid{frame.width - 1, frame.height, *frame.intrinsics},
                                  CameraGrid{frame.width, frame.height, core::Intrinsics{526, 525, 319.5, 239.5}}}) {
    const core::Cloud c = onImageGrid(flat, wrong);
    EXPECT_EQ(c.width, estimated.width);
    EXPECT_EQ(c.height, estimated.height);
    EXPECT_EQ(c.intrinsics, estimated.intrinsics);
  }
  const core::Cloud exact = onImageGrid(flat, CameraGrid{frame.width, frame.height, *frame.intrinsics});
  EXPECT_EQ(exact.width, frame.width);
  EXPECT_EQ(exact.intrinsics, frame.intrinsics);
}

// A record that does not parse (NaN, a side past 2^32) is skipped as any comment is, and one whose grid arsurf would
// not build (2^64 pixels) is not trusted: the file reads as it would without it, here on the grid its points give.
TEST(ImageGrid, ABrokenOrHostileRecordIsNotTrusted) {
  const core::Cloud& frame = room();
  const auto dir = test::scratchDir("io_grid_record");
  ASSERT_TRUE(writeLabelledPly(dir / "room.ply", frame, labelsOf(frame)).ok());
  const std::string bytes = test::readFile(dir / "room.ply");
  const std::string record = "comment arsurf camera 640 480 525 525 319.5 239.5\n";
  const std::size_t at = bytes.find(record);
  ASSERT_NE(at, std::string::npos);
  const core::Cloud estimated = onImageGrid(validPoints(frame));
  for (const char* other : {"comment arsurf camera 640 480 nan 525 319.5 239.5\n",
                            "comment arsurf camera 4294967296 480 525 525 319.5 239.5\n",
                            "comment arsurf camera 4294967295 4294967295 525 525 319.5 239.5\n"}) {
    test::writeFile(dir / "other.ply", std::string(bytes).replace(at, record.size(), other));
    auto r = readCloud(dir / "other.ply");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->width, estimated.width) << other;
    EXPECT_EQ(r->height, estimated.height) << other;
    EXPECT_EQ(r->intrinsics, estimated.intrinsics) << other;
  }
}

// Order does not matter: the frame's points shuffled come back on the same grid, each at its pixel.
TEST(ImageGrid, ShuffledPointsStillLieOnTheirGrid) {
  const core::Cloud& frame = room();
  std::vector<std::size_t> pixels;
  const core::Cloud flat = validPoints(frame, &pixels);
  std::vector<std::size_t> order(flat.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  core::Cloud shuffled = flat;
  std::vector<std::size_t> shuffledPixels(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    shuffled.positions[k] = flat.positions[order[k]];
    shuffled.colors[k] = flat.colors[order[k]];
    shuffled.labels[k] = flat.labels[order[k]];
    shuffledPixels[k] = pixels[order[k]];
  }
  const core::Cloud inOrder = onImageGrid(flat);
  const core::Cloud c = onImageGrid(shuffled);
  ASSERT_TRUE(c.organized());
  EXPECT_EQ(c.width, inOrder.width);
  EXPECT_EQ(c.height, inOrder.height);
  const Box box = validBox(frame);
  expectAtTheirPixels(c, frame, shuffled, shuffledPixels, box.u0, box.v0);
}

// The points of `c` and `before` are the same, in the same order: `c` was left as it was.
void expectUnchanged(const core::Cloud& c, const core::Cloud& before) {
  EXPECT_FALSE(c.organized());
  EXPECT_FALSE(c.intrinsics.has_value());
  EXPECT_EQ(c.width, before.width);
  EXPECT_TRUE(c.positions == before.positions);
  EXPECT_EQ(c.labels, before.labels);
}

// Two frames merged (the second moved by a pose, as a registration puts it), a frame moved by a pose, and a frame
// with one more point on a ray it already has (two points in one pixel) are not one camera's frame: unchanged.
TEST(ImageGrid, CloudsThatAreNotOneFrameStayUnorganized) {
  const core::Cloud flat = validPoints(room());
  const core::Cloud other = moved(flat, 10.0, {0.2f, 0.0f, 0.1f});
  core::Cloud merged = flat;
  merged.positions.insert(merged.positions.end(), other.positions.begin(), other.positions.end());
  merged.colors.insert(merged.colors.end(), other.colors.begin(), other.colors.end());
  merged.labels.insert(merged.labels.end(), other.labels.begin(), other.labels.end());
  merged.width = static_cast<std::uint32_t>(merged.size());
  expectUnchanged(onImageGrid(merged), merged);

  for (const core::Cloud& posed :
       {moved(flat, 3.0, Eigen::Vector3f::Zero()), moved(flat, 0.0, {0.05f, 0, 0}), moved(flat, 0.0, {0, 0, 0.05f})})
    expectUnchanged(onImageGrid(posed), posed);

  core::Cloud twice = flat;
  twice.positions.push_back(flat.positions[1000] * 1.1f);  // the same ray, 10 % farther
  twice.colors.push_back(flat.colors[1000]);
  twice.labels.push_back(flat.labels[1000]);
  twice.width = static_cast<std::uint32_t>(twice.size());
  expectUnchanged(onImageGrid(twice), twice);
}

// A file whose viewpoint is not the origin is not in its camera's frame: read as it is written, unorganized.
TEST(ImageGrid, APcdWithAViewpointElsewhereStaysUnorganized) {
  core::Cloud flat = validPoints(room());
  flat.viewpoint = Eigen::Vector3f(1.0f, 0.0f, 0.0f);
  const auto dir = test::scratchDir("io_grid_viewpoint");
  ASSERT_TRUE(writeLabelledPcd(dir / "flat.pcd", flat, labelsOf(flat)).ok());
  auto r = readCloud(dir / "flat.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  expectUnchanged(r.value(), flat);
}

// Small hand-made clouds with round coordinates lie on a lattice by construction: fewer than 1024 points are left
// as they are unless a record gives their grid.
TEST(ImageGrid, FewPointsStayUnorganizedUnlessRecorded) {
  core::Cloud patch;
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 20; ++u) patch.positions.emplace_back(0.01f * float(u), 0.01f * float(v), 1.5f);
  patch.width = static_cast<std::uint32_t>(patch.size());
  expectUnchanged(onImageGrid(patch), patch);
  // The patch as a 20 x 20 camera's frame: u = 150 x / z.
  const core::Cloud c = onImageGrid(patch, CameraGrid{20, 20, core::Intrinsics{150, 150, 0, 0}});
  EXPECT_EQ(c.width, 20u);
  EXPECT_EQ(c.height, 20u);
  EXPECT_TRUE(c.positions == patch.positions);  // already in row-major order
}

// A hostile spread: 1024 points on a lattice of 1/512 and one 2^30 columns out, exactly on it (a grid of 2^31
// pixels, 75 GB as a cloud). Refused as a grid before anything is sized by it: read within 32 MB, unorganized.
TEST(ImageGrid, AHugeSpreadIsNoGridAndAllocatesNothing) {
  std::vector<test::XyzPoint> pts;
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 512; ++u) pts.push_back({float(u) / 512.0f, float(v) / 512.0f, 1.0f});
  pts.push_back({std::ldexp(1.0f, 30 - 9), 0.0f, 1.0f});
  const auto dir = test::scratchDir("io_grid_hostile");
  test::writeFile(
      dir / "spread.pcd",
      test::pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", pts.size(), 1, pts.size(), "binary") + test::xyzBinary(pts));
  const std::string msg = test::errorWithMemoryLeft(32u << 20, [&] {
    auto r = readCloud(dir / "spread.pcd");
    if (!r) return r.error().message;
    return r->organized() || r->size() != pts.size() ? std::string("regridded") : std::string();
  });
  EXPECT_EQ(msg, "");
  // Without the far point, the same lattice is a grid (512 x 2): the far point alone was refused.
  pts.pop_back();
  test::writeFile(
      dir / "lattice.pcd",
      test::pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", pts.size(), 1, pts.size(), "binary") + test::xyzBinary(pts));
  auto r = readCloud(dir / "lattice.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->width, 512u);
  EXPECT_EQ(r->height, 2u);
}

// At the size of the benchmark's prebuilt model (the room at 2560 x 1600, 4 M valid points in one row, the camera's
// frame): put back on its grid, in memory and read from a binary PCD; the same points moved by a pose (a model in a
// world frame) stay unorganized both ways. (Its cost is the model benchmark's business, not a test's.)
TEST(ImageGrid, FourMillionPoints) {
  auto s = scene::makeBuiltin("room?width=2560&height=1600");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const core::Cloud flat = validPoints(s->cloud);
  const core::Cloud posed = moved(flat, 5.0, {0.1f, 0.0f, 0.2f});
  const core::Cloud grid = onImageGrid(core::Cloud(flat));
  EXPECT_TRUE(grid.organized());
  EXPECT_EQ(grid.width, validBox(s->cloud).width);  // the box of the valid pixels
  EXPECT_EQ(grid.validCount(), flat.size());
  EXPECT_FALSE(onImageGrid(core::Cloud(posed)).organized());

  const auto dir = test::scratchDir("io_grid_four_million");
  ASSERT_TRUE(writeLabelledPcd(dir / "frame.pcd", flat, labelsOf(flat)).ok());
  ASSERT_TRUE(writeLabelledPcd(dir / "model.pcd", posed, labelsOf(posed)).ok());
  const auto frameRead = readCloud(dir / "frame.pcd");
  const auto modelRead = readCloud(dir / "model.pcd");
  fs::remove_all(dir);  // 200 MB
  ASSERT_TRUE(frameRead.ok() && modelRead.ok());
  EXPECT_TRUE(frameRead->organized());
  EXPECT_FALSE(modelRead->organized());
}

}  // namespace
}  // namespace arsurf::io
