// The staged pipeline: version bookkeeping, timing, and the one-shot detect.
#include "arsurf/segment/pipeline.h"

#include <cmath>
#include <new>

#include <chrono>

#include "arsurf/segment/description.h"
#include "arsurf/segment/noise.h"

namespace arsurf::segment {
namespace {

template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Pipeline::Pipeline(std::unique_ptr<SupervoxelBuilder> builder) : builder_(std::move(builder)) {}

void Pipeline::setCloud(std::shared_ptr<const core::Cloud> cloud) {
  cloud_ = std::move(cloud);
  ++cloudVersion_;
}

// Out of memory on a huge cloud, or an exception out of PCL, is an error like the stages' own: a stage's output is
// kept only once it is complete, so the stages before the one that threw stay as they were.
core::Status Pipeline::update(const core::Progress& progress) {
  try {
    return updateStages(progress);
  } catch (const std::bad_alloc&) {
    return core::makeError("out of memory while detecting surfaces in " + std::to_string(cloud_ ? cloud_->size() : 0) +
                           " points (more than this machine can give)");
  } catch (const std::exception& e) {
    return core::makeError(std::string("detection failed: ") + e.what());
  }
}

core::Status Pipeline::updateStages(const core::Progress& progress) {
  if (!cloud_) return core::makeError("no cloud to detect surfaces in");
  if (auto bad = core::validate(params_)) return core::makeError(*bad);
  const core::Cloud& cloud = *cloud_;
  const core::Error cancelled{"cancelled"};
  if (progress.cancelled()) return cancelled;

  if (graph_.stale(params_.supervoxels, cloudVersion_)) {
    core::Result<SupervoxelGraph> g = core::makeError("");
    const double ms = timed([&] { g = builder_->build(cloud, params_.supervoxels, progress); });
    if (!g) return g.error();
    if (g->size() == 0) return core::makeError("supervoxels: no supervoxel could be formed from the valid points");
    // A cloud whose points all lie within a voxel (one point, a thousand copies of one) has no surface to find,
    // whichever builder made a supervoxel of it: said so, as VCCS says it (from the supervoxels' moments, cheap).
    core::Moments all;
    for (const auto& m : g->moments) all.merge(m);
    const double spread = std::sqrt(all.covariance().diagonal().maxCoeff());
    if (!(spread >= 0.25 * double(params_.supervoxels.voxelResolution)))
      return core::makeError("supervoxels: the valid points all lie within about " +
                             std::to_string(int(std::lround(1000.0 * double(params_.supervoxels.voxelResolution)))) +
                             " mm, the voxel resolution: there is no surface to find");
    // A cloud without a sensor model: its noise measured once per graph, from the supervoxels (noise.h), in
    // regions of four seed cells.
    const double noiseMs = cloud.sensorOrigin() ? 0.0 : timed([&] {
      g->measuredSigma = measureNoise(*g, 4.0 * double(params_.supervoxels.seedResolution)).sigma;
    });
    graph_.out = std::make_shared<const SupervoxelGraph>(std::move(g).value());
    graph_.params = params_.supervoxels;
    graph_.inputVersion = cloudVersion_;
    graph_.ms = ms + noiseMs;
    ++graph_.version;
    ++runs_.supervoxels;
  }
  if (progress.cancelled()) return cancelled;

  if (grow_.stale(params_.growing, graph_.version)) {
    std::shared_ptr<const GrowingResult> out;
    grow_.ms = timed([&] { out = std::make_shared<const GrowingResult>(growSurfaces(*graph_.out, params_.growing)); });
    grow_.out = std::move(out);
    grow_.params = params_.growing;
    grow_.inputVersion = graph_.version;
    ++grow_.version;
    ++runs_.growing;
  }
  if (progress.cancelled()) return cancelled;

  if (refine_.stale(params_.refine, grow_.version)) {
    std::shared_ptr<const RefinementResult> out;
    refine_.ms = timed([&] {
      out = std::make_shared<const RefinementResult>(refineSurfaces(cloud, *graph_.out, *grow_.out, params_.refine));
    });
    refine_.out = std::move(out);
    refine_.params = params_.refine;
    refine_.inputVersion = grow_.version;
    ++refine_.version;
    ++runs_.refinement;
  }
  if (progress.cancelled()) return cancelled;

  if (describe_.stale(params_.describe, refine_.version)) {
    auto seg = std::make_shared<core::Segmentation>();
    describe_.ms = timed([&] { describeSurfaces(cloud, *graph_.out, *refine_.out, params_.describe, *seg); });
    seg->stats.supervoxels = static_cast<std::uint32_t>(graph_.out->size());
    seg->stats.adjacencyEdges = static_cast<std::uint32_t>(graph_.out->edgeCount());
    seg->stats.seeds = static_cast<std::uint32_t>(grow_.out->seeds.size());
    seg->stats.criterionTests = grow_.out->criterionTests;
    seg->stats.noiseCandidates = refine_.out->noiseCandidates;
    seg->stats.recombined = refine_.out->recombined;
    seg->stats.noise = refine_.out->noise;
    seg->stats.cells = graph_.out->levels;
    seg->seed = grow_.params.seed;
    seg->timings = {{"supervoxels", graph_.ms}, {"growing", grow_.ms}, {"refinement", refine_.ms},
                    {"description", describe_.ms}};
    describe_.out = std::move(seg);
    describe_.params = params_.describe;
    describe_.inputVersion = refine_.version;
    ++describe_.version;
    ++runs_.description;
  }
  published_ = {cloud_, graph_.out, grow_.out, refine_.out, describe_.out};
  return {};
}

core::Segmentation Pipeline::takeResult() {
  published_.result.reset();
  // describe_.out was made as a mutable Segmentation (update), so taking it back as one is sound.
  auto seg = std::const_pointer_cast<core::Segmentation>(std::move(describe_.out));
  describe_ = {};
  if (!seg) return {};
  if (seg.use_count() > 1) return *seg;
  return std::move(*seg);
}

core::Result<core::Segmentation> detectSurfaces(const core::Cloud& cloud, const core::DetectParams& params,
                                                const core::Progress& progress) {
  Pipeline p;
  // The pipeline wants shared ownership; the caller keeps the cloud alive for this call, so alias it.
  p.setCloud(std::shared_ptr<const core::Cloud>(std::shared_ptr<const core::Cloud>(), &cloud));
  p.setParams(params);
  if (auto s = p.update(progress); !s) return s.error();
  return p.takeResult();
}

}  // namespace arsurf::segment
