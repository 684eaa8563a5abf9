// A user's edits on a detection of the built-in room (image-tile supervoxels, so the test needs no PCL): labels
// move as each edit says, the other surfaces keep their colours (keys), and the numbers are those of the points.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "arsurf/scene/builtin.h"
#include "arsurf/segment/description.h"
#include "arsurf/segment/edits.h"
#include "arsurf/segment/pipeline.h"
#include "tile_builder.h"

namespace arsurf::segment {
namespace {

using Op = Edit::Op;

class EditsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto s = scene::makeBuiltin("room?width=160&height=120");
    ASSERT_TRUE(s.ok());
    cloud_ = std::make_shared<const core::Cloud>(std::move(s->cloud));
    Pipeline p(std::make_unique<testing::TileBuilder>(4));
    p.setCloud(cloud_);
    ASSERT_TRUE(p.update().ok());
    graph_ = p.snapshot().supervoxels;
    seg_ = *p.result();
    ASSERT_GE(seg_.surfaces.size(), 4u);
  }
  core::Result<core::Segmentation> apply(const Edit& e) {
    return applyEdit(*cloud_, *graph_, seg_, e, core::DescribeParams{});
  }
  std::size_t labelled(const core::Segmentation& s) const {
    return static_cast<std::size_t>(std::count_if(s.labels.begin(), s.labels.end(), [](auto l) { return l != 0; }));
  }
  std::shared_ptr<const core::Cloud> cloud_;
  std::shared_ptr<const SupervoxelGraph> graph_;
  core::Segmentation seg_;
};

// Describing the detector's own labels again from their points gives the detector's numbers: the point-level
// description that edits use is the same description.
TEST_F(EditsTest, DescribingUneditedLabelsReproducesTheDetection) {
  core::Segmentation again = seg_;
  std::vector<LabelledSurface> given;
  for (const auto& s : seg_.surfaces) given.push_back({s.type, s.key, core::SurfaceKind::Unset});
  describeLabelledPoints(*cloud_, *graph_, given, core::DescribeParams{}, again);
  ASSERT_EQ(again.surfaces.size(), seg_.surfaces.size());
  for (std::size_t k = 0; k < seg_.surfaces.size(); ++k) {
    const auto &a = seg_.surfaces[k], &b = again.surfaces[k];
    EXPECT_EQ(b.pointCount, a.pointCount) << k;
    EXPECT_EQ(b.supervoxelCount, a.supervoxelCount) << k;
    EXPECT_LT((b.centroid - a.centroid).norm(), 1e-4f) << k;
    EXPECT_GT(b.normal.dot(a.normal), 0.9999f) << k;
    EXPECT_NEAR(b.area, a.area, 1e-4f * std::max(1.0f, a.area)) << k;
    EXPECT_NEAR(b.curvature, a.curvature, 1e-4f) << k;
    EXPECT_EQ(b.orientation, a.orientation) << k;
    EXPECT_EQ(b.key, a.key) << k;
  }
}

TEST_F(EditsTest, MergeJoinsThePointsAndKeepsTheOthersColours) {
  const auto& a = seg_.surfaces[1];
  const auto& b = seg_.surfaces[3];
  auto r = apply({Op::Merge, {a.id, b.id}, {}, {}});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const core::Segmentation& m = r.value();
  ASSERT_EQ(m.surfaces.size(), seg_.surfaces.size() - 1);
  EXPECT_EQ(labelled(m), labelled(seg_));
  // #2 stays #2 with both point sets; #3 stays #3; #5 becomes #4 with its key (colour) unchanged.
  EXPECT_EQ(m.surfaces[1].pointCount, a.pointCount + b.pointCount);
  EXPECT_EQ(m.surfaces[1].key, a.key);
  EXPECT_EQ(m.surfaces[2].pointCount, seg_.surfaces[2].pointCount);
  EXPECT_EQ(m.surfaces[3].key, seg_.surfaces[4].key);
  for (std::size_t i = 0; i < m.labels.size(); ++i)
    if (seg_.labels[i] == a.id || seg_.labels[i] == b.id) {
      ASSERT_EQ(m.labels[i], 2u);
    }
  const bool bothPlanes = a.type == core::SurfaceType::Plane && b.type == core::SurfaceType::Plane;
  EXPECT_EQ(m.surfaces[1].type == core::SurfaceType::Plane, bothPlanes);
}

TEST_F(EditsTest, DeleteMakesNoiseAndRenumbersTheRest) {
  const auto& d = seg_.surfaces[2];
  auto r = apply({Op::Delete, {d.id}, {}, {}});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->surfaces.size(), seg_.surfaces.size() - 1);
  EXPECT_EQ(labelled(r.value()), labelled(seg_) - d.pointCount);
  for (std::size_t i = 0; i < seg_.labels.size(); ++i)
    if (seg_.labels[i] == d.id) {
      ASSERT_EQ(r->labels[i], 0u);
    }
  EXPECT_EQ(r->surfaces[2].key, seg_.surfaces[3].key);
  EXPECT_EQ(r->surfaces[2].pointCount, seg_.surfaces[3].pointCount);
}

// Splitting the floor by a vertical cut in the image: the selected points become a new surface (new key, appended),
// the two parts hold all the floor's points, and their areas add up to the floor's (an organized surface's area is
// the sum of its pixels' footprints).
TEST_F(EditsTest, SplitMovesTheSelectionToANewSurface) {
  const auto& floor = seg_.surfaces[0];
  std::vector<std::uint32_t> left;
  for (std::uint32_t v = 0; v < cloud_->height; ++v)
    for (std::uint32_t u = 0; u < cloud_->width / 2; ++u) left.push_back(v * cloud_->width + u);
  auto r = apply({Op::Split, {floor.id}, left, {}});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const core::Segmentation& s = r.value();
  ASSERT_EQ(s.surfaces.size(), seg_.surfaces.size() + 1);
  const core::Surface& part = s.surfaces.back();
  std::uint32_t maxKey = 0;
  for (const auto& x : seg_.surfaces) maxKey = std::max(maxKey, x.key);
  EXPECT_EQ(part.key, maxKey + 1);
  EXPECT_EQ(part.pointCount + s.surfaces[0].pointCount, floor.pointCount);
  EXPECT_GT(part.pointCount, 0u);
  EXPECT_NEAR(part.area + s.surfaces[0].area, floor.area, 1e-4f * floor.area);
  EXPECT_GT(part.normal.dot(floor.normal), 0.99f) << "both halves of the floor face up";
}

TEST_F(EditsTest, BadEditsAreErrorsThatSayWhy) {
  const std::uint32_t n = static_cast<std::uint32_t>(seg_.surfaces.size());
  auto noSuch = apply({Op::Delete, {n + 1}, {}, {}});
  ASSERT_FALSE(noSuch.ok());
  EXPECT_NE(noSuch.error().message.find("is not a surface"), std::string::npos) << noSuch.error().message;
  EXPECT_FALSE(apply({Op::Merge, {1}, {}, {}}).ok());
  auto empty = apply({Op::Split, {2}, {}, {}});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("none"), std::string::npos);
  std::vector<std::uint32_t> all(cloud_->size());
  std::iota(all.begin(), all.end(), 0u);
  auto whole = apply({Op::Split, {2}, all, {}});
  ASSERT_FALSE(whole.ok());
  EXPECT_NE(whole.error().message.find("all"), std::string::npos);
}

TEST_F(EditsTest, KindsAndSequencesApplyInOrder) {
  const std::vector<Edit> edits{{Op::SetKind, {1}, {}, core::SurfaceKind::Floor},
                                {Op::Delete, {2}, {}, {}},
                                {Op::Merge, {2, 3}, {}, {}}};
  auto r = applyEdits(*cloud_, *graph_, seg_, edits, core::DescribeParams{});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->surfaces.size(), seg_.surfaces.size() - 2);
  EXPECT_EQ(r->surfaces[0].kind, core::SurfaceKind::Floor) << "a kind survives later edits";
  EXPECT_TRUE(r->surfaces[0].kindByUser);
  EXPECT_EQ(r->surfaces[0].kindConfidence, 1.0f);
  // "As the rules say" hands it back: the kind the description gave it, no longer the user's.
  auto back = applyEdit(*cloud_, *graph_, *r, {Op::SetKind, {1}, {}, core::SurfaceKind::Unset}, {});
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(back->surfaces[0].kindByUser);
  EXPECT_EQ(back->surfaces[0].kind, seg_.surfaces[0].kind);
  EXPECT_EQ(r->surfaces[1].pointCount, seg_.surfaces[2].pointCount + seg_.surfaces[3].pointCount);
  const std::vector<Edit> bad{{Op::Delete, {1}, {}, {}}, {Op::Delete, {99}, {}, {}}};
  auto f = applyEdits(*cloud_, *graph_, seg_, bad, core::DescribeParams{});
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().message.rfind("edit 2:", 0), 0u) << f.error().message;
}

}  // namespace
}  // namespace arsurf::segment
