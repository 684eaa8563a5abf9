// SurfaceTracker on hand-made frames: surfaces given as pixel rectangles with their planes, so that each test
// controls exactly which pixels two frames share and how the planes differ.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Geometry>
#include <numbers>

#include "arsurf/segment/tracking.h"

namespace arsurf::segment {
namespace {

constexpr std::uint32_t kW = 40, kH = 10;

struct Rect {
  std::uint32_t x0, x1;  // columns [x0, x1), all rows
  float tiltDeg = 0.0f;  // the plane's normal turned about +y from -z (facing the camera)
  float depth = 2.0f;    // m: the centroid's distance along +z
  core::SurfaceType type = core::SurfaceType::Plane;
};

struct Frame {
  core::Cloud cloud;
  core::Segmentation seg;
};

// An organized kW × kH frame whose surfaces are `rects` (ids in the order given); pixels in none are unlabelled.
Frame makeFrame(const std::vector<Rect>& rects) {
  Frame f;
  f.cloud.width = kW;
  f.cloud.height = kH;
  f.cloud.positions.assign(kW * kH, Eigen::Vector3f(0, 0, 2));
  f.seg.labels.assign(kW * kH, 0);
  f.seg.curvature.assign(kW * kH, 0.0f);
  for (std::size_t r = 0; r < rects.size(); ++r) {
    const Rect& rect = rects[r];
    core::Surface s;
    s.id = s.key = std::uint32_t(r + 1);
    s.type = rect.type;
    s.pointCount = (rect.x1 - rect.x0) * kH;
    s.centroid = {0.0f, 0.0f, rect.depth};
    const float a = rect.tiltDeg * std::numbers::pi_v<float> / 180.0f;
    s.normal = Eigen::Vector3f(std::sin(a), 0.0f, -std::cos(a));
    if (rect.type == core::SurfaceType::Plane) s.plane << s.normal, -s.normal.dot(s.centroid);
    f.seg.surfaces.push_back(s);
    for (std::uint32_t y = 0; y < kH; ++y)
      for (std::uint32_t x = rect.x0; x < rect.x1; ++x) f.seg.labels[y * kW + x] = s.id;
  }
  return f;
}

// The keys the tracker gives `rects`' surfaces, in their order.
std::vector<std::uint32_t> track(SurfaceTracker& t, const std::vector<Rect>& rects) {
  Frame f = makeFrame(rects);
  const auto st = t.track(f.cloud, f.seg);
  EXPECT_TRUE(st) << st.error().message;
  std::vector<std::uint32_t> keys;
  for (const auto& s : f.seg.surfaces) keys.push_back(s.key);
  return keys;
}

TEST(Tracking, SurfacesKeepTheirKeysAsTheCameraMovesAndNewOnesGetNewKeys) {
  SurfaceTracker t;
  EXPECT_EQ(track(t, {{0, 20}, {20, 40}}), (std::vector<std::uint32_t>{1, 2}));
  // Shifted by 3 pixels, listed in the other order (ids swap), and a third surface: keys follow the surfaces.
  EXPECT_EQ(track(t, {{23, 40}, {0, 23}}), (std::vector<std::uint32_t>{2, 1}));
  EXPECT_EQ(track(t, {{0, 14}, {26, 40}, {14, 26, 0.0f, 3.0f}}), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(t.lastCounts().continued, 2u);
  EXPECT_EQ(t.lastCounts().started, 1u);
}

TEST(Tracking, ASplitKeepsTheKeyInItsLargerPartAndAMergeKeepsTheLargerOnes) {
  SurfaceTracker t;
  track(t, {{0, 30}, {30, 40}});                                                      // keys 1, 2
  EXPECT_EQ(track(t, {{0, 10}, {10, 30}, {30, 40}}), (std::vector<std::uint32_t>{3, 1, 2}));  // 1 split
  EXPECT_EQ(track(t, {{0, 40}}), (std::vector<std::uint32_t>{1}));  // all merged: 1 holds the most
}

TEST(Tracking, PlaneGatesTellADifferentSurfaceBehindTheSamePixels) {
  // Same pixels each time; only the plane changes. From the gates' defaults: 45° and 0.15 m.
  SurfaceTracker t;
  track(t, {{0, 40}});
  EXPECT_EQ(track(t, {{0, 40, 30.0f}}), (std::vector<std::uint32_t>{1}));  // a small plane's wobble
  // Parallel to it, but the centroid 0.43 m behind its plane (2.5 m deep instead of 2 m, along a 30° normal).
  EXPECT_EQ(track(t, {{0, 40, 30.0f, 2.5f}}), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(track(t, {{0, 40, 120.0f, 2.5f}}), (std::vector<std::uint32_t>{3}));  // a face at a right angle
  // A curved surface has no plane to compare: overlap alone decides, both ways.
  EXPECT_EQ(track(t, {{0, 40, 0.0f, 2.5f, core::SurfaceType::Curved}}), (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(track(t, {{0, 40, 0.0f, 2.5f}}), (std::vector<std::uint32_t>{3}));
}

TEST(Tracking, ASurfaceMissedForAFewFramesComesBackWithItsKeyButNotAfterItRetired) {
  SurfaceTracker t;  // maxMissedFrames = 5
  track(t, {{0, 15}, {15, 40}});  // A = 1, B = 2
  // A is missed: its pixels go to B for two frames (B larger, so B keeps its own key).
  EXPECT_EQ(track(t, {{0, 40}}), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(track(t, {{0, 40}}), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(track(t, {{0, 15}, {15, 40}}), (std::vector<std::uint32_t>{1, 2}));
  // Gone for 6 frames, A is retired: when it shows again it is new, and its old key is not given again.
  for (int k = 0; k < 6; ++k) track(t, {{15, 40}});
  EXPECT_EQ(track(t, {{0, 15}, {15, 40}}), (std::vector<std::uint32_t>{3, 2}));
}

TEST(Tracking, UnorganizedFramesMatchByVoxel) {
  SurfaceTracker t;  // 5 cm voxels
  auto frame = [](float shift, float z) {
    Frame f;
    for (int i = 0; i < 100; ++i) {
      f.cloud.positions.emplace_back(0.01f * float(i) + shift, 0.0f, z);
      f.seg.labels.push_back(1);
    }
    f.cloud.width = 100;
    f.seg.curvature.assign(100, 0.0f);
    core::Surface s;
    s.id = s.key = 1;
    s.pointCount = 100;
    s.centroid = {0.5f + shift, 0.0f, z};
    s.normal = {0, 0, -1};
    s.plane << s.normal, z;
    f.seg.surfaces.push_back(s);
    return f;
  };
  for (auto [shift, z, key] : {std::tuple{0.0f, 2.0f, 1u}, std::tuple{0.1f, 2.0f, 1u}, std::tuple{0.0f, 3.0f, 2u}}) {
    Frame f = frame(shift, z);
    ASSERT_TRUE(t.track(f.cloud, f.seg));
    EXPECT_EQ(f.seg.surfaces[0].key, key) << shift << " " << z;  // 10 cm along: 80 % shared; 1 m away: none
  }
}

TEST(Tracking, TwoTracksMergedIntoOneSurfaceNameTheOneThatAbsorbedThem) {
  // Two planes side by side, then one surface over both (the refinement joined them): the larger track continues;
  // the smaller, once it retires (missed for maxMissedFrames = 5, its place held by the larger all along), is
  // subsumed by it, said once. One that is simply not seen retires without a parent.
  SurfaceTracker t;
  const auto first = track(t, {{0, 24}, {24, 36}});
  for (int k = 1; k <= 6; ++k) {
    Frame merged = makeFrame({{0, 36}});
    ASSERT_TRUE(t.track(merged.cloud, merged.seg));
    EXPECT_EQ(merged.seg.surfaces[0].key, first[0]);
    if (k < 6) {
      EXPECT_TRUE(merged.seg.subsumed.empty()) << "frame " << k << ": it may still come back";
    } else {
      ASSERT_EQ(merged.seg.subsumed.size(), 1u);
      EXPECT_EQ(merged.seg.subsumed[0], std::make_pair(first[1], first[0]));
      EXPECT_EQ(t.lastCounts().retired, 1u);
    }
  }
  Frame again = makeFrame({{0, 36}});
  ASSERT_TRUE(t.track(again.cloud, again.seg));
  EXPECT_TRUE(again.seg.subsumed.empty()) << "it is said once";

  SurfaceTracker u;
  track(u, {{0, 10}, {20, 30}});
  for (int k = 1; k <= 6; ++k) {
    Frame gone = makeFrame({{0, 10}});  // the second surface's pixels are seen by no surface
    ASSERT_TRUE(u.track(gone.cloud, gone.seg));
    EXPECT_TRUE(gone.seg.subsumed.empty());
  }
  EXPECT_EQ(u.lastCounts().retired, 1u);
}

TEST(Tracking, AKindHoldsUntilTheRulesGiveAnotherForThreeFramesRunning) {
  // One surface over six frames whose rules say table, other, table, other, other, other: the single "other" is
  // held as table; the run of three takes over on its third frame.
  SurfaceTracker t;
  const core::SurfaceKind T = core::SurfaceKind::Table, O = core::SurfaceKind::Other;
  const std::vector<core::SurfaceKind> said{T, O, T, O, O, O}, held{T, T, T, T, T, O};
  for (std::size_t k = 0; k < said.size(); ++k) {
    Frame f = makeFrame({{0, 20}});
    f.seg.surfaces[0].kind = said[k];
    f.seg.surfaces[0].kindConfidence = 0.9f;
    ASSERT_TRUE(t.track(f.cloud, f.seg));
    EXPECT_EQ(f.seg.surfaces[0].kind, held[k]) << "frame " << k;
    if (said[k] != held[k]) {
      EXPECT_EQ(f.seg.surfaces[0].kindConfidence, 0.5f) << "frame " << k;
    }
  }
}

TEST(Tracking, ASegmentationOfAnotherCloudOrBadParametersAreRefused) {
  SurfaceTracker t;
  Frame f = makeFrame({{0, 40}});
  f.seg.labels.pop_back();
  const auto st = t.track(f.cloud, f.seg);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("labels for a cloud of"), std::string::npos) << st.error().message;
  Frame g = makeFrame({{0, 40}});
  SurfaceTracker bad(TrackingParams{.minOverlap = 0.0});
  ASSERT_FALSE(bad.track(g.cloud, g.seg));
  EXPECT_EQ(g.seg.surfaces[0].key, 1u);  // unchanged
}

// A plane surface with key `key`: n·x + d = 0 (n made unit), `points` points.
core::Surface plane(std::uint32_t key, Eigen::Vector3f n, float d, std::uint32_t points = 5000) {
  core::Surface s;
  s.id = s.key = key;
  s.pointCount = points;
  n.normalize();
  s.normal = n;
  s.plane << n, d;
  return s;
}

// The same planes seen after the camera moved by (r, t): n' = R n, d' = d − n'·t.
std::vector<core::Surface> moved(const std::vector<core::Surface>& before, const Eigen::Matrix3f& r,
                                 const Eigen::Vector3f& t) {
  std::vector<core::Surface> after;
  for (const auto& s : before) {
    const Eigen::Vector3f n = r * s.plane.head<3>();
    after.push_back(plane(s.key, n, s.plane.w() - n.dot(t), s.pointCount));
  }
  return after;
}

// A room corner as a camera frame sees it: the floor below (+y down), two walls ahead.
std::vector<core::Surface> corner() {
  return {plane(1, {0, -1, 0}, 1.4f), plane(2, {0.6f, 0, -0.8f}, 3.0f), plane(3, {-0.7f, 0, -0.714f}, 2.6f)};
}

TEST(PlaneMotion, ThreeIndependentPlanesGiveTheWholeMotion) {
  // A hand-held step: 3° about a tilted axis, 4 cm sideways and 1 cm down.
  const Eigen::Matrix3f r = Eigen::AngleAxisf(3.0f * std::numbers::pi_v<float> / 180.0f,
                                              Eigen::Vector3f(0.2f, 1.0f, 0.1f).normalized())
                                .toRotationMatrix();
  const Eigen::Vector3f t(0.04f, 0.01f, -0.005f);
  const auto m = planeMotion(corner(), moved(corner(), r, t));
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->planes, 3);
  EXPECT_TRUE(m->fullRotation);
  EXPECT_TRUE(m->fullTranslation);
  EXPECT_LT((m->rotation - r).norm(), 1e-5f);
  EXPECT_LT((m->translation - t).norm(), 1e-5f);
}

TEST(PlaneMotion, TwoPlanesLeaveTheMotionAlongTheirCommonLineUnknownAndTakeItAsNone) {
  // Floor and one wall: the motion along their intersection line (the wall's horizontal direction) is unseen.
  const std::vector<core::Surface> before = {corner()[0], corner()[1]};
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.02f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  // The line after the turn: n'·t = d − d' holds the normals as the later frame sees them.
  const Eigen::Vector3f line = (r * before[0].normal).cross(r * before[1].normal).normalized();
  const Eigen::Vector3f seen(0.03f, -0.02f, 0.01f);
  const Eigen::Vector3f seenPart = seen - seen.dot(line) * line;
  const auto m = planeMotion(before, moved(before, r, seenPart + 0.5f * line));
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->fullRotation);
  EXPECT_FALSE(m->fullTranslation);
  EXPECT_LT((m->rotation - r).norm(), 1e-5f);
  EXPECT_LT((m->translation - seenPart).norm(), 1e-4f);  // the seen part, and nothing along the line
}

TEST(PlaneMotion, AMismatchedPlaneIsDroppedAndSmallOrUnsharedPlanesDoNotCount) {
  const Eigen::Vector3f t(0.02f, 0.0f, 0.03f);
  std::vector<core::Surface> before = corner(), after = moved(corner(), Eigen::Matrix3f::Identity(), t);
  // A fourth, smaller plane whose key went to a different surface 30 cm away.
  before.push_back(plane(4, {0.3f, -0.5f, -0.8f}, 1.0f, 2000));
  after.push_back(plane(4, {0.3f, -0.5f, -0.8f}, 0.7f, 2000));
  auto m = planeMotion(before, after);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->planes, 3);
  EXPECT_LT((m->translation - t).norm(), 1e-5f);
  // Too small (under 1,000 points), or in one frame only: nothing to go by.
  EXPECT_FALSE(planeMotion({plane(1, {0, -1, 0}, 1.4f, 500)}, {plane(1, {0, -1, 0}, 1.3f, 500)}));
  EXPECT_FALSE(planeMotion({plane(1, {0, -1, 0}, 1.4f)}, {plane(2, {0, -1, 0}, 1.3f)}));
}

}  // namespace
}  // namespace arsurf::segment
