// Placement: the pose at which an AR model stands on a detected surface (docs/method.md §6, paper §3.D) — a RANSAC
// plane fit on the surface's own points, refined by least squares on the inliers, in ARCore's frame convention.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::ar {

struct PlacementParams {
  float inlierDistanceM = 0.0f;  // RANSAC inlier band, m; 0 = 2.5 σ of the sensor's noise at the surface's depth
                                 // (clouds with a sensor), else of the surface's measured σ, at least 1 cm
  int iterations = 200;          // RANSAC hypotheses
  std::uint64_t seed = 1;        // RANSAC's random seed: the same pose every run
  float localRadiusM = 0.15f;    // curved surfaces: fit only the points within this distance of the hit point
  float onSurfaceM = 0.03f;      // a hit point farther than this from every point of the surface is refused
  bool operator==(const PlacementParams&) const = default;
};

struct Placement {
  // Model → cloud frame: +Y the surface normal (a floor's up, a ceiling's down, else toward the eye), X in the
  // plane perpendicular to the view ray,
  // Z = X × Y (ARCore's convention); the origin on the fitted plane.
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // m, on the plane
  Eigen::Vector3f normal = Eigen::Vector3f::UnitY();   // unit
  float inlierRatio = 0.0f;  // inliers / points fitted
  float rmsM = 0.0f;         // RMS distance of the inliers to the refined plane
  std::size_t pointsFitted = 0;
  bool local = false;        // fitted around the hit point (a curved surface)
  // Standing upright against the surface (uprightAgainst): the pose's Z leaves the plane and modelPose puts the
  // model's back, not its middle, at the position.
  bool backToPlane = false;
};

// Places on surface `surfaceId` of `seg`: at `at` (projected onto the fitted plane) or, without it, at the centre of
// the inliers; `eye` is the viewer's position (orients the X axis, and the normal of a surface that is not
// horizontal). Errors: no such surface, too few
// points, `at` off the surface (farther than onSurfaceM from all its points).
core::Result<Placement> placeOnSurface(const core::Cloud& cloud, const core::Segmentation& seg,
                                       std::uint32_t surfaceId, const std::optional<Eigen::Vector3f>& at,
                                       const Eigen::Vector3f& eye, const PlacementParams& params = {});

// A placement moved onto the axis of the cylinder it stands on the top of (`--snap axis`): of the surfaces fitted
// as cylinders (Surface::primitive), the one whose axis is within 10° of the placement's normal and meets its
// plane nearest the placement, within 1.5 of its radii (a model dropped on a drum's or a can's top, anywhere on
// it). The position goes to where the axis meets the plane; the frame's axes stay. Returns the cylinder's id and the
// moved placement; nothing when no cylinder's axis meets the plane there.
struct AxisSnap {
  std::uint32_t cylinder = 0;
  Placement placement;
};
std::optional<AxisSnap> snapToAxis(const core::Segmentation& seg, const Placement& placement);

// A model standing upright against a placement's plane (`place --upright`: a wall), its back to it: the pose's +Y
// `up`, its +Z the plane's normal made level (out of the wall), X = Y × Z; the position dropped along up onto the
// floor (the lowest plane of kind Floor below it, where the vertical line meets its plane), or the placement's own
// when there is none. Fails when the plane is within 30° of level (there is no wall to lean on).
core::Result<Placement> uprightAgainst(const Placement& onPlane, const core::Segmentation& seg,
                                       const Eigen::Vector3f& up);

// The surface to stand things on: the largest facing up (Orientation::HorizontalUp), e.g. the floor; failing that
// the largest plane whose normal is within `maxTiltDeg` of `up` (a tilted camera's "up" guess is off by its tilt:
// a Kinect looking down at a table sees the table as sloped); 0 when there is none.
std::uint32_t largestHorizontalSurface(const core::Segmentation& seg,
                                       const Eigen::Vector3f& up = Eigen::Vector3f::Zero(), float maxTiltDeg = 45.0f);

// The model → cloud matrix that stands `model` on a placement: scaled uniformly to `heightM` metres tall (along its
// +Y; 0 keeps its own size, glTF's units being metres), turned by `yawDeg` about the normal, its lowest point (its
// base) on the plane, its X/Z centre at the placement's position (with backToPlane, its back: its least Z).
Eigen::Matrix4f modelPose(const core::Model& model, const Placement& placement, float heightM = 0.0f,
                          float yawDeg = 0.0f);

}  // namespace arsurf::ar
