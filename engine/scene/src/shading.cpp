// Shader: procedural materials and Lambert + Blinn-Phong lighting with soft shadows from a disc lamp.
#include "shading.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace arsurf::scene {

namespace {

float srgbToLinear(float c) {
  c /= 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

Eigen::Vector3f toLinear(const Eigen::Vector3f& srgb) {
  return {srgbToLinear(srgb.x()), srgbToLinear(srgb.y()), srgbToLinear(srgb.z())};
}

// A deterministic hash of a grid cell to [0, 1) (tile and plank tones).
double cellHash(std::int64_t i, std::int64_t j, std::uint64_t salt) {
  std::uint64_t z = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                    (static_cast<std::uint64_t>(j) + salt) * 0xC2B2AE3D27D4EB4Full;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// Share of a pixel footprint of width w, centred at distance s from the centre line of a stripe of width lw,
// that the stripe covers (a box filter: thin lines fade instead of flickering).
double stripeCoverage(double s, double lw, double w) {
  const double lo = std::max(s - 0.5 * w, -0.5 * lw);
  const double hi = std::min(s + 0.5 * w, 0.5 * lw);
  return std::clamp((hi - lo) / w, 0.0, 1.0);
}

// Distance from x to the nearest multiple of `period`.
double toGridLine(double x, double period) {
  const double f = x / period - std::floor(x / period);
  return std::min(f, 1.0 - f) * period;
}

}  // namespace

Shader::Shader(const std::vector<Shape>& shapes, const std::vector<Material>& materials, const Eigen::Vector3d& light,
               double lightRadius, const Eigen::Vector3d& up)
    : shapes_(shapes), materials_(materials), light_(light), lightRadius_(lightRadius), up_(up.normalized()) {
  // The lamp is a horizontal disc sampled on three rings of four. The first four samples span the disc, so a point
  // that they see all lit (or all blocked) is taken as such and only penumbra points pay for all twelve.
  const Eigen::Vector3d helper = std::abs(up_.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  lampAxis0_ = up_.cross(helper).normalized();
  lampAxis1_ = up_.cross(lampAxis0_);
  constexpr std::array<double, 3> kRing = {0.8, 0.4, 1.0}, kTurn = {0.0, 45.0, 22.5};
  for (int k = 0; k < kLightSamples; ++k) {
    const double r = lightRadius_ * kRing[static_cast<std::size_t>(k / 4)];
    const double a = (kTurn[static_cast<std::size_t>(k / 4)] + 90.0 * (k % 4)) * std::numbers::pi / 180.0;
    lightSamples_[static_cast<std::size_t>(k)] = {r * std::cos(a), r * std::sin(a)};
  }
  // The room's floor and walls enclose the lamp, so they cannot shadow anything; only the objects can.
  std::vector<int> objects;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& s = shapes_[i];
    if (s.kind == ShapeKind::Quad) continue;
    Caster c;
    c.shape = static_cast<int>(i);
    c.kind = s.kind;
    c.frame = s.frame;
    c.center = s.origin;
    c.size = s.size;
    if (s.kind == ShapeKind::Cylinder || s.kind == ShapeKind::Cone) {
      c.center = s.origin + 0.5 * s.size.z() * s.frame.col(2);
      c.size = {s.size.x(), s.size.x(), 0.5 * s.size.z()};
    } else if (s.kind == ShapeKind::Cap) {
      c.center = s.origin + 0.5 * s.size.z() * s.frame.col(2);
      c.size = {capBaseRadius(s), capBaseRadius(s), 0.5 * s.size.z()};
      c.sphereRadius = s.size.x();
    }
    c.grown = c.size.array() + lightRadius_;
    c.reach = c.size.norm();
    c.lamp = c.frame.transpose() * (light_ - c.center);
    c.lampAxis0 = c.frame.transpose() * lampAxis0_;
    c.lampAxis1 = c.frame.transpose() * lampAxis1_;
    casters_.push_back(c);
    objects.push_back(s.object >= 0 ? s.object : -1 - static_cast<int>(i));  // unique when not shared
  }
  // Group the casters of each object (stable, so the order of shapes within an object is kept).
  std::vector<std::size_t> order(casters_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return objects[a] < objects[b]; });
  std::vector<Caster> sorted;
  for (const std::size_t k : order) sorted.push_back(casters_[k]);
  casters_ = std::move(sorted);
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || objects[order[k]] != objects[order[k - 1]]) groups_.push_back({Eigen::Vector3d::Zero(), 0.0, k, k});
    groups_.back().last = k + 1;
  }
  for (CasterGroup& g : groups_) {
    for (std::size_t k = g.first; k < g.last; ++k) g.center += casters_[k].center;
    g.center /= static_cast<double>(g.last - g.first);
    for (std::size_t k = g.first; k < g.last; ++k) {
      g.reach = std::max(g.reach, (casters_[k].center - g.center).norm() + casters_[k].reach);
    }
  }
  for (const Material& m : materials_) linearColors_.push_back(toLinear(m.color));
  for (std::size_t i = 0; i < toSrgb_.size(); ++i) {
    const double x = static_cast<double>(i) / static_cast<double>(toSrgb_.size() - 1);
    const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    toSrgb_[i] = static_cast<std::uint8_t>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
  }
}

Eigen::Vector3f Shader::albedo(int material, const Hit& hit, double footprint) const {
  const Material& m = materials_[static_cast<std::size_t>(material)];
  const Eigen::Vector3f base = linearColors_[static_cast<std::size_t>(material)];
  const double u = hit.uv.x(), v = hit.uv.y();
  switch (m.pattern) {
    case Pattern::Plain:
      return base;
    case Pattern::FloorTiles: {
      // 0.6 m stone tiles, each a slightly different tone, with 5 mm grout.
      constexpr double kTile = 0.6, kGrout = 0.005;
      const double tone = 0.94 + 0.12 * cellHash(static_cast<std::int64_t>(std::floor(u / kTile)),
                                                 static_cast<std::int64_t>(std::floor(v / kTile)), 17);
      const double cu = stripeCoverage(toGridLine(u, kTile), kGrout, footprint);
      const double cv = stripeCoverage(toGridLine(v, kTile), kGrout, footprint);
      const double grout = 1.0 - (1.0 - cu) * (1.0 - cv);
      const Eigen::Vector3f groutColor = 0.55f * base;
      return (static_cast<float>((1.0 - grout) * tone) * base + static_cast<float>(grout) * groutColor);
    }
    case Pattern::WallPaint: {
      // Flat paint above a white skirting board 8 cm high, with a soft line where they meet.
      constexpr double kBoard = 0.08;
      const Eigen::Vector3f board(0.85f, 0.83f, 0.79f);  // sRGB (238, 236, 230)
      const double onBoard = std::clamp((kBoard - v) / footprint + 0.5, 0.0, 1.0);
      const double seam = stripeCoverage(std::abs(v - kBoard), 0.004, footprint);
      const Eigen::Vector3f c = static_cast<float>(onBoard) * board + static_cast<float>(1.0 - onBoard) * base;
      return c * static_cast<float>(1.0 - 0.35 * seam);
    }
    case Pattern::Wood: {
      // Planks 12 cm wide along u, each its own tone, with a wavy grain and thin joints.
      constexpr double kPlank = 0.12;
      const auto plank = static_cast<std::int64_t>(std::floor(v / kPlank));
      const double tone = 0.90 + 0.18 * cellHash(plank, 0, 41);
      const double phase = 6.0 * cellHash(plank, 1, 41);
      const double grain =
          std::sin(2.0 * std::numbers::pi * (v * 38.0 + 0.45 * std::sin(u * 2.1 + phase) + 0.12 * std::sin(u * 9.3)));
      const double joint = stripeCoverage(toGridLine(v, kPlank), 0.0025, footprint);
      const double shade = tone * (0.93 + 0.07 * grain) * (1.0 - 0.45 * joint);
      return static_cast<float>(shade) * base;
    }
  }
  return base;
}

bool Shader::blocks(const Caster& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  // The ray starts just outside every surface (offset along its normal), so an entry in (0, 1) is a blocker.
  switch (c.kind) {
    case ShapeKind::Sphere: {
      const double a = d.squaredNorm(), b = o.dot(d), cc = o.squaredNorm() - c.size.x() * c.size.x();
      const double disc = b * b - a * cc;
      if (disc < 0.0) return false;
      const double root = std::sqrt(disc);
      return (-b + root) > 0.0 && (-b - root) < a;  // the chord overlaps t in (0, 1)
    }
    case ShapeKind::Cap: {
      // The sphere's chord, cut to the side of the base plane (z = -half height) where the dome is.
      const Eigen::Vector3d oc = o - Eigen::Vector3d(0.0, 0.0, c.size.z() - c.sphereRadius);
      const double a = d.squaredNorm(), b = oc.dot(d), cc = oc.squaredNorm() - c.sphereRadius * c.sphereRadius;
      const double disc = b * b - a * cc;
      if (disc < 0.0) return false;
      const double root = std::sqrt(disc);
      double lo = std::max(0.0, (-b - root) / a), hi = std::min(1.0, (-b + root) / a);
      if (std::abs(d.z()) < 1e-12) return o.z() >= -c.size.z() && lo < hi;
      const double tBase = (-c.size.z() - o.z()) / d.z();
      if (d.z() > 0.0) {
        lo = std::max(lo, tBase);
      } else {
        hi = std::min(hi, tBase);
      }
      return lo < hi;
    }
    case ShapeKind::Cone: {
      // The solid cone is convex: the segment is blocked when f(t) = x² + y² − (k (H − z))² ≤ 0 somewhere on
      // its part within the slab z in [−H, H] (H: half the height; the other nappe lies above the slab).
      double lo = 0.0, hi = 1.0;
      const double half = c.size.z(), k = c.size.x() / (2.0 * half);
      if (std::abs(d.z()) < 1e-12) {
        if (std::abs(o.z()) > half) return false;
      } else {
        const double ta = (-half - o.z()) / d.z(), tb = (half - o.z()) / d.z();
        lo = std::max(lo, std::min(ta, tb));
        hi = std::min(hi, std::max(ta, tb));
      }
      if (lo >= hi) return false;
      const double w0 = half - o.z();
      const double a = d.x() * d.x() + d.y() * d.y() - k * k * d.z() * d.z();
      const double b = o.x() * d.x() + o.y() * d.y() + k * k * w0 * d.z();
      const double cc = o.x() * o.x() + o.y() * o.y() - k * k * w0 * w0;
      const auto f = [&](double t) { return (a * t + 2.0 * b) * t + cc; };
      if (f(lo) <= 0.0 || f(hi) <= 0.0) return true;
      const double vertex = a > 0.0 ? -b / a : lo;
      return vertex > lo && vertex < hi && f(vertex) <= 0.0;
    }
    case ShapeKind::Cylinder: {
      double lo = 0.0, hi = 1.0;
      if (std::abs(d.z()) < 1e-12) {
        if (std::abs(o.z()) > c.size.z()) return false;
      } else {
        const double ta = (-c.size.z() - o.z()) / d.z(), tb = (c.size.z() - o.z()) / d.z();
        lo = std::max(lo, std::min(ta, tb));
        hi = std::min(hi, std::max(ta, tb));
      }
      const double a = d.x() * d.x() + d.y() * d.y();
      const double b = o.x() * d.x() + o.y() * d.y();
      const double cc = o.x() * o.x() + o.y() * o.y() - c.size.x() * c.size.x();
      if (a < 1e-12) return cc <= 0.0 && lo < hi;
      const double disc = b * b - a * cc;
      if (disc < 0.0) return false;
      const double root = std::sqrt(disc);
      lo = std::max(lo, (-b - root) / a);
      hi = std::min(hi, (-b + root) / a);
      return lo < hi;
    }
    default: {
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-12) {
          if (std::abs(o[k]) > c.size[k]) return false;
          continue;
        }
        const double ta = (-c.size[k] - o[k]) / d[k], tb = (c.size[k] - o[k]) / d[k];
        lo = std::max(lo, std::min(ta, tb));
        hi = std::min(hi, std::max(ta, tb));
        if (lo >= hi) return false;
      }
      return true;
    }
  }
}

float Shader::lightVisibility(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, int self,
                              double dither) const {
  // The casters that the segment from the point to the lamp's centre passes within a lamp radius of; usually none.
  struct Near {
    const Caster* caster;
    Eigen::Vector3d origin;  // the ray's origin in the caster's frame
  };
  std::array<Near, 16> near;  // not value-initialised: this runs once per pixel
  std::size_t nearCount = 0;
  const Eigen::Vector3d o = point + 1e-4 * normal;  // off the surface, so that it does not shadow itself
  // A shadow ray passes within a lamp radius of the segment o -> lamp centre; a caster farther than that from the
  // segment (its bounding sphere) cannot block it.
  const Eigen::Vector3d toLight = light_ - o;
  const double toLight2 = toLight.squaredNorm();
  const auto nearSegment = [&](const Eigen::Vector3d& center, double radius) {
    const double s = std::clamp((center - o).dot(toLight) / toLight2, 0.0, 1.0);
    const double reach = radius + lightRadius_;
    return (o + s * toLight - center).squaredNorm() <= reach * reach;
  };
  for (const CasterGroup& g : groups_) {
    if (!nearSegment(g.center, g.reach)) continue;
    for (std::size_t k = g.first; k < g.last; ++k) {
      const Caster& c = casters_[k];
      // A convex shape does not shadow its own points that face the lamp (the only ones asked about).
      if (c.shape == self) continue;
      if (g.last - g.first > 1 && !nearSegment(c.center, c.reach)) continue;
      const Eigen::Vector3d ol = c.frame.transpose() * (o - c.center);
      const Eigen::Vector3d dl = c.lamp - ol;
      double t0 = 0.0, t1 = 1.0;  // slab test of the segment against the grown box
      for (int a = 0; a < 3 && t0 <= t1; ++a) {
        if (std::abs(dl[a]) < 1e-12) {
          if (std::abs(ol[a]) > c.grown[a]) t1 = -1.0;
          continue;
        }
        const double ta = (-c.grown[a] - ol[a]) / dl[a];
        const double tb = (c.grown[a] - ol[a]) / dl[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
      }
      if (t0 > t1) continue;
      if (nearCount == near.size()) return 0.5f;  // never in the built-in scenes; a neutral guess if it happens
      near[nearCount++] = {&c, ol};
    }
  }
  if (nearCount == 0) return 1.0f;

  const double turn = 2.0 * std::numbers::pi * dither;
  const double cs = std::cos(turn), sn = std::sin(turn);
  int lit = 0;
  for (int k = 0; k < kLightSamples; ++k) {
    if (k == 4 && (lit == 0 || lit == 4)) return static_cast<float>(lit) / 4.0f;
    const Eigen::Vector2d& q = lightSamples_[static_cast<std::size_t>(k)];
    const double a0 = cs * q.x() - sn * q.y(), a1 = sn * q.x() + cs * q.y();
    bool blocked = false;
    for (std::size_t j = 0; j < nearCount && !blocked; ++j) {
      const Caster& c = *near[j].caster;
      blocked = blocks(c, near[j].origin, c.lamp + a0 * c.lampAxis0 + a1 * c.lampAxis1 - near[j].origin);
    }
    lit += blocked ? 0 : 1;
  }
  return static_cast<float>(lit) / kLightSamples;
}

core::Rgb Shader::shade(const Hit& hit, const Eigen::Vector3d& point, double footprint, double dither) const {
  const Shape& shape = shapes_[static_cast<std::size_t>(hit.shape)];
  const int material = shape.parts[static_cast<std::size_t>(hit.part)].material;
  const Material& m = materials_[static_cast<std::size_t>(material)];
  const Eigen::Vector3d toEye = (-point).normalized();
  Eigen::Vector3d n = hit.normal;
  if (n.dot(toEye) < 0.0) n = -n;  // quads are two-sided

  const Eigen::Vector3d toLight = light_ - point;
  const double dist2 = toLight.squaredNorm();
  const Eigen::Vector3d l = toLight / std::sqrt(dist2);
  const double cosL = n.dot(l);

  // Exposure: a lamp of this power lights a surface 2 m below it at about 0.85 of white; the sky-like ambient
  // term keeps shadows and walls from going black.
  constexpr double kLampPower = 3.6, kAmbient = 0.2;
  double direct = 0.0, spec = 0.0;
  if (cosL > 0.0) {
    const double vis = lightVisibility(point, n, hit.shape, dither);
    direct = kLampPower * cosL / (dist2 + 0.3) * vis;
    if (m.specular > 0.0f && vis > 0.0) {
      const Eigen::Vector3d h = (l + toEye).normalized();
      spec =
          static_cast<double>(m.specular) * std::pow(std::max(0.0, n.dot(h)), 60.0) * vis * kLampPower / (dist2 + 0.3);
    }
  }
  const double ambient = kAmbient * (0.75 + 0.25 * n.dot(up_));
  const Eigen::Vector3f lin = albedo(material, hit, footprint) * static_cast<float>(direct + ambient) +
                              Eigen::Vector3f::Constant(static_cast<float>(spec));
  const auto enc = [&](float x) {
    const double c = std::clamp(static_cast<double>(x), 0.0, 1.0);
    return toSrgb_[static_cast<std::size_t>(c * static_cast<double>(toSrgb_.size() - 1) + 0.5)];
  };
  return {enc(lin.x()), enc(lin.y()), enc(lin.z())};
}

}  // namespace arsurf::scene
