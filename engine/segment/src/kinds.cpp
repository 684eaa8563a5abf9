// Kinds of surfaces from gravity, size and height (docs/method.md §5.2).
#include "arsurf/segment/kinds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace arsurf::segment {
namespace {

using core::Orientation;
using core::SurfaceKind;

constexpr float kFloorArea = 1.0f;         // m²: the least floor that sets the floor's height
constexpr float kFloorBelowSensor = 1.0f;  // m: a hand-held or head-worn sensor is higher above a floor than this
constexpr float kSameHeight = 0.05f;       // m: planes facing up this close to the floor's height are floor
constexpr float kTableLow = 0.55f, kTableHigh = 1.1f, kTableArea = 0.15f;
constexpr float kSeatLow = 0.3f, kSeatArea = 0.1f;
constexpr float kTableBelowSensorLow = 0.3f;     // m: without a floor, a table is seen from this high above ...
constexpr float kCeilingArea = 1.0f, kCeilingAboveFloor = 1.8f, kCeilingAboveSensor = 0.3f;
constexpr float kWallArea = 1.0f, kLongWallArea = 0.5f, kLongWall = 1.5f;

// How far x is inside [lo, hi], over `scale`, clamped to [0, 1] (1: at least `scale` inside).
float inside(float x, float lo, float hi, float scale) {
  return std::clamp(std::min(x - lo, hi - x) / scale, 0.0f, 1.0f);
}
float above(float x, float lo, float scale) { return std::clamp((x - lo) / scale, 0.0f, 1.0f); }

// The confidence of a choice whose deciding margins (each 0..1) are given: 0.5 at a threshold, 1 well within.
float confidence(std::initializer_list<float> margins) {
  float m = 1.0f;
  for (float x : margins) m = std::min(m, x);
  return 0.5f + 0.5f * m;
}

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// How level a surface's normal is against up: 1 when it faces straight up or down (within 5°), 0 at 15°.
float levelness(const Eigen::Vector3f& n, const Eigen::Vector3f& up) {
  const double deg = std::acos(std::min(1.0, std::abs(double(n.dot(up))))) * kDegPerRad;
  return std::clamp(float((15.0 - deg) / 10.0), 0.0f, 1.0f);
}
// How upright it is: 1 within 5° of vertical, 0 at 15°.
float uprightness(const Eigen::Vector3f& n, const Eigen::Vector3f& up) {
  const double deg = std::abs(std::asin(std::clamp(double(n.dot(up)), -1.0, 1.0))) * kDegPerRad;
  return std::clamp(float((15.0 - deg) / 10.0), 0.0f, 1.0f);
}

}  // namespace

std::optional<Eigen::Vector3f> supportUp(const core::Cloud& cloud, const core::Segmentation& seg) {
  if (!cloud.sensorOrigin()) return std::nullopt;
  const Eigen::Vector3f sensorUp = -Eigen::Vector3f::UnitY();
  const float minCos = float(std::cos(60.0 * std::numbers::pi / 180.0));
  std::optional<Eigen::Vector3f> best;
  float bestScore = 0.0f;
  for (const core::Surface& s : seg.surfaces) {
    if (s.type != core::SurfaceType::Plane || s.pointCount == 0) continue;
    const float c = s.normal.dot(sensorUp);  // normals face the sensor: a support seen from above has c > 0
    if (c < minCos) continue;
    const float score = s.area * c * c;
    if (score > bestScore) bestScore = score, best = s.normal.normalized();
  }
  return best;
}

void assignKinds(const core::Cloud& cloud, core::Segmentation& seg) {
  const Eigen::Vector3f up = seg.up.normalized();
  const std::optional<Eigen::Vector3f> sensor = cloud.sensorOrigin();
  const auto height = [&](const core::Surface& s) { return up.dot(s.centroid); };
  const auto belowSensor = [&](const core::Surface& s) { return sensor ? up.dot(*sensor - s.centroid) : 0.0f; };
  const auto isPlane = [](const core::Surface& s) { return s.type == core::SurfaceType::Plane && s.pointCount > 0; };

  // The floor's height: the lowest plane facing up of kFloorArea or more (seen from at least kFloorBelowSensor
  // above, with a sensor).
  std::optional<float> floor;
  for (const core::Surface& s : seg.surfaces) {
    if (!isPlane(s) || s.orientation != Orientation::HorizontalUp || s.area < kFloorArea) continue;
    if (sensor && belowSensor(s) < kFloorBelowSensor) continue;
    if (!floor || height(s) < *floor) floor = height(s);
  }
  // Without a floor, the table a sensor looks down on: the largest plane facing up, seen from 0.3-1.1 m above.
  const core::Surface* support = nullptr;
  if (!floor && sensor)
    for (const core::Surface& s : seg.surfaces)
      if (isPlane(s) && s.orientation == Orientation::HorizontalUp && s.area >= kTableArea &&
          belowSensor(s) >= kTableBelowSensorLow && belowSensor(s) <= kTableHigh && (!support || s.area > support->area))
        support = &s;

  for (core::Surface& s : seg.surfaces) {
    if (s.kindByUser) continue;
    SurfaceKind kind = SurfaceKind::Other;
    float conf = 0.5f;
    if (isPlane(s)) {
      const float level = levelness(s.normal, up);
      const float h = height(s);
      if (s.orientation == Orientation::HorizontalUp) {
        if (floor && std::abs(h - *floor) <= kSameHeight) {
          kind = SurfaceKind::Floor;
          conf = confidence({level, inside(h - *floor, -kSameHeight, kSameHeight, 0.5f * kSameHeight)});
        } else if (floor && h - *floor >= kTableLow && h - *floor <= kTableHigh && s.area >= kTableArea) {
          kind = SurfaceKind::Table;
          conf = confidence({level, inside(h - *floor, kTableLow, kTableHigh, 0.1f), above(s.area, kTableArea, 0.2f)});
        } else if (floor && h - *floor >= kSeatLow && h - *floor < kTableLow && s.area >= kSeatArea) {
          kind = SurfaceKind::Seat;
          conf = confidence({level, inside(h - *floor, kSeatLow, kTableLow, 0.05f), above(s.area, kSeatArea, 0.1f)});
        } else if (&s == support) {
          kind = SurfaceKind::Table;
          conf = confidence({level, inside(belowSensor(s), kTableBelowSensorLow, kTableHigh, 0.1f),
                             above(s.area, kTableArea, 0.2f)});
        }
      } else if (s.orientation == Orientation::HorizontalDown && s.area >= kCeilingArea &&
                 ((floor && h - *floor >= kCeilingAboveFloor) || (sensor && -belowSensor(s) >= kCeilingAboveSensor))) {
        kind = SurfaceKind::Ceiling;
        conf = confidence({level, above(s.area, kCeilingArea, 1.0f)});
      } else if (s.orientation == Orientation::Vertical &&
                 (s.area >= kWallArea || (s.area >= kLongWallArea && s.extent.x() >= kLongWall))) {
        kind = SurfaceKind::Wall;
        conf = confidence({uprightness(s.normal, up), std::max(above(s.area, kWallArea, 1.0f), above(s.extent.x(), kLongWall, 0.5f))});
      }
    }
    s.kind = kind;
    s.kindConfidence = conf;
  }
}

}  // namespace arsurf::segment
