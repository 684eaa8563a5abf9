// Tests of the built-in scenes: determinism, geometry against the ground truth, the sensor model, coverage, labels.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "arsurf/core/sensor_noise.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::scene {
namespace {

BuiltinScene make(const std::string& spec) {
  auto r = makeBuiltin(spec);
  EXPECT_TRUE(r.ok()) << spec << ": " << (r.ok() ? "" : r.error().message);
  if (!r.ok()) return {};
  return std::move(r).value();
}

const GroundTruthSurface* find(const BuiltinScene& s, const std::string& name) {
  for (const auto& g : s.surfaces) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

// The surface called `name`; a test failure, and an empty surface, when there is none.
const GroundTruthSurface& get(const BuiltinScene& s, const std::string& name) {
  static const GroundTruthSurface kNone;
  const GroundTruthSurface* g = find(s, name);
  if (!g) ADD_FAILURE() << "no surface '" << name << "'";
  return g ? *g : kNone;
}

// Distance (m) of a point to the exact primitive of a ground-truth surface (infinite plane, sphere, infinite
// cylinder), from the definitions of those primitives.
double distanceTo(const GroundTruthSurface& g, const Eigen::Vector3f& pf) {
  const Eigen::Vector3d p = pf.cast<double>();
  switch (g.primitive) {
    case Primitive::Plane:
      return std::abs(g.normal.cast<double>().dot(p) + static_cast<double>(g.d));
    case Primitive::Sphere:
      return std::abs((p - g.center.cast<double>()).norm() - static_cast<double>(g.radius));
    case Primitive::Cylinder: {
      const Eigen::Vector3d a = g.axis.cast<double>().normalized();
      const Eigen::Vector3d v = p - g.center.cast<double>();
      return std::abs((v - v.dot(a) * a).norm() - static_cast<double>(g.radius));
    }
    case Primitive::Cone: {  // a point at height h along the axis from the apex and ρ from it: (ρ cos α − h sin α)
      const Eigen::Vector3d a = g.axis.cast<double>().normalized();
      const Eigen::Vector3d v = p - g.center.cast<double>();
      const double h = v.dot(a), rho = (v - h * a).norm(), alpha = double(g.halfAngle);
      return std::abs(rho * std::cos(alpha) - h * std::sin(alpha));
    }
  }
  return 1e9;
}

// The outward unit normal of a ground-truth surface at a point on it.
Eigen::Vector3d normalAt(const GroundTruthSurface& g, const Eigen::Vector3d& p) {
  switch (g.primitive) {
    case Primitive::Plane:
      return g.normal.cast<double>();
    case Primitive::Sphere:
      return (p - g.center.cast<double>()).normalized();
    case Primitive::Cylinder: {
      const Eigen::Vector3d a = g.axis.cast<double>().normalized();
      const Eigen::Vector3d v = p - g.center.cast<double>();
      return (v - v.dot(a) * a).normalized();
    }
    case Primitive::Cone: {  // out from the axis, tilted toward the apex by the half-angle
      const Eigen::Vector3d a = g.axis.cast<double>().normalized();
      const Eigen::Vector3d v = p - g.center.cast<double>();
      const Eigen::Vector3d out = (v - v.dot(a) * a).normalized();
      const double alpha = double(g.halfAngle);
      return (std::cos(alpha) * out - std::sin(alpha) * a).normalized();
    }
  }
  return Eigen::Vector3d::Zero();
}

std::vector<std::size_t> labelCounts(const BuiltinScene& s) {
  std::vector<std::size_t> counts(s.surfaces.size() + 1, 0);
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    if (s.cloud.isValid(i) && s.cloud.labels[i] < counts.size()) ++counts[s.cloud.labels[i]];
  }
  return counts;
}

const std::vector<std::string> kAllScenes = {"room", "clutter", "occluded", "twins", "shapes", "sphere", "cylinder"};

TEST(BuiltinScenes, ListsTheSevenScenesWithDescriptions) {
  // The scene names are the product's documented ones (builtin.h, the brief of this module).
  std::set<std::string> names;
  for (const auto& s : builtinScenes()) {
    names.insert(s.name);
    EXPECT_FALSE(s.description.empty()) << s.name;
  }
  EXPECT_EQ(names, std::set<std::string>(kAllScenes.begin(), kAllScenes.end()));
}

TEST(BuiltinScenes, SameSpecGivesBitIdenticalClouds) {
  // Determinism is a definition: the same spec must reproduce every bit (NaNs included, so compare bytes).
  for (const std::string spec : {"room", "room?seed=7", "clutter", "clutter?seed=7", "occluded", "twins?seed=3",
                                 "sphere?radius=0.3", "cylinder"}) {
    const BuiltinScene a = make(spec), b = make(spec);
    ASSERT_EQ(a.cloud.size(), b.cloud.size()) << spec;
    EXPECT_EQ(0, std::memcmp(a.cloud.positions.data(), b.cloud.positions.data(),
                             a.cloud.positions.size() * sizeof(Eigen::Vector3f)))
        << spec;
    EXPECT_EQ(a.cloud.colors, b.cloud.colors) << spec;
    EXPECT_EQ(a.cloud.labels, b.cloud.labels) << spec;
    ASSERT_EQ(a.surfaces.size(), b.surfaces.size()) << spec;
    for (std::size_t k = 0; k < a.surfaces.size(); ++k) {
      EXPECT_EQ(a.surfaces[k].name, b.surfaces[k].name);
      EXPECT_EQ(a.surfaces[k].normal, b.surfaces[k].normal);
      EXPECT_EQ(a.surfaces[k].d, b.surfaces[k].d);
      EXPECT_EQ(a.surfaces[k].center, b.surfaces[k].center);
    }
  }
}

TEST(BuiltinScenes, DifferentSeedsGiveDifferentButSimilarRooms) {
  // The seed jitters the camera and the layout: the floor plane moves and most pixels change; the same surfaces
  // (by name) stay in view.
  const BuiltinScene a = make("room?seed=1"), b = make("room?seed=2");
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    differing += std::memcmp(&a.cloud.positions[i], &b.cloud.positions[i], sizeof(Eigen::Vector3f)) != 0 ? 1 : 0;
  }
  EXPECT_GT(differing, a.cloud.size() / 2);
  EXPECT_NE(get(a, "floor").d, get(b, "floor").d);
  std::set<std::string> na, nb;
  for (const auto& g : a.surfaces) na.insert(g.name);
  for (const auto& g : b.surfaces) nb.insert(g.name);
  EXPECT_EQ(na, nb);
}

TEST(BuiltinScenes, NoiseOffKeepsTheLayoutOfTheSameSeed) {
  // noise=0 changes the sensor, not the scene: the ground truth is the same geometry.
  const BuiltinScene a = make("room?seed=3"), b = make("room?seed=3&noise=0");
  ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
  for (std::size_t k = 0; k < a.surfaces.size(); ++k) {
    EXPECT_EQ(a.surfaces[k].normal, b.surfaces[k].normal) << a.surfaces[k].name;
    EXPECT_EQ(a.surfaces[k].d, b.surfaces[k].d) << a.surfaces[k].name;
  }
  EXPECT_EQ(a.cloud.colors, b.cloud.colors);
}

// A laser's noise is the same at every range, where the Kinect's grows with the square of the depth (σ 1.4 mm at
// 1 m, 2.6 cm at 4 m): the depth of each pixel against the same room without noise, near (z < 2.5 m) and far.
// Truncated at 3 σ, a normal's spread is 0.9866 σ; over tens of thousands of pixels each half is within 4 % of it.
// No dropouts: every pixel the ideal sensor measures, the laser measures.
TEST(BuiltinScenes, LaserNoiseIsTheSameAtEveryRange) {
  const BuiltinScene ideal = make("room?seed=2&noise=0"), laser = make("room?seed=2&laser=0.003");
  ASSERT_EQ(ideal.cloud.size(), laser.cloud.size());
  double sum2[2] = {0, 0};
  std::size_t n[2] = {0, 0}, bothValid = 0;
  for (std::size_t i = 0; i < ideal.cloud.size(); ++i) {
    if (!ideal.cloud.isValid(i) || !laser.cloud.isValid(i)) continue;
    ++bothValid;
    const double z = ideal.cloud.positions[i].z(), dz = double(laser.cloud.positions[i].z()) - z;
    const int far = z >= 2.5 ? 1 : 0;
    sum2[far] += dz * dz;
    ++n[far];
  }
  // Points the noise pushed past the depth limits are the only ones missing.
  EXPECT_GE(double(bothValid), 0.999 * double(ideal.cloud.validCount()));
  for (int far : {0, 1}) {
    ASSERT_GT(n[far], 20000u) << far;
    EXPECT_NEAR(std::sqrt(sum2[far] / double(n[far])), 0.9866 * 0.003, 0.04 * 0.003) << (far ? "far" : "near");
  }
}

TEST(BuiltinScenes, TheWalkSeesTheSameRoomFromACameraThatTurnsAndComesBack) {
  // Frame 0 of the walk is the still view; frame 30 is a quarter period on, where the camera has turned its full 8°
  // about "up": the walls (vertical) turn by 8° in the camera frame, the floor's normal (along up) not at all; frame
  // 120 is one whole period on, the still view's geometry again. Without noise, so the clouds compare exactly.
  const BuiltinScene still = make("room?noise=0"), first = make("room?noise=0&walk=0");
  EXPECT_EQ(0, std::memcmp(still.cloud.positions.data(), first.cloud.positions.data(),
                           still.cloud.size() * sizeof(Eigen::Vector3f)));
  const BuiltinScene quarter = make("room?noise=0&walk=30"), lap = make("room?noise=0&walk=120");
  const double deg = 180.0 / 3.14159265358979;
  auto angle = [&](const BuiltinScene& a, const BuiltinScene& b, const char* name) {
    return deg * std::acos(std::clamp(double(get(a, name).normal.dot(get(b, name).normal)), -1.0, 1.0));
  };
  EXPECT_NEAR(angle(still, quarter, "wall-left"), 8.0, 0.01);
  EXPECT_NEAR(angle(still, quarter, "wall-right"), 8.0, 0.01);
  EXPECT_NEAR(angle(still, quarter, "floor"), 0.0, 0.01);
  EXPECT_NEAR(angle(still, lap, "wall-left"), 0.0, 0.01);
  EXPECT_NEAR(get(still, "floor").d, get(lap, "floor").d, 1e-5);
  // With noise, every frame has its own.
  const BuiltinScene n0 = make("room?walk=0"), n120 = make("room?walk=120");
  EXPECT_NE(0, std::memcmp(n0.cloud.positions.data(), n120.cloud.positions.data(),
                           n0.cloud.size() * sizeof(Eigen::Vector3f)));
}

TEST(BuiltinScenes, CloudIsAnOrganizedKinectFrame) {
  // Kinect v1 intrinsics at 640x480 (fx = fy = 525, principal point at the image centre), scaled with the size.
  const BuiltinScene s = make("room");
  EXPECT_EQ(s.cloud.width, 640u);
  EXPECT_EQ(s.cloud.height, 480u);
  ASSERT_EQ(s.cloud.size(), 640u * 480u);
  EXPECT_EQ(s.cloud.colors.size(), s.cloud.size());
  EXPECT_EQ(s.cloud.labels.size(), s.cloud.size());
  ASSERT_TRUE(s.cloud.intrinsics.has_value());
  EXPECT_EQ(*s.cloud.intrinsics, (core::Intrinsics{525.0, 525.0, 319.5, 239.5}));
  ASSERT_TRUE(s.cloud.viewpoint.has_value());
  EXPECT_EQ(*s.cloud.viewpoint, Eigen::Vector3f::Zero());

  const BuiltinScene half = make("room?width=320&height=240");
  EXPECT_EQ(half.cloud.width, 320u);
  EXPECT_EQ(half.cloud.height, 240u);
  ASSERT_TRUE(half.cloud.intrinsics.has_value());
  EXPECT_EQ(*half.cloud.intrinsics, (core::Intrinsics{262.5, 262.5, 159.5, 119.5}));
}

// Every labelled point lies on its primitive: exactly (float rounding, 1e-4 m) without noise; within 5 sigma of the
// Nguyen 2012 depth noise at its depth with noise (the noise is along the ray, |ray| <= 1.25 for z = 1 in the
// image corners, truncated at 3 sigma: at most 3.75 sigma off the surface).
void expectPointsOnTheirSurfaces(const std::string& spec, bool noisy) {
  const BuiltinScene s = make(spec);
  const core::DepthNoise model;
  std::size_t checked = 0, worst = 0;
  double worstRatio = 0.0;
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    if (!s.cloud.isValid(i) || s.cloud.labels[i] == 0) continue;
    ASSERT_LE(s.cloud.labels[i], s.surfaces.size()) << spec;
    const GroundTruthSurface& g = s.surfaces[s.cloud.labels[i] - 1];
    const double dist = distanceTo(g, s.cloud.positions[i]);
    const double bound = noisy ? 5.0 * model.sigma(s.cloud.positions[i].z()) : 1e-4;
    if (dist / bound > worstRatio) worstRatio = dist / bound, worst = i;
    ++checked;
  }
  EXPECT_GT(checked, s.cloud.size() / 2) << spec;
  EXPECT_LE(worstRatio, 1.0) << spec << ": point " << worst << " (label " << s.cloud.labels[worst] << ")";
}

TEST(BuiltinScenes, LabelledPointsLieOnTheirPrimitiveWithoutNoise) {
  for (const auto& name : kAllScenes) expectPointsOnTheirSurfaces(name + "?noise=0", false);
  expectPointsOnTheirSurfaces("room?seed=4&noise=0", false);
}

TEST(BuiltinScenes, LabelledPointsLieWithinFiveSigmaWithNoise) {
  for (const auto& name : kAllScenes) expectPointsOnTheirSurfaces(name, true);
  expectPointsOnTheirSurfaces("room?seed=5", true);
}

TEST(BuiltinScenes, PointsReprojectToTheirPixel) {
  // Pinhole projection u = fx x / z + cx (core::Intrinsics); the depth noise is along the ray, so it holds with
  // noise too.
  for (const std::string spec : {"room?noise=0", "room", "occluded?width=200&height=150"}) {
    const BuiltinScene s = make(spec);
    const core::Intrinsics in = *s.cloud.intrinsics;
    double worst = 0.0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
      if (!s.cloud.isValid(i)) continue;
      const Eigen::Vector3d p = s.cloud.positions[i].cast<double>();
      const double u = in.fx * p.x() / p.z() + in.cx, v = in.fy * p.y() / p.z() + in.cy;
      worst = std::max({worst, std::abs(u - static_cast<double>(i % s.cloud.width)),
                        std::abs(v - static_cast<double>(i / s.cloud.width))});
    }
    EXPECT_LT(worst, 1e-3) << spec;  // pixels; float coordinates round at ~1e-7 relative
  }
}

TEST(BuiltinScenes, MeasurementsRespectTheSensorLimits) {
  // The simulated sensor's documented limits: depth in [0.5, 5] m, missing points NaN with label 0, and with noise
  // some sparse dropouts.
  for (const auto& name : kAllScenes) {
    const BuiltinScene s = make(name);
    std::size_t missing = 0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
      const Eigen::Vector3f& p = s.cloud.positions[i];
      if (!s.cloud.isValid(i)) {
        ++missing;
        EXPECT_TRUE(std::isnan(p.y()) && std::isnan(p.z())) << name;
        EXPECT_EQ(s.cloud.labels[i], 0u) << name;
        continue;
      }
      EXPECT_GE(p.z(), 0.5f) << name;
      EXPECT_LE(p.z(), 5.0f) << name;
    }
    EXPECT_GT(missing, 0u) << name;                   // dropouts exist
    EXPECT_LT(missing, s.cloud.size() / 20) << name;  // and are sparse in these scenes
  }
}

TEST(BuiltinScenes, GrazingSurfacesAreNotMeasured) {
  // No point is seen at more than 80 degrees between the ray and the surface normal (the sensor's documented limit;
  // 0.01 for float rounding). Without noise, so that the normal at the point is the normal at the hit.
  for (const auto& name : kAllScenes) {
    const BuiltinScene s = make(name + "?noise=0");
    std::size_t worst = 0;
    double worstCos = 1.0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
      if (!s.cloud.isValid(i) || s.cloud.labels[i] == 0) continue;
      const Eigen::Vector3d p = s.cloud.positions[i].cast<double>();
      const double cosIncidence = std::abs(normalAt(s.surfaces[s.cloud.labels[i] - 1], p).dot(p.normalized()));
      if (cosIncidence < worstCos) worstCos = cosIncidence, worst = i;
    }
    EXPECT_GE(worstCos, std::cos(80.0 * M_PI / 180.0) - 0.01) << name << ": pixel " << worst;
  }
}

TEST(BuiltinScenes, UpIsUnitAndTheFloorIsLevel) {
  // The floor is horizontal by construction, so its normal toward the (higher) sensor is world up.
  for (const std::string spec :
       {"room", "room?seed=2", "room?seed=9", "occluded", "occluded?seed=3", "twins", "twins?seed=4"}) {
    const BuiltinScene s = make(spec);
    ASSERT_TRUE(s.cloud.up.has_value()) << spec;
    EXPECT_NEAR(s.cloud.up->norm(), 1.0f, 1e-6f) << spec;
    EXPECT_LT((get(s, "floor").normal - *s.cloud.up).norm(), 1e-5f) << spec;
    // The camera is pitched down (+y is down in the camera frame, so up has a negative y).
    EXPECT_LT(s.cloud.up->y(), -0.8f) << spec;
  }
}

TEST(BuiltinScenes, GroundTruthIsWellFormed) {
  // Definitions of GroundTruthSurface: labels 1..N in order, each used by some valid point; unit normals and axes;
  // plane normals toward the sensor (the origin on the positive side: d > 0).
  for (const std::string spec :
       {"room", "room?seed=3", "clutter", "clutter?seed=5&walk=20", "occluded", "twins", "shapes", "shapes?seed=7", "sphere",
        "cylinder", "room?width=16&height=16", "occluded?width=24&height=18&noise=0", "clutter?width=16&height=16"}) {
    const BuiltinScene s = make(spec);
    ASSERT_FALSE(s.surfaces.empty()) << spec;
    const std::vector<std::size_t> counts = labelCounts(s);
    for (std::size_t k = 0; k < s.surfaces.size(); ++k) {
      const GroundTruthSurface& g = s.surfaces[k];
      EXPECT_EQ(g.label, k + 1) << spec;
      EXPECT_FALSE(g.name.empty()) << spec;
      EXPECT_GT(counts[k + 1], 0u) << spec << ": " << g.name << " has no point";
      if (g.primitive == Primitive::Plane) {
        EXPECT_NEAR(g.normal.norm(), 1.0f, 1e-5f) << spec << ": " << g.name;
        EXPECT_GT(g.d, 0.0f) << spec << ": " << g.name;
      } else if (g.primitive == Primitive::Cone) {
        EXPECT_GT(g.halfAngle, 0.0f) << spec << ": " << g.name;
        EXPECT_LT(g.halfAngle, 1.5f) << spec << ": " << g.name;
        EXPECT_NEAR(g.axis.norm(), 1.0f, 1e-5f) << spec;
      } else {
        EXPECT_GT(g.radius, 0.0f) << spec << ": " << g.name;
      }
      if (g.primitive == Primitive::Cylinder) {
        EXPECT_NEAR(g.axis.norm(), 1.0f, 1e-5f) << spec;
      }
    }
    for (const auto l : s.cloud.labels) EXPECT_LE(l, s.surfaces.size()) << spec;
  }
}

TEST(BuiltinScenes, RoomHasTheDocumentedSurfaces) {
  // The room's surfaces as specified: planes for the room and the box faces, one cylinder side, one sphere.
  const BuiltinScene s = make("room");
  const std::map<std::string, Primitive> expected = {
      {"floor", Primitive::Plane},     {"wall-left", Primitive::Plane},   {"wall-right", Primitive::Plane},
      {"table-top", Primitive::Plane}, {"box-top", Primitive::Plane},     {"box-front", Primitive::Plane},
      {"box-side", Primitive::Plane},  {"cylinder", Primitive::Cylinder}, {"cylinder-top", Primitive::Plane},
      {"sphere", Primitive::Sphere}};
  for (const auto& [name, primitive] : expected) {
    EXPECT_EQ(get(s, name).primitive, primitive) << name;
  }
  EXPECT_EQ(s.surfaces.size(), expected.size());
}

TEST(BuiltinScenes, RoomMainSurfacesEachCoverOnePercentForSeedsOneToFive) {
  // The product needs every main surface large enough to be found; 1 % of the valid points is the brief's bar.
  const std::vector<std::string> mainSurfaces = {"floor",     "wall-left", "wall-right", "table-top", "box-top",
                                                 "box-front", "box-side",  "cylinder",   "sphere"};
  for (int seed = 1; seed <= 5; ++seed) {
    const BuiltinScene s = make("room?seed=" + std::to_string(seed));
    const std::vector<std::size_t> counts = labelCounts(s);
    const double valid = static_cast<double>(s.cloud.validCount());
    for (const auto& name : mainSurfaces) {
      const GroundTruthSurface& g = get(s, name);
      EXPECT_GE(static_cast<double>(counts[g.label]) / valid, 0.01) << "seed " << seed << ": " << name;
    }
  }
}

TEST(BuiltinScenes, RoomObjectsRestOnTheFloorAndDoNotIntersect) {
  // Solid geometry from the ground truth alone, over many seeds at a small size (the layout does not depend on
  // the size): the sphere touches the floor (centre one radius above it); the cylinder stands upright on it; the
  // sphere and the cylinder are apart; each of them lies wholly outside the convex box, beyond one of its faces
  // (a box face's outward normal points toward the sensor, so the box is on its negative side).
  for (int seed = 1; seed <= 40; ++seed) {
    const std::string spec = "room?noise=0&width=160&height=120&seed=" + std::to_string(seed);
    const BuiltinScene s = make(spec);
    const GroundTruthSurface& floor = get(s, "floor");
    const GroundTruthSurface& ball = get(s, "sphere");
    const GroundTruthSurface& tube = get(s, "cylinder");
    const GroundTruthSurface& tubeTop = get(s, "cylinder-top");
    const Eigen::Vector3f up = floor.normal;
    const auto height = [&](const Eigen::Vector3f& p) { return up.dot(p) + floor.d; };
    EXPECT_NEAR(height(ball.center), ball.radius, 1e-5f) << spec;
    EXPECT_LT((tube.axis.cross(up)).norm(), 1e-5f) << spec;
    EXPECT_NEAR(height(tube.center), 0.0f, 1e-5f) << spec;  // the axis point is the centre of the bottom cap
    // The cap's plane is parallel to the floor (same normal): the height is the difference of their offsets.
    EXPECT_LT((tubeTop.normal - up).norm(), 1e-5f) << spec;
    const float tubeHeight = floor.d - tubeTop.d;
    EXPECT_GT(tubeHeight, 0.3f) << spec;

    const Eigen::Vector3f between = ball.center - tube.center;
    const float horizontal = (between - between.dot(up) * up).norm();
    EXPECT_GT(horizontal, ball.radius + tube.radius) << spec;

    bool ballOutside = false, tubeOutside = false;
    for (const std::string face : {"box-front", "box-side", "box-top"}) {
      const GroundTruthSurface* f = find(s, face);
      if (!f) continue;
      ballOutside = ballOutside || f->normal.dot(ball.center) + f->d > ball.radius;
      // The cylinder's lowest value of n·x + d: its axis segment's lower end, less the radius across the axis.
      const Eigen::Vector3f top = tube.center + tubeHeight * up;
      const float cosA = std::abs(f->normal.dot(up));
      const float lowest = std::min(f->normal.dot(tube.center), f->normal.dot(top)) + f->d -
                           tube.radius * std::sqrt(std::max(0.0f, 1.0f - cosA * cosA));
      tubeOutside = tubeOutside || lowest > 0.0f;
    }
    EXPECT_TRUE(ballOutside) << spec << ": the sphere may touch the box";
    EXPECT_TRUE(tubeOutside) << spec << ": the cylinder may touch the box";
  }
}

// The 4-connected components of the pixels with `label`, largest first (sizes in pixels), and each pixel's
// component in `component` (-1 elsewhere).
std::vector<std::size_t> components(const core::Cloud& c, std::uint32_t label, std::vector<int>& component) {
  component.assign(c.size(), -1);
  std::vector<std::size_t> sizes;
  for (std::size_t start = 0; start < c.size(); ++start) {
    if (c.labels[start] != label || component[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    std::queue<std::size_t> todo;
    todo.push(start);
    component[start] = id;
    while (!todo.empty()) {
      const std::size_t i = todo.front();
      todo.pop();
      ++sizes.back();
      const std::size_t u = i % c.width, v = i / c.width;
      const std::size_t next[4] = {u > 0 ? i - 1 : i, u + 1 < c.width ? i + 1 : i, v > 0 ? i - c.width : i,
                                   v + 1 < c.height ? i + c.width : i};
      for (const std::size_t j : next) {
        if (c.labels[j] == label && component[j] < 0) {
          component[j] = id;
          todo.push(j);
        }
      }
    }
  }
  return sizes;
}

TEST(BuiltinScenes, OccludedWallIsSeenAsTwoSeparateParts) {
  // The pillar stands in front of the wall and spans the image from the floor to above its top edge, so the wall
  // ("wall-split", one label) shows as two 4-connected regions. In 3-D they are apart by at least the pillar's
  // width (the strip hidden behind an opaque pillar is wider than the pillar: 2 x 0.165 m at the least), measured
  // along the wall's horizontal direction.
  for (const std::string spec : {"occluded", "occluded?noise=0", "occluded?seed=2", "occluded?seed=5"}) {
    const BuiltinScene s = make(spec);
    const GroundTruthSurface* wall = find(s, "wall-split");
    ASSERT_TRUE(wall != nullptr) << spec;
    EXPECT_EQ(wall->primitive, Primitive::Plane);
    std::vector<int> component;
    const std::vector<std::size_t> sizes = components(s.cloud, wall->label, component);
    ASSERT_GE(sizes.size(), 2u) << spec;
    // The two largest regions are real parts of the wall, not specks between dropouts.
    std::vector<std::size_t> order(sizes.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sizes[a] > sizes[b]; });
    const std::size_t total = labelCounts(s)[wall->label];
    EXPECT_GT(sizes[order[1]], total / 10) << spec;

    const Eigen::Vector3f along = s.cloud.up->cross(wall->normal).normalized();
    float lo[2] = {1e9f, 1e9f}, hi[2] = {-1e9f, -1e9f};
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
      for (int k = 0; k < 2; ++k) {
        if (component[i] != static_cast<int>(order[static_cast<std::size_t>(k)])) continue;
        const float x = along.dot(s.cloud.positions[i]);
        lo[k] = std::min(lo[k], x), hi[k] = std::max(hi[k], x);
      }
    }
    const float gap = std::max(lo[0] - hi[1], lo[1] - hi[0]);
    EXPECT_GT(gap, 0.33f) << spec;
  }
}

TEST(BuiltinScenes, RadiusKeySetsTheObjectRadius) {
  // The radius key is the primitive's radius (m), recorded as is in the ground truth; defaults 0.25 and 0.15.
  const BuiltinScene ballDefault = make("sphere"), ball = make("sphere?radius=0.4");
  const BuiltinScene tubeDefault = make("cylinder"), tube = make("cylinder?radius=0.1");
  EXPECT_FLOAT_EQ(get(ballDefault, "sphere").radius, 0.25f);
  EXPECT_FLOAT_EQ(get(ball, "sphere").radius, 0.4f);
  EXPECT_FLOAT_EQ(get(tubeDefault, "cylinder").radius, 0.15f);
  EXPECT_FLOAT_EQ(get(tube, "cylinder").radius, 0.1f);
  // About 1.7 m in front of the camera and 0.8 m in front of the wall (the fixtures' documented layout).
  const Eigen::Vector3f center = get(ball, "sphere").center;
  EXPECT_GT(center.norm(), 1.5f);
  EXPECT_LT(center.norm(), 2.0f);
  const GroundTruthSurface& wall = get(ball, "wall");
  EXPECT_GT(wall.normal.dot(center) + wall.d, 0.7f);
}

TEST(BuiltinScenes, ColoursAreFilledAndVaried) {
  // A shaded, textured frame: the brief asks for a pleasant look, at the least not a flat or black image.
  const BuiltinScene s = make("room");
  std::set<std::uint32_t> distinct;
  std::size_t black = 0;
  for (const auto& c : s.cloud.colors) {
    distinct.insert((std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b);
    black += (c.r == 0 && c.g == 0 && c.b == 0) ? 1 : 0;
  }
  EXPECT_GT(distinct.size(), 1000u);
  EXPECT_LT(black, s.cloud.size() / 100);
}

// The clutter scene's surfaces (builtin.h) and their primitives.
const std::map<std::string, Primitive> kClutterSurfaces = {
    {"floor", Primitive::Plane},     {"wall", Primitive::Plane},         {"table-top", Primitive::Plane},
    {"book1-top", Primitive::Plane}, {"book1-front", Primitive::Plane},  {"book1-side", Primitive::Plane},
    {"book2-top", Primitive::Plane}, {"book2-front", Primitive::Plane},  {"book2-side", Primitive::Plane},
    {"book3-top", Primitive::Plane}, {"book3-front", Primitive::Plane},  {"book3-side", Primitive::Plane},
    {"box1-top", Primitive::Plane},  {"box1-front", Primitive::Plane},   {"box1-side", Primitive::Plane},
    {"plate-top", Primitive::Plane}, {"plate-rim", Primitive::Cylinder}, {"bowl", Primitive::Sphere},
    {"can", Primitive::Cylinder},    {"can-end", Primitive::Plane}};
// The tops of the books and the box: what a detector must tell from the table top.
const std::vector<std::string> kClutterTops = {"book1-top", "book2-top", "book3-top", "box1-top"};

TEST(BuiltinScenes, ShapesShowsEveryObjectOnSeedsOneToTen) {
  // The ball, the cone, the drum's side and the box's top are each seen by a few thousand pixels at 1.5-2 m on
  // every seed (the drum's end and the box's sides, seen edge-on on some seeds, are not counted on).
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string spec = "shapes?seed=" + std::to_string(seed);
    const BuiltinScene s = make(spec);
    const std::vector<std::size_t> counts = labelCounts(s);
    for (const char* name : {"floor", "wall", "sphere", "cone", "cylinder", "box-top"})
      EXPECT_GE(counts[get(s, name).label], 2000u) << spec << ": " << name;
    EXPECT_EQ(get(s, "cone").primitive, Primitive::Cone) << spec;
  }
}

TEST(BuiltinScenes, ClutterShowsTheTableAndEveryObjectOnSeedsOneToTen) {
  // Every surface is a documented one with its primitive. The table and every object are seen on every seed with
  // a plausible share of the 640x480 frame: the table top is most of the picture, more than all the objects
  // together; a top of 15-30 cm at 1.1 m is a few thousand pixels. The sides of books and boxes, a few pixels tall,
  // may be hidden (turned away or seen edge-on) and are not counted on.
  const std::map<std::string, std::size_t> atLeast = {{"table-top", 100000}, {"wall", 10000},     {"book1-top", 1000},
                                                      {"book2-top", 1000},   {"book3-top", 1000}, {"box1-top", 1000},
                                                      {"plate-top", 1000},   {"plate-rim", 100},  {"bowl", 1000},
                                                      {"can", 500},          {"can-end", 100}};
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string spec = "clutter?seed=" + std::to_string(seed);
    const BuiltinScene s = make(spec);
    const std::vector<std::size_t> counts = labelCounts(s);
    std::size_t objects = 0;
    for (const auto& g : s.surfaces) {
      const auto known = kClutterSurfaces.find(g.name);
      ASSERT_NE(known, kClutterSurfaces.end()) << spec << ": " << g.name;
      EXPECT_EQ(g.primitive, known->second) << spec << ": " << g.name;
      if (g.name != "table-top" && g.name != "floor" && g.name != "wall") objects += counts[g.label];
    }
    for (const auto& [name, least] : atLeast) EXPECT_GE(counts[get(s, name).label], least) << spec << ": " << name;
    const std::size_t table = counts[get(s, "table-top").label];
    EXPECT_GT(table, objects) << spec;
    for (const auto& g : s.surfaces) EXPECT_LE(counts[g.label], table) << spec << ": " << g.name;
  }
}

TEST(BuiltinScenes, ClutterTopsAreLevelAndOneAndAHalfToFiveCentimetresAboveTheTable) {
  // The point of the scene: each top is a plane of its own, parallel to the table top and 1.5-5 cm above it (the
  // stack's upper book 1.5-5 cm above the lower one, and still at most 5 cm above the table). Both normals point
  // toward the sensor, above them, so n·x + d is the height above a plane and d_table - d_top the top's height.
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string spec = "clutter?noise=0&width=320&height=240&seed=" + std::to_string(seed);
    const BuiltinScene s = make(spec);
    const GroundTruthSurface& table = get(s, "table-top");
    ASSERT_TRUE(s.cloud.up.has_value());
    EXPECT_LT((table.normal - *s.cloud.up).norm(), 1e-5f) << spec << ": the table is level";
    for (const auto& name : kClutterTops) {
      const GroundTruthSurface& top = get(s, name);
      EXPECT_LT((top.normal - table.normal).norm(), 1e-5f) << spec << ": " << name;
      EXPECT_GE(table.d - top.d, 0.015f) << spec << ": " << name;
      EXPECT_LE(table.d - top.d, 0.05f) << spec << ": " << name;
    }
    const float onBook = get(s, "book1-top").d - get(s, "book2-top").d;
    EXPECT_GE(onBook, 0.015f) << spec;
    EXPECT_LE(onBook, 0.05f) << spec;
  }
}

TEST(BuiltinScenes, ClutterObjectsRestOnTheTable) {
  // From the ground truth alone: the plate stands on the table (its rim's axis upright from a point on the table,
  // its top 1.5-2 cm up); the bowl is a sphere cut by the table (centre below it, dome 4-7 cm high); the can lies
  // on its side (axis level, one radius above the table) and its end is a plane across the axis.
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string spec = "clutter?noise=0&width=320&height=240&seed=" + std::to_string(seed);
    const BuiltinScene s = make(spec);
    const GroundTruthSurface& table = get(s, "table-top");
    const auto height = [&](const Eigen::Vector3f& p) { return table.normal.dot(p) + table.d; };

    const GroundTruthSurface& rim = get(s, "plate-rim");
    EXPECT_LT(rim.axis.cross(table.normal).norm(), 1e-5f) << spec;
    EXPECT_NEAR(height(rim.center), 0.0f, 1e-5f) << spec;  // the axis point is the centre of the bottom cap
    EXPECT_GE(rim.radius, 0.10f) << spec;
    EXPECT_LE(rim.radius, 0.13f) << spec;
    const GroundTruthSurface& plate = get(s, "plate-top");
    EXPECT_LT((plate.normal - table.normal).norm(), 1e-5f) << spec;
    EXPECT_GE(table.d - plate.d, 0.015f) << spec;
    EXPECT_LE(table.d - plate.d, 0.02f) << spec;

    const GroundTruthSurface& bowl = get(s, "bowl");
    EXPECT_LT(height(bowl.center), 0.0f) << spec;
    EXPECT_GE(bowl.radius + height(bowl.center), 0.04f) << spec;
    EXPECT_LE(bowl.radius + height(bowl.center), 0.07f) << spec;

    const GroundTruthSurface& can = get(s, "can");
    EXPECT_LT(std::abs(can.axis.dot(table.normal)), 1e-5f) << spec;
    EXPECT_NEAR(height(can.center), can.radius, 1e-5f) << spec;
    EXPECT_GT(std::abs(get(s, "can-end").normal.dot(can.axis)), 1.0f - 1e-5f) << spec;
  }
}

TEST(BuiltinScenes, ClutterPointsLieOnTheirSurfacesOnSeedsOneToTen) {
  // The ground truth of every layout is exact: without noise every labelled point is on its primitive (1e-4 m,
  // float rounding), the bowl's dome and the lying can included.
  for (int seed = 1; seed <= 10; ++seed)
    expectPointsOnTheirSurfaces("clutter?noise=0&seed=" + std::to_string(seed), false);
}

TEST(BuiltinScenes, ClutterAndTwinsDifferBetweenSeeds) {
  // The seed moves the camera and the objects: most pixels change and so do the planes of the tops.
  for (const std::string name : {"clutter", "twins"}) {
    const BuiltinScene a = make(name + "?seed=1"), b = make(name + "?seed=2");
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.cloud.size(); ++i) {
      differing += std::memcmp(&a.cloud.positions[i], &b.cloud.positions[i], sizeof(Eigen::Vector3f)) != 0 ? 1 : 0;
    }
    EXPECT_GT(differing, a.cloud.size() / 2) << name;
    const std::string top = name == "clutter" ? "book1-top" : "box1-top";
    EXPECT_NE(get(a, top).d, get(b, top).d) << name;
    EXPECT_NE(get(a, "wall").normal, get(b, "wall").normal) << name;
  }
}

TEST(BuiltinScenes, TwinsTopsLieInOnePlaneButAreSeparateSurfaces) {
  // The two box tops and the cylinder's top are one plane (within float rounding), level, about 0.5 m above the
  // floor, and three surfaces: their points are 0.3 m apart at the least (floor lies between them).
  const std::vector<std::string> tops = {"box1-top", "box2-top", "cylinder-top"};
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string spec = "twins?noise=0&width=320&height=240&seed=" + std::to_string(seed);
    const BuiltinScene s = make(spec);
    const GroundTruthSurface& floor = get(s, "floor");
    std::vector<std::vector<Eigen::Vector3f>> points(tops.size());
    for (std::size_t k = 0; k < tops.size(); ++k) {
      const GroundTruthSurface& g = get(s, tops[k]);
      EXPECT_LT((g.normal - floor.normal).norm(), 1e-5f) << spec << ": " << tops[k];
      EXPECT_NEAR(g.d, get(s, tops[0]).d, 1e-5f) << spec << ": " << tops[k];
      EXPECT_NEAR(floor.d - g.d, 0.5f, 0.03f + 1e-5f) << spec << ": " << tops[k];
      for (std::size_t i = 0; i < s.cloud.size(); ++i) {
        if (s.cloud.isValid(i) && s.cloud.labels[i] == g.label) points[k].push_back(s.cloud.positions[i]);
      }
      EXPECT_GT(points[k].size(), 100u) << spec << ": " << tops[k];
    }
    for (std::size_t a = 0; a < tops.size(); ++a) {
      for (std::size_t b = a + 1; b < tops.size(); ++b) {
        float nearest = 1e9f;
        for (const auto& p : points[a]) {
          for (const auto& q : points[b]) nearest = std::min(nearest, (p - q).norm());
        }
        EXPECT_GT(nearest, 0.3f) << spec << ": " << tops[a] << " and " << tops[b];
      }
    }
  }
}

}  // namespace
}  // namespace arsurf::scene
