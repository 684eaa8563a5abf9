// Camera: a GL-free perspective camera that orbits, pans and dollies about a target — driven by the viewer's mouse,
// by the command line's explicit cameras and by tests alike.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::render {

// Looks from `eye` at `target` with `up` roughly up; a vertical field of view in degrees. World = the cloud's frame.
// Matrices follow OpenGL's conventions: the view looks down −z, clip space is [−1, 1]³, column vectors.
class Camera {
 public:
  Camera() = default;
  Camera(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up, float fovDeg);

  // The depth sensor's own view of an organized cloud: eye at the origin, looking down +z with +y down (OpenNI),
  // the vertical field of view from the intrinsics (or Kinect's 525 px focal length at 480 rows).
  static Camera sensorView(const core::Cloud& cloud);

  // Frames the valid points of `cloud`: looks at the centre of their bounding box from the sensor's side (or, when
  // there is no sensor, down at 40° with the cloud's up, else +z, up), far enough back for the bounding sphere to
  // fit the field of view.
  static Camera fit(const core::Cloud& cloud, float fovDeg = 50.0f);

  // "eye=x,y,z;target=x,y,z;up=x,y,z;fov=deg" (up and fov optional: 0,-1,0 and 50). Errors name the bad part.
  static core::Result<Camera> parse(std::string_view text);
  std::string toString() const;

  // Rotates the eye about the target: `yawRad` about `up`, `pitchRad` about the camera's right axis, stopping
  // short of looking straight along `up` so the view never flips.
  void orbit(float yawRad, float pitchRad);
  // Moves eye and target together in the view plane by fractions of the view's height at the target's distance
  // (dx right, dy up), so a drag across the window moves the scene by about the same amount at any zoom.
  void pan(float dx, float dy);
  // Moves the eye toward the target by a factor: distance *= factor (factor < 1 comes closer), never onto it.
  void dolly(float factor);
  // Makes `pivot` the target: the eye stays where it is and turns to look at it, so `pivot` comes to the middle of
  // the picture and orbiting and dollying turn about it (the viewer's double-click). A pivot at the eye, or
  // straight along `up` from it, is ignored.
  void pivotAt(const Eigen::Vector3f& pivot);

  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect, float nearM = 0.05f, float farM = 100.0f) const;

  const Eigen::Vector3f& eye() const { return eye_; }
  const Eigen::Vector3f& target() const { return target_; }
  const Eigen::Vector3f& up() const { return up_; }
  float fovDeg() const { return fovDeg_; }
  float distance() const { return (eye_ - target_).norm(); }

 private:
  Eigen::Vector3f eye_{0, 0, 0}, target_{0, 0, 1}, up_{0, -1, 0};
  float fovDeg_ = 50.0f;
};

}  // namespace arsurf::render
