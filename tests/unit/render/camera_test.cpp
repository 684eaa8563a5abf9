// The camera's matrices and motions, checked against the pinhole model and plain geometry.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "arsurf/render/camera.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::render {
namespace {

Eigen::Vector3f ndc(const Camera& c, float aspect, const Eigen::Vector3f& p) {
  const Eigen::Vector4f clip = c.projection(aspect) * c.view() * p.homogeneous();
  return clip.head<3>() / clip.w();
}

TEST(Camera, ViewPutsTheEyeAtTheOriginLookingDownMinusZ) {
  const Camera c({1, 2, 3}, {1, 2, 8}, {0, 1, 0}, 60);
  EXPECT_TRUE((c.view() * Eigen::Vector4f(1, 2, 3, 1)).isApprox(Eigen::Vector4f(0, 0, 0, 1), 1e-6f));
  EXPECT_TRUE((c.view() * Eigen::Vector4f(1, 2, 8, 1)).isApprox(Eigen::Vector4f(0, 0, -5, 1), 1e-5f));
}

TEST(Camera, ProjectionMapsNearAndFarToTheClipRange) {
  // OpenGL's perspective: z = −near → −1, z = −far → +1 in normalized device coordinates.
  const Camera c({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60);
  EXPECT_NEAR(ndc(c, 1.0f, {0, 0, -0.05f}).z(), -1.0f, 1e-4f);
  EXPECT_NEAR(ndc(c, 1.0f, {0, 0, -100.0f}).z(), 1.0f, 1e-4f);
}

TEST(Camera, SensorViewReproducesThePinholeProjection) {
  // A 640×480 frame with fx = fy = 525: pixel u = 525 x/z + 320, v = 525 y/z + 240 (the view is centred, so the
  // principal point is the image centre).
  auto s = scene::makeBuiltin("room?noise=0");
  ASSERT_TRUE(s.ok());
  const core::Cloud& cloud = s->cloud;
  const Camera c = Camera::sensorView(cloud);
  EXPECT_NEAR(c.fovDeg(), 2.0 * std::atan(240.0 / 525.0) * 180.0 / std::numbers::pi, 1e-4);
  for (std::size_t i = 0; i < cloud.size(); i += 997) {
    if (!cloud.isValid(i)) continue;
    const Eigen::Vector3f p = cloud.positions[i];
    const Eigen::Vector3f n = ndc(c, 640.0f / 480.0f, p);
    const float u = (n.x() + 1.0f) * 0.5f * 640.0f, v = (1.0f - n.y()) * 0.5f * 480.0f;
    EXPECT_NEAR(u, 525.0f * p.x() / p.z() + 320.0f, 1e-2f);
    EXPECT_NEAR(v, 525.0f * p.y() / p.z() + 240.0f, 1e-2f);
  }
}

TEST(Camera, OrbitKeepsTheTargetAndDistanceAndNeverFlips) {
  Camera c({0, -1, -3}, {0, 0, 0}, {0, -1, 0}, 50);
  const float d = c.distance();
  c.orbit(0.7f, 0.3f);
  EXPECT_NEAR(c.distance(), d, 1e-5f);
  EXPECT_TRUE(c.target().isApprox(Eigen::Vector3f::Zero()));
  // A huge pitch stops short of the pole: the view direction stays off the up axis.
  c.orbit(0.0f, 100.0f);
  const float cosToUp = (c.eye() - c.target()).normalized().dot(c.up());
  EXPECT_LT(std::abs(cosToUp), 1.0f - 1e-5f);
  EXPECT_TRUE(c.view().allFinite());
}

TEST(Camera, AFullYawComesBack) {
  Camera c({1, -1, -3}, {0, 0.5f, 1}, {0, -1, 0}, 50);
  const Eigen::Vector3f eye = c.eye();
  c.orbit(2.0f * static_cast<float>(std::numbers::pi), 0.0f);
  EXPECT_TRUE(c.eye().isApprox(eye, 1e-5f));
}

TEST(Camera, PanMovesEyeAndTargetTogetherInTheViewPlane) {
  Camera c({0, 0, -2}, {0, 0, 0}, {0, -1, 0}, 60);
  c.pan(0.5f, 0.0f);
  // Half the view height at the target's distance (2·2·tan 30° · 0.5), along the camera's right (+x here).
  const float expected = 2.0f * 2.0f * std::tan(30.0f * static_cast<float>(std::numbers::pi) / 180.0f) * 0.5f;
  EXPECT_NEAR(c.target().x(), expected, 1e-5f);
  EXPECT_NEAR(c.eye().x(), expected, 1e-5f);
  EXPECT_NEAR(c.distance(), 2.0f, 1e-5f);
}

TEST(Camera, DollyScalesTheDistanceAndNeverReachesTheTarget) {
  Camera c({0, 0, -4}, {0, 0, 0}, {0, -1, 0}, 60);
  c.dolly(0.5f);
  EXPECT_NEAR(c.distance(), 2.0f, 1e-5f);
  c.dolly(0.0f);  // ignored
  EXPECT_NEAR(c.distance(), 2.0f, 1e-5f);
  c.dolly(1e-9f);
  EXPECT_GT(c.distance(), 0.0f);
  EXPECT_TRUE(c.view().allFinite());
}

TEST(Camera, FitShowsEveryValidPoint) {
  // The bounding sphere fits the vertical field of view, so with a wide window every point is on screen.
  auto s = scene::makeBuiltin("room?width=160&height=120");
  ASSERT_TRUE(s.ok());
  const Camera c = Camera::fit(s->cloud);
  for (std::size_t i = 0; i < s->cloud.size(); ++i) {
    if (!s->cloud.isValid(i)) continue;
    const Eigen::Vector3f n = ndc(c, 16.0f / 9.0f, s->cloud.positions[i]);
    ASSERT_LE(std::abs(n.x()), 1.0f) << i;
    ASSERT_LE(std::abs(n.y()), 1.0f) << i;
  }
}

TEST(Camera, TextFormRoundTripsAndNamesMistakes) {
  auto c = Camera::parse("eye=1,2,3;target=0,0,0;up=0,0,1;fov=40");
  ASSERT_TRUE(c.ok()) << c.error().message;
  auto back = Camera::parse(c->toString());
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->eye().isApprox(c->eye()));
  EXPECT_TRUE(back->target().isApprox(c->target()));
  EXPECT_FLOAT_EQ(back->fovDeg(), 40.0f);
  const std::pair<const char*, const char*> bad[] = {
      {"eye=1,2,3", "target"},      {"eye=1,2;target=0,0,0", "eye"},        {"eye=0,0,1;target=0,0,0;fov=0", "fov"},
      {"eye=0,0,1;target=0,0,0;zoom=2", "zoom"}, {"eye=0,0,1;target=0,0,0;up=0,0,1", "up"},
      {"eye=0,0,0;target=0,0,0", "same point"}};
  for (auto [text, word] : bad) {
    auto r = Camera::parse(text);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().message.find(word), std::string::npos) << text << ": " << r.error().message;
  }
}

}  // namespace
}  // namespace arsurf::render
