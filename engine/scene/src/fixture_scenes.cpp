// The test-fixture scenes: "occluded" (a wall split by a pillar), "sphere" and "cylinder" (one curved object).
#include <cmath>
#include <numbers>

#include "arsurf/core/rng.h"
#include "scenes.h"

namespace arsurf::scene {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A wall in the plane y = 0, facing +y, spanning x in [-half, half] and z in [0, height]; one plane surface.
void addBackWall(World& w, const char* name, double half, double height, int material) {
  const int s = addQuad(w, {half, 0, 0}, {-2.0 * half, 0, 0}, {0, 0, height}, material);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addPlaneSurface(name, {0, 1, 0}, {0, 0, 0});
}

// A camera on the line x = 0 at distance `distance` from the back wall, looking at it (toward -y).
void placeFacingCamera(World& w, core::Rng& rng, double distance, double height, double pitchDeg) {
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  w.cameraPosition = {jitter(0.03), distance + jitter(0.05), height + jitter(0.03)};
  w.cameraRotation = cameraLookRotation(-0.5 * std::numbers::pi + jitter(2.0) * kDeg, (pitchDeg + jitter(2.0)) * kDeg,
                                        jitter(0.5) * kDeg);
}

}  // namespace

World makeOccludedWorld(std::uint64_t seed) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w;
  placeFacingCamera(w, rng, 3.5, 1.5, 15.0);
  w.lightPosition = {-0.4, 3.2, 2.6};

  const int floorMat = w.addMaterial({Pattern::FloorTiles, {206, 199, 188}, 0.0f});
  const int wallMat = w.addMaterial({Pattern::WallPaint, {226, 221, 232}, 0.0f});
  const int pillarMat = w.addMaterial({Pattern::Plain, {188, 186, 180}, 0.0f});

  const int floor = addQuad(w, {-5, 0, 0}, {10, 0, 0}, {0, 7, 0}, floorMat);
  w.shapes[static_cast<std::size_t>(floor)].parts[0].surface = w.addPlaneSurface("floor", {0, 0, 1}, {0, 0, 0});
  // The wall is one plane; the pillar 2.2 m from the camera hides a vertical strip of it from the floor to above
  // the image, so it is seen as a left and a right part that share no pixel and no point.
  addBackWall(w, "wall-split", 5.0, 2.8, wallMat);
  const Eigen::Vector3d pillarHalf(0.18 + jitter(0.015), 0.15, 1.5);
  const int pillar = addBox(w, {-0.3 + jitter(0.04), 1.3 + jitter(0.04), pillarHalf.z()}, (15.0 + jitter(3.0)) * kDeg,
                            pillarHalf, pillarMat);
  addVisibleBoxSides(w, pillar, "pillar-front", "pillar-side");
  return w;
}

// The set-up the single-object fixtures share: a camera 2.5 m before a painted back wall, lit from above left.
static World singleObjectWorld(core::Rng& rng) {
  World w;
  placeFacingCamera(w, rng, 2.5, 1.2, 0.0);
  w.lightPosition = {-0.7, 3.0, 2.4};
  const int wallMat = w.addMaterial({Pattern::WallPaint, {230, 226, 218}, 0.0f});
  addBackWall(w, "wall", 5.0, 3.0, wallMat);
  return w;
}

World makeSphereWorld(std::uint64_t seed, double radius) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w = singleObjectWorld(rng);
  const int ballMat = w.addMaterial({Pattern::Plain, {246, 172, 38}, 0.35f});
  // 1.7 m from the camera, 0.8 m before the wall: radius up to 0.7 m leaves a gap of at least 7 cm.
  SurfaceDef ball;
  ball.name = "sphere";
  ball.primitive = Primitive::Sphere;
  ball.center = {jitter(0.03), 0.8 + jitter(0.02), 1.2 + jitter(0.03)};
  ball.radius = radius;
  const int s = addSphere(w, ball.center, radius, ballMat);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addSurface(ball);
  return w;
}

World makeCylinderWorld(std::uint64_t seed, double radius) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w = singleObjectWorld(rng);
  const int tubeMat = w.addMaterial({Pattern::Plain, {46, 100, 198}, 0.25f});
  // Upright, from below the image's bottom edge to above its top edge: only the side is seen.
  SurfaceDef tube;
  tube.name = "cylinder";
  tube.primitive = Primitive::Cylinder;
  tube.center = {jitter(0.03), 0.8 + jitter(0.02), -0.5};
  tube.axis = Eigen::Vector3d::UnitZ();
  tube.radius = radius;
  const int s = addCylinder(w, tube.center, tube.axis, radius, 3.5, tubeMat);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addSurface(tube);
  return w;
}

}  // namespace arsurf::scene
