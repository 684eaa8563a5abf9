// The renderer's behaviour in a real (off-screen) GL context: what it uploads and when, what it draws where, and
// its errors.
#include <gtest/gtest.h>

#include "render_fixture.h"

namespace arsurf::test {
namespace {

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static auto ctx = render::HeadlessContext::create(64, 64);
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    ctx.value()->makeCurrent();
    auto r = render::Renderer::create(render::HeadlessContext::procLoader());
    ASSERT_TRUE(r.ok()) << r.error().message;
    renderer = std::move(r.value());
    std::printf("GL_RENDERER: %s\n", renderer->glRenderer().c_str());
  }
  core::Status draw(const render::ViewOptions& v = {}, int w = 160, int h = 120) {
    return renderer->draw(goldenCamera(), v, w, h);
  }
  std::unique_ptr<render::Renderer> renderer;
};

// Buffers are uploaded once and again only when their snapshot changes: the second frame, a view change, a moved
// camera and a size change upload nothing; a new segmentation re-uploads the labels but not the points.
TEST_F(RendererTest, UploadsOnlyWhatChanged) {
  const RoomFixture& f = room();
  renderer->setScene(f.scene);
  ASSERT_TRUE(draw().ok());
  const auto first = renderer->uploads();
  EXPECT_EQ(first.positions, 1);
  EXPECT_EQ(first.labels, 1);
  EXPECT_EQ(first.supervoxels, 1);
  EXPECT_GT(first.bytes, f.scene.cloud->validCount() * sizeof(Eigen::Vector3f));

  ASSERT_TRUE(draw().ok());
  render::ViewOptions curvature;
  curvature.color = render::ColorMode::Curvature;
  curvature.pointSizePx = 5.0f;
  curvature.curvatureMaxPerM = 3.0f;
  ASSERT_TRUE(draw(curvature).ok());
  ASSERT_TRUE(renderer->draw(render::Camera::sensorView(*f.scene.cloud), {}, 200, 150).ok());
  renderer->setScene(f.scene);  // the same snapshots again
  ASSERT_TRUE(draw().ok());
  EXPECT_EQ(renderer->uploads(), first);

  render::Scene relabelled = f.scene;
  relabelled.segmentation = room(0.5f).scene.segmentation;
  relabelled.supervoxels = room(0.5f).scene.supervoxels;
  renderer->setScene(relabelled);
  ASSERT_TRUE(draw().ok());
  const auto after = renderer->uploads();
  EXPECT_EQ(after.positions, first.positions);
  EXPECT_EQ(after.labels, first.labels + 1);
  EXPECT_EQ(after.supervoxels, first.supervoxels + 1);
}

// A layer's geometry is computed and uploaded the first time it is shown, then reused.
TEST_F(RendererTest, LayersUploadOnFirstUse) {
  renderer->setScene(room().scene);
  ASSERT_TRUE(draw().ok());
  EXPECT_EQ(renderer->uploads().layers, 0);
  auto v = render::parseViews("labels,outlines,normals,frames,graph");
  ASSERT_TRUE(v.ok());
  ASSERT_TRUE(draw(v.value()).ok());
  // outline points, plane polygons, frames, centroids, adjacency, normals
  EXPECT_EQ(renderer->uploads().layers, 6);
  ASSERT_TRUE(draw(v.value()).ok());
  EXPECT_EQ(renderer->uploads().layers, 6);
  v->normalLengthM = 0.1f;  // a new length recomputes the normal lines alone
  ASSERT_TRUE(draw(v.value()).ok());
  EXPECT_EQ(renderer->uploads().layers, 7);
}

// Points land where the camera puts them: in the sensor's view each pixel shows the colour of the point the sensor
// saw there (the built-in room has colours), and a pixel the sensor saw nothing at shows the background.
TEST_F(RendererTest, SensorViewShowsEachPointAtItsPixel) {
  const RoomFixture& f = room();
  const core::Cloud& cloud = *f.scene.cloud;
  renderer->setScene({f.scene.cloud, nullptr, nullptr, nullptr});
  render::ViewOptions v;
  v.color = render::ColorMode::Rgb;
  v.pointSizePx = 1.0f;
  v.legend = false;
  ASSERT_TRUE(renderer->draw(render::Camera::sensorView(cloud), v, static_cast<int>(cloud.width),
                             static_cast<int>(cloud.height)).ok());
  const core::Image img = renderer->readPixels();
  ASSERT_EQ(img.width, cloud.width);
  std::size_t checked = 0, exact = 0, background = 0, missing = 0;
  for (std::uint32_t y = 0; y < cloud.height; y += 7)
    for (std::uint32_t x = 0; x < cloud.width; x += 7) {
      const std::size_t i = std::size_t(y) * cloud.width + x;
      const std::uint8_t* p = img.pixel(x, y);
      if (!cloud.isValid(i)) {
        ++missing;
        // a missing pixel may be covered by a neighbour's point; when not, it shows the background
        background += p[0] == v.background.r && p[1] == v.background.g && p[2] == v.background.b;
        continue;
      }
      ++checked;
      const core::Rgb c = cloud.colors[i];
      exact += std::abs(p[0] - c.r) <= 2 && std::abs(p[1] - c.g) <= 2 && std::abs(p[2] - c.b) <= 2;
    }
  ASSERT_GT(checked, 5000u);
  // Pixel centres sit exactly on the projected points, so rasterization rounding may shift a few to a neighbour.
  EXPECT_GT(static_cast<double>(exact) / static_cast<double>(checked), 0.97);
  if (missing > 0) {
    EXPECT_GT(background, 0u);
  }
}

TEST_F(RendererTest, HighlightBrightensOneSurfaceAndDimsTheRest) {
  const RoomFixture& f = room();
  renderer->setScene(f.scene);
  render::ViewOptions v;
  v.legend = false;
  ASSERT_TRUE(draw(v).ok());
  const core::Image plain = renderer->readPixels();
  v.highlight = {1};  // the largest surface, the floor
  ASSERT_TRUE(draw(v).ok());
  const core::Image lit = renderer->readPixels();
  double sumPlain = 0, sumLit = 0;
  for (std::size_t i = 0; i < plain.rgba.size(); i += 4) {
    sumPlain += plain.rgba[i] + plain.rgba[i + 1] + plain.rgba[i + 2];
    sumLit += lit.rgba[i] + lit.rgba[i + 1] + lit.rgba[i + 2];
  }
  EXPECT_NE(plain, lit);
  EXPECT_LT(sumLit, sumPlain);  // most of the picture is other surfaces, dimmed
}

// The level of detail draws a sample of the points, enlarged, and uploads its index list once per size.
TEST_F(RendererTest, LevelOfDetailDrawsASampleOfThePoints) {
  renderer->setScene({room().scene.cloud, nullptr, nullptr, nullptr});
  render::ViewOptions v;
  v.color = render::ColorMode::Rgb;
  v.legend = false;
  v.pointSizePx = 1.0f;
  auto covered = [&](std::uint32_t maxPoints) {
    v.maxPoints = maxPoints;
    EXPECT_TRUE(draw(v, 320, 240).ok());
    const core::Image img = renderer->readPixels();
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
      n += img.rgba[i] != v.background.r || img.rgba[i + 1] != v.background.g || img.rgba[i + 2] != v.background.b;
    return n;
  };
  const std::size_t all = covered(0);
  const auto before = renderer->uploads().bytes;
  const std::size_t few = covered(2000);  // 2000 points of 305k, each at most 2 px across
  EXPECT_EQ(renderer->uploads().bytes, before + 2000 * sizeof(std::uint32_t));
  EXPECT_LT(few, 2000u * 4u + 1u);
  EXPECT_GT(few, 1000u);
  EXPECT_GT(all, 5 * few) << "the whole cloud covers most of the picture, the sample a few pixels per point";
  (void)covered(2000);
  EXPECT_EQ(renderer->uploads().bytes, before + 2000 * sizeof(std::uint32_t)) << "the sample is reused";
}

TEST_F(RendererTest, EmptySceneDrawsTheBackground) {
  render::ViewOptions v;
  v.background = {10, 200, 30};
  ASSERT_TRUE(draw(v, 320, 160).ok());
  const core::Image img = renderer->readPixels();
  ASSERT_EQ(img.width, 320u);
  ASSERT_EQ(img.height, 160u);
  const std::uint8_t* p = img.pixel(319, 159);  // the bottom-right corner: the legend is top-left
  EXPECT_EQ(p[0], 10);
  EXPECT_EQ(p[1], 200);
  EXPECT_EQ(p[2], 30);
}

TEST_F(RendererTest, BadSizeIsAnErrorThatNamesIt) {
  const auto s = draw({}, 0, 100);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("0x100"), std::string::npos) << s.error().message;
  const auto huge = draw({}, 1 << 20, 10);
  ASSERT_FALSE(huge.ok());
  EXPECT_TRUE(draw({}, 16, 16).ok()) << "the renderer stays usable after a refused size";
}

// Indices past the end of a model's vertices are dropped rather than read out of bounds.
TEST_F(RendererTest, ModelWithOutOfRangeIndicesDrawsTheValidTriangles) {
  auto model = std::make_shared<core::Model>();
  core::MeshPart part;
  part.positions = {{-0.2f, -0.2f, 1.0f}, {0.2f, -0.2f, 1.0f}, {0.0f, 0.2f, 1.0f}};
  part.indices = {0, 1, 2, 0, 1, 99};
  model->parts.push_back(part);
  auto overlays = std::make_shared<render::Overlays>();
  overlays->models.push_back({model, Eigen::Matrix4f::Identity()});
  renderer->setScene({nullptr, nullptr, nullptr, overlays});
  render::ViewOptions v;
  v.legend = false;
  ASSERT_TRUE(renderer->draw(render::Camera({0, 0, 0}, {0, 0, 1}, {0, -1, 0}, 60.0f), v, 64, 64).ok());
  const core::Image img = renderer->readPixels();
  const std::uint8_t* centre = img.pixel(32, 32);
  EXPECT_GT(centre[0], 100) << "the valid triangle covers the centre in the default white material";
  EXPECT_EQ(renderer->uploads().models, 1);
}

}  // namespace
}  // namespace arsurf::test
