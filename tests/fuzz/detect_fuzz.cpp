// libFuzzer target: the detector on arbitrary small clouds, as the readers hand them over (finite coordinates
// within 1e8 m, or all-NaN missing points): organized or not, any layout of points, with both supervoxel builders
// of the fast path and, for the smallest clouds, VCCS. An error or a segmentation that belongs to the cloud, never
// a crash or a hang.
#include <cmath>
#include <cstring>

#include "arsurf/segment/pipeline.h"

namespace {

// Bytes as 16-bit fixed-point coordinates: ±32 m in 1 mm steps, and 0x8000 a missing point — exact values, so a
// crash found is a cloud anyone can write down.
float coordinate(const std::uint8_t* p) {
  std::int16_t v;
  std::memcpy(&v, p, 2);
  return v == INT16_MIN ? std::numeric_limits<float>::quiet_NaN() : float(v) * 0.001f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace arsurf;
  if (size < 3) return 0;
  // Byte 0: the layout (organized width, 0 = unorganized); byte 1: the builder and μ; then x y z per point.
  const std::uint32_t width = data[0] % 32;
  const std::size_t n = std::min<std::size_t>((size - 2) / 6, 2048);
  core::Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = data + 2 + 6 * i;
    Eigen::Vector3f v(coordinate(p), coordinate(p + 2), coordinate(p + 4));
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z())) v = core::missingPoint();
    c.positions.push_back(v);
  }
  if (width >= 2 && n >= width * 2 && n % width == 0) {
    c.width = width;
    c.height = std::uint32_t(n / width);
  } else {
    std::erase_if(c.positions, [](const Eigen::Vector3f& v) { return !std::isfinite(v.x()); });
    c.width = std::uint32_t(c.positions.size());
    c.height = 1;
  }
  core::DetectParams params;
  const std::uint8_t mode = data[1];
  params.supervoxels.method =
      (mode & 1) || c.size() > 200 ? core::SupervoxelParams::Method::Fast : core::SupervoxelParams::Method::Vccs;
  params.growing.mu = float(mode >> 1) / 127.0f;
  auto seg = segment::detectSurfaces(c, params);
  if (!seg) return 0;
  if (seg->labels.size() != c.size() || seg->curvature.size() != c.size()) __builtin_trap();
  for (const std::uint32_t l : seg->labels)
    if (l > seg->surfaces.size()) __builtin_trap();
  return 0;
}
