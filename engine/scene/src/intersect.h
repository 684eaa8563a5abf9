// Ray–shape intersection for the built-in scenes' ray caster (quads, oriented boxes, finite cylinders, spheres,
// spherical caps, cones).
#pragma once

#include <Eigen/Core>
#include <limits>

#include "world.h"

namespace arsurf::scene {

// The nearest intersection of a ray o + t·d with a shape, t in (tMin, tMax). `d` need not be unit; t is in units
// of |d| (the ray caster passes d with z = 1, so t is the depth).
struct Hit {
  double t = std::numeric_limits<double>::infinity();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, outward (quads: their +axis 2)
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();      // metres in the part's own coordinates, for textures
                                                     // (quads, boxes and flat caps; (0, height) on a cylinder
                                                     // side, zero on a sphere or a dome)
  int shape = -1;
  int part = 0;
  bool found() const { return shape >= 0; }
};

// Updates `hit` when shape `index` is hit nearer than hit.t. Returns whether it was.
bool intersect(const Shape& shape, int index, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin,
               Hit& hit);

}  // namespace arsurf::scene
