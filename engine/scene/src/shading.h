// Shader: the colour of a ray-cast point — a procedural material (tiles, paint, wood) lit by a small ceiling lamp
// with soft shadows, so that the synthetic frames read as a room when shown to a user.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "arsurf/core/cloud.h"
#include "intersect.h"
#include "world.h"

namespace arsurf::scene {

class Shader {
 public:
  // Everything in the camera frame. The shader keeps references: `shapes` and `materials` must outlive it.
  Shader(const std::vector<Shape>& shapes, const std::vector<Material>& materials, const Eigen::Vector3d& light,
         double lightRadius, const Eigen::Vector3d& up);

  // The colour seen at `point` (camera frame, m) of `hit`; `footprint` (m) is the width of the pixel on the
  // surface there, so that thin lines (grout, joints) are filtered instead of aliasing. `dither` in [0, 1) turns
  // the lamp's sample pattern from pixel to pixel, so that penumbras show fine grain instead of bands.
  core::Rgb shade(const Hit& hit, const Eigen::Vector3d& point, double footprint, double dither) const;

 private:
  static constexpr int kLightSamples = 12;

  Eigen::Vector3f albedo(int material, const Hit& hit, double footprint) const;  // linear RGB
  // The share of the lamp seen from `point` on shape `self` (0..1).
  float lightVisibility(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, int self, double dither) const;

  const std::vector<Shape>& shapes_;
  const std::vector<Material>& materials_;
  Eigen::Vector3d light_;
  double lightRadius_;
  Eigen::Vector3d up_;
  Eigen::Vector3d lampAxis0_, lampAxis1_;                    // the lamp disc's plane
  std::array<Eigen::Vector2d, kLightSamples> lightSamples_;  // offsets on the disc (m)
  // A shape that can shadow (not the room's enclosing quads), in its own frame about `center` (a cylinder's or a
  // cap's centre is the middle of its axis). A shadow ray to any lamp sample can only meet the shape if the segment to
  // the lamp's centre meets the shape's box grown by the lamp's radius (`grown`), and passes within a lamp radius of
  // its bounding sphere (centre, `reach`).
  struct Caster {
    int shape = -1;  // index into the shapes
    ShapeKind kind = ShapeKind::Box;
    Eigen::Vector3d center;
    Eigen::Matrix3d frame;
    Eigen::Vector3d size;       // box: half-extents; cylinder: (radius, radius, half height); sphere: (r, r, r);
                                // cap: (base radius, base radius, half height), its centre half-way up the dome
    double sphereRadius = 0.0;  // caps: the radius of their sphere
    Eigen::Vector3d grown;
    double reach = 0.0;
    Eigen::Vector3d lamp;       // the lamp's centre and disc axes in this frame, so that each shadow ray
    Eigen::Vector3d lampAxis0;  // costs a few multiply-adds
    Eigen::Vector3d lampAxis1;
  };
  // Whether the segment o + t·d, t in (0, 1), meets the caster (o, d in its frame).
  static bool blocks(const Caster& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d);

  std::vector<Caster> casters_;  // grouped by object
  // An object's casters casters_[first, last) and a sphere around all their bounding spheres: tested first.
  struct CasterGroup {
    Eigen::Vector3d center;
    double reach = 0.0;
    std::size_t first = 0, last = 0;
  };
  std::vector<CasterGroup> groups_;
  std::vector<Eigen::Vector3f> linearColors_;  // per material, Material::color in linear RGB
  std::array<std::uint8_t, 4096> toSrgb_{};    // linear 0..1 -> sRGB 8 bit
};

}  // namespace arsurf::scene
