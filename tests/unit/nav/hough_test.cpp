// Randomized Hough normals (Boulch & Marlet 2012): the accumulator's bins are near-equal in area and cover the
// hemisphere; on a noisy plane the normal is within a few degrees; next to a sharp edge it finds the dominant side's
// normal where the plain PCA normal of the same points is off by tens of degrees.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "arsurf/nav/hough.h"
#include "nav_fixtures.h"

namespace arsurf::nav {
namespace {

float angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {  // between directions, modulo sign
  return std::acos(std::min(1.0f, std::abs(a.normalized().dot(b.normalized())))) * 180.0f / std::numbers::pi_v<float>;
}

Eigen::Vector3f pcaNormal(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (const auto& p : pts) mean += p;
  mean /= float(pts.size());
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f>(cov).eigenvectors().col(0);
}

TEST(HemisphereAccumulator, BinsCoverTheHemisphereWithNearlyEqualAreas) {
  const HemisphereAccumulator acc(8);
  double total = 0.0, lo = 1e9, hi = 0.0;
  for (int b = 0; b < acc.bins(); ++b) total += acc.area(b), lo = std::min(lo, acc.area(b)), hi = std::max(hi, acc.area(b));
  EXPECT_NEAR(total, 2.0 * std::numbers::pi, 1e-9) << "the bins partition the hemisphere";
  EXPECT_EQ(acc.bins(), 163) << "the seed report's accumulator has 171; ours rounds per ring";
  const double mean = total / acc.bins();
  EXPECT_LT(hi / mean, 1.05);
  EXPECT_GT(lo / mean, 0.95);
  // Every direction has a bin, the same for n and −n, and directions in one bin are close together.
  core::Rng rng(3);
  std::vector<Eigen::Vector3f> firstOf(static_cast<std::size_t>(acc.bins()), Eigen::Vector3f::Zero());
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3f n = Eigen::Vector3f(float(rng.normal()), float(rng.normal()), float(rng.normal())).normalized();
    const int b = acc.bin(n);
    ASSERT_GE(b, 0);
    ASSERT_LT(b, acc.bins());
    EXPECT_EQ(acc.bin(-n), b);
    auto& f = firstOf[static_cast<std::size_t>(b)];
    if (f.isZero()) {
      f = n;
    } else if (std::abs(n.z()) > 0.2f) {
      EXPECT_LT(angleDeg(f, n), 16.0f) << "a bin is 11.25° across: two of its points are at most its diagonal apart";
    }
  }
}

TEST(HoughNormal, OnANoisyPlaneIsWithinAFewDegrees) {
  core::Rng rng(11);
  const HemisphereAccumulator acc;
  float worst = 0.0f, sum = 0.0f;
  constexpr int kPatches = 100;
  for (int t = 0; t < kPatches; ++t) {
    // A 5 cm voxel of a plane at a random orientation, 3 mm point spacing, σ = 3 mm (a Kinect at about 1.5 m).
    const Eigen::Vector3f n = Eigen::Vector3f(float(rng.normal()), float(rng.normal()), float(rng.normal())).normalized();
    const Eigen::Vector3f u = n.unitOrthogonal() * 0.05f, v = n.cross(u).normalized() * 0.05f;
    core::Cloud c;
    test::addRect(c, Eigen::Vector3f::Zero(), u, v, 0.003f, 0.003f, rng);
    const Eigen::Vector3f est = houghNormal(c.positions, HoughParams{}, rng, acc);
    const float e = angleDeg(est, n);
    worst = std::max(worst, e), sum += e;
  }
  std::printf("noisy plane: mean error %.2f°, worst %.2f° over %d patches\n", double(sum / kPatches), double(worst),
              kPatches);
  EXPECT_LT(sum / kPatches, 3.0f);
  EXPECT_LT(worst, 8.0f);  // measured: mean 2.65°, worst 5.7° (bins are 11° wide; the mean of a bin refines it)
}

TEST(HoughNormal, NearASharpEdgeFindsTheDominantSideWherePcaIsOff) {
  core::Rng rng(5);
  const HemisphereAccumulator acc;
  // A voxel at a floor/wall corner: the floor (z = 0) over 5 × 5 cm, a wall (x = 5 cm) rising 3.5 cm, 2.5 mm spacing,
  // 1 mm noise. 58 % of the points are on the floor.
  core::Cloud c;
  test::addRect(c, Eigen::Vector3f::Zero(), {0.05f, 0, 0}, {0, 0.05f, 0}, 0.0025f, 0.001f, rng);
  test::addRect(c, Eigen::Vector3f(0.05f, 0, 0), {0, 0.05f, 0}, {0, 0, 0.035f}, 0.0025f, 0.001f, rng);
  const Eigen::Vector3f floorN = Eigen::Vector3f::UnitZ();
  const float pca = angleDeg(pcaNormal(c.positions), floorN);
  const float hough = angleDeg(houghNormal(c.positions, HoughParams{}, rng, acc), floorN);
  std::printf("edge voxel: PCA %.1f° off the floor's normal, Hough %.2f°\n", double(pca), double(hough));
  EXPECT_GT(pca, 20.0f);
  EXPECT_LT(hough, 5.0f);  // measured: PCA 26°, Hough 3.1°
}

TEST(HoughNormals, OnePerVoxelOrientedTowardTheSensorAndRepeatable) {
  core::Rng rng(2);
  core::Cloud c;
  test::addRect(c, Eigen::Vector3f::Zero(), {0.5f, 0, 0}, {0, 0.5f, 0}, 0.01f, 0.002f, rng);
  c.positions.push_back({2.0f, 2.0f, 0.0f});  // a lone point: its voxel gets no normal
  c.width = static_cast<std::uint32_t>(c.positions.size());
  c.viewpoint = Eigen::Vector3f(0.25f, 0.25f, -2.0f);  // the sensor below the plane: normals point down
  auto g = voxelize(c, 0.1f);
  ASSERT_TRUE(g.ok());
  const auto a = houghNormals(c, *g, HoughParams{}, c.viewpoint);
  const auto b = houghNormals(c, *g, HoughParams{}, c.viewpoint);
  ASSERT_EQ(a.size(), g->size());
  std::size_t withNormal = 0;
  for (std::size_t v = 0; v < a.size(); ++v) {
    const std::uint32_t count = g->count(static_cast<std::uint32_t>(v));
    if (count < 6) {
      EXPECT_TRUE(std::isnan(a[v].x()));
      continue;
    }
    if (count < 30) continue;  // a line of points along the rectangle's far edge: no plane to find
    ++withNormal;
    EXPECT_LT(a[v].z(), -0.99f) << "toward the sensor";
    EXPECT_EQ(a[v], b[v]) << "the same seed gives the same normals";
  }
  EXPECT_GT(withNormal, 20u);
}

}  // namespace
}  // namespace arsurf::nav
