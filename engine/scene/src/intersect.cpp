// Ray–shape intersection: closed-form quadrics and slabs, in double so that points land on their surfaces to
// well below the 1e-4 m the ground truth promises.
#include "intersect.h"

#include <algorithm>
#include <cmath>

namespace arsurf::scene {

namespace {

constexpr double kParallel = 1e-12;

bool intersectQuad(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin, Hit& hit) {
  const Eigen::Vector3d n = s.frame.col(2);
  const double denom = n.dot(d);
  if (std::abs(denom) < kParallel) return false;
  const double t = n.dot(s.origin - o) / denom;
  if (!(t > tMin && t < hit.t)) return false;
  const Eigen::Vector3d rel = o + t * d - s.origin;
  const double a = rel.dot(s.frame.col(0));
  const double b = rel.dot(s.frame.col(1));
  if (a < 0.0 || a > s.size.x() || b < 0.0 || b > s.size.y()) return false;
  hit.t = t;
  hit.normal = n;
  hit.uv = {a, b};
  hit.part = 0;
  return true;
}

bool intersectBox(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin, Hit& hit) {
  const Eigen::Vector3d ol = s.frame.transpose() * (o - s.origin);
  const Eigen::Vector3d dl = s.frame.transpose() * d;
  double tNear = -std::numeric_limits<double>::infinity();
  double tFar = std::numeric_limits<double>::infinity();
  int nearPart = -1;
  for (int i = 0; i < 3; ++i) {
    const double h = s.size[i];
    if (std::abs(dl[i]) < kParallel) {
      if (std::abs(ol[i]) > h) return false;
      continue;
    }
    const double ta = (-h - ol[i]) / dl[i];  // the -face
    const double tb = (h - ol[i]) / dl[i];   // the +face
    const bool entersMinus = ta < tb;
    const double t0 = entersMinus ? ta : tb;
    const double t1 = entersMinus ? tb : ta;
    if (t0 > tNear) {
      tNear = t0;
      nearPart = 2 * i + (entersMinus ? 1 : 0);
    }
    tFar = std::min(tFar, t1);
  }
  // Only entries count: a ray that starts inside (never the camera's) sees no face.
  if (nearPart < 0 || tNear > tFar || !(tNear > tMin && tNear < hit.t)) return false;
  const int axis = nearPart / 2;
  const double sign = nearPart % 2 == 0 ? 1.0 : -1.0;
  const Eigen::Vector3d pl = ol + tNear * dl;
  hit.t = tNear;
  hit.normal = sign * s.frame.col(axis);
  hit.uv = axis == 0   ? Eigen::Vector2d(pl.y(), pl.z())
           : axis == 1 ? Eigen::Vector2d(pl.x(), pl.z())
                       : Eigen::Vector2d(pl.x(), pl.y());
  hit.part = nearPart;
  return true;
}

bool intersectCylinder(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin, Hit& hit) {
  const Eigen::Vector3d ol = s.frame.transpose() * (o - s.origin);
  const Eigen::Vector3d dl = s.frame.transpose() * d;
  const double r = s.size.x();
  const double height = s.size.z();
  bool found = false;

  const double a = dl.x() * dl.x() + dl.y() * dl.y();
  if (a > kParallel) {
    const double b = ol.x() * dl.x() + ol.y() * dl.y();
    const double c = ol.x() * ol.x() + ol.y() * ol.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;  // the nearer root: the outside of the side
      const double z = ol.z() + t * dl.z();
      if (t > tMin && t < hit.t && z >= 0.0 && z <= height) {
        const double x = ol.x() + t * dl.x();
        const double y = ol.y() + t * dl.y();
        hit.t = t;
        hit.normal = (s.frame.col(0) * x + s.frame.col(1) * y) / r;
        hit.uv = {0.0, z};  // no texture wraps around a cylinder: skip the angle
        hit.part = 0;
        found = true;
      }
    }
  }
  if (std::abs(dl.z()) > kParallel) {
    for (int cap = 1; cap <= 2; ++cap) {
      const double zc = cap == 1 ? height : 0.0;
      const double t = (zc - ol.z()) / dl.z();
      if (!(t > tMin && t < hit.t)) continue;
      const double x = ol.x() + t * dl.x();
      const double y = ol.y() + t * dl.y();
      if (x * x + y * y > r * r) continue;
      // A cap is only seen from outside: the ray must go against its outward normal.
      const double outward = cap == 1 ? 1.0 : -1.0;
      if (outward * dl.z() >= 0.0) continue;
      hit.t = t;
      hit.normal = outward * s.frame.col(2);
      hit.uv = {x, y};
      hit.part = cap;
      found = true;
    }
  }
  return found;
}

bool intersectSphere(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin, Hit& hit) {
  const Eigen::Vector3d oc = o - s.origin;
  const double r = s.size.x();
  const double a = d.squaredNorm();
  const double b = oc.dot(d);
  const double c = oc.squaredNorm() - r * r;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double t = (-b - std::sqrt(disc)) / a;
  if (!(t > tMin && t < hit.t)) return false;
  const Eigen::Vector3d n = (oc + t * d) / r;
  hit.t = t;
  hit.normal = n;
  hit.uv = Eigen::Vector2d::Zero();  // spheres are plain
  hit.part = 0;
  return true;
}

// The base disc (part 1) of a cap or a cone, in the plane z = 0 of its frame with `radius`, facing -axis 2: only a
// ray going up through it enters there. ol, dl: the ray in the shape's frame.
bool hitBase(const Shape& s, const Eigen::Vector3d& ol, const Eigen::Vector3d& dl, double tMin, double radius,
             Hit& hit) {
  if (dl.z() <= kParallel) return false;
  const double t = -ol.z() / dl.z();
  const double x = ol.x() + t * dl.x(), y = ol.y() + t * dl.y();
  if (!(t > tMin && t < hit.t) || x * x + y * y > radius * radius) return false;
  hit.t = t;
  hit.normal = -s.frame.col(2);
  hit.uv = {x, y};
  hit.part = 1;
  return true;
}

// A solid dome: entered through its outer surface above the base plane, or through the base disc from below.
bool intersectCap(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin, Hit& hit) {
  const Eigen::Vector3d ol = s.frame.transpose() * (o - s.origin);
  const Eigen::Vector3d dl = s.frame.transpose() * d;
  const double r = s.size.x();
  const Eigen::Vector3d centre(0.0, 0.0, s.size.z() - r);  // the sphere's, in the cap's frame
  bool found = false;

  const Eigen::Vector3d oc = ol - centre;
  const double a = dl.squaredNorm();
  const double b = oc.dot(dl);
  const double disc = b * b - a * (oc.squaredNorm() - r * r);
  if (disc >= 0.0) {
    const double t = (-b - std::sqrt(disc)) / a;  // the nearer root: the outside of the sphere
    const Eigen::Vector3d pl = ol + t * dl;
    if (t > tMin && t < hit.t && pl.z() >= 0.0) {
      hit.t = t;
      hit.normal = s.frame * ((pl - centre) / r);
      hit.uv = Eigen::Vector2d::Zero();  // domes are plain
      hit.part = 0;
      found = true;
    }
  }
  return hitBase(s, ol, dl, tMin, capBaseRadius(s), hit) || found;
}

// A solid cone: entered through its side, or through its base disc (facing -axis 2) from below. In its frame the
// side is x² + y² = (k (h − z))², k = r / h, z in [0, h]: a ray o + t d meets it where A t² + 2B t + C = 0.
bool intersectCone(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin, Hit& hit) {
  const Eigen::Vector3d ol = s.frame.transpose() * (o - s.origin);
  const Eigen::Vector3d dl = s.frame.transpose() * d;
  const double r = s.size.x(), h = s.size.z(), k = r / h;
  const double w0 = h - ol.z();  // the height below the apex at t = 0
  const double a = dl.x() * dl.x() + dl.y() * dl.y() - k * k * dl.z() * dl.z();
  const double b = ol.x() * dl.x() + ol.y() * dl.y() + k * k * w0 * dl.z();
  const double c = ol.x() * ol.x() + ol.y() * ol.y() - k * k * w0 * w0;
  double roots[2];
  int count = 0;
  if (std::abs(a) > kParallel) {
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double q = std::sqrt(disc);
      roots[0] = (-b - q) / a, roots[1] = (-b + q) / a;
      if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
      count = 2;
    }
  } else if (std::abs(b) > kParallel) {
    roots[0] = -c / (2.0 * b);
    count = 1;
  }
  bool found = false;
  for (int i = 0; i < count; ++i) {
    const double t = roots[i];
    const Eigen::Vector3d p = ol + t * dl;
    if (!(t > tMin && t < hit.t) || p.z() < 0.0 || p.z() > h) continue;  // z > h: the other nappe
    const double rho = std::hypot(p.x(), p.y());
    if (rho <= 0.0) continue;  // the apex itself
    const Eigen::Vector3d nl(p.x() / rho, p.y() / rho, k);
    if (nl.dot(dl) >= 0.0) continue;  // leaving the solid: the outside is seen only from outside
    hit.t = t;
    hit.normal = s.frame * nl.normalized();
    hit.uv = {0.0, p.z()};
    hit.part = 0;
    found = true;
    break;
  }
  return hitBase(s, ol, dl, tMin, r, hit) || found;
}

}  // namespace

bool intersect(const Shape& shape, int index, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tMin,
               Hit& hit) {
  if (shape.kind != ShapeKind::Quad && shape.kind != ShapeKind::Sphere) {
    // Bounding-sphere rejection: the ray misses it, or it lies wholly beyond the current hit or behind tMin.
    const Eigen::Vector3d oc = o - shape.boundCenter;
    const double a = d.squaredNorm();
    const double b = oc.dot(d);
    const double c = oc.squaredNorm() - shape.boundRadius * shape.boundRadius;
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    const double root = std::sqrt(disc);
    if ((-b - root) / a >= hit.t || (-b + root) / a <= tMin) return false;
  }
  bool found = false;
  switch (shape.kind) {
    case ShapeKind::Quad:
      found = intersectQuad(shape, o, d, tMin, hit);
      break;
    case ShapeKind::Box:
      found = intersectBox(shape, o, d, tMin, hit);
      break;
    case ShapeKind::Cylinder:
      found = intersectCylinder(shape, o, d, tMin, hit);
      break;
    case ShapeKind::Sphere:
      found = intersectSphere(shape, o, d, tMin, hit);
      break;
    case ShapeKind::Cap:
      found = intersectCap(shape, o, d, tMin, hit);
      break;
    case ShapeKind::Cone:
      found = intersectCone(shape, o, d, tMin, hit);
      break;
  }
  if (found) hit.shape = index;
  return found;
}

}  // namespace arsurf::scene
