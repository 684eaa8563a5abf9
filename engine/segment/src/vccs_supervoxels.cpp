// VCCS supervoxels through pcl::SupervoxelClustering, adapted to the SupervoxelBuilder interface.
#include <pcl/point_types.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "arsurf/core/limits.h"

#include "arsurf/segment/supervoxels.h"

namespace arsurf::segment {
namespace {

constexpr float kMinCameraDepth = 0.001f;  // m

// VCCS voxelizes in octrees whose keys PCL asserts (aborts) on when the cloud's extent over the voxel size does not
// fit them: one point 9·10^7 m away, --voxel 1e-9, or a depth scale of 10^30 m. It builds them both in camera space
// (x/z, y/z, ln z; when it uses the camera transform) and in the cloud's own metres (its search octree), so the
// extent is bounded in both, by core::limits::kMaxGridCells voxels per axis.
core::Status checkGridSize(const pcl::PointCloud<pcl::PointXYZRGBA>& points, bool camera, float voxel) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Array3d lo = Eigen::Array3d::Constant(inf), hi = -lo, clo = lo, chi = -lo;
  for (const auto& p : points) {
    const Eigen::Array3d q(p.x, p.y, p.z);
    lo = lo.min(q), hi = hi.max(q);
    if (camera) {
      const Eigen::Array3d c(double(p.x) / double(p.z), double(p.y) / double(p.z), std::log(double(p.z)));
      clo = clo.min(c), chi = chi.max(c);
    }
  }
  auto tooLarge = [&](const Eigen::Array3d& a, const Eigen::Array3d& b, const char* unit) -> core::Status {
    const double cells = ((b - a) / double(voxel)).maxCoeff();
    if (cells <= core::limits::kMaxGridCells) return {};
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "supervoxels: the cloud spans %.3g %s, which at a voxel resolution of %g is %.3g voxels across, "
                  "more than the %.0f an octree here may hold (raise --voxel, or crop the cloud to the scene)",
                  (b - a).maxCoeff(), unit, double(voxel), cells, core::limits::kMaxGridCells);
    return core::makeError(buf);
  };
  if (auto s = tooLarge(lo, hi, "m"); !s) return s;
  if (camera) return tooLarge(clo, chi, "in VCCS's camera space (x/z, y/z, ln z)");
  return {};
}

class VccsBuilder final : public SupervoxelBuilder {
 public:
  std::string_view name() const override { return "vccs"; }

  core::Result<SupervoxelGraph> build(const core::Cloud& cloud, const core::SupervoxelParams& params,
                                      const core::Progress& progress) const override {
    // VCCS gets the valid points only (it has no notion of NaN placeholders); `index` maps back to the cloud.
    // With the single camera transform (x/z, y/z, ln z) it gets only points in front of the camera: a point at
    // z <= 0 maps to infinity, and PCL's octree then aborts on an assertion (found by fuzzing: an organized cloud
    // whose missing points were written as 0, 0, 0). Such points are not measurements; they get no supervoxel.
    const bool camera = usesCameraTransform(cloud, params);
    auto input = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
    std::vector<std::uint32_t> index;
    input->reserve(cloud.size());
    index.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud.isValid(i) || (camera && !(cloud.positions[i].z() > kMinCameraDepth))) continue;
      pcl::PointXYZRGBA p;
      p.getVector3fMap() = cloud.positions[i];
      if (cloud.hasColors()) {
        p.r = cloud.colors[i].r;
        p.g = cloud.colors[i].g;
        p.b = cloud.colors[i].b;
      }
      p.a = 255;
      input->push_back(p);
      index.push_back(static_cast<std::uint32_t>(i));
    }
    if (input->empty())
      return core::makeError(camera ? "supervoxels: no valid point lies in front of the camera (z > 1 mm), which VCCS's "
                                      "camera transform needs (--camera-transform off treats the cloud as a model)"
                                    : "supervoxels: the cloud has no valid points");
    if (auto s = checkGridSize(*input, camera, params.voxelResolution); !s) return s.error();
    if (progress.cancelled()) return core::makeError("cancelled");
    progress.report("supervoxels", 0.0f);

    pcl::SupervoxelClustering<pcl::PointXYZRGBA> vccs(params.voxelResolution, params.seedResolution);
    vccs.setUseSingleCameraTransform(camera);
    vccs.setInputCloud(input);
    vccs.setColorImportance(params.colorWeight);
    vccs.setSpatialImportance(params.spatialWeight);
    vccs.setNormalImportance(params.normalWeight);
    std::map<std::uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> clusters;
    vccs.extract(clusters);  // one call PCL cannot interrupt; its result is kept even when cancelled meanwhile

    // Per-point supervoxel label (0 = unlabelled in PCL), mapped back to the cloud's indices.
    const auto labelled = vccs.getLabeledCloud();
    std::vector<std::int32_t> assignment(cloud.size(), -1);
    if (labelled && labelled->size() == input->size()) {
      for (std::size_t k = 0; k < labelled->size(); ++k) {
        const std::uint32_t l = (*labelled)[k].label;
        if (l != 0) assignment[index[k]] = static_cast<std::int32_t>(l);
      }
    }
    std::multimap<std::uint32_t, std::uint32_t> adjacency;
    vccs.getSupervoxelAdjacency(adjacency);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges(adjacency.begin(), adjacency.end());
    progress.report("supervoxels", 1.0f);
    return buildSupervoxelGraph(cloud, std::move(assignment), edges);
  }
};

}  // namespace

bool usesCameraTransform(const core::Cloud& cloud, const core::SupervoxelParams& params) {
  using CT = core::SupervoxelParams::CameraTransform;
  return params.cameraTransform == CT::On ||
         (params.cameraTransform == CT::Auto && (cloud.organized() || cloud.intrinsics.has_value()));
}

std::unique_ptr<SupervoxelBuilder> makeVccsBuilder() { return std::make_unique<VccsBuilder>(); }

}  // namespace arsurf::segment
