// Where placed models stand and how they move (spots.h).
#include "arsurf/ar/spots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arsurf::ar {

Eigen::Vector3f spotInView(const core::Cloud& cloud, const core::Segmentation& seg, std::uint32_t id,
                           const Eigen::Vector3f& eye, const Eigen::Vector3f& ahead, float insetM) {
  const Eigen::Vector3f centroid = seg.surfaces.at(id - 1).centroid;
  float best = std::numeric_limits<float>::max();
  Eigen::Vector3f at = centroid;
  for (std::size_t i = 0; i < cloud.positions.size() && i < seg.labels.size(); ++i) {
    if (seg.labels[i] != id) continue;
    const Eigen::Vector3f d = cloud.positions[i] - eye;
    const float offAxis = (d - d.dot(ahead) * ahead).squaredNorm();
    if (offAxis < best) best = offAxis, at = cloud.positions[i];
  }
  const Eigen::Vector3f toCentre = centroid - at;
  const float distance = toCentre.norm();
  if (distance <= 0.0f) return at;
  return at + std::min(insetM, distance) / distance * toCentre;
}

std::uint32_t largestRaisedSurface(const core::Segmentation& seg, std::uint32_t floor) {
  std::uint32_t raised = 0;
  for (const core::Surface& f : seg.surfaces)
    if (f.id != floor && f.type == core::SurfaceType::Plane && f.orientation == core::Orientation::HorizontalUp &&
        (raised == 0 || f.pointCount > seg.surfaces[raised - 1].pointCount))
      raised = f.id;
  return raised;
}

std::optional<std::uint32_t> nearestValidPoint(const core::Cloud& cloud, const Eigen::Vector3f& at) {
  std::optional<std::uint32_t> nearest;
  float best = std::numeric_limits<float>::max();
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    const float d = (cloud.positions[i] - at).squaredNorm();
    if (d < best) best = d, nearest = i;
  }
  return nearest;
}

Placement followSurface(const Placement& p, const Eigen::Isometry3f& motion, const core::Surface* surface) {
  Placement out = p;
  out.pose = motion.matrix() * p.pose;
  out.position = motion * p.position;
  out.normal = (motion.linear() * p.normal).normalized();
  if (!surface || surface->type != core::SurfaceType::Plane) return out;
  Eigen::Vector3f n = surface->plane.head<3>();
  float d = surface->plane.w();
  if (n.dot(out.normal) < 0.0f) n = -n, d = -d;
  const Eigen::Vector3f at = out.position;
  const Eigen::Vector3f onPlane = at - (n.dot(at) + d) * n;
  const Eigen::Matrix3f turn = Eigen::Quaternionf::FromTwoVectors(out.normal, n).toRotationMatrix();
  Eigen::Matrix4f fix = Eigen::Matrix4f::Identity();
  fix.topLeftCorner<3, 3>() = turn;
  fix.block<3, 1>(0, 3) = onPlane - turn * at;
  out.pose = fix * out.pose;
  out.position = onPlane;
  out.normal = n;
  return out;
}

std::optional<Eigen::Vector3f> rayOnPlane(const Placement& p, const Eigen::Vector3f& from, const Eigen::Vector3f& to) {
  const Eigen::Vector3f dir = to - from;
  const float along = p.normal.dot(dir);
  if (std::abs(along) <= 1e-6f) return std::nullopt;
  const float t = p.normal.dot(p.position - from) / along;
  if (!(t > 0.0f)) return std::nullopt;
  return Eigen::Vector3f(from + t * dir);
}

Placement slidTo(const Placement& p, const Eigen::Vector3f& at) {
  Placement out = p;
  out.pose.block<3, 1>(0, 3) += at - p.position;
  out.position = at;
  return out;
}

float footprintRadius(const core::Model& model, float heightM) {
  const auto [lo, hi] = core::modelBounds(model);
  const float height = hi.y() - lo.y();
  const float scale = heightM > 0.0f && height > 0.0f ? heightM / height : 1.0f;
  return 0.5f * scale * std::max(hi.x() - lo.x(), hi.z() - lo.z());
}

}  // namespace arsurf::ar
