// The "clutter" scene: a cluttered table top seen by a Kinect from close above, as in the mOSD table-top dataset
// (Richtsfeld et al. 2012) — books (one on another), a flat box, a plate, an upturned bowl and a can lying down.
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "arsurf/core/rng.h"
#include "ray_caster.h"
#include "scenes.h"

namespace arsurf::scene {

namespace {

// A book or a flat box lying on a support whose top is at foot.z(): its top and the two sides the camera sees are
// the surfaces "NAME-top", "NAME-front" and "NAME-side". Returns the shape.
int addSlab(World& w, const std::string& name, const Eigen::Vector3d& foot, double yaw, const Eigen::Vector3d& half,
            int material) {
  const int s = addBox(w, foot + Eigen::Vector3d(0, 0, half.z()), yaw, half, material);
  addBoxFaceSurface(w, s, 4, name + "-top");
  addVisibleBoxSides(w, s, (name + "-front").c_str(), (name + "-side").c_str());
  return s;
}

// Whether a rectangle of half-extents `half`, turned by `yaw` and centred at `offset` in the frame of a rectangle of
// half-extents `base` (both about their centres), lies inside it with `margin` to spare.
[[maybe_unused]] bool liesWithin(const Eigen::Vector2d& offset, double yaw, const Eigen::Vector2d& half,
                                 const Eigen::Vector2d& base, double margin) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return std::abs(offset.x()) + c * half.x() + s * half.y() <= base.x() - margin &&
         std::abs(offset.y()) + s * half.x() + c * half.y() <= base.y() - margin;
}

// An object's footprint on the table as a circle (it holds the object at any yaw) and its height, for the asserts.
struct Footprint {
  Eigen::Vector3d center;  // on the table top
  double radius = 0.0;
  double height = 0.0;
};

}  // namespace

World makeClutterWorld(std::uint64_t seed) {
  core::Rng rng(streamSeed(seed, 1));
  const auto jitter = [&rng](double a) { return rng.uniform(-a, a); };
  World w;

  // The table's long side faces the camera; its far edge is 1.8 m before the back wall (y = 0), far enough for a
  // strip of floor to show between them over the table.
  constexpr double kLength = 1.6, kDepth = 1.0, kWallGap = 1.8;
  const double tableHeight = 0.74 + jitter(0.02);
  const Eigen::Vector3d table(0.0, kWallGap + 0.5 * kDepth, 0.0);  // the centre of its footprint
  // A Kinect on a tripod at the table's near edge, 0.68 m above the top and 0.9 m back from its centre (1.1 m from
  // it), pitched down 40°: the table fills the picture below a band of wall.
  placeFacingCamera(w, rng, table.y() + 0.9, tableHeight + 0.68, 40.0);
  w.lightPosition = {0.3, table.y() + 0.1, 2.5};
  w.lightRadius = 0.15;

  const int floorMat = w.addMaterial({Pattern::FloorTiles, {206, 199, 188}, 0.0f});
  const int wallMat = w.addMaterial({Pattern::WallPaint, {232, 226, 214}, 0.0f});
  const int woodMat = w.addMaterial({Pattern::Wood, {186, 140, 96}, 0.04f});
  const int legMat = w.addMaterial({Pattern::Plain, {110, 76, 52}, 0.0f});
  const int pagesMat = w.addMaterial({Pattern::Plain, {238, 230, 210}, 0.0f});
  const int redCover = w.addMaterial({Pattern::Plain, {150, 36, 40}, 0.08f});
  const int blueCover = w.addMaterial({Pattern::Plain, {38, 66, 132}, 0.08f});
  const int greenCover = w.addMaterial({Pattern::Plain, {48, 108, 72}, 0.08f});
  const int boxMat = w.addMaterial({Pattern::Plain, {222, 128, 50}, 0.12f});
  const int plateMat = w.addMaterial({Pattern::Plain, {242, 242, 236}, 0.35f});
  const int bowlMat = w.addMaterial({Pattern::Plain, {64, 146, 156}, 0.3f});
  const int canMat = w.addMaterial({Pattern::Plain, {196, 40, 44}, 0.35f});
  const int lidMat = w.addMaterial({Pattern::Plain, {188, 190, 194}, 0.5f});

  int s = addQuad(w, {-3, 0, 0}, {6, 0, 0}, {0, 5, 0}, floorMat);
  w.shapes[static_cast<std::size_t>(s)].parts[0].surface = w.addPlaneSurface("floor", {0, 0, 1}, {0, 0, 0});
  addBackWall(w, "wall", 3.0, 2.6, wallMat);
  addTable(w, table, kLength, kDepth, tableHeight, woodMat, legMat);

  // The objects lie in two loose rows on the table, each at its own spot (x to the camera's left, y toward the
  // camera) jittered by 2 cm; the books and the box at any yaw.
  const Eigen::Vector3d top = table + Eigen::Vector3d(0, 0, tableHeight);  // the centre of the table top
  const auto onTable = [&](double x, double y) -> Eigen::Vector3d {
    return top + Eigen::Vector3d{x + jitter(0.02), y + jitter(0.02), 0.0};
  };
  const auto anyYaw = [&rng] { return rng.uniform(0.0, std::numbers::pi); };  // a rectangle repeats every 180°
  // A book's cover is its top, bottom and spine (local -y); its other three sides show the pages.
  const auto asBook = [&w, pagesMat](int shape) {
    for (const std::size_t part : {0, 1, 2}) w.shapes[static_cast<std::size_t>(shape)].parts[part].material = pagesMat;
  };

  // Back row, from the camera's left: a large book with a small one on it, a plate, a flat box.
  const Eigen::Vector3d book1Half{0.155 + jitter(0.005), 0.115 + jitter(0.005), 0.014 + jitter(0.0005)};
  const Eigen::Vector3d book1 = onTable(0.42, -0.22);
  const double book1Yaw = anyYaw();
  const int book1Shape = addSlab(w, "book1", book1, book1Yaw, book1Half, redCover);
  asBook(book1Shape);
  // Put down on the stack off-centre and a little askew, as one does; the stack is at most 4.8 cm high.
  const Eigen::Vector3d book2Half{0.09 + jitter(0.004), 0.066 + jitter(0.003), 0.009 + jitter(0.0005)};
  const Eigen::Vector3d book2Offset{-0.02 + jitter(0.01), jitter(0.01), 2.0 * book1Half.z()};
  const double book2Turn = jitter(12.0) * kDeg;
  const Eigen::Matrix3d book1Frame = w.shapes[static_cast<std::size_t>(book1Shape)].frame;
  asBook(addSlab(w, "book2", book1 + book1Frame * book2Offset, book1Yaw + book2Turn, book2Half, blueCover));

  const double plateRadius = 0.115 + jitter(0.008), plateHeight = 0.017 + jitter(0.002);
  const Eigen::Vector3d plate = onTable(0.02, -0.30);
  s = addCylinder(w, plate, Eigen::Vector3d::UnitZ(), plateRadius, plateHeight, plateMat);
  addCurvedSurface(w, s, "plate-rim");
  addCylinderCapSurface(w, s, 1, "plate-top");

  const Eigen::Vector3d box1Half{0.11 + jitter(0.005), 0.08 + jitter(0.005), 0.0225 + jitter(0.001)};
  const Eigen::Vector3d box1 = onTable(-0.42, -0.17);
  addSlab(w, "box1", box1, anyYaw(), box1Half, boxMat);

  // Front row: a thin book (1.5–1.7 cm: its top is still some 8 sigmas of the sensor's noise above the table), an
  // upturned bowl, a can lying on its side.
  const Eigen::Vector3d book3Half{0.12 + jitter(0.005), 0.085 + jitter(0.005), 0.008 + jitter(0.0004)};
  const Eigen::Vector3d book3 = onTable(0.30, 0.19);
  asBook(addSlab(w, "book3", book3, anyYaw(), book3Half, greenCover));

  // The bowl is a dome of less than a hemisphere: a sphere of radius (base² + height²) / (2 height) cut by the table.
  const double bowlBase = 0.085 + jitter(0.005), bowlHeight = 0.055 + jitter(0.005);
  const Eigen::Vector3d bowl = onTable(-0.04, 0.10);
  const double bowlSphere = (bowlBase * bowlBase + bowlHeight * bowlHeight) / (2.0 * bowlHeight);
  addCurvedSurface(w, addCap(w, bowl, Eigen::Vector3d::UnitZ(), bowlSphere, bowlHeight, bowlMat), "bowl");

  // The can's axis is level, turned 35–65° from the direction to the camera: its end at +axis faces the camera
  // obliquely, its other end away.
  const double canRadius = 0.037 + jitter(0.002), canLength = 0.12 + jitter(0.005);
  const Eigen::Vector3d can = onTable(-0.36, 0.24);  // the middle of the line it touches the table along
  const Eigen::Vector3d toCamera = w.cameraPosition - can;
  const double canYaw = std::atan2(toCamera.y(), toCamera.x()) + (50.0 + jitter(15.0)) * kDeg;
  const Eigen::Vector3d canAxis(std::cos(canYaw), std::sin(canYaw), 0.0);
  s = addCylinder(w, can + Eigen::Vector3d(0, 0, canRadius) - 0.5 * canLength * canAxis, canAxis, canRadius, canLength,
                  canMat);
  w.shapes[static_cast<std::size_t>(s)].parts[1].material = lidMat;
  w.shapes[static_cast<std::size_t>(s)].parts[2].material = lidMat;
  addCurvedSurface(w, s, "can");
  addCylinderCapSurface(w, s, 1, "can-end");

  // The margins the spots and jitter ranges above were chosen with: every object wholly on the table and in view,
  // a centimetre or more between any two, the small book wholly on the large one.
  const std::array<Footprint, 6> footprints = {{
      {book1, book1Half.head<2>().norm(), 2.0 * (book1Half.z() + book2Half.z())},
      {plate, plateRadius, plateHeight},
      {box1, box1Half.head<2>().norm(), 2.0 * box1Half.z()},
      {book3, book3Half.head<2>().norm(), 2.0 * book3Half.z()},
      {bowl, bowlBase, bowlHeight},
      {can, std::hypot(0.5 * canLength, canRadius), 2.0 * canRadius},
  }};
  for (std::size_t i = 0; i < footprints.size(); ++i) {
    assert(liesWithin((footprints[i].center - top).head<2>(), 0.0, Eigen::Vector2d::Constant(footprints[i].radius),
                      {0.5 * kLength, 0.5 * kDepth}, 0.05) &&
           "clutter: an object off the table");
    assert(ballInView(w, footprints[i].center + Eigen::Vector3d(0, 0, 0.5 * footprints[i].height),
                      std::hypot(footprints[i].radius, 0.5 * footprints[i].height)) &&
           "clutter: an object out of view");
    for (std::size_t j = i + 1; j < footprints.size(); ++j) {
      assert(footprintGap(footprints[i].center, footprints[i].radius, footprints[j].center, footprints[j].radius) >
                 0.01 &&
             "clutter: two objects touch");
    }
  }
  assert(liesWithin(book2Offset.head<2>(), book2Turn, book2Half.head<2>(), book1Half.head<2>(), 0.005) &&
         "clutter: the small book overhangs the large one");
  assert(canAxis.head<2>().dot(toCamera.head<2>()) > 0.0 && "clutter: the can's end turned away");
  return w;
}

}  // namespace arsurf::scene
