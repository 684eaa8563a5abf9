// Model bounds: the vertices after their parts' transforms.
#include "arsurf/core/mesh.h"

#include <Eigen/Geometry>
#include <limits>

namespace arsurf::core {

std::pair<Eigen::Vector3f, Eigen::Vector3f> modelBounds(const Model& model) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  bool any = false;
  for (const auto& part : model.parts)
    for (const auto& p : part.positions) {
      const Eigen::Vector3f q = (part.transform * p.homogeneous()).hnormalized();
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
      any = true;
    }
  if (!any) return {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  return {lo, hi};
}

}  // namespace arsurf::core
