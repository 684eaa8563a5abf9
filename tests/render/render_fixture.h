// Shared by the render tests: the built-in room detected once per μ, the goldens' camera, a model made in code, and
// an off-screen render through the same Renderer the window uses.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <memory>

#include "arsurf/core/mesh.h"
#include "arsurf/render/headless_context.h"
#include "arsurf/render/renderer.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf::test {

struct RoomFixture {
  render::Scene scene;  // cloud, supervoxels, segmentation
  scene::GroundTruthSurface floor;
};

// builtin:room (seed 1, the default scene) detected with the default parameters but μ; cached per μ.
inline const RoomFixture& room(float mu = core::GrowingParams{}.mu) {
  static std::map<float, RoomFixture> cache;
  auto it = cache.find(mu);
  if (it != cache.end()) return it->second;
  auto built = scene::makeBuiltin("room");
  EXPECT_TRUE(built.ok());
  RoomFixture f;
  for (const auto& s : built->surfaces)
    if (s.name == "floor") f.floor = s;
  auto cloud = std::make_shared<const core::Cloud>(std::move(built->cloud));
  segment::Pipeline pipeline;
  pipeline.setCloud(cloud);
  core::DetectParams params;
  params.growing.mu = mu;
  pipeline.setParams(params);
  EXPECT_TRUE(pipeline.update().ok());
  f.scene.cloud = cloud;
  f.scene.supervoxels = pipeline.snapshot().supervoxels;
  f.scene.segmentation = pipeline.snapshot().result;
  return cache.emplace(mu, std::move(f)).first->second;
}

// The goldens' camera: a little right of and above the sensor, looking into the room, so depth and occlusion show.
inline render::Camera goldenCamera() {
  return render::Camera({0.45f, -0.2f, 0.0f}, {0.0f, 0.2f, 2.6f}, {0.0f, -1.0f, 0.0f}, 55.0f);
}
inline constexpr int kGoldenWidth = 640, kGoldenHeight = 480;

// A small tower made in code: a textured square shaft (an 8×8 checker texture, with normals) and a pyramid roof
// (no normals: shaded flat) in red, 0.18 m wide and 0.45 m tall, its base centred on the origin, +Y up.
inline std::shared_ptr<const core::Model> makeTower() {
  auto m = std::make_shared<core::Model>();
  m->name = "test-tower";
  core::Image checker(64, 64);
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      std::uint8_t* p = checker.pixel(x, y);
      const bool light = (x / 8 + y / 8) % 2 == 0;
      p[0] = light ? 235 : 60, p[1] = light ? 225 : 70, p[2] = light ? 200 : 90, p[3] = 255;
    }
  m->textures.push_back(checker);
  m->materials.push_back({Eigen::Vector4f(1, 1, 1, 1), 0, false});
  m->materials.push_back({Eigen::Vector4f(0.85f, 0.15f, 0.12f, 1), -1, false});
  core::MeshPart shaft;
  const float h = 0.09f, top = 0.33f;
  const Eigen::Vector3f n[4] = {{0, 0, 1}, {1, 0, 0}, {0, 0, -1}, {-1, 0, 0}};
  const Eigen::Vector3f c[5] = {{-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}, {-h, 0, h}};
  for (int side = 0; side < 4; ++side) {
    const auto base = static_cast<std::uint32_t>(shaft.positions.size());
    const Eigen::Vector3f a = c[side], b = c[side + 1];
    shaft.positions.insert(shaft.positions.end(), {a, b, b + Eigen::Vector3f(0, top, 0), a + Eigen::Vector3f(0, top, 0)});
    for (int k = 0; k < 4; ++k) shaft.normals.push_back(n[side]);
    shaft.uvs.insert(shaft.uvs.end(), {{0, 1}, {1, 1}, {1, 0}, {0, 0}});
    shaft.indices.insert(shaft.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  shaft.material = 0;
  m->parts.push_back(shaft);
  core::MeshPart roof;
  roof.positions = {{-h * 1.3f, top, h * 1.3f}, {h * 1.3f, top, h * 1.3f}, {h * 1.3f, top, -h * 1.3f},
                    {-h * 1.3f, top, -h * 1.3f}, {0, 0.45f, 0}};
  roof.indices = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  roof.material = 1;
  m->parts.push_back(roof);
  return m;
}

// The pose that stands a +Y-up model on the floor plane at `at` (projected onto the plane).
inline Eigen::Matrix4f standOnFloor(const scene::GroundTruthSurface& floor, const Eigen::Vector3f& at) {
  const Eigen::Vector3f y = floor.normal.normalized();
  const Eigen::Vector3f onPlane = at - (y.dot(at) + floor.d) * y;
  const Eigen::Vector3f x = y.unitOrthogonal();
  const Eigen::Vector3f z = x.cross(y);
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  pose.block<3, 1>(0, 0) = x;
  pose.block<3, 1>(0, 1) = y;
  pose.block<3, 1>(0, 2) = z;
  pose.block<3, 1>(0, 3) = onPlane;
  return pose;
}

// One off-screen context for the whole test program; a fresh renderer per picture.
inline core::Image renderOffscreen(const render::Scene& scene, const render::Camera& camera,
                                   const render::ViewOptions& view, int w = kGoldenWidth, int h = kGoldenHeight) {
  static auto context = render::HeadlessContext::create(64, 64);
  EXPECT_TRUE(context.ok()) << (context.ok() ? "" : context.error().message);
  if (!context.ok()) return {};
  context.value()->makeCurrent();
  auto renderer = render::Renderer::create(render::HeadlessContext::procLoader());
  EXPECT_TRUE(renderer.ok()) << (renderer.ok() ? "" : renderer.error().message);
  if (!renderer.ok()) return {};
  static const bool logged = [&] {  // which GL drew the goldens, in the test log
    std::printf("GL_RENDERER: %s\n", renderer.value()->glRenderer().c_str());
    return true;
  }();
  (void)logged;
  renderer.value()->setScene(scene);
  const auto status = renderer.value()->draw(camera, view, w, h);
  EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
  return renderer.value()->readPixels();
}

}  // namespace arsurf::test
