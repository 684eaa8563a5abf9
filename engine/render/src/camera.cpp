// Camera: look-at and perspective matrices, orbit/pan/dolly, fitting, and the text form of an explicit camera.
#include "arsurf/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "arsurf/core/geometry.h"
#include "arsurf/core/parse.h"

namespace arsurf::render {
namespace {

// The closest the view direction may come to ±up during an orbit (radians): keeps the look-at basis defined.
constexpr float kMinPolar = 0.01f;
constexpr float kMinDistance = 1e-3f;  // m

bool parseVector(std::string_view text, Eigen::Vector3f& out) {
  const auto v = core::parseVector3(text);
  if (v) out = *v;
  return v.has_value();
}

}  // namespace

Camera::Camera(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up, float fovDeg)
    : eye_(eye), target_(target), up_(up.normalized()), fovDeg_(fovDeg) {}

Camera Camera::sensorView(const core::Cloud& cloud) {
  const double fy = cloud.intrinsics ? cloud.intrinsics->fy : 525.0;
  const double rows = cloud.organized() ? cloud.height : 480.0;
  const auto fov = static_cast<float>(core::radToDeg(2.0 * std::atan(0.5 * rows / fy)));
  return Camera({0, 0, 0}, {0, 0, 1}, {0, -1, 0}, fov);
}

Camera Camera::fit(const core::Cloud& cloud, float fovDeg) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    lo = lo.cwiseMin(cloud.positions[i]);
    hi = hi.cwiseMax(cloud.positions[i]);
  }
  if (lo.x() > hi.x()) return Camera({0, 0, -1}, {0, 0, 0}, {0, -1, 0}, fovDeg);  // no valid point
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * (hi - lo).norm(), kMinDistance);
  // From the sensor's side of the cloud when there is a sensor, up as the cloud says, else −y (a depth camera's).
  // Without a sensor (a prebuilt model, a scan), up as the cloud says, else +z (as the detector takes it), looking
  // down at 40° from the side of the first of −y, −z, −x that is not along up: a room's floor seen from above, not
  // from under it.
  const auto origin = cloud.sensorOrigin();
  Eigen::Vector3f back(0, 0, -1), up(0, -1, 0);
  if (origin) {
    back = *origin - centre;
    if (cloud.up) up = *cloud.up;
  } else {
    up = cloud.up ? cloud.up->normalized() : Eigen::Vector3f::UnitZ();
    Eigen::Vector3f side = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& axis : {Eigen::Vector3f(0, -1, 0), Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(-1, 0, 0)}) {
      side = axis - axis.dot(up) * up;
      if (side.norm() > 0.5f) break;
    }
    const float elevation = static_cast<float>(core::degToRad(40.0));
    back = std::cos(elevation) * side.normalized() + std::sin(elevation) * up;
  }
  if (back.norm() < kMinDistance) back = {0, 0, -1};
  back.normalize();
  const float dist = radius / std::sin(static_cast<float>(core::degToRad(0.5 * static_cast<double>(fovDeg))));
  return Camera(centre + dist * back, centre, up, fovDeg);
}

core::Result<Camera> Camera::parse(std::string_view text) {
  Eigen::Vector3f eye, target, up(0, -1, 0);
  bool hasEye = false, hasTarget = false;
  float fov = 50.0f;
  std::stringstream ss{std::string(text)};
  std::string part;
  while (std::getline(ss, part, ';')) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) return core::makeError("camera: '" + part + "' is not key=value");
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    if (key == "eye" || key == "target" || key == "up") {
      Eigen::Vector3f& v = key == "eye" ? eye : key == "target" ? target : up;
      if (!parseVector(value, v)) return core::makeError("camera: " + key + " takes x,y,z, got '" + value + "'");
      hasEye |= key == "eye";
      hasTarget |= key == "target";
    } else if (key == "fov") {
      try {
        std::size_t used = 0;
        fov = std::stof(value, &used);
        if (used != value.size()) throw std::invalid_argument(value);
      } catch (const std::exception&) {
        return core::makeError("camera: fov takes degrees, got '" + value + "'");
      }
      if (!(fov > 1.0f && fov < 179.0f)) return core::makeError("camera: fov must be in (1, 179) degrees");
    } else {
      return core::makeError("camera: unknown key '" + key + "' (keys: eye, target, up, fov)");
    }
  }
  if (!hasEye || !hasTarget) return core::makeError("camera: eye and target are required");
  if ((eye - target).norm() < kMinDistance) return core::makeError("camera: eye and target are the same point");
  if (up.norm() < 1e-6f || (eye - target).normalized().cross(up.normalized()).norm() < 1e-4f)
    return core::makeError("camera: up must not be zero nor along the view direction");
  return Camera(eye, target, up, fov);
}

std::string Camera::toString() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "eye=%g,%g,%g;target=%g,%g,%g;up=%g,%g,%g;fov=%g", double(eye_.x()),
                double(eye_.y()), double(eye_.z()), double(target_.x()), double(target_.y()), double(target_.z()),
                double(up_.x()), double(up_.y()), double(up_.z()), double(fovDeg_));
  return buf;
}

void Camera::orbit(float yawRad, float pitchRad) {
  Eigen::Vector3f offset = eye_ - target_;
  const float r = offset.norm();
  offset = Eigen::AngleAxisf(yawRad, up_) * offset;
  // Limit the pitch so that the angle between the offset and ±up stays in [kMinPolar, π − kMinPolar].
  const float polar = std::acos(std::clamp(offset.normalized().dot(up_), -1.0f, 1.0f));
  const float pi = static_cast<float>(std::numbers::pi);
  const float newPolar = std::clamp(polar - pitchRad, kMinPolar, pi - kMinPolar);
  const Eigen::Vector3f right = up_.cross(offset).normalized();
  offset = Eigen::AngleAxisf(polar - newPolar, right) * offset;
  eye_ = target_ + offset.normalized() * r;
}

void Camera::pan(float dx, float dy) {
  const Eigen::Vector3f forward = (target_ - eye_).normalized();
  const Eigen::Vector3f right = forward.cross(up_).normalized();
  const Eigen::Vector3f trueUp = right.cross(forward);
  const float height = 2.0f * distance() * std::tan(static_cast<float>(core::degToRad(0.5 * static_cast<double>(fovDeg_))));
  const Eigen::Vector3f move = (dx * right + dy * trueUp) * height;
  eye_ += move;
  target_ += move;
}

void Camera::pivotAt(const Eigen::Vector3f& pivot) {
  if (!pivot.allFinite() || (pivot - eye_).norm() < kMinDistance) return;
  const Eigen::Vector3f look = (pivot - eye_).normalized();
  if (std::abs(look.dot(up_.normalized())) > 0.999f) return;  // straight along up: the view would have no "up"
  target_ = pivot;
}

void Camera::dolly(float factor) {
  if (!(factor > 0.0f) || !std::isfinite(factor)) return;
  const Eigen::Vector3f offset = eye_ - target_;
  const float r = std::max(offset.norm() * factor, kMinDistance);
  eye_ = target_ + offset.normalized() * r;
}

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f f = (target_ - eye_).normalized();
  const Eigen::Vector3f s = f.cross(up_).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye_);
  m(1, 3) = -u.dot(eye_);
  m(2, 3) = f.dot(eye_);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect, float nearM, float farM) const {
  const float t = 1.0f / std::tan(static_cast<float>(core::degToRad(0.5 * static_cast<double>(fovDeg_))));
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (farM + nearM) / (nearM - farM);
  p(2, 3) = 2.0f * farM * nearM / (nearM - farM);
  p(3, 2) = -1.0f;
  return p;
}

}  // namespace arsurf::render
