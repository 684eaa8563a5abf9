// Synthetic clouds for the navigation tests, with geometry known exactly: points on rectangles (floors, walls, box
// faces) at a given spacing, with Gaussian noise along the rectangle's normal. "Up" is +z.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>

#include "arsurf/core/cloud.h"
#include "arsurf/core/rng.h"

namespace arsurf::test {

// Points o + a·u + b·v for a in [0, |u|], b in [0, |v|] every `spacing` metres, displaced along u × v by N(0, σ²).
inline void addRect(core::Cloud& c, const Eigen::Vector3f& o, const Eigen::Vector3f& u, const Eigen::Vector3f& v,
                    float spacing, float sigma, core::Rng& rng) {
  const Eigen::Vector3f n = u.cross(v).normalized();
  const int nu = static_cast<int>(u.norm() / spacing), nv = static_cast<int>(v.norm() / spacing);
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Eigen::Vector3f p = o + u * (float(i) / float(std::max(nu, 1))) + v * (float(j) / float(std::max(nv, 1)));
      c.positions.push_back(p + n * (sigma * float(rng.normal())));
    }
  c.width = static_cast<std::uint32_t>(c.positions.size());
}

// A closed box (its five visible faces: four sides and the top) standing on z = 0.
inline void addBox(core::Cloud& c, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float spacing, float sigma,
                   core::Rng& rng) {
  const Eigen::Vector3f d = hi - lo;
  addRect(c, Eigen::Vector3f(lo.x(), lo.y(), hi.z()), {d.x(), 0, 0}, {0, d.y(), 0}, spacing, sigma, rng);  // top
  addRect(c, lo, {d.x(), 0, 0}, {0, 0, d.z()}, spacing, sigma, rng);
  addRect(c, Eigen::Vector3f(lo.x(), hi.y(), lo.z()), {d.x(), 0, 0}, {0, 0, d.z()}, spacing, sigma, rng);
  addRect(c, lo, {0, d.y(), 0}, {0, 0, d.z()}, spacing, sigma, rng);
  addRect(c, Eigen::Vector3f(hi.x(), lo.y(), lo.z()), {0, d.y(), 0}, {0, 0, d.z()}, spacing, sigma, rng);
}

}  // namespace arsurf::test
