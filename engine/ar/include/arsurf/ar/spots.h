// Where placed models stand and how they move, as the front ends need it: a spot of a surface in view, the nearest
// point to a position, a placement following its surface over a stream, sliding along its plane, and the footprint
// a model covers (the towers the enemies go around). Geometry only: no window, no GL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "arsurf/ar/placement.h"
#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::ar {

// The point of surface `id` nearest the view axis (from `eye` along `ahead`, unit), pulled `insetM` toward the
// surface's centroid (so a model stood there is in sight and not on an edge). The centroid when the surface has no
// point.
Eigen::Vector3f spotInView(const core::Cloud& cloud, const core::Segmentation& seg, std::uint32_t id,
                           const Eigen::Vector3f& eye, const Eigen::Vector3f& ahead, float insetM = 0.1f);

// The largest plane facing up other than `floor` (a table, a shelf: a raised support); 0 when there is none.
std::uint32_t largestRaisedSurface(const core::Segmentation& seg, std::uint32_t floor);

// The valid point nearest `at`; none in a cloud without valid points.
std::optional<std::uint32_t> nearestValidPoint(const core::Cloud& cloud, const Eigen::Vector3f& at);

// A placement in a new frame of a stream: moved by the camera's `motion` (the previous frame's coordinates → this
// one's), then, when `surface` (its surface in this frame, null when the frame does not show it) is a plane, set
// back onto that plane (shifted along the normal and turned so its up is the plane's normal), so the motion's
// errors do not add up over the frames. Its turn about the normal stays.
Placement followSurface(const Placement& p, const Eigen::Isometry3f& motion, const core::Surface* surface);

// Where the ray from `from` through `to` meets the placement's plane ahead of `from`; none when it runs along the
// plane or meets it behind.
std::optional<Eigen::Vector3f> rayOnPlane(const Placement& p, const Eigen::Vector3f& from, const Eigen::Vector3f& to);

// The placement shifted within its plane to `at` (a point of the plane), pose and position together.
Placement slidTo(const Placement& p, const Eigen::Vector3f& at);

// The radius of the circle a model covers on its surface: half its larger width across X and Z, scaled as it is
// drawn `heightM` tall (0: its own size).
float footprintRadius(const core::Model& model, float heightM);

}  // namespace arsurf::ar
