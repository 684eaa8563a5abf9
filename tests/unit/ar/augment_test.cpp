// Sampling a model into points and painting the real cloud with it, on geometry whose answers are counted by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "arsurf/ar/augment.h"

namespace arsurf::ar {
namespace {

// A square [x0, x1] × [y0, y1] at z in one colour (two triangles).
core::Model square(float x0, float y0, float x1, float y1, float z, Eigen::Vector4f color) {
  core::Model m;
  m.materials.push_back({color, -1, false});
  core::MeshPart p;
  p.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = 0;
  m.parts.push_back(p);
  return m;
}

// Each triangle of a 1 m² square holds 0.5 m² / 0.1² = exactly 50 samples (no fractional remainder).
TEST(Augment, SamplesFollowTheAreaAndTheMaterial) {
  const core::Model m = square(0, 0, 1, 1, 2, {1, 0.5f, 0, 1});
  const ModelSamples s = sampleModel(m, Eigen::Matrix4f::Identity(), 0.1f);
  ASSERT_EQ(s.positions.size(), 100u);
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    const auto& p = s.positions[k];
    EXPECT_TRUE(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1 && std::abs(p.z() - 2) < 1e-6f);
    EXPECT_EQ(s.colors[k], (core::Rgb{255, 128, 0}));
  }
  Eigen::Matrix4f up = Eigen::Matrix4f::Identity();
  up(2, 3) = 1.0f;
  EXPECT_NEAR(sampleModel(m, up, 0.1f).positions[0].z(), 3.0f, 1e-6f) << "the pose moves the samples";
}

// A square of 100 m x 100 m (a model placed 100 m tall) sampled every 4 mm would be 10^4 / 16e-6 = 6.25·10^8
// points: the spacing grows until the samples stay within kMaxModelSamples, whatever the random rounding of each
// triangle's share; a 1 m square keeps its 4 mm (62,500 samples).
TEST(Augment, AHugeModelIsSampledMoreCoarselyWithinTheLimit) {
  const ModelSamples huge = sampleModel(square(0, 0, 100, 100, 2, {1, 1, 1, 1}), Eigen::Matrix4f::Identity(), 0.004f);
  EXPECT_LE(huge.positions.size(), kMaxModelSamples);
  EXPECT_GT(huge.positions.size(), kMaxModelSamples * 99 / 100) << "as many as the limit allows, no fewer";
  EXPECT_NEAR(huge.spacingM, std::sqrt(1e4 / double(kMaxModelSamples - 2)), 1e-6);
  const ModelSamples small = sampleModel(square(0, 0, 1, 1, 2, {1, 1, 1, 1}), Eigen::Matrix4f::Identity(), 0.004f);
  EXPECT_FLOAT_EQ(small.spacingM, 0.004f);
  EXPECT_EQ(small.positions.size(), 62500u);
}

TEST(Augment, TexturedSamplesTakeTheTexel) {
  core::Model m = square(0, 0, 1, 1, 0, {1, 1, 1, 1});
  core::Image t(1, 1);
  t.rgba = {10, 20, 30, 255};
  m.textures.push_back(t);
  m.materials[0].texture = 0;
  m.parts[0].uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const ModelSamples s = sampleModel(m, Eigen::Matrix4f::Identity(), 0.2f);
  ASSERT_FALSE(s.colors.empty());
  EXPECT_EQ(s.colors[0], (core::Rgb{10, 20, 30}));
}

// A 50 × 50 grid at 1 cm spacing on z = 1 (one point missing), and a model square covering [0.10, 0.30]² on the
// same plane, sampled at 2 mm: with a 5 mm limit exactly the 21 × 21 grid points inside the square take its
// colour; the next column is 1 cm away and keeps its own.
TEST(Augment, ReprojectionPaintsThePointsUnderTheModelOnly) {
  core::Cloud c;
  c.width = c.height = 50;
  for (int v = 0; v < 50; ++v)
    for (int u = 0; u < 50; ++u) {
      c.positions.emplace_back(0.01f * float(u), 0.01f * float(v), 1.0f);
      c.colors.push_back({100, 100, 100});
    }
  c.positions[0] = core::missingPoint();
  const ModelSamples s = sampleModel(square(0.1f, 0.1f, 0.3f, 0.3f, 1.0f, {0, 1, 0, 1}), Eigen::Matrix4f::Identity(),
                                     0.002f);
  std::size_t changed = 0;
  const core::Cloud out = reproject(c, s, 0.005f, &changed);
  EXPECT_EQ(changed, 21u * 21u);
  EXPECT_EQ(out.colors[20 * 50 + 20], (core::Rgb{0, 255, 0}));
  EXPECT_EQ(out.colors[9 * 50 + 20], (core::Rgb{100, 100, 100}));
  EXPECT_EQ(out.width, 50u);
  EXPECT_FALSE(out.isValid(0)) << "the layout and the missing point are kept";

  const core::Cloud both = combine(c, s);
  EXPECT_EQ(both.size(), c.validCount() + s.positions.size());
  EXPECT_EQ(both.height, 1u);
  EXPECT_EQ(both.positions[0], c.positions[1]) << "the real points first, in order";
}

}  // namespace
}  // namespace arsurf::ar
