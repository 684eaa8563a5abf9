// The ray caster: one primary ray per pixel, Kinect (or laser) depth noise along it, missing data, colours, labels.
#include "ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "arsurf/core/rng.h"
#include "arsurf/core/sensor_noise.h"
#include "intersect.h"
#include "shading.h"

namespace arsurf::scene {

namespace {

// A point seen in the camera frame: x_camera = Rᵀ (x_world − position).
struct ToCamera {
  Eigen::Matrix3d rt;
  Eigen::Vector3d position;
  Eigen::Vector3d point(const Eigen::Vector3d& p) const { return rt * (p - position); }
  Eigen::Vector3d direction(const Eigen::Vector3d& d) const { return rt * d; }
};

GroundTruthSurface toCameraFrame(const SurfaceDef& s, const ToCamera& tc) {
  GroundTruthSurface g;
  g.name = s.name;
  g.primitive = s.primitive;
  if (s.primitive == Primitive::Plane) {
    Eigen::Vector3d n = tc.direction(s.normal);
    double d = s.d + s.normal.dot(tc.position);  // n·(R x_c + C) + d = (Rᵀn)·x_c + (n·C + d)
    if (d < 0.0) {                               // toward the sensor: the origin on the positive side
      n = -n;
      d = -d;
    }
    g.normal = n.cast<float>();
    g.d = static_cast<float>(d);
  } else {
    g.center = tc.point(s.center).cast<float>();
    g.axis = tc.direction(s.axis).cast<float>();
    g.radius = static_cast<float>(s.radius);
    g.halfAngle = static_cast<float>(s.halfAngle);
  }
  return g;
}

// Standard normals from core::Rng::normal, truncated to ±3: the error of a point then stays within a known bound of
// its surface, which the ground-truth tests rely on (the clipped tail is 0.27 % of the draws).
class TruncatedNormal {
 public:
  explicit TruncatedNormal(core::Rng& rng) : rng_(rng) {}
  double operator()() {
    for (;;) {
      const double x = rng_.normal();
      if (std::abs(x) <= 3.0) return x;
    }
  }

 private:
  core::Rng& rng_;
};

// The pixels a shape can cover: the image rectangle around the projected corners of the cube around its bounding
// sphere (a quad, or a shape reaching behind the camera, may cover any pixel).
struct PixelRect {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive
};

PixelRect pixelRect(const Shape& s, const core::Intrinsics& in, int width, int height) {
  PixelRect r{0, 0, width - 1, height - 1};
  const double radius = s.boundRadius;
  const Eigen::Vector3d& c = s.boundCenter;
  if (s.kind == ShapeKind::Quad || c.z() - radius < 0.05) return r;
  double uMin = 1e30, uMax = -1e30, vMin = 1e30, vMax = -1e30;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = c + radius * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    const double u = in.fx * p.x() / p.z() + in.cx, v = in.fy * p.y() / p.z() + in.cy;
    uMin = std::min(uMin, u), uMax = std::max(uMax, u), vMin = std::min(vMin, v), vMax = std::max(vMax, v);
  }
  // One pixel of margin, then clamped to the image (an empty rectangle when the shape is outside it).
  r.u0 = static_cast<int>(std::clamp(std::floor(uMin) - 1.0, -1.0, static_cast<double>(width)));
  r.u1 = static_cast<int>(std::clamp(std::ceil(uMax) + 1.0, -1.0, static_cast<double>(width)));
  r.v0 = static_cast<int>(std::clamp(std::floor(vMin) - 1.0, -1.0, static_cast<double>(height)));
  r.v1 = static_cast<int>(std::clamp(std::ceil(vMax) + 1.0, -1.0, static_cast<double>(height)));
  return r;
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

BuiltinScene render(const World& world, const SensorOptions& sensor) {
  const ToCamera tc{world.cameraRotation.transpose(), world.cameraPosition};

  std::vector<Shape> shapes = world.shapes;
  for (Shape& s : shapes) {
    s.origin = tc.point(s.origin);
    s.frame = tc.rt * s.frame;
    s.boundCenter = tc.point(s.boundCenter);
  }
  const Eigen::Vector3d up = tc.direction(world.up).normalized();
  const Shader shader(shapes, world.materials, tc.point(world.lightPosition), world.lightRadius, up);

  core::Intrinsics in;
  in.fx = kKinectFocal * sensor.width / kKinectWidth;
  in.fy = kKinectFocal * sensor.height / kKinectHeight;
  in.cx = 0.5 * (sensor.width - 1);
  in.cy = 0.5 * (sensor.height - 1);

  BuiltinScene out;
  core::Cloud& cloud = out.cloud;
  const auto w = static_cast<std::size_t>(sensor.width);
  const auto h = static_cast<std::size_t>(sensor.height);
  cloud.width = static_cast<std::uint32_t>(w);
  cloud.height = static_cast<std::uint32_t>(h);
  cloud.positions.assign(w * h, core::missingPoint());
  cloud.colors.assign(w * h, core::Rgb{});
  cloud.labels.assign(w * h, 0);
  cloud.intrinsics = in;
  cloud.viewpoint = Eigen::Vector3f::Zero();
  cloud.up = up.cast<float>();

  const core::DepthNoise noise;
  core::Rng rng(sensor.seed);
  TruncatedNormal gaussian(rng);
  const double minCos = std::cos(sensor.maxIncidenceDeg * std::numbers::pi / 180.0);
  // Dropouts: sparse everywhere, and more as the surface turns away (the speckle is lost at oblique angles).
  constexpr double kDropout = 0.002, kGrazingDropout = 0.12;
  const double rampStart = std::cos(72.0 * std::numbers::pi / 180.0);
  const double meanFocal = 0.5 * (in.fx + in.fy);
  std::vector<std::size_t> counts(world.surfaces.size(), 0);

  std::vector<PixelRect> rects;
  for (const Shape& s : shapes) rects.push_back(pixelRect(s, in, sensor.width, sensor.height));
  std::vector<int> rowShapes;  // the shapes whose rectangle spans the current row

  for (std::size_t v = 0; v < h; ++v) {
    rowShapes.clear();
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      if (rects[k].v0 <= static_cast<int>(v) && static_cast<int>(v) <= rects[k].v1)
        rowShapes.push_back(static_cast<int>(k));
    }
    for (std::size_t u = 0; u < w; ++u) {
      const std::size_t i = v * w + u;
      // d has z = 1, so the ray parameter of a hit is its depth.
      const Eigen::Vector3d d((static_cast<double>(u) - in.cx) / in.fx, (static_cast<double>(v) - in.cy) / in.fy, 1.0);
      Hit hit;
      for (const int k : rowShapes) {
        const PixelRect& r = rects[static_cast<std::size_t>(k)];
        if (r.u0 <= static_cast<int>(u) && static_cast<int>(u) <= r.u1) {
          intersect(shapes[static_cast<std::size_t>(k)], k, Eigen::Vector3d::Zero(), d, 1e-9, hit);
        }
      }
      if (!hit.found()) continue;
      const Eigen::Vector3d p = hit.t * d;
      const double cosIncidence = std::abs(hit.normal.dot(d)) / d.norm();
      const double footprint = hit.t * d.norm() / meanFocal / std::max(cosIncidence, 0.2);
      // Interleaved gradient noise (Jimenez 2014): a cheap, well spread per-pixel dither for the soft shadows.
      const double g = 0.06711056 * static_cast<double>(u) + 0.00583715 * static_cast<double>(v);
      const double dither = 52.9829189 * (g - std::floor(g));
      cloud.colors[i] = shader.shade(hit, p, footprint, dither - std::floor(dither));

      if (cosIncidence < minCos) continue;  // grazing: the projected pattern is not seen back
      double depth = hit.t;
      if (sensor.noise && sensor.laserSigma > 0.0) {
        depth += sensor.laserSigma * gaussian();
      } else if (sensor.noise) {
        const double dropout = kDropout + kGrazingDropout * smoothstep(rampStart, minCos, cosIncidence);
        if (rng.uniform() < dropout) continue;
        depth += noise.sigma(hit.t) * gaussian();
      }
      if (depth < sensor.minDepth || depth > sensor.maxDepth) continue;
      const int surface = shapes[static_cast<std::size_t>(hit.shape)].parts[static_cast<std::size_t>(hit.part)].surface;
      cloud.positions[i] = (depth * d).cast<float>();
      if (surface >= 0) {
        cloud.labels[i] = static_cast<std::uint32_t>(surface + 1);
        ++counts[static_cast<std::size_t>(surface)];
      }
    }
  }

  // Keep the surfaces that are seen, numbered 1..N in their order.
  std::vector<std::uint32_t> remap(world.surfaces.size() + 1, 0);
  for (std::size_t s = 0; s < world.surfaces.size(); ++s) {
    if (counts[s] == 0) continue;
    out.surfaces.push_back(toCameraFrame(world.surfaces[s], tc));
    out.surfaces.back().label = static_cast<std::uint32_t>(out.surfaces.size());
    remap[s + 1] = out.surfaces.back().label;
  }
  for (auto& l : cloud.labels) l = remap[l];
  return out;
}

bool ballInView(const World& world, const Eigen::Vector3d& center, double radius) {
  const Eigen::Vector3d c = world.cameraRotation.transpose() * (center - world.cameraPosition);
  // The four side planes of the viewing pyramid pass through the camera; their inward normals are
  // (±1, 0, tan) / |.| with tan the half-width over the focal length (and likewise for y).
  const double tanX = 0.5 * kKinectWidth / kKinectFocal, tanY = 0.5 * kKinectHeight / kKinectFocal;
  const double nx = std::hypot(1.0, tanX), ny = std::hypot(1.0, tanY);
  return (tanX * c.z() - std::abs(c.x())) / nx >= radius && (tanY * c.z() - std::abs(c.y())) / ny >= radius;
}

}  // namespace arsurf::scene
