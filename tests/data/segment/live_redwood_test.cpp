// Live tracking on the Redwood / Augmented ICL-NUIM "living room 1" frames (../shared/data/rgbd/redwood_livingroom1):
// the floor and the main wall keep their ids over the recording, and the camera's motion estimated from the tracked
// planes agrees with the recording's ground-truth trajectory.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include "arsurf/io/sequence.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/tracking.h"
#include "arsurf_test/data.h"

namespace arsurf::segment {
namespace {

// The Redwood .log trajectory: per frame a line of three integers, then a 4×4 camera-to-world matrix.
std::vector<Eigen::Matrix4d> readTrajectory(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<Eigen::Matrix4d> out;
  for (int a, b, c; in >> a >> b >> c;) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) in >> m(r, k);
    out.push_back(m);
  }
  return out;
}

// The surface of `seg` with the most points among those with orientation `o`; nullptr when there is none.
const core::Surface* largest(const core::Segmentation& seg, core::Orientation o) {
  const core::Surface* best = nullptr;
  for (const auto& s : seg.surfaces)
    if (s.orientation == o && (!best || s.pointCount > best->pointCount)) best = &s;
  return best;
}

TEST(LiveRedwood, FloorAndWallKeepTheirIdsAndThePlanesGiveTheTrueMotion) {
  ARSURF_REQUIRE_DATA(folder, "rgbd/redwood_livingroom1");
  auto seq = io::openSequence(folder);
  ASSERT_TRUE(seq) << seq.error().message;
  ASSERT_EQ(seq->size(), 5u);
  const auto truth = readTrajectory(folder / "trajectory.log");
  ASSERT_EQ(truth.size(), 5u);

  core::DetectParams params;
  params.supervoxels.method = core::SupervoxelParams::Method::Fast;
  Pipeline pipeline;
  pipeline.setParams(params);
  SurfaceTracker tracker;
  std::vector<core::Segmentation> frames;
  for (std::size_t k = 0; k < seq->size(); ++k) {
    auto cloud = seq->load(k);
    ASSERT_TRUE(cloud) << cloud.error().message;
    auto c = std::make_shared<const core::Cloud>(std::move(cloud.value()));
    pipeline.setCloud(c);
    ASSERT_TRUE(pipeline.update());
    frames.push_back(pipeline.takeResult());
    ASSERT_TRUE(tracker.track(*c, frames.back()));
  }
  const core::Surface* floor0 = largest(frames[0], core::Orientation::HorizontalUp);
  const core::Surface* wall0 = largest(frames[0], core::Orientation::Vertical);
  ASSERT_TRUE(floor0 && wall0);
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const core::Surface* floor = largest(frames[k], core::Orientation::HorizontalUp);
    const core::Surface* wall = largest(frames[k], core::Orientation::Vertical);
    ASSERT_TRUE(floor && wall) << "frame " << k;
    EXPECT_EQ(floor->key, floor0->key) << "the floor changed its id in frame " << k;
    EXPECT_EQ(wall->key, wall0->key) << "the wall changed its id in frame " << k;

    // The true motion from frame 0's camera to frame k's: T_k⁻¹ T_0 (camera-to-world poses).
    const Eigen::Matrix4d gt = truth[k].inverse() * truth[0];
    auto m = planeMotion(frames[0].surfaces, frames[k].surfaces);
    ASSERT_TRUE(m.has_value()) << "frame " << k;
    const Eigen::Matrix3d r = m->rotation.cast<double>();
    const double angleErr = Eigen::AngleAxisd(r.transpose() * gt.topLeftCorner<3, 3>()).angle() * 180.0 / M_PI;
    const double moved = gt.block<3, 1>(0, 3).norm();
    const double tErr = (m->translation.cast<double>() - gt.block<3, 1>(0, 3)).norm();
    const double turned = Eigen::AngleAxisd(Eigen::Matrix3d(gt.topLeftCorner<3, 3>())).angle() * 180.0 / M_PI;
    std::printf("frame %zu: %d planes, rotation off by %.2f deg (turned %.2f), translation off by %.1f mm (moved %.1f "
                "mm)%s\n", k, m->planes, angleErr, turned, 1000.0 * tErr, 1000.0 * moved,
                m->fullTranslation ? "" : ", partly seen");
    // Bounds: half a degree, and 1 cm plus a tenth of the distance moved — against the 3° and 10 cm the camera turns
    // and moves over the recording, the difference between a model that stays on its table and one that drifts off
    // it (measured here: at most 0.43° and 9 mm, in the last frame, where 8 planes are shared).
    EXPECT_LT(angleErr, 0.5) << "frame " << k;
    EXPECT_LT(tErr, 0.01 + 0.1 * moved) << "frame " << k;
  }
}

}  // namespace
}  // namespace arsurf::segment
