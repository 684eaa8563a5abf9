// Moments: merging and the eigen-decomposition behind every plane fit.
#include "arsurf/core/geometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace arsurf::core {

void Moments::merge(const Moments& o) {
  if (o.n_ <= 0.0) return;
  if (n_ <= 0.0) {
    *this = o;
    return;
  }
  // Move o's sums to this reference point: q' = q + (o.ref - ref).
  const Eigen::Vector3d t = o.ref_ - ref_;
  s_ += o.s_ + o.n_ * t;
  ss_ += o.ss_ + o.s_ * t.transpose() + t * o.s_.transpose() + o.n_ * t * t.transpose();
  n_ += o.n_;
}

void Moments::remove(const Moments& o) {
  if (o.n_ <= 0.0) return;
  const Eigen::Vector3d t = o.ref_ - ref_;
  s_ -= o.s_ + o.n_ * t;
  ss_ -= o.ss_ + o.s_ * t.transpose() + t * o.s_.transpose() + o.n_ * t * t.transpose();
  n_ -= o.n_;
  if (n_ <= 0.5) *this = Moments{};  // weights are counts here: less than one point is none
}

Eigen::Matrix3d Moments::covariance() const {
  if (n_ <= 0.0) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d m = s_ / n_;
  return ss_ / n_ - m * m.transpose();
}

PcaFit Moments::pca() const {
  PcaFit fit;
  fit.count = static_cast<std::size_t>(n_ + 0.5);
  if (n_ <= 0.0) return fit;
  fit.centroid = mean();
  // The closed-form solver (Eigen's computeDirect): in double it agrees with the iterative one to 1e-7 rad on
  // noisy planar patches (λ3/λ1 ~ 1e-4) and is twice as fast; every supervoxel and cell fit goes through here.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(covariance());  // ascending eigenvalues
  const Eigen::Vector3d ev = es.eigenvalues();
  const Eigen::Matrix3d vec = es.eigenvectors();
  fit.eigenvalues = Eigen::Vector3f(static_cast<float>(ev(2)), static_cast<float>(ev(1)), static_cast<float>(ev(0)));
  fit.axes.col(0) = vec.col(2).cast<float>();
  fit.axes.col(1) = vec.col(1).cast<float>();
  fit.axes.col(2) = vec.col(0).cast<float>();
  fit.normal = fit.axes.col(2).normalized();
  return fit;
}

}  // namespace arsurf::core
