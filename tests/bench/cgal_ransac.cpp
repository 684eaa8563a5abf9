// runCgalRansac(): CGAL's normals and Efficient RANSAC on a cloud's valid points, as a user of CGAL runs them.
#include "cgal_ransac.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/version_macros.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <numbers>
#include <tuple>
#include <utility>

#include "bench_method.h"

namespace arsurf::bench {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// A point, its normal, and its index in the cloud: Efficient RANSAC reorders its input while it builds its octrees,
// and the shapes' point indices are into the reordered range.
using PointWithNormal = std::tuple<Kernel::Point_3, Kernel::Vector_3, std::uint32_t>;
using Points = std::vector<PointWithNormal>;
using PointMap = CGAL::Nth_of_tuple_property_map<0, PointWithNormal>;
using NormalMap = CGAL::Nth_of_tuple_property_map<1, PointWithNormal>;
using Traits = CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, Points, PointMap, NormalMap>;
using Ransac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using Plane = CGAL::Shape_detection::Plane<Traits>;
using Sphere = CGAL::Shape_detection::Sphere<Traits>;
using Cylinder = CGAL::Shape_detection::Cylinder<Traits>;
using Cone = CGAL::Shape_detection::Cone<Traits>;
using Torus = CGAL::Shape_detection::Torus<Traits>;


Eigen::Vector3f toEigen(const Kernel::Vector_3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

eval::TypedShape typed(const Ransac::Shape& shape, int counts[5]) {
  eval::TypedShape t;
  if (const auto* p = dynamic_cast<const Plane*>(&shape)) {
    t.shape = core::Shape::Plane;
    t.normal = toEigen(p->plane_normal()).normalized();
    ++counts[0];
  } else if (const auto* s = dynamic_cast<const Sphere*>(&shape)) {
    t.shape = core::Shape::Sphere;
    t.radius = float(s->radius());
    ++counts[1];
  } else if (const auto* c = dynamic_cast<const Cylinder*>(&shape)) {
    t.shape = core::Shape::Cylinder;
    t.axis = toEigen(c->axis().to_vector()).normalized();
    t.radius = float(c->radius());
    ++counts[2];
  } else if (const auto* k = dynamic_cast<const Cone*>(&shape)) {
    t.shape = core::Shape::Cone;
    t.axis = toEigen(k->axis()).normalized();
    t.halfAngleDeg = float(double(k->angle()) * 180.0 / std::numbers::pi);
    ++counts[3];
  } else {
    t.shape = core::Shape::FreeForm;  // a torus: no built-in scene has one
    ++counts[4];
  }
  return t;
}

}  // namespace

core::Result<CgalShapes> runCgalRansac(const core::Cloud& cloud, const CgalParams& params) {
  try {
    CgalShapes out;
    Points points;
    points.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud.isValid(i)) continue;
      const auto& p = cloud.positions[i];
      points.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Vector_3(0, 0, 0), std::uint32_t(i));
    }
    if (points.size() < params.minPoints) return core::makeError("CGAL RANSAC: fewer valid points than min_points");

    auto t0 = Clock::now();
    CGAL::pca_estimate_normals<CGAL::Sequential_tag>(
        points, params.normalNeighbours,
        CGAL::parameters::point_map(PointMap()).normal_map(NormalMap()));
    out.normalsMs = msSince(t0);

    // The RANSAC draws from CGAL's process-wide generator, seeded from the clock: reseeded, a run is repeatable.
    CGAL::get_default_random() = CGAL::Random(params.seed);
    t0 = Clock::now();
    Ransac ransac;
    ransac.set_input(points);
    ransac.add_shape_factory<Plane>();
    ransac.add_shape_factory<Sphere>();
    ransac.add_shape_factory<Cylinder>();
    ransac.add_shape_factory<Cone>();
    ransac.add_shape_factory<Torus>();
    ransac.preprocess();
    Ransac::Parameters p;
    p.probability = params.probability;
    p.min_points = params.minPoints;
    p.epsilon = params.epsilon;
    p.cluster_epsilon = params.clusterEpsilon;
    p.normal_threshold = params.normalThreshold;
    ransac.detect(p);
    out.ransacMs = msSince(t0);

    out.labels.assign(cloud.size(), 0);
    std::uint32_t label = 0;
    for (const auto& shape : ransac.shapes()) {
      eval::TypedShape t = typed(*shape, out.counts);
      t.label = ++label;
      out.shapes.push_back(t);
      for (const std::size_t i : shape->indices_of_assigned_points()) out.labels[std::get<2>(points[i])] = label;
    }
    return out;
  } catch (const std::exception& e) {
    return core::makeError(std::string("CGAL RANSAC: ") + e.what());
  }
}

std::string cgalVersion() { return "CGAL " CGAL_VERSION_STR; }

}  // namespace arsurf::bench
