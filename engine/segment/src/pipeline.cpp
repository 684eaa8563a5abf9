// The staged pipeline: each stage refreshed by one helper (Stage::refresh: staleness, timing, versions), and the
// one-shot detect.
#include "arsurf/segment/pipeline.h"

#include <chrono>
#include <cmath>
#include <new>

#include "arsurf/core/clock.h"
#include "arsurf/segment/description.h"
#include "arsurf/segment/noise.h"

namespace arsurf::segment {
namespace {

using core::msSince;

// A stage's output, made mutable and handed out const: takeResult() moves the description's back out.
template <class O>
core::Result<std::shared_ptr<const O>> shared(O&& out) {
  return std::shared_ptr<const O>(std::make_shared<O>(std::move(out)));
}

// The supervoxel stage: the builder's graph, refused when it holds no surface to find, with the noise of a cloud
// without a sensor measured once per graph (noise.h), in regions of four seed cells.
core::Result<std::shared_ptr<const SupervoxelGraph>> buildGraph(SupervoxelBuilder& builder, const core::Cloud& cloud,
                                                                const core::SupervoxelParams& params,
                                                                const core::Progress& progress) {
  core::Result<SupervoxelGraph> g = builder.build(cloud, params, progress);
  if (!g) return g.error();
  if (g->size() == 0) return core::makeError("supervoxels: no supervoxel could be formed from the valid points");
  // A cloud whose points all lie within a voxel (one point, a thousand copies of one) has no surface to find,
  // whichever builder made a supervoxel of it: said so, as VCCS says it (from the supervoxels' moments, cheap).
  core::Moments all;
  for (const auto& m : g->moments) all.merge(m);
  const double spread = std::sqrt(all.covariance().diagonal().maxCoeff());
  if (!(spread >= 0.25 * double(params.voxelResolution)))
    return core::makeError("supervoxels: the valid points all lie within about " +
                           std::to_string(int(std::lround(1000.0 * double(params.voxelResolution)))) +
                           " mm, the voxel resolution: there is no surface to find");
  if (!cloud.sensorOrigin()) g->measuredSigma = measureNoise(*g, 4.0 * double(params.seedResolution)).sigma;
  return shared(std::move(g).value());
}

}  // namespace

template <class P, class O>
template <class F>
core::Status Pipeline::Stage<P, O>::refresh(const P& p, std::uint64_t upstream, int& runs, F&& compute) {
  if (!stale(p, upstream)) return {};
  const auto t0 = std::chrono::steady_clock::now();
  core::Result<std::shared_ptr<const O>> result = compute();
  if (!result) return result.error();
  ms = msSince(t0);
  out = std::move(result).value();
  params = p;
  inputVersion = upstream;
  ++version;
  ++runs;
  return {};
}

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

  progress.report("supervoxels", -1.0f);  // the stage now (its builder may report how far it is)
  auto st = graph_.refresh(params_.supervoxels, cloudVersion_, runs_.supervoxels,
                           [&] { return buildGraph(*builder_, cloud, params_.supervoxels, progress); });
  if (!st) return st;
  if (progress.cancelled()) return cancelled;

  progress.report("growing", -1.0f);
  st = grow_.refresh(params_.growing, graph_.version, runs_.growing,
                     [&] { return shared(growSurfaces(*graph_.out, params_.growing)); });
  if (!st) return st;
  if (progress.cancelled()) return cancelled;

  progress.report("refinement", -1.0f);
  st = refine_.refresh(params_.refine, grow_.version, runs_.refinement,
                       [&] { return shared(refineSurfaces(cloud, *graph_.out, *grow_.out, params_.refine)); });
  if (!st) return st;
  if (progress.cancelled()) return cancelled;

  progress.report("description", -1.0f);
  st = describe_.refresh(params_.describe, refine_.version, runs_.description, [&] {
    core::Segmentation seg;
    const auto t0 = std::chrono::steady_clock::now();
    describeSurfaces(cloud, *graph_.out, *refine_.out, params_.describe, seg);
    seg.timings = {
        {"supervoxels", graph_.ms}, {"growing", grow_.ms}, {"refinement", refine_.ms}, {"description", msSince(t0)}};
    seg.stats.supervoxels = static_cast<std::uint32_t>(graph_.out->size());
    seg.stats.adjacencyEdges = static_cast<std::uint32_t>(graph_.out->edgeCount());
    seg.stats.seeds = static_cast<std::uint32_t>(grow_.out->seeds.size());
    seg.stats.criterionTests = grow_.out->criterionTests;
    seg.stats.noiseCandidates = refine_.out->noiseCandidates;
    seg.stats.recombined = refine_.out->recombined;
    seg.stats.noise = refine_.out->noise;
    seg.stats.cells = graph_.out->levels;
    seg.seed = grow_.params.seed;
    return shared(std::move(seg));
  });
  if (!st) return st;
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
