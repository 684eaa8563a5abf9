// The staged pipeline re-runs only what a change affects (STYLE.md "a slider re-runs only what it affects").
#include <gtest/gtest.h>

#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "tile_builder.h"

namespace arsurf::segment {
namespace {

using RC = Pipeline::RunCounts;

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto s = scene::makeBuiltin("room?width=160&height=120");
    ASSERT_TRUE(s.ok()) << s.error().message;
    cloud_ = std::make_shared<const core::Cloud>(std::move(s->cloud));
    auto b = std::make_unique<testing::TileBuilder>(4);
    builder_ = b.get();
    pipeline_ = std::make_unique<Pipeline>(std::move(b));
    pipeline_->setCloud(cloud_);
    ASSERT_TRUE(pipeline_->update().ok());
  }
  std::shared_ptr<const core::Cloud> cloud_;
  testing::TileBuilder* builder_ = nullptr;
  std::unique_ptr<Pipeline> pipeline_;
};

TEST_F(PipelineTest, FirstUpdateRunsEveryStageOnce) {
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 1, 1, 1}));
  EXPECT_EQ(builder_->builds, 1);
  ASSERT_NE(pipeline_->result(), nullptr);
  EXPECT_EQ(pipeline_->result()->labels.size(), cloud_->size());
}

TEST_F(PipelineTest, EqualParamsRunNothing) {
  auto p = pipeline_->params();
  pipeline_->setParams(p);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 1, 1, 1}));
}

TEST_F(PipelineTest, MuAndAngleRerunGrowingAndLaterOnly) {
  auto p = pipeline_->params();
  p.growing.mu = 0.4f;
  pipeline_->setParams(p);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 2, 2, 2}));
  p.growing.angleDeg = 12.0f;
  pipeline_->setParams(p);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 3, 3, 3}));
  EXPECT_EQ(builder_->builds, 1);
}

TEST_F(PipelineTest, RefinementParamsSkipGrowing) {
  auto p = pipeline_->params();
  p.refine.mergeDistance = 0.02f;
  pipeline_->setParams(p);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 1, 2, 2}));
  p.describe.orientationToleranceDeg = 10.0f;
  pipeline_->setParams(p);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 1, 2, 3}));
}

TEST_F(PipelineTest, VoxelSizeAndNewCloudRerunEverything) {
  auto p = pipeline_->params();
  p.supervoxels.voxelResolution = 0.02f;
  pipeline_->setParams(p);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{2, 2, 2, 2}));
  pipeline_->setCloud(cloud_);
  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{3, 3, 3, 3}));
}

TEST_F(PipelineTest, InvalidParamsAreRefusedAndTheResultStays) {
  const auto before = pipeline_->result();
  auto p = pipeline_->params();
  p.growing.mu = 1.5f;
  pipeline_->setParams(p);
  const core::Status s = pipeline_->update();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("mu"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("[0, 1]"), std::string::npos) << s.error().message;
  EXPECT_EQ(pipeline_->result(), before);
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 1, 1, 1}));
}

TEST_F(PipelineTest, CancelledUpdateKeepsThePreviousResult) {
  const auto before = pipeline_->result();
  auto p = pipeline_->params();
  p.supervoxels.voxelResolution = 0.015f;
  pipeline_->setParams(p);
  core::Progress progress;
  progress.cancel();
  EXPECT_FALSE(pipeline_->update(progress).ok());
  EXPECT_EQ(pipeline_->result(), before);
}

// detectSurfaces hands its result over with takeResult instead of copying it; a caller still holding the shared
// result must keep it whole, and the pipeline must describe again (and only describe) on its next update.
TEST_F(PipelineTest, TakeResultMovesWhenUnsharedAndCopiesWhenShared) {
  const std::vector<std::uint32_t> labels = pipeline_->result()->labels;
  auto shared = pipeline_->result();
  const core::Segmentation copied = pipeline_->takeResult();
  EXPECT_EQ(copied.labels, labels);
  EXPECT_EQ(shared->labels, labels);
  EXPECT_EQ(pipeline_->result(), nullptr);
  shared.reset();

  ASSERT_TRUE(pipeline_->update().ok());
  EXPECT_EQ(pipeline_->runCounts(), (RC{1, 1, 1, 2}));
  const core::Segmentation moved = pipeline_->takeResult();
  EXPECT_EQ(moved.labels, labels);
  EXPECT_TRUE(Pipeline().takeResult().labels.empty());
}

// Found by fuzzing (tests/fuzz/detect_fuzz.cpp): VCCS with its camera transform on an organized cloud holding
// points at z = 0 (missing points written as 0, 0, 0) aborted inside PCL's octree. Those points now get no
// supervoxel, the others are clustered as before, and a cloud with nothing in front of the camera is an error.
TEST(VccsCameraTransform, PointsAtOrBehindTheCameraGetNoSupervoxelAndDoNotAbort) {
  auto room = scene::makeBuiltin("room?width=64&height=48");
  ASSERT_TRUE(room);
  core::Cloud c = room->cloud;
  std::size_t zeroed = 0;
  for (std::size_t i = 0; i < c.size(); i += 7)
    if (c.isValid(i)) c.positions[i] = Eigen::Vector3f::Zero(), ++zeroed;
  ASSERT_GT(zeroed, 0u);
  core::DetectParams vccs;
  vccs.supervoxels.method = core::SupervoxelParams::Method::Vccs;  // camera transform on (organized)
  auto seg = detectSurfaces(c, vccs);
  ASSERT_TRUE(seg) << seg.error().message;
  EXPECT_FALSE(seg->surfaces.empty());
  for (std::size_t i = 0; i < c.size(); i += 7) EXPECT_EQ(seg->labels[i], 0u) << i;
  core::Cloud flat = c;
  for (auto& p : flat.positions) p = Eigen::Vector3f(p.x(), p.y(), 0.0f);
  auto none = detectSurfaces(flat, vccs);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("in front of the camera"), std::string::npos) << none.error().message;
}

}  // namespace
}  // namespace arsurf::segment
