// Cloud: the point cloud every module works on — positions, optional colour/normals/labels, organized or not.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace arsurf::core {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// Pinhole intrinsics in pixels: u = fx * x / z + cx, v = fy * y / z + cy (camera frame: +x right, +y down, +z ahead).
struct Intrinsics {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
  bool operator==(const Intrinsics&) const = default;
};

// A per-point field of the input that arsurf does not read itself (intensity, PCL's unitless curvature, a time):
// kept byte for byte, so that the PCD export writes it back (docs/formats.md, "PCD"). `type` and `size` are PCD's
// TYPE ('F', 'U', 'I') and SIZE (1, 2, 4, 8 bytes), `count` its COUNT; `bytes` holds size × count bytes per point,
// in the cloud's order.
struct ExtraField {
  std::string name;
  char type = 'F';
  std::uint8_t size = 4;
  std::uint32_t count = 1;
  std::vector<std::uint8_t> bytes;
  std::size_t pointBytes() const { return std::size_t{size} * count; }
};

// A point cloud in metres. Structure of arrays: every non-empty attribute has one entry per point.
//
// Organized clouds (height > 1, from a depth camera) keep their image layout, point (u, v) at index v * width + u;
// a missing measurement is a point whose coordinates are NaN, kept so that the grid stays intact. Every stage skips
// such points. Unorganized clouds have height == 1 and width == size().
struct Cloud {
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  std::vector<Eigen::Vector3f> positions;  // metres; NaN coordinates = missing point
  std::vector<Rgb> colors;                 // empty, or one per point
  std::vector<Eigen::Vector3f> normals;    // empty, or one per point (from the file; the detector computes its own)
  std::vector<std::uint32_t> labels;       // empty, or one per point (ground truth read from a file)
  std::vector<ExtraField> extras;          // the input's other fields; a cloud made anew (augmented) has none

  std::optional<Intrinsics> intrinsics;    // known for RGB-D frames and built-in scenes
  std::optional<Eigen::Vector3f> viewpoint;  // the sensor's origin in the cloud frame, when known
  std::optional<Eigen::Vector3f> up;         // gravity "up" in the cloud frame (unit), when known (IMU, built-in)

  std::size_t size() const { return positions.size(); }
  bool empty() const { return positions.empty(); }
  bool organized() const { return height > 1; }
  bool hasColors() const { return !colors.empty(); }
  bool hasLabels() const { return !labels.empty(); }
  bool isValid(std::size_t i) const { return std::isfinite(positions[i].x()); }  // readers reject partial NaN/Inf

  std::size_t validCount() const {
    std::size_t n = 0;
    for (const auto& p : positions) n += std::isfinite(p.x()) ? 1 : 0;
    return n;
  }

  // The sensor's origin for orienting normals: the viewpoint when known, the camera origin for organized clouds.
  std::optional<Eigen::Vector3f> sensorOrigin() const {
    if (viewpoint) return viewpoint;
    if (organized() || intrinsics) return Eigen::Vector3f::Zero();
    return std::nullopt;
  }
};

// A missing point: all coordinates NaN.
inline Eigen::Vector3f missingPoint() {
  const float n = std::numeric_limits<float>::quiet_NaN();
  return {n, n, n};
}

}  // namespace arsurf::core
