// The AR scene in glTF's frame (ar_scene.h).
#include "ar_scene.h"

#include "arsurf/ar/placement.h"

namespace arsurf::app {

Eigen::Matrix4f gltfFrame(const core::Segmentation& seg) {
  const Eigen::Vector3f up = seg.up;  // the description's: the parameter, the cloud's, or its support's
  const std::uint32_t floor = ar::largestHorizontalSurface(seg, up);
  if (floor == 0) return io::gltfWorldFromCloud(up);
  return io::gltfWorldFromCloud(up, seg.surfaces[floor - 1].plane);
}

io::GlbScene arScene(const core::Cloud& cloud, const core::Segmentation& seg, std::vector<io::PlacedModel> models) {
  return {&cloud, &seg, std::move(models), gltfFrame(seg)};
}

}  // namespace arsurf::app
