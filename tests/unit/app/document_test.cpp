// The viewer's document without a window, ImGui or GL: opening and detecting a scene, editing it with undo and
// redo, refusing parameters, standing models on surfaces (the demo's tower and walker), a new cloud dropping what
// belonged to the old one, the recent files, and exports. The truth is builtin:room's own labels (the cloud's
// per-point ground truth) and the files written.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <algorithm>
#include <filesystem>
#include <map>

#include "arsurf/io/gltf.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/scene/models.h"
#include "arsurf_test/data.h"
#include "viewer/document.h"

namespace arsurf::app {
namespace {

namespace fs = std::filesystem;

constexpr double kWait = 120.0;  // seconds: far beyond what a detection of builtin:room takes

DetectRequest request(const std::string& input) {
  DetectRequest r;
  r.input = input;
  return r;
}

// The ground-truth surface most of surface `id`'s points belong to, by name.
std::string truthOf(const Document& doc, std::uint32_t id, const scene::BuiltinScene& truth) {
  const core::Cloud& cloud = *doc.scene().cloud;
  const core::Segmentation& seg = *doc.scene().segmentation;
  std::map<std::uint32_t, std::size_t> votes;
  for (std::size_t i = 0; i < seg.labels.size(); ++i)
    if (seg.labels[i] == id) ++votes[cloud.labels[i]];
  const auto best = std::max_element(votes.begin(), votes.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  if (best == votes.end()) return "";
  for (const auto& s : truth.surfaces)
    if (s.label == best->first) return s.name;
  return "";
}

// The point nearest the centroid of the detected surface that is mostly the truth's `name` (a point well inside
// it, not on an edge where another surface may have taken it).
std::optional<std::uint32_t> pointOf(const Document& doc, const std::string& name, const scene::BuiltinScene& truth) {
  const core::Segmentation& seg = *doc.scene().segmentation;
  const core::Cloud& cloud = *doc.scene().cloud;
  for (const core::Surface& s : seg.surfaces) {
    if (truthOf(doc, s.id, truth) != name) continue;
    std::optional<std::uint32_t> best;
    float bestDistance = 0.0f;
    for (std::uint32_t i = 0; i < cloud.size(); ++i) {
      if (seg.labels[i] != s.id) continue;
      const float d = (cloud.positions[i] - s.centroid).squaredNorm();
      if (!best || d < bestDistance) best = i, bestDistance = d;
    }
    return best;
  }
  return std::nullopt;
}

class DocumentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto t = scene::makeBuiltin("room");
    ASSERT_TRUE(t) << t.error().message;
    truth = std::move(t.value());
    doc.open("builtin:room");
    ASSERT_TRUE(doc.settle(kWait));
    ASSERT_TRUE(doc.hasScene()) << doc.message();
  }
  scene::BuiltinScene truth;
  Document doc{request("builtin:room"), ""};
};

TEST_F(DocumentTest, OpensAndDetectsASceneWithoutAWindow) {
  EXPECT_EQ(doc.shown().request.input, "builtin:room");
  EXPECT_EQ(doc.cloudVersion(), 1u);
  EXPECT_GT(doc.sceneVersion(), 0u) << "the view must learn that there is a scene to draw";
  ASSERT_TRUE(doc.scene().segmentation);
  EXPECT_GE(doc.scene().segmentation->surfaces.size(), 6u) << "floor, two walls, table, box, cylinder, ball";
  EXPECT_EQ(doc.shown().runs.supervoxels, 1);
  EXPECT_TRUE(doc.message().empty()) << doc.message();
}

TEST_F(DocumentTest, AnEditEntersTheHistoryAndUndoAndRedoStepThroughIt) {
  const std::size_t before = doc.scene().segmentation->surfaces.size();
  ASSERT_TRUE(doc.edit({segment::Edit::Op::Merge, {1, 2}, {}, {}}));
  EXPECT_EQ(doc.scene().segmentation->surfaces.size(), before - 1);
  EXPECT_TRUE(doc.history().canUndo());
  ASSERT_TRUE(doc.stepHistory(false));
  EXPECT_EQ(doc.scene().segmentation->surfaces.size(), before);
  ASSERT_TRUE(doc.stepHistory(true));
  EXPECT_EQ(doc.scene().segmentation->surfaces.size(), before - 1);
  EXPECT_FALSE(doc.stepHistory(true)) << "nothing more to redo";

  const auto edits = doc.history().current().edits.size();
  EXPECT_FALSE(doc.edit({segment::Edit::Op::Delete, {999}, {}, {}})) << "no surface #999";
  EXPECT_TRUE(doc.messageIsError());
  EXPECT_EQ(doc.history().current().edits.size(), edits) << "a refused edit does not enter the history";
}

TEST_F(DocumentTest, ParametersOutOfRangeAreRefusedByName) {
  core::DetectParams p = doc.wanted().params;
  p.growing.mu = 2.0f;
  const auto st = doc.setParams(p);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("mu"), std::string::npos) << st.error().message;
  EXPECT_FLOAT_EQ(doc.wanted().params.growing.mu, core::DetectParams{}.growing.mu) << "nothing asked";

  p.growing.mu = 0.3f;  // a growing parameter: the supervoxels are not built again
  ASSERT_TRUE(doc.setParams(p));
  ASSERT_TRUE(doc.settle(kWait));
  EXPECT_EQ(doc.shown().runs.supervoxels, 1);
  EXPECT_EQ(doc.shown().runs.growing, 2);
  EXPECT_TRUE(doc.history().canUndo()) << "a parameter change is a history step";
}

TEST_F(DocumentTest, SelectionTogglesWithAddAndClearsWithAPlainClickOnNothing) {
  doc.select(3, false);
  doc.select(5, true);
  EXPECT_EQ(doc.selection(), (std::vector<std::uint32_t>{3, 5}));
  doc.select(3, true);
  EXPECT_EQ(doc.selection(), (std::vector<std::uint32_t>{5}));
  doc.select(0, false);
  EXPECT_TRUE(doc.selection().empty());
}

TEST_F(DocumentTest, AModelPlacedOnTheFloorStandsOnItAndANewCloudDropsIt) {
  const auto floorPoint = pointOf(doc, "floor", truth);
  ASSERT_TRUE(floorPoint);
  const Eigen::Vector3f eye = Eigen::Vector3f::Zero();  // the sensor's position: the cloud is in its frame
  doc.placeAt(floorPoint, eye, false);
  ASSERT_TRUE(doc.settle(kWait));
  ASSERT_EQ(doc.placed().size(), 1u) << doc.message();
  const PlacedModel& p = doc.placed()[0];
  EXPECT_EQ(p.name, "builtin:tower");
  EXPECT_EQ(truthOf(doc, p.surface, truth), "floor");
  // The floor's truth normal faces the sensor, as up does in this scene.
  Eigen::Vector3f floorNormal = Eigen::Vector3f::Zero();
  for (const auto& s : truth.surfaces)
    if (s.name == "floor") floorNormal = s.normal;
  EXPECT_GT(p.placement.normal.dot(floorNormal), std::cos(3.0f * 3.14159265f / 180.0f)) << "within 3 degrees";
  ASSERT_TRUE(doc.scene().overlays);
  EXPECT_EQ(doc.scene().overlays->models.size(), 1u) << "the model is drawn";

  ASSERT_TRUE(doc.edit({segment::Edit::Op::Delete, {doc.scene().segmentation->surfaces.back().id}, {}, {}}));
  doc.open("builtin:twins");
  ASSERT_TRUE(doc.settle(kWait));
  EXPECT_EQ(doc.shown().request.input, "builtin:twins");
  EXPECT_EQ(doc.cloudVersion(), 2u);
  EXPECT_TRUE(doc.placed().empty()) << "the models stood on the old cloud";
  EXPECT_TRUE(doc.history().current().edits.empty()) << "so did its edits";
  EXPECT_FALSE(doc.history().canUndo());
}

TEST_F(DocumentTest, ClickingOffEverySurfaceSaysSoAndPlacesNothing) {
  doc.placeAt(std::nullopt, Eigen::Vector3f::Zero(), false);
  EXPECT_TRUE(doc.placed().empty());
  EXPECT_TRUE(doc.messageIsError());
  EXPECT_NE(doc.message().find("click on a surface"), std::string::npos) << doc.message();
}

TEST_F(DocumentTest, TheDemoStandsTheTowerOnTheTableAndTheWalkerOnTheFloor) {
  const core::Cloud& cloud = *doc.scene().cloud;
  const Eigen::Vector3f target = cloud.positions[cloud.width * (cloud.height / 2) + cloud.width / 2];
  doc.placeDemo(Eigen::Vector3f::Zero(), target);
  ASSERT_EQ(doc.placed().size(), 2u);
  EXPECT_EQ(doc.placed()[0].name, "builtin:tower");
  EXPECT_EQ(truthOf(doc, doc.placed()[0].surface, truth), "table-top");
  EXPECT_EQ(doc.placed()[1].name, "builtin:walker");
  EXPECT_EQ(truthOf(doc, doc.placed()[1].surface, truth), "floor");
}

TEST_F(DocumentTest, RemembersTheFilesItOpenedAcrossSessions) {
  const fs::path dir = test::scratchDir("document-recent");
  const fs::path file = dir / "room.pcd";
  ASSERT_TRUE(doc.exportTo(file.string(), false)) << doc.message();
  EXPECT_TRUE(doc.recent().empty()) << "built-in scenes are not files to remember";
  {
    Document mine(request(file.string()), (dir / "config").string());
    mine.open(file.string());
    ASSERT_TRUE(mine.settle(kWait));
    ASSERT_TRUE(mine.hasScene()) << mine.message();
    ASSERT_EQ(mine.recent().size(), 1u);
    EXPECT_EQ(mine.recent()[0], file.string());
  }
  Document again(request("builtin:room"), (dir / "config").string());
  ASSERT_EQ(again.recent().size(), 1u) << "read back from the configuration folder";
  EXPECT_EQ(again.recent()[0], file.string());
}

TEST_F(DocumentTest, ExportsWriteTheShownSceneAndAnUnknownFormatIsRefused) {
  const fs::path dir = test::scratchDir("document-export");
  const std::string stem = (dir / "room").string();
  const core::Cloud& cloud = *doc.scene().cloud;
  doc.placeDemo(Eigen::Vector3f::Zero(), cloud.positions[cloud.width * (cloud.height / 2) + cloud.width / 2]);
  ASSERT_EQ(doc.placed().size(), 2u);
  for (const char* format : {"ply", "pcd", "json", "glb"}) {
    ASSERT_TRUE(doc.exportTo(stem + "." + format, false)) << doc.message();
    EXPECT_TRUE(fs::is_regular_file(stem + "." + format)) << format;
    EXPECT_EQ(doc.message(), "wrote " + stem + "." + format);
  }
  // The AR scene holds the placed models: the tower's and the walker's parts, read back.
  const auto back = io::readGltf(stem + ".glb");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->parts.size(), scene::builtinModel("tower")->parts.size() + scene::builtinModel("walker")->parts.size());
  EXPECT_FALSE(doc.exportTo(stem + ".obj", false));
  EXPECT_FALSE(fs::exists(stem + ".obj"));
  EXPECT_TRUE(doc.messageIsError());
}

// An export never replaces a file without leave: the viewer asks, and only then writes with `overwrite`. The file
// refused is left as it was, byte for byte.
TEST_F(DocumentTest, AnExportReplacesAFileOnlyWhenAllowed) {
  const fs::path dir = test::scratchDir("document-overwrite");
  auto readAll = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  for (const char* name : {"mine.ply", "mine.png"}) {
    const std::string file = (dir / name).string();
    std::ofstream(file) << "the user's own file";
    const core::Status refused = std::string(name) == "mine.png"
                                     ? doc.exportPicture(file, core::Image(4, 4), false)
                                     : doc.exportTo(file, false);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message.rfind(Document::kExists, 0), 0u) << refused.error().message;
    EXPECT_EQ(readAll(file), "the user's own file");
    const core::Status replaced = std::string(name) == "mine.png" ? doc.exportPicture(file, core::Image(4, 4), true)
                                                                   : doc.exportTo(file, true);
    ASSERT_TRUE(replaced) << doc.message();
    EXPECT_NE(readAll(file), "the user's own file");
  }
}

}  // namespace
}  // namespace arsurf::app
