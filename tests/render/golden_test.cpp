// Golden images of every view of builtin:room (screenshots/golden/render/), drawn off screen through OSMesa with the
// renderer the window uses. Deterministic: seeded scene, default detection, fixed size and camera, no MSAA, no clock.
// The goldens were reviewed by eye when made (they show what their names say); `update-goldens` rewrites them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "arsurf/ar/augment.h"
#include "arsurf/ar/placement.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/io/png.h"
#include "arsurf/nav/display.h"
#include "arsurf/segment/description.h"
#include "arsurf_test/data.h"
#include "arsurf/scene/models.h"
#include "arsurf_test/golden.h"
#include "render_fixture.h"

namespace arsurf::test {
namespace {

render::ViewOptions views(const char* list, float pointSize = 3.0f) {
  auto v = render::parseViews(list);
  EXPECT_TRUE(v.ok());
  v->pointSizePx = pointSize;
  return v.value();
}

// The overlay scene: the room with the product's tower and walker (scene/models.h) and a textured test tower on the
// floor, a path over the floor and its end markers.
render::Scene overlayScene() {
  const RoomFixture& f = room();
  render::Scene s = f.scene;
  auto o = std::make_shared<render::Overlays>();
  auto builtin = [](const char* name) {
    auto m = scene::builtinModel(name);
    EXPECT_TRUE(m.ok());
    return std::make_shared<const core::Model>(std::move(m.value()));
  };
  o->models.push_back({makeTower(), standOnFloor(f.floor, {-0.35f, 0.0f, 1.9f})});
  o->models.push_back({builtin("tower"), standOnFloor(f.floor, {0.55f, 0.0f, 1.55f})});
  o->models.push_back({builtin("walker"), standOnFloor(f.floor, {-0.2f, 0.0f, 1.4f})});
  render::Polyline path;
  const Eigen::Vector3f lift = 0.01f * f.floor.normal;  // 1 cm above the floor
  for (const Eigen::Vector3f& p : {Eigen::Vector3f(-0.2f, 0, 1.4f), Eigen::Vector3f(0.1f, 0, 1.25f),
                                  Eigen::Vector3f(0.3f, 0, 1.5f), Eigen::Vector3f(0.45f, 0, 1.45f)})
    path.points.push_back(standOnFloor(f.floor, p).block<3, 1>(0, 3) + lift);
  o->paths.push_back(path);
  o->markers.push_back({path.points.front(), {80, 220, 120}, 14.0f});
  o->markers.push_back({path.points.back(), {240, 80, 80}, 14.0f});
  s.overlays = o;
  return s;
}

struct GoldenCase {
  const char* name;
  const char* views;
  bool sensorCamera = false;
};

class RoomGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(RoomGolden, MatchesGolden) {
  const GoldenCase& c = GetParam();
  const RoomFixture& f = room();
  const render::Camera camera = c.sensorCamera ? render::Camera::sensorView(*f.scene.cloud) : goldenCamera();
  const core::Image image = renderOffscreen(f.scene, camera, views(c.views, c.sensorCamera ? 1.0f : 3.0f));
  EXPECT_TRUE(matchesGolden(image, "render", c.name));
}

INSTANTIATE_TEST_SUITE_P(Views, RoomGolden,
                         ::testing::Values(GoldenCase{"room_cloud", "cloud"},
                                           GoldenCase{"room_sensor_view", "cloud", true},
                                           GoldenCase{"room_supervoxels", "supervoxels"},
                                           GoldenCase{"room_labels", "labels"},
                                           GoldenCase{"room_curvature", "curvature"},
                                           GoldenCase{"room_outlines_normals_frames", "labels,outlines,normals,frames"}),
                         [](const auto& test) { return std::string(test.param.name); });

// builtin:clutter's labels from the sensor's view (issue "Detector v2"): the table one plane, each book's top, the
// box's and the plate's their own planes, the bowl and the can their own curved surfaces.
TEST(ClutterGolden, LabelsMatchGolden) {
  auto built = scene::makeBuiltin("clutter");
  ASSERT_TRUE(built.ok()) << built.error().message;
  render::Scene s;
  auto cloud = std::make_shared<const core::Cloud>(std::move(built->cloud));
  segment::Pipeline pipeline;
  pipeline.setCloud(cloud);
  ASSERT_TRUE(pipeline.update().ok());
  s.cloud = cloud;
  s.supervoxels = pipeline.snapshot().supervoxels;
  s.segmentation = pipeline.snapshot().result;
  const core::Image image = renderOffscreen(s, render::Camera::sensorView(*cloud), views("labels", 1.0f));
  EXPECT_TRUE(matchesGolden(image, "render", "clutter_labels"));
}

TEST(RoomGolden, OverlaysMatchGolden) {
  const core::Image image = renderOffscreen(overlayScene(), goldenCamera(), views("labels"));
  EXPECT_TRUE(matchesGolden(image, "render", "room_overlays"));
}

// Navigation on the built-in room: the walkable ground tinted, a tower put in the way of the enemies' path and the
// path re-planned around it by D* Lite and pulled straight, from the sensor's view in the room's colours. Looked at: the tiles cover the
// floor (and the tops of the table, box and cylinder, not joined to it), clear of the walls and furniture by the
// walker's radius; the path runs from the right front around the tower to behind the cylinder.
TEST(RoomGolden, NavigationMatchesGolden) {
  const RoomFixture& f = room();
  auto map = nav::buildNavMap(*f.scene.cloud, f.scene.segmentation.get(), nav::NavParams{});
  ASSERT_TRUE(map.ok()) << map.error().message;
  const auto s = map->nearestNode({0.88f, 0.578f, 2.03f}, 0.1f), t = map->nearestNode({-0.89f, -0.015f, 3.10f}, 0.1f);
  ASSERT_TRUE(s && t);
  nav::DStarLite planner(map->graph, *s, *t);
  const auto before = planner.plan();
  ASSERT_TRUE(before.has_value());
  const nav::Obstacle tower{{0.135f, 0.544f, 2.077f}, 0.12f};  // a node of the first path, 1/3 of the way
  std::vector<std::uint8_t> blocked(map->graph.nodes(), 0);
  for (std::uint32_t n : nav::nodesBlockedBy(map.value(), tower)) blocked[n] = 1, planner.setBlocked(n, true);
  const auto after = planner.plan();
  ASSERT_TRUE(after.has_value());
  EXPECT_GT(after->lengthM, before->lengthM) << "the way around is longer";

  render::Scene scene = f.scene;
  auto o = std::make_shared<render::Overlays>();
  o->models.push_back({std::make_shared<const core::Model>(nav::walkableTiles(map.value(), blocked)),
                       Eigen::Matrix4f::Identity()});
  auto model = std::make_shared<const core::Model>(scene::builtinModel("tower").value());
  o->models.push_back({model, nav::obstaclePose(*model, tower, map->up.direction)});
  o->paths.push_back({nav::pathPoints(map.value(), nav::smoothPath(map.value(), *after, blocked)), {255, 196, 36}, 5.0f});
  o->markers.push_back({map->graph.position[*s], {80, 220, 255}, 16.0f});
  o->markers.push_back({map->graph.position[*t], {255, 90, 60}, 16.0f});
  scene.overlays = o;
  render::ViewOptions v = views("cloud", 1.0f);
  v.legend = false;
  const core::Image image = renderOffscreen(scene, render::Camera::sensorView(*scene.cloud), v, 640, 480);
  EXPECT_TRUE(matchesGolden(image, "render", "room_navigation"));
}

// The comparison can fail: a different μ (other surfaces, so other colours) and a camera moved by 2° each exceed
// the budget against the labels golden by far.
TEST(RoomGolden, DeliberateChangesFailTheComparison) {
  if (const char* u = std::getenv("ARSURF_UPDATE_GOLDENS"); u && std::string(u) == "1")
    GTEST_SKIP() << "updating goldens";
  const auto golden = io::readPng(goldenPath("render", "room_labels"));
  ASSERT_TRUE(golden.ok()) << "run the golden tests once with update-goldens first";
  const GoldenTolerance tol;

  const core::Image otherMu = renderOffscreen(room(0.5f).scene, goldenCamera(), views("labels"));
  const ImageDiff muDiff = compareImages(otherMu, golden.value(), tol.channel);
  EXPECT_GT(muDiff.share(), 10 * tol.failingShare) << "μ = 0.5 should change the labels picture";

  render::Camera moved = goldenCamera();
  moved.orbit(2.0f * 3.14159265f / 180.0f, 0.0f);
  const core::Image otherCamera = renderOffscreen(room().scene, moved, views("labels"));
  const ImageDiff camDiff = compareImages(otherCamera, golden.value(), tol.channel);
  EXPECT_GT(camDiff.share(), 10 * tol.failingShare) << "a 2° orbit should move the picture";
  std::printf("failing pixels against room_labels: mu 0.5 %.1f %%, camera orbited 2 deg %.1f %%\n",
              100.0 * muDiff.share(), 100.0 * camDiff.share());

  core::Image cropped(golden->width - 1, golden->height);
  EXPECT_TRUE(compareImages(cropped, golden.value(), tol.channel).sizeMismatch);
  EXPECT_FALSE(matchesGolden(cropped, "render", "room_labels")) << "a size mismatch fails at once";
}

TEST(RoomGolden, MissingGoldenFailsAndWritesTheActualImage) {
  if (const char* u = std::getenv("ARSURF_UPDATE_GOLDENS"); u && std::string(u) == "1")
    GTEST_SKIP() << "updating goldens";
  core::Image img(8, 8);
  EXPECT_FALSE(matchesGolden(img, "render", "no_such_golden"));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(ARSURF_BINARY_DIR) / "golden-failures" / "render" /
                                      "no_such_golden.actual.png"));
}

// A real Kinect frame (mOSD learn0, ../shared/data): the product's tower placed on the table in front of the boxes
// (RANSAC fit on the table's points), the table's points under it recoloured by reprojection, drawn from the
// sensor's view with the model depth-tested against the real points. Looked at: the tower stands upright on the
// table, to the right of the cereal boxes.
TEST(DataGolden, PlacedModelOnARealTableMatchesGolden) {
  ARSURF_REQUIRE_DATA(frame, "organized/mosd/learn0.pcd");
  auto loaded = io::readCloud(frame);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto cloud = std::make_shared<const core::Cloud>(std::move(loaded.value()));
  auto seg = segment::detectSurfaces(*cloud, core::DetectParams{});
  ASSERT_TRUE(seg.ok());
  const std::uint32_t table = ar::largestHorizontalSurface(seg.value(), seg.value().up);
  ASSERT_EQ(table, 1u) << "the table is the largest plane facing up";
  auto placed = ar::placeOnSurface(*cloud, seg.value(), table, Eigen::Vector3f(0.15f, 0.203f, 0.75f),
                                   Eigen::Vector3f::Zero());
  ASSERT_TRUE(placed.ok()) << placed.error().message;
  auto tower = scene::builtinModel("tower");
  ASSERT_TRUE(tower.ok());
  const Eigen::Matrix4f pose = ar::modelPose(tower.value(), placed.value(), 0.12f, 20.0f);
  auto painted = std::make_shared<const core::Cloud>(ar::reproject(*cloud, ar::sampleModel(*tower, pose), 0.02f));
  auto overlays = std::make_shared<render::Overlays>();
  overlays->models.push_back({std::make_shared<const core::Model>(std::move(tower.value())), pose});
  render::ViewOptions v;
  v.color = render::ColorMode::Rgb;
  v.legend = false;
  v.pointSizePx = 1.0f;
  const core::Image img = renderOffscreen({painted, nullptr, nullptr, overlays}, render::Camera::sensorView(*cloud), v,
                                          static_cast<int>(cloud->width), static_cast<int>(cloud->height));
  EXPECT_TRUE(matchesGolden(img, "data", "learn0_tower_reprojected"));
}

}  // namespace
}  // namespace arsurf::test
