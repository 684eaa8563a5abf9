// RANSAC plane placement: seeded hypotheses from three points, the best consensus refined by a least-squares fit.
#include "arsurf/ar/placement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "arsurf/core/geometry.h"
#include "arsurf/core/rng.h"
#include "arsurf/core/sensor_noise.h"

namespace arsurf::ar {
namespace {

// Least-squares plane of the points within `band` of `plane`; returns the refined plane and the inlier count.
std::pair<core::PcaFit, std::size_t> refine(const std::vector<Eigen::Vector3f>& pts, const core::Plane& plane,
                                            float band) {
  core::Moments m;
  std::size_t n = 0;
  for (const auto& p : pts)
    if (std::abs(plane.signedDistance(p)) <= band) m.add(p), ++n;
  return {n >= 3 ? m.pca() : core::PcaFit{}, n};
}

}  // namespace

std::uint32_t largestHorizontalSurface(const core::Segmentation& seg, const Eigen::Vector3f& up, float maxTiltDeg) {
  std::uint32_t best = 0, bestPoints = 0;
  for (const auto& s : seg.surfaces)
    if (s.orientation == core::Orientation::HorizontalUp && s.pointCount > bestPoints) best = s.id, bestPoints = s.pointCount;
  if (best != 0 || up.squaredNorm() == 0.0f) return best;
  const float cosTilt = std::cos(maxTiltDeg * std::numbers::pi_v<float> / 180.0f);
  for (const auto& s : seg.surfaces)
    if (s.type == core::SurfaceType::Plane && s.normal.dot(up.normalized()) >= cosTilt && s.pointCount > bestPoints)
      best = s.id, bestPoints = s.pointCount;
  return best;
}

core::Result<Placement> placeOnSurface(const core::Cloud& cloud, const core::Segmentation& seg,
                                       std::uint32_t surfaceId, const std::optional<Eigen::Vector3f>& at,
                                       const Eigen::Vector3f& eye, const PlacementParams& params) {
  if (surfaceId == 0 || surfaceId > seg.surfaces.size())
    return core::makeError("surface #" + std::to_string(surfaceId) + " does not exist (there are " +
                           std::to_string(seg.surfaces.size()) + ")");
  if (seg.labels.size() != cloud.size()) return core::makeError("the segmentation is not of this cloud");
  const core::Surface& surface = seg.surfaces[surfaceId - 1];
  const bool curved = surface.type == core::SurfaceType::Curved;

  std::vector<Eigen::Vector3f> pts;
  float nearest2 = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (seg.labels[i] != surfaceId || !cloud.isValid(i)) continue;
    const Eigen::Vector3f& p = cloud.positions[i];
    if (at) nearest2 = std::min(nearest2, (p - *at).squaredNorm());
    // A curved surface has no one plane: fit the patch around the hit point.
    if (curved && at && (p - *at).norm() > params.localRadiusM) continue;
    pts.push_back(p);
  }
  if (at && nearest2 > params.onSurfaceM * params.onSurfaceM) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "the point (%.3f, %.3f, %.3f) is not on surface #%u: its nearest point is %.3f m "
                  "away (at most %.3f m allowed)", double(at->x()), double(at->y()), double(at->z()), surfaceId,
                  std::sqrt(double(nearest2)), double(params.onSurfaceM));
    return core::makeError(msg);
  }
  if (pts.size() < 3)
    return core::makeError("surface #" + std::to_string(surfaceId) + " has too few points there to fit a plane (" +
                           std::to_string(pts.size()) + ")");

  // The inlier band: 2.5 σ of the sensor's noise at this depth, or of the noise the detector measured on the surface
  // of a prebuilt model (at least 1 cm: 2.5 × the 5 mm the detector takes at least, and a band earlier versions used).
  float band = params.inlierDistanceM;
  if (band <= 0.0f) {
    const auto origin = cloud.sensorOrigin();
    band = origin ? static_cast<float>(2.5 * core::DepthNoise{}.sigma((surface.centroid - *origin).norm()))
                  : std::max(0.01f, 2.5f * surface.noiseSigma);
  }

  core::Rng rng(params.seed);
  const auto n = static_cast<std::uint32_t>(pts.size());
  core::Plane best;
  std::size_t bestCount = 0;
  for (int it = 0; it < params.iterations; ++it) {
    const Eigen::Vector3f &a = pts[rng.below(n)], &b = pts[rng.below(n)], &c = pts[rng.below(n)];
    const Eigen::Vector3f normal = (b - a).cross(c - a);
    if (normal.squaredNorm() < 1e-12f) continue;  // collinear sample
    const core::Plane h{normal.normalized(), -normal.normalized().dot(a)};
    std::size_t count = 0;
    for (const auto& p : pts) count += std::abs(h.signedDistance(p)) <= band;
    if (count > bestCount) bestCount = count, best = h;
  }
  if (bestCount < 3) return core::makeError("RANSAC found no plane on surface #" + std::to_string(surfaceId));
  auto [fit, inliers] = refine(pts, best, band);
  if (inliers < 3) return core::makeError("the plane fit on surface #" + std::to_string(surfaceId) + " failed");

  Placement out;
  out.local = curved && at.has_value();
  out.pointsFitted = pts.size();
  out.inlierRatio = static_cast<float>(inliers) / static_cast<float>(pts.size());
  // A floor faces up and a ceiling down, as the detector oriented them against "up", wherever the viewer is: a
  // prebuilt model's viewer may look at its floor from below. Other surfaces face the viewer.
  const bool horizontal = surface.orientation == core::Orientation::HorizontalUp ||
                          surface.orientation == core::Orientation::HorizontalDown;
  out.normal = horizontal ? core::orientToward(fit.normal.normalized(), fit.centroid, fit.centroid + surface.normal)
                          : core::orientToward(fit.normal.normalized(), fit.centroid, eye);
  const core::Plane plane{out.normal, -out.normal.dot(fit.centroid)};
  double sum2 = 0.0;
  for (const auto& p : pts)
    if (std::abs(best.signedDistance(p)) <= band) sum2 += double(plane.signedDistance(p)) * double(plane.signedDistance(p));
  out.rmsM = static_cast<float>(std::sqrt(sum2 / static_cast<double>(inliers)));
  const Eigen::Vector3f target = at ? *at : fit.centroid;
  out.position = target - plane.signedDistance(target) * out.normal;

  // ARCore's frame: Y the normal; X in the plane, perpendicular to the view ray; Z = X × Y.
  const Eigen::Vector3f y = out.normal;
  Eigen::Vector3f ray = out.position - eye;
  Eigen::Vector3f x = ray.cross(y);
  if (x.squaredNorm() < 1e-10f) x = y.unitOrthogonal();  // looking straight down the normal
  x.normalize();
  const Eigen::Vector3f z = x.cross(y);
  out.pose.block<3, 1>(0, 0) = x;
  out.pose.block<3, 1>(0, 1) = y;
  out.pose.block<3, 1>(0, 2) = z;
  out.pose.block<3, 1>(0, 3) = out.position;
  return out;
}

std::optional<AxisSnap> snapToAxis(const core::Segmentation& seg, const Placement& placement) {
  const float minCos = std::cos(10.0f * std::numbers::pi_v<float> / 180.0f);
  const Eigen::Vector3f n = placement.normal.normalized(), p = placement.position;
  std::optional<AxisSnap> best;
  float bestDistance = std::numeric_limits<float>::max();
  for (const core::Surface& s : seg.surfaces) {
    const core::Primitive& c = s.primitive;
    if (s.type != core::SurfaceType::Curved || c.shape != core::Shape::Cylinder || c.radius <= 0.0f) continue;
    const Eigen::Vector3f a = c.axis.normalized();
    const float along = a.dot(n);
    if (std::abs(along) < minCos) continue;
    const Eigen::Vector3f hit = c.center + (n.dot(p - c.center) / along) * a;  // the axis meets the plane
    const float distance = (hit - p).norm();
    if (distance > 1.5f * c.radius || distance >= bestDistance) continue;
    bestDistance = distance;
    AxisSnap snap{s.id, placement};
    snap.placement.position = hit;
    snap.placement.pose.block<3, 1>(0, 3) = hit;
    best = snap;
  }
  return best;
}

Eigen::Matrix4f modelPose(const core::Model& model, const Placement& placement, float heightM, float yawDeg) {
  const auto [lo, hi] = core::modelBounds(model);
  const float height = hi.y() - lo.y();
  const float s = heightM > 0.0f && height > 0.0f ? heightM / height : 1.0f;
  // Model space: centre its footprint on the origin and put its base at y = 0, then scale, then yaw about +Y.
  Eigen::Affine3f m = Eigen::Affine3f::Identity();
  m.rotate(Eigen::AngleAxisf(yawDeg * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitY()));
  m.scale(s);
  m.translate(Eigen::Vector3f(-0.5f * (lo.x() + hi.x()), -lo.y(), placement.backToPlane ? -lo.z() : -0.5f * (lo.z() + hi.z())));
  return placement.pose * m.matrix();
}

core::Result<Placement> uprightAgainst(const Placement& onPlane, const core::Segmentation& seg,
                                       const Eigen::Vector3f& upIn) {
  const Eigen::Vector3f up = upIn.normalized();
  Eigen::Vector3f z = onPlane.normal - onPlane.normal.dot(up) * up;
  if (z.norm() < std::sin(30.0f * std::numbers::pi_v<float> / 180.0f))
    return core::makeError("the surface is within 30 degrees of level: there is no wall to stand against");
  z.normalize();
  Placement out = onPlane;
  out.backToPlane = true;
  out.normal = up;
  // Down onto the floor: the highest floor plane below the point that the vertical line meets.
  float drop = 0.0f;
  bool found = false;
  for (const core::Surface& s : seg.surfaces) {
    if (s.kind != core::SurfaceKind::Floor || s.type != core::SurfaceType::Plane) continue;
    const Eigen::Vector3f n = s.plane.head<3>();
    const float along = n.dot(up);
    if (std::abs(along) < 0.5f) continue;
    const float t = -(n.dot(onPlane.position) + s.plane.w()) / along;  // position + t·up lies on the floor
    if (t <= 0.0f && (!found || t > drop)) drop = t, found = true;
  }
  out.position = onPlane.position + drop * up;
  const Eigen::Vector3f x = up.cross(z).normalized();
  out.pose = Eigen::Matrix4f::Identity();
  out.pose.block<3, 1>(0, 0) = x;
  out.pose.block<3, 1>(0, 1) = up;
  out.pose.block<3, 1>(0, 2) = z;
  out.pose.block<3, 1>(0, 3) = out.position;
  return out;
}

}  // namespace arsurf::ar
