// The "room" scene: a room corner seen from eye height — floor, two walls, a table, a box, a cylinder, a sphere.
#include <cassert>
#include <cmath>
#include <numbers>

#include "arsurf/core/rng.h"
#include "scenes.h"

namespace arsurf::scene {

World makeRoomWorld(std::uint64_t seed) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double amplitude) { return rng.uniform(-amplitude, amplitude); };
  const double deg = std::numbers::pi / 180.0;

  World w;
  // The corner is the world origin; the walls are the planes y = 0 (on the left as the camera sees it) and
  // x = 0 (on the right); the room extends over x, y in [0, 6] m.
  constexpr double kRoom = 6.0, kWallHeight = 2.6;

  // Eye height of a standing person, looking down toward the corner.
  w.cameraPosition = {2.75 + jitter(0.08), 2.95 + jitter(0.08), 1.5 + jitter(0.05)};
  const double yaw = std::atan2(-w.cameraPosition.y(), -w.cameraPosition.x()) + jitter(3.0) * deg;
  w.cameraRotation = cameraLookRotation(yaw, (27.5 + jitter(2.5)) * deg, jitter(1.0) * deg);
  w.lightPosition = {2.0, 2.1, 2.5};
  w.lightRadius = 0.15;

  const int floorMat = w.addMaterial({Pattern::FloorTiles, {206, 199, 188}, 0.0f});
  const int leftMat = w.addMaterial({Pattern::WallPaint, {236, 231, 222}, 0.0f});
  const int rightMat = w.addMaterial({Pattern::WallPaint, {212, 223, 226}, 0.0f});
  const int woodMat = w.addMaterial({Pattern::Wood, {176, 124, 80}, 0.04f});
  const int legMat = w.addMaterial({Pattern::Plain, {110, 76, 52}, 0.0f});
  const int redMat = w.addMaterial({Pattern::Plain, {198, 54, 46}, 0.06f});
  const int blueMat = w.addMaterial({Pattern::Plain, {46, 100, 198}, 0.25f});
  const int yellowMat = w.addMaterial({Pattern::Plain, {246, 172, 38}, 0.35f});

  int s = addQuad(w, {0, 0, 0}, {kRoom, 0, 0}, {0, kRoom, 0}, floorMat);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addPlaneSurface("floor", {0, 0, 1}, {0, 0, 0});
  s = addQuad(w, {kRoom, 0, 0}, {-kRoom, 0, 0}, {0, 0, kWallHeight}, leftMat);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addPlaneSurface("wall-left", {0, 1, 0}, {0, 0, 0});
  s = addQuad(w, {0, 0, 0}, {0, kRoom, 0}, {0, 0, kWallHeight}, rightMat);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addPlaneSurface("wall-right", {1, 0, 0}, {0, 0, 0});

  // A table against the left wall.
  const double tableLength = 1.2 + jitter(0.06), tableDepth = 0.7, tableHeight = 0.75 + jitter(0.02);
  const Eigen::Vector3d table(1.52 + jitter(0.05), 0.40 + jitter(0.02), 0.0);
  addTable(w, table, tableLength, tableDepth, tableHeight, woodMat, legMat);

  // A box on the floor near the right wall, turned so that two of its sides face the camera at about 45°.
  const Eigen::Vector3d boxHalf(0.30 + jitter(0.015), 0.27 + jitter(0.015), 0.25 + jitter(0.015));
  const Eigen::Vector3d box(0.50 + jitter(0.04), 1.80 + jitter(0.04), boxHalf.z());
  const Eigen::Vector3d boxToCamera = w.cameraPosition - box;
  const double boxYaw = std::atan2(boxToCamera.y(), boxToCamera.x()) + (45.0 + jitter(10.0)) * deg;
  s = addBox(w, box, boxYaw, boxHalf, redMat);
  addBoxFaceSurface(w, s, 4, "box-top");
  addVisibleBoxSides(w, s, "box-front", "box-side");

  // An upright cylinder: its side is one curved surface, its top a plane.
  // Taller than the box (0.5 m), so that its top is not coplanar with the box top: planar recombination would
  // rightly join two coplanar tops, which is not what this scene is for.
  const double cylRadius = 0.15 + jitter(0.01), cylHeight = 0.64 + jitter(0.03);
  const Eigen::Vector3d cyl(1.61 + jitter(0.04), 1.19 + jitter(0.04), 0.0);
  s = addCylinder(w, cyl, Eigen::Vector3d::UnitZ(), cylRadius, cylHeight, blueMat);
  addCurvedSurface(w, s, "cylinder");
  addCylinderCapSurface(w, s, 1, "cylinder-top");

  // A ball resting on the floor: its centre one radius above it.
  const double ballRadius = 0.21 + jitter(0.015);
  const Eigen::Vector3d ball(1.27 + jitter(0.04), 1.62 + jitter(0.04), ballRadius);
  addCurvedSurface(w, addSphere(w, ball, ballRadius, yellowMat), "sphere");

  // The jitter ranges above keep the objects apart; these are the margins they were chosen with.
  const double boxReach = boxHalf.head<2>().norm();
  assert(footprintGap(ball, ballRadius, cyl, cylRadius) > 0.05 && "room: sphere and cylinder overlap");
  assert(footprintGap(ball, ballRadius, box, boxReach) > 0.0 && "room: sphere and box overlap");
  assert(footprintGap(cyl, cylRadius, box, boxReach) > 0.05 && "room: cylinder and box overlap");
  assert(cyl.y() - cylRadius > table.y() + 0.5 * tableDepth + 0.1 && "room: cylinder under the table");
  assert(box.x() - boxReach > 0.0 && table.y() - 0.5 * tableDepth > 0.0 && "room: an object in a wall");
  (void)boxReach;
  return w;
}

}  // namespace arsurf::scene
