// The test-fixture scenes: "occluded" (a wall split by a pillar), "twins" (separate tops in one plane), "shapes"
// (one of each primitive), "sphere" and "cylinder" (one curved object).
#include <array>
#include <cassert>
#include <cmath>
#include <string>

#include "arsurf/core/rng.h"
#include "ray_caster.h"
#include "scenes.h"

namespace arsurf::scene {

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

World makeTwinsWorld(std::uint64_t seed) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w;
  placeFacingCamera(w, rng, 3.6, 1.5, 24.0);
  w.lightPosition = {0.4, 2.8, 2.6};

  const int floorMat = w.addMaterial({Pattern::FloorTiles, {206, 199, 188}, 0.0f});
  const int wallMat = w.addMaterial({Pattern::WallPaint, {221, 228, 218}, 0.0f});
  const int boxMat = w.addMaterial({Pattern::Plain, {198, 54, 46}, 0.06f});
  const int tubeMat = w.addMaterial({Pattern::Plain, {46, 100, 198}, 0.25f});

  const int floor = addQuad(w, {-5, 0, 0}, {10, 0, 0}, {0, 7, 0}, floorMat);
  w.shapes[static_cast<std::size_t>(floor)].parts[0].surface = w.addPlaneSurface("floor", {0, 0, 1}, {0, 0, 0});
  addBackWall(w, "wall", 5.0, 2.8, wallMat);

  // Two equal boxes side by side, 1 m apart (centre to centre), and behind the gap between them, about 1 m from
  // each, a cylinder of the same height: three tops in the one plane z = height, each a surface of its own with
  // floor between them. Planar recombination must keep them apart ("occluded" tests the opposite: one wall seen in
  // two parts must be joined).
  const double height = 0.5 + jitter(0.03);
  const Eigen::Vector3d boxHalf(0.22, 0.22, 0.5 * height);
  const double boxReach = boxHalf.head<2>().norm();
  std::array<Eigen::Vector3d, 2> boxes;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1.0 : 1.0;
    boxes[static_cast<std::size_t>(k)] = {side * 0.5 + jitter(0.03), 1.6 + jitter(0.03), boxHalf.z()};
    // Turned so that two of its sides face the camera at about 45°.
    const Eigen::Vector3d toCamera = w.cameraPosition - boxes[static_cast<std::size_t>(k)];
    const double yaw = std::atan2(toCamera.y(), toCamera.x()) + (45.0 + jitter(10.0)) * kDeg;
    const int box = addBox(w, boxes[static_cast<std::size_t>(k)], yaw, boxHalf, boxMat);
    const std::string name = "box" + std::to_string(k + 1);
    addBoxFaceSurface(w, box, 4, name + "-top");
    addVisibleBoxSides(w, box, (name + "-front").c_str(), (name + "-side").c_str());
  }
  const double tubeRadius = 0.15 + jitter(0.01);
  const Eigen::Vector3d tube{jitter(0.03), 0.7 + jitter(0.03), 0.0};
  const int s = addCylinder(w, tube, Eigen::Vector3d::UnitZ(), tubeRadius, height, tubeMat);
  addCurvedSurface(w, s, "cylinder");
  addCylinderCapSurface(w, s, 1, "cylinder-top");

  // The margins the jitter ranges above keep: 0.3 m of floor and more between the tops, and everything in view.
  assert(footprintGap(boxes[0], boxReach, boxes[1], boxReach) > 0.3 && "twins: the boxes are too close");
  assert(footprintGap(boxes[0], boxReach, tube, tubeRadius) > 0.4 && "twins: a box is too close to the cylinder");
  assert(footprintGap(boxes[1], boxReach, tube, tubeRadius) > 0.4 && "twins: a box is too close to the cylinder");
  assert(ballInView(w, boxes[0], boxHalf.norm()) && ballInView(w, boxes[1], boxHalf.norm()) &&
         "twins: a box out of view");
  assert(ballInView(w, tube + Eigen::Vector3d(0, 0, 0.5 * height), std::hypot(tubeRadius, 0.5 * height)) &&
         "twins: the cylinder out of view");
  (void)boxReach;
  return w;
}

World makeShapesWorld(std::uint64_t seed) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w;
  placeFacingCamera(w, rng, 3.4, 1.4, 30.0);
  w.lightPosition = {0.3, 2.6, 2.6};

  const int floorMat = w.addMaterial({Pattern::FloorTiles, {206, 199, 188}, 0.0f});
  const int wallMat = w.addMaterial({Pattern::WallPaint, {226, 228, 220}, 0.0f});
  const int ballMat = w.addMaterial({Pattern::Plain, {246, 172, 38}, 0.35f});
  const int coneMat = w.addMaterial({Pattern::Plain, {236, 96, 32}, 0.2f});
  const int tubeMat = w.addMaterial({Pattern::Plain, {46, 100, 198}, 0.25f});
  const int boxMat = w.addMaterial({Pattern::Plain, {198, 54, 46}, 0.06f});

  const int floor = addQuad(w, {-5, 0, 0}, {10, 0, 0}, {0, 7, 0}, floorMat);
  w.shapes[static_cast<std::size_t>(floor)].parts[0].surface = w.addPlaneSurface("floor", {0, 0, 1}, {0, 0, 0});
  addBackWall(w, "wall", 5.0, 2.8, wallMat);

  // From left to right, 1.5 to 2 m from the camera: a ball resting on the floor, a traffic cone, a drum lying on
  // its side (its axis turned 20-40° from the image's rows, so that both the side and an end are seen) and a box.
  const double ballRadius = 0.2 + jitter(0.02);
  const Eigen::Vector3d ball{-0.95 + jitter(0.03), 1.5 + jitter(0.05), ballRadius};
  addCurvedSurface(w, addSphere(w, ball, ballRadius, ballMat), "sphere");

  const double coneRadius = 0.17 + jitter(0.015), coneHeight = 0.5 + jitter(0.03);
  const Eigen::Vector3d cone{-0.38 + jitter(0.03), 1.4 + jitter(0.05), 0.0};
  addCurvedSurface(w, addCone(w, cone, Eigen::Vector3d::UnitZ(), coneRadius, coneHeight, coneMat), "cone");

  const double drumRadius = 0.13 + jitter(0.01), drumLength = 0.55 + jitter(0.03);
  const double drumYaw = (30.0 + jitter(10.0)) * kDeg;
  const Eigen::Vector3d drumAxis(std::cos(drumYaw), std::sin(drumYaw), 0.0);
  const Eigen::Vector3d drum{0.3 + jitter(0.03), 1.5 + jitter(0.05), drumRadius};
  const int s = addCylinder(w, drum - 0.5 * drumLength * drumAxis, drumAxis, drumRadius, drumLength, tubeMat);
  addCurvedSurface(w, s, "cylinder");
  addCylinderCapSurface(w, s, 2, "cylinder-end");

  const Eigen::Vector3d boxHalf(0.2, 0.18, 0.17 + jitter(0.02));
  const Eigen::Vector3d box{0.95 + jitter(0.03), 1.5 + jitter(0.05), boxHalf.z()};
  const Eigen::Vector3d toCamera = w.cameraPosition - box;
  const int b = addBox(w, box, std::atan2(toCamera.y(), toCamera.x()) + (45.0 + jitter(10.0)) * kDeg, boxHalf, boxMat);
  addBoxFaceSurface(w, b, 4, "box-top");
  addVisibleBoxSides(w, b, "box-front", "box-side");

  assert(footprintGap(ball, ballRadius, cone, coneRadius) > 0.1 && "shapes: the ball touches the cone");
  assert(footprintGap(cone, coneRadius, drum, 0.5 * drumLength) > 0.05 && "shapes: the cone touches the drum");
  assert(footprintGap(drum, 0.5 * drumLength, box, boxHalf.head<2>().norm()) > 0.05 && "shapes: the drum touches the box");
  // Each object's middle in view, with a margin of its smaller half-size (the box's corners may reach the edge).
  assert(ballInView(w, ball, 0.5 * ballRadius) && ballInView(w, cone + Eigen::Vector3d(0, 0, 0.5 * coneHeight), coneRadius) &&
         ballInView(w, drum, drumRadius) && ballInView(w, box, boxHalf.z()) && "shapes: an object out of view");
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
  const Eigen::Vector3d center{jitter(0.03), 0.8 + jitter(0.02), 1.2 + jitter(0.03)};
  addCurvedSurface(w, addSphere(w, center, radius, ballMat), "sphere");
  return w;
}

World makeCylinderWorld(std::uint64_t seed, double radius) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w = singleObjectWorld(rng);
  const int tubeMat = w.addMaterial({Pattern::Plain, {46, 100, 198}, 0.25f});
  // Upright, from below the image's bottom edge to above its top edge: only the side is seen.
  const Eigen::Vector3d base{jitter(0.03), 0.8 + jitter(0.02), -0.5};
  addCurvedSurface(w, addCylinder(w, base, Eigen::Vector3d::UnitZ(), radius, 3.5, tubeMat), "cylinder");
  return w;
}

}  // namespace arsurf::scene
