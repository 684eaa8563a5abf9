// PCL's own segmentations as benchmark baselines: VCCS+LCCP, OrganizedMultiPlaneSegmentation, RegionGrowing.

// The only file of the benchmark that includes PCL (compile time on 2 cores). Every class used here is
// precompiled in libpcl_* for these point types, so no PCL template implementation is compiled here.
#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d.h>
#include <pcl/pcl_config.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <chrono>
#include <numbers>
#include <set>
#include <unordered_map>

#include "arsurf/segment/supervoxels.h"
#include "bench_method.h"

namespace arsurf::bench {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;


std::uint32_t countSegments(const std::vector<std::uint32_t>& labels) {
  std::set<std::uint32_t> distinct(labels.begin(), labels.end());
  distinct.erase(0);
  return static_cast<std::uint32_t>(distinct.size());
}

// The valid points only, as a dense PCL cloud, and their indices in the arsurf cloud. Ours feeds VCCS the same
// way (segment/src/vccs_supervoxels.cpp), and the kd-tree methods have no use for NaN placeholders.
template <class PointT>
void denseValidPoints(const core::Cloud& cloud, pcl::PointCloud<PointT>& out, std::vector<std::uint32_t>& index) {
  out.clear();
  index.clear();
  out.reserve(cloud.size());
  index.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    PointT p;
    p.getVector3fMap() = cloud.positions[i];
    if constexpr (std::is_same_v<PointT, pcl::PointXYZRGBA>) {
      if (cloud.hasColors()) {
        p.r = cloud.colors[i].r;
        p.g = cloud.colors[i].g;
        p.b = cloud.colors[i].b;
      }
      p.a = 255;
    }
    out.push_back(p);
    index.push_back(static_cast<std::uint32_t>(i));
  }
}

// Stein, Schoeler, Papon, Wörgötter, "Object partitioning using local convexity" (CVPR 2014): the paper's
// "Stein et al." row. LCCP settings are those of PCL's LCCP tutorial (example_lccp_segmentation.cpp), with the
// sanity criterion and a minimum segment size of 3 supervoxels switched on as the benchmark's brief asks.
class VccsLccp final : public Method {
 public:
  explicit VccsLccp(const core::SupervoxelParams& p) : params_(p) {}

  core::Status prepare(const core::Cloud& cloud) override {
    cloudSize_ = cloud.size();
    denseValidPoints(cloud, *input_, index_);
    if (input_->empty()) return core::makeError("VCCS+LCCP: the cloud has no valid points");
    // The same decision as ours, so that both start from the same over-segmentation.
    camera_ = segment::usesCameraTransform(cloud, params_);
    return {};
  }

  core::Result<MethodRun> run() override {
    MethodRun out;
    auto t0 = Clock::now();
    pcl::SupervoxelClustering<pcl::PointXYZRGBA> vccs(params_.voxelResolution, params_.seedResolution);
    vccs.setUseSingleCameraTransform(camera_);
    vccs.setInputCloud(input_);
    vccs.setColorImportance(params_.colorWeight);
    vccs.setSpatialImportance(params_.spatialWeight);
    vccs.setNormalImportance(params_.normalWeight);
    std::map<std::uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> clusters;
    vccs.extract(clusters);
    std::multimap<std::uint32_t, std::uint32_t> adjacency;
    vccs.getSupervoxelAdjacency(adjacency);
    pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = vccs.getLabeledCloud();
    out.stages.push_back({"vccs", msSince(t0)});
    if (clusters.empty()) return core::makeError("VCCS+LCCP: VCCS formed no supervoxel");

    t0 = Clock::now();
    pcl::LCCPSegmentation<pcl::PointXYZRGBA> lccp;
    lccp.setConcavityToleranceThreshold(10.0f);  // degrees
    lccp.setSanityCheck(true);
    lccp.setSmoothnessCheck(true, params_.voxelResolution, params_.seedResolution, 0.1f);
    lccp.setKFactor(0);  // 0 = plain convexity, no extended-convexity neighbourhood
    lccp.setInputSupervoxels(clusters, adjacency);
    lccp.setMinSegmentSize(3);  // supervoxels
    lccp.segment();
    lccp.relabelCloud(*labelled);
    out.stages.push_back({"lccp", msSince(t0)});

    if (!labelled || labelled->size() != input_->size())
      return core::makeError("VCCS+LCCP: VCCS's labelled cloud does not match its input");
    out.labels.assign(cloudSize_, 0);
    for (std::size_t k = 0; k < labelled->size(); ++k) out.labels[index_[k]] = (*labelled)[k].label;
    out.segments = countSegments(out.labels);
    out.note = std::to_string(clusters.size()) + " supervoxels";
    return out;
  }

 private:
  core::SupervoxelParams params_;
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr input_ = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  std::vector<std::uint32_t> index_;
  std::size_t cloudSize_ = 0;
  bool camera_ = false;
};

// Planes from the image grid: integral-image normals, then connected components of similar plane equations and
// their refinement (PCL's organized_segmentation_demo pipeline, segmentAndRefine). Planes only, so curved
// surfaces stay unlabelled: its quality scores are expected to suffer on clouds with curved ground truth.
class OrganizedMultiPlane final : public Method {
 public:
  core::Status prepare(const core::Cloud& cloud) override {
    if (!cloud.organized())
      return core::makeError("OrganizedMultiPlane: needs an organized cloud (image grid), this one is unorganized");
    input_->width = cloud.width;
    input_->height = cloud.height;
    input_->is_dense = false;
    input_->resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) (*input_)[i].getVector3fMap() = cloud.positions[i];
    return {};
  }

  core::Result<MethodRun> run() override {
    MethodRun out;
    auto t0 = Clock::now();
    auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
    pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setNormalEstimationMethod(ne.COVARIANCE_MATRIX);  // also gives the curvature OMPS checks its planes with
    ne.setMaxDepthChangeFactor(0.02f);
    ne.setNormalSmoothingSize(10.0f);
    ne.setInputCloud(input_);
    ne.compute(*normals);
    out.stages.push_back({"normals", msSince(t0)});

    t0 = Clock::now();
    pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> mps;
    mps.setMinInliers(1000);
    mps.setAngularThreshold(3.0 * kDegToRad);
    mps.setDistanceThreshold(0.02);  // m
    mps.setInputNormals(normals);
    mps.setInputCloud(input_);
    std::vector<pcl::PlanarRegion<pcl::PointXYZ>, Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZ>>> regions;
    std::vector<pcl::ModelCoefficients> coefficients;
    std::vector<pcl::PointIndices> inliers, labelIndices, boundaryIndices;
    auto labels = pcl::make_shared<pcl::PointCloud<pcl::Label>>();
    mps.segmentAndRefine(regions, coefficients, inliers, labels, labelIndices, boundaryIndices);
    out.stages.push_back({"planes", msSince(t0)});

    // `labels` holds connected-component labels, planes and non-planes alike; a plane's component is the label
    // of its first inlier (refinement only grows planes into non-plane components, so that pixel keeps it).
    std::unordered_map<std::uint32_t, std::uint32_t> planeOf;
    for (std::size_t i = 0; i < inliers.size(); ++i)
      if (!inliers[i].indices.empty())
        planeOf[(*labels)[inliers[i].indices.front()].label] = static_cast<std::uint32_t>(i + 1);
    out.labels.assign(input_->size(), 0);
    if (labels->size() == input_->size()) {
      for (std::size_t k = 0; k < labels->size(); ++k) {
        if (!std::isfinite((*input_)[k].x)) continue;
        auto it = planeOf.find((*labels)[k].label);
        if (it != planeOf.end()) out.labels[k] = it->second;
      }
    }
    out.segments = countSegments(out.labels);
    out.note = std::to_string(regions.size()) + " planes";
    return out;
  }

 private:
  pcl::PointCloud<pcl::PointXYZ>::Ptr input_ = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
};

// PCL's region growing tutorial (region_growing_segmentation.cpp): k-nearest-neighbour normals, then smoothness-
// constrained growing. k = 30 for the normals (the tutorial has 50; the brief's 30 matches the growing's
// neighbourhood). Normals are oriented toward the origin, the sensor of every default cloud.
class RegionGrowing final : public Method {
 public:
  core::Status prepare(const core::Cloud& cloud) override {
    cloudSize_ = cloud.size();
    denseValidPoints(cloud, *input_, index_);
    if (input_->empty()) return core::makeError("RegionGrowing: the cloud has no valid points");
    return {};
  }

  core::Result<MethodRun> run() override {
    MethodRun out;
    auto t0 = Clock::now();
    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;  // the single-threaded one, not NormalEstimationOMP
    ne.setSearchMethod(tree);
    ne.setInputCloud(input_);
    ne.setKSearch(30);
    ne.compute(*normals);
    out.stages.push_back({"normals", msSince(t0)});

    t0 = Clock::now();
    pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
    rg.setMinClusterSize(100);
    rg.setMaxClusterSize(std::numeric_limits<pcl::uindex_t>::max());
    rg.setSearchMethod(tree);  // RegionGrowing sets the tree's input again, which rebuilds it: timed as growing
    rg.setNumberOfNeighbours(30);
    rg.setInputCloud(input_);
    rg.setInputNormals(normals);
    rg.setSmoothnessThreshold(static_cast<float>(3.0 * kDegToRad));
    rg.setCurvatureThreshold(1.0f);
    std::vector<pcl::PointIndices> clusters;
    rg.extract(clusters);
    out.stages.push_back({"growing", msSince(t0)});

    out.labels.assign(cloudSize_, 0);
    for (std::size_t c = 0; c < clusters.size(); ++c)
      for (const auto k : clusters[c].indices) out.labels[index_[k]] = static_cast<std::uint32_t>(c + 1);
    out.segments = static_cast<std::uint32_t>(clusters.size());
    return out;
  }

 private:
  pcl::PointCloud<pcl::PointXYZ>::Ptr input_ = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::uint32_t> index_;
  std::size_t cloudSize_ = 0;
};

}  // namespace

std::unique_ptr<Method> makeVccsLccp(const core::SupervoxelParams& supervoxels) {
  return std::make_unique<VccsLccp>(supervoxels);
}
std::unique_ptr<Method> makeOrganizedMultiPlane() {
  return std::make_unique<OrganizedMultiPlane>();
}
std::unique_ptr<Method> makeRegionGrowing() {
  return std::make_unique<RegionGrowing>();
}

std::string pclVersion() {
  return "PCL " PCL_VERSION_PRETTY;
}

}  // namespace arsurf::bench
