// CGAL's Efficient RANSAC (Schnabel, Wahl and Klein 2007, as CGAL 5.5 implements it) as a typing baseline: planes,
// spheres, cylinders, cones and tori with the points each holds. The only file of the benchmarks that includes
// CGAL, whose headers are all templates and take a minute to compile.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"
#include "arsurf/eval/typing.h"

namespace arsurf::bench {

// CGAL::Shape_detection::Efficient_RANSAC::Parameters. The manual's example values but for the two distances,
// which CGAL leaves to the data's scale (its default, 1 % of the bounding box's diagonal, is 5-6 cm on a room and
// takes a box face and the floor under it for one shape): the sensor's noise and spacing at 2-3 m instead.
struct CgalParams {
  double probability = 0.05;      // the chance of missing the largest shape
  std::size_t minPoints = 500;    // a shape's least support
  double epsilon = 0.015;         // m, a point's greatest distance to its shape (3 σ of a Kinect at 2.5 m)
  double clusterEpsilon = 0.03;   // m, the greatest gap within one shape's points (5 pixels' spacing at 3 m)
  double normalThreshold = 0.9;   // cos of the greatest angle between a point's normal and its shape's (25.8°)
  int normalNeighbours = 12;      // k of CGAL::pca_estimate_normals
  unsigned seed = 1;              // of CGAL's default random generator, which the RANSAC draws from
};

struct CgalShapes {
  std::vector<std::uint32_t> labels;    // one per cloud point; 1..N = the shape holding it, 0 = none (or invalid)
  std::vector<eval::TypedShape> shapes; // label i + 1 ↔ shapes[i]; a torus is free-form
  double normalsMs = 0.0;               // CGAL::pca_estimate_normals on the valid points
  double ransacMs = 0.0;                // Efficient_RANSAC::preprocess() and detect()
  int counts[5] = {0, 0, 0, 0, 0};      // planes, spheres, cylinders, cones, tori found
};

core::Result<CgalShapes> runCgalRansac(const core::Cloud& cloud, const CgalParams& params);

std::string cgalVersion();  // "CGAL 5.5.1"

}  // namespace arsurf::bench
