// builtin:twins with a board laid across both box tops, in their plane: the frames of a stream in which two tracked
// surfaces become one (the tracker's subsumption), for the viewer's and `arsurf live`'s tests.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::test {

// The centroid of the points of the ground-truth surface `name`, if the frame shows it.
inline std::optional<Eigen::Vector3f> truthCentroid(const scene::BuiltinScene& s, const char* name) {
  for (const auto& g : s.surfaces) {
    if (g.name != name) continue;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i)
      if (s.cloud.labels[i] == g.label) sum += s.cloud.positions[i], ++n;
    if (n > 0) return sum / float(n);
  }
  return std::nullopt;
}

// Every pixel of builtin:twins whose ray meets the board before what it saw now sees the board, without noise: the
// rectangle in the tops' plane that bounds both tops' points, along the line between their centres and across it.
// The two tops and the floor between them become one plane. Empty when the scene has not both tops or intrinsics.
inline std::optional<core::Cloud> twinsWithABoard(const scene::BuiltinScene& twins) {
  core::Cloud c = twins.cloud;
  const scene::GroundTruthSurface *a = nullptr, *b = nullptr;
  for (const auto& g : twins.surfaces) {
    if (g.name == "box1-top") a = &g;
    if (g.name == "box2-top") b = &g;
  }
  const auto ca = truthCentroid(twins, "box1-top"), cb = truthCentroid(twins, "box2-top");
  if (!a || !b || !ca || !cb || !c.intrinsics || std::abs(a->d - b->d) > 1e-4f) return std::nullopt;
  const Eigen::Vector3f n = a->normal;
  Eigen::Vector3f u = (*cb - *ca) - (*cb - *ca).dot(n) * n;
  u.normalize();
  const Eigen::Vector3f v = n.cross(u);
  Eigen::Vector2f lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.labels[i] == a->label || c.labels[i] == b->label) {
      const Eigen::Vector2f q(u.dot(c.positions[i] - *ca), v.dot(c.positions[i] - *ca));
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    }
  const core::Intrinsics& k = *c.intrinsics;
  for (std::uint32_t y = 0; y < c.height; ++y)
    for (std::uint32_t x = 0; x < c.width; ++x) {
      const Eigen::Vector3f ray(float((x - k.cx) / k.fx), float((y - k.cy) / k.fy), 1.0f);
      const float t = -a->d / n.dot(ray);  // the board's depth along the ray
      const std::size_t i = std::size_t(y) * c.width + x;
      const Eigen::Vector3f& seen = c.positions[i];
      if (!(t > 0.0f) || (std::isfinite(seen.z()) && seen.z() < t)) continue;
      const Eigen::Vector3f p = t * ray;
      const Eigen::Vector2f q(u.dot(p - *ca), v.dot(p - *ca));
      if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any()) continue;
      c.positions[i] = p;
      if (!c.colors.empty()) c.colors[i] = {150, 120, 90};
      c.labels[i] = a->label;
    }
  return c;
}

}  // namespace arsurf::test
