// The noise the detector measures flatness against: σ of a point along a surface's normal.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

// The sensor's depth noise at the point's range for clouds from a sensor (σ(z), RefineParams::noise); for prebuilt
// models the least σ (RefineParams::noiseSigma), where refinement has no measured σ (measureNoise) at hand. A
// value: copies what it needs of the cloud and the params.
class NoiseAt {
 public:
  NoiseAt(const core::Cloud& cloud, const core::RefineParams& p)
      : noise_(p.noise), fixed_(p.noiseSigma), origin_(cloud.sensorOrigin()) {}
  double operator()(const Eigen::Vector3f& x) const {
    if (!origin_) return fixed_;
    return noise_.sigma((x - *origin_).norm());
  }
  // σ along a surface normal n at x: depth noise is along the view ray, so a surface seen at a slant is noisy along
  // its normal by σ·|cos| of the angle between them only.
  double alongNormal(const Eigen::Vector3f& x, const Eigen::Vector3f& n, double minCos) const {
    if (!origin_) return fixed_;
    const Eigen::Vector3f ray = x - *origin_;
    const float r = ray.norm();
    const double c = r > 0.0f ? std::abs(double(ray.dot(n) / r)) : 1.0;
    return noise_.sigma(r) * std::max(c, minCos);
  }

 private:
  core::DepthNoise noise_;
  double fixed_;
  std::optional<Eigen::Vector3f> origin_;
};

// The noise of a cloud without a sensor model (a prebuilt model, merged scans, a reconstruction), measured from
// the data, never under RefineParams::noiseSigma (5 mm by default: a surface within 5 mm of its plane is flat
// enough to stand a model on, whatever finer noise the scanner has): each supervoxel's RMS distance of its points to
// their own plane, and per region — blocks of `block` metres (4 seed cells), each with its 26 neighbours — the lower
// quartile of those residuals, by points. Measured at the supervoxels' scale, the scale at which the plane test
// compares supervoxels with a surface's plane: a fused reconstruction warped by millimetres over centimetres, or
// merged scans offset by their registration, read as noisier than a single scan's points do, and must. A laser's
// σ, the same at every range, and one that grows with the range (a lidar whose spots widen) are both what their
// regions read. Regions of fewer than 6 measured supervoxels take the cloud's lower quartile.
struct MeasuredNoise {
  std::vector<float> sigma;              // per supervoxel, m
  float p10 = 0.0f, median = 0.0f, p90 = 0.0f;  // of σ over the points, m
};
MeasuredNoise measureNoise(const SupervoxelGraph& graph, double block);

}  // namespace arsurf::segment
