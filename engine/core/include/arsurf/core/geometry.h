// Small geometry shared by every module: running moments of a point set, least-squares planes, angles.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace arsurf::core {

inline double degToRad(double deg) { return deg * std::numbers::pi / 180.0; }
inline double radToDeg(double rad) { return rad * 180.0 / std::numbers::pi; }

// Angle in radians between two unit vectors, accurate near 0 and pi (atan2 of |a×b| and a·b).
inline double angleBetween(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::atan2(static_cast<double>(a.cross(b).norm()), static_cast<double>(a.dot(b)));
}

// Angle in radians between two undirected lines (normals modulo sign), in [0, pi/2].
inline double axisAngle(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::atan2(static_cast<double>(a.cross(b).norm()), std::abs(static_cast<double>(a.dot(b))));
}

// A plane n·x + d = 0 with unit n.
struct Plane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float d = 0.0f;
  float signedDistance(const Eigen::Vector3f& p) const { return normal.dot(p) + d; }
  Eigen::Vector4f coefficients() const { return {normal.x(), normal.y(), normal.z(), d}; }
};

// The result of a principal component analysis of a point set.
struct PcaFit {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  // eigenvector of the smallest eigenvalue
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();  // columns: largest, middle, smallest principal axis
  Eigen::Vector3f eigenvalues = Eigen::Vector3f::Zero();  // descending, variances in m²
  std::size_t count = 0;

  Plane plane() const { return {normal, -normal.dot(centroid)}; }
  // RMS distance of the points to the least-squares plane (metres): the square root of the smallest variance.
  float rms() const { return std::sqrt(std::max(0.0f, eigenvalues.z())); }
  // Surface variation λ3 / (λ1 + λ2 + λ3) (Pauly et al. 2002), 0 for a perfect plane, 1/3 for isotropic noise.
  float variation() const {
    const float s = eigenvalues.sum();
    return s > 0.0f ? eigenvalues.z() / s : 0.0f;
  }
};

// Running first and second moments of points, in double, about a reference point so that clouds far from the
// origin keep their precision. Mergeable, so per-cell moments can be summed into per-region ones.
class Moments {
 public:
  void add(const Eigen::Vector3f& p, double weight = 1.0) {
    if (n_ == 0.0) ref_ = p.cast<double>();
    const Eigen::Vector3d q = p.cast<double>() - ref_;
    n_ += weight;
    s_ += weight * q;
    ss_ += weight * q * q.transpose();
  }
  void merge(const Moments& o);
  // Takes out points merged or added before (o's sums); empty when none is left.
  void remove(const Moments& o);
  // Moments given as sums about `ref`: weight n, Σ(p − ref) and Σ(p − ref)(p − ref)ᵀ (from an accumulator of
  // its own, such as a per-cell one in float).
  static Moments fromSums(const Eigen::Vector3d& ref, double n, const Eigen::Vector3d& s, const Eigen::Matrix3d& ss) {
    Moments m;
    m.ref_ = ref, m.n_ = n, m.s_ = s, m.ss_ = ss;
    return m;
  }

  double weight() const { return n_; }
  bool empty() const { return n_ <= 0.0; }
  Eigen::Vector3f mean() const { return (ref_ + s_ / n_).cast<float>(); }
  Eigen::Matrix3d covariance() const;  // population covariance, m²
  PcaFit pca() const;
  // The mean squared distance of the points to a plane (m²), exactly, from the moments: nᵀΣn + (n·mean + d)², with
  // nᵀΣn = nᵀ(Σqqᵀ)n / N − (n·Σq / N)² about the reference point (no covariance matrix built: refinement asks it
  // of every supervoxel of every surface and split trial).
  double meanSquaredDistance(const Plane& plane) const {
    if (n_ <= 0.0) return 0.0;
    const Eigen::Vector3d n = plane.normal.cast<double>();
    const double along = n.dot(s_) / n_;  // n·(mean − ref)
    const double offset = n.dot(ref_) + along + static_cast<double>(plane.d);
    return std::max(0.0, n.dot(ss_ * n) / n_ - along * along) + offset * offset;
  }

 private:
  Eigen::Vector3d ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d s_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss_ = Eigen::Matrix3d::Zero();
  double n_ = 0.0;
};

// Orients a normal so that it points toward `origin` from `at` (toward the sensor).
inline Eigen::Vector3f orientToward(const Eigen::Vector3f& normal, const Eigen::Vector3f& at,
                                    const Eigen::Vector3f& origin) {
  return normal.dot(origin - at) < 0.0f ? Eigen::Vector3f(-normal) : normal;
}

}  // namespace arsurf::core
