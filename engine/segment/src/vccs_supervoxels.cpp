// VCCS supervoxels through pcl::SupervoxelClustering, adapted to the SupervoxelBuilder interface.
#include <pcl/point_types.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "arsurf/core/limits.h"

#include "arsurf/segment/supervoxels.h"
#include "fast_common.h"

namespace arsurf::segment {
namespace {

constexpr float kMinCameraDepth = 0.001f;  // m

// VCCS voxelizes in octrees whose keys PCL asserts (aborts) on when the cloud's extent over the voxel size does not
// fit them: one point 9·10^7 m away, --voxel 1e-9, or a depth scale of 10^30 m. It builds them both in camera space
// (x/z, y/z, ln z; when it uses the camera transform) and in the cloud's own metres (its search octree), so the
// extent is bounded in both, by core::limits::kMaxGridCells voxels per axis.
// The points checked are the cloud's `index`, the ones VCCS gets. (The coarse run's voxels, four times as wide,
// fit whenever these do.)
core::Status checkGridSize(const core::Cloud& cloud, const std::vector<std::uint32_t>& index, bool camera,
                           float voxel) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Array3d lo = Eigen::Array3d::Constant(inf), hi = -lo, clo = lo, chi = -lo;
  for (std::uint32_t i : index) {
    const Eigen::Array3d q = cloud.positions[i].cast<double>().array();
    lo = lo.min(q), hi = hi.max(q);
    if (camera) {
      const Eigen::Array3d c(q.x() / q.z(), q.y() / q.z(), std::log(q.z()));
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

// One VCCS run over the cloud's points `index` at the given resolutions: each point's supervoxel label (PCL's,
// offset by `first`; −1 for none), written into `assignment`, and the adjacency, offset too. Returns the largest
// label written.
struct VccsRun {
  float voxel = 0.0f, seed = 0.0f;
};
std::uint32_t runVccs(const core::Cloud& cloud, const std::vector<std::uint32_t>& index, const VccsRun& res,
                      const core::SupervoxelParams& params, bool camera, std::uint32_t first,
                      std::vector<std::int32_t>& assignment, std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  auto input = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  input->reserve(index.size());
  for (std::uint32_t i : index) {
    pcl::PointXYZRGBA p;
    p.getVector3fMap() = cloud.positions[i];
    if (cloud.hasColors()) {
      p.r = cloud.colors[i].r;
      p.g = cloud.colors[i].g;
      p.b = cloud.colors[i].b;
    }
    p.a = 255;
    input->push_back(p);
  }
  pcl::SupervoxelClustering<pcl::PointXYZRGBA> vccs(res.voxel, res.seed);
  vccs.setUseSingleCameraTransform(camera);
  vccs.setInputCloud(input);
  vccs.setColorImportance(params.colorWeight);
  vccs.setSpatialImportance(params.spatialWeight);
  vccs.setNormalImportance(params.normalWeight);
  std::map<std::uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> clusters;
  vccs.extract(clusters);  // one call PCL cannot interrupt; its result is kept even when cancelled meanwhile

  // Per-point supervoxel label (0 = unlabelled in PCL), mapped back to the cloud's indices.
  std::uint32_t last = first;
  const auto labelled = vccs.getLabeledCloud();
  if (labelled && labelled->size() == input->size()) {
    for (std::size_t k = 0; k < labelled->size(); ++k) {
      const std::uint32_t l = (*labelled)[k].label;
      if (l == 0) continue;
      assignment[index[k]] = static_cast<std::int32_t>(first + l);
      last = std::max(last, first + l);
    }
  }
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  vccs.getSupervoxelAdjacency(adjacency);
  for (const auto& [a, b] : adjacency) edges.emplace_back(first + a, first + b);
  return last;
}

// Edges between the supervoxels of two runs where their points come within `reach` metres of each other (cells of
// `reach`, each point's 27 nearest): the seam between a scan's dense and sparse parts.
void linkRuns(const core::Cloud& cloud, const std::vector<std::uint32_t>& dense, const std::vector<std::uint32_t>& sparse,
              const std::vector<std::int32_t>& assignment, double reach,
              std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  const auto cellOf = [&](std::uint32_t i) {
    const Eigen::Vector3f& p = cloud.positions[i];
    return std::array<std::int64_t, 3>{std::int64_t(std::floor(double(p.x()) / reach)),
                                       std::int64_t(std::floor(double(p.y()) / reach)),
                                       std::int64_t(std::floor(double(p.z()) / reach))};
  };
  std::vector<std::pair<std::array<std::int64_t, 3>, std::int32_t>> coarse;  // (cell, sparse supervoxel)
  coarse.reserve(sparse.size());
  for (std::uint32_t i : sparse)
    if (assignment[i] >= 0) coarse.emplace_back(cellOf(i), assignment[i]);
  std::sort(coarse.begin(), coarse.end());
  coarse.erase(std::unique(coarse.begin(), coarse.end()), coarse.end());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found;
  for (std::uint32_t i : dense) {
    if (assignment[i] < 0) continue;
    const auto c = cellOf(i);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::array<std::int64_t, 3> key{c[0] + dx, c[1] + dy, c[2] + dz};
          auto it = std::lower_bound(coarse.begin(), coarse.end(), std::make_pair(key, std::int32_t(-1)));
          for (; it != coarse.end() && it->first == key; ++it)
            found.emplace_back(std::uint32_t(assignment[i]), std::uint32_t(it->second));
        }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  edges.insert(edges.end(), found.begin(), found.end());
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
    std::vector<std::uint32_t> index;
    index.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.isValid(i) && (!camera || cloud.positions[i].z() > kMinCameraDepth))
        index.push_back(static_cast<std::uint32_t>(i));
    if (index.empty())
      return core::makeError(camera ? "supervoxels: no valid point lies in front of the camera (z > 1 mm), which VCCS's "
                                      "camera transform needs (--camera-transform off treats the cloud as a model)"
                                    : "supervoxels: the cloud has no valid points");
    if (auto s = checkGridSize(cloud, index, camera, params.voxelResolution); !s) return s.error();
    if (progress.cancelled()) return core::makeError("cancelled");
    progress.report("supervoxels", 0.0f);

    // A model's scale from its density, as the octree builder finds it (fast::sparsePoints): where the points are
    // too sparse for cells of seedResolution (a laser scan's far floor and walls, its lines centimetres apart),
    // VCCS runs again at four times both resolutions, and the two runs are joined where their points meet (within
    // the coarse voxel). One resolution left those parts in no supervoxel or in lines of them: 34.5 % of
    // pcl_room_scan1's points on surfaces.
    std::vector<std::uint32_t> dense, sparse;
    if (!camera) {
      std::size_t count = 0;
      // A cloud wider than the octree's keys reach at this seed resolution (which VCCS's own voxels may still
      // reach) is taken at one resolution.
      auto marks = fast::sparsePoints(cloud, params, count);
      if (marks && count > 0 && count < index.size())
        for (std::uint32_t i : index) ((*marks)[i] ? sparse : dense).push_back(i);
    }
    std::vector<std::int32_t> assignment(cloud.size(), -1);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    if (sparse.empty()) {
      runVccs(cloud, index, {params.voxelResolution, params.seedResolution}, params, camera, 0, assignment, edges);
      progress.report("supervoxels", 1.0f);
      return buildSupervoxelGraph(cloud, std::move(assignment), edges);
    }
    const VccsRun fine{params.voxelResolution, params.seedResolution};
    const VccsRun coarse{4.0f * params.voxelResolution, 4.0f * params.seedResolution};
    const std::uint32_t last = runVccs(cloud, dense, fine, params, camera, 0, assignment, edges);
    if (progress.cancelled()) return core::makeError("cancelled");
    progress.report("supervoxels", 0.6f);
    runVccs(cloud, sparse, coarse, params, camera, last + 1, assignment, edges);
    linkRuns(cloud, dense, sparse, assignment, double(coarse.voxel), edges);
    progress.report("supervoxels", 1.0f);
    SupervoxelGraph g = buildSupervoxelGraph(cloud, std::move(assignment), edges);
    std::uint32_t onFine = 0, onCoarse = 0;
    for (std::uint32_t i : dense) onFine += g.pointToSupervoxel[i] >= 0 ? 1 : 0;
    for (std::uint32_t i : sparse) onCoarse += g.pointToSupervoxel[i] >= 0 ? 1 : 0;
    g.levels = {{fine.seed, onFine}, {coarse.seed, onCoarse}};
    return g;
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
