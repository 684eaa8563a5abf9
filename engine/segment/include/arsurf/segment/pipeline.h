// The staged detector: supervoxels → growing → refinement → description, each stage re-run only when needed.
#pragma once

#include <cstdint>
#include <memory>

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/progress.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/segment/growing.h"
#include "arsurf/segment/refinement.h"
#include "arsurf/segment/supervoxels.h"

namespace arsurf::segment {

// Each stage keeps {its params, its cached output, the version of that output}. update() recomputes a stage only
// when its own params changed or an upstream output's version rose (VTK's modified-time idea): changing μ re-runs
// growing, refinement and description but never supervoxels; setting equal params runs nothing. Outputs are
// immutable snapshots (shared_ptr<const …>), safe to hand to a renderer while the next update runs.
// Not thread-safe: one thread calls update() at a time.
class Pipeline {
 public:
  struct RunCounts {
    int supervoxels = 0, growing = 0, refinement = 0, description = 0;
    bool operator==(const RunCounts&) const = default;
  };

  explicit Pipeline(std::unique_ptr<SupervoxelBuilder> builder = makeSupervoxelBuilder());

  // A new cloud: every stage is out of date.
  void setCloud(std::shared_ptr<const core::Cloud> cloud);
  void setParams(const core::DetectParams& params) { params_ = params; }
  const core::DetectParams& params() const { return params_; }

  // Brings every stage up to date. Fails on invalid parameters (the message names the parameter and its range),
  // on a cloud without valid points, or when cancelled; the previous outputs then stay as they were.
  core::Status update(const core::Progress& progress = core::Progress());

  // The outputs of the last update that completed: always one consistent set (a failed or cancelled update
  // publishes nothing, even when some of its stages had already run).
  struct Snapshot {
    std::shared_ptr<const core::Cloud> cloud;
    std::shared_ptr<const SupervoxelGraph> supervoxels;
    std::shared_ptr<const GrowingResult> growing;
    std::shared_ptr<const RefinementResult> refinement;
    std::shared_ptr<const core::Segmentation> result;
  };
  const Snapshot& snapshot() const { return published_; }
  std::shared_ptr<const core::Segmentation> result() const { return published_.result; }
  RunCounts runCounts() const { return runs_; }
  // Moves the last published result out instead of copying it when nothing outside the pipeline shares it (else
  // copies it); the pipeline then holds no result, and its next update describes again. Empty before any update.
  core::Segmentation takeResult();

 private:
  core::Status updateStages(const core::Progress& progress);
  template <class P, class O>
  struct Stage {
    P params{};
    std::shared_ptr<const O> out;
    std::uint64_t version = 0;       // bumped on every recompute
    std::uint64_t inputVersion = 0;  // the upstream version `out` was computed from
    double ms = 0.0;
    bool stale(const P& p, std::uint64_t upstream) const { return !out || !(p == params) || upstream != inputVersion; }
    // Every stage's step: when stale, runs `compute` (a Result<shared_ptr<const O>>), times it, and on success
    // records the output with the params and upstream version it came from. pipeline.cpp.
    template <class F>
    core::Status refresh(const P& p, std::uint64_t upstream, int& runs, F&& compute);
  };

  std::unique_ptr<SupervoxelBuilder> builder_;
  std::shared_ptr<const core::Cloud> cloud_;
  std::uint64_t cloudVersion_ = 0;
  core::DetectParams params_;
  Stage<core::SupervoxelParams, SupervoxelGraph> graph_;
  Stage<core::GrowingParams, GrowingResult> grow_;
  Stage<core::RefineParams, RefinementResult> refine_;
  Stage<core::DescribeParams, core::Segmentation> describe_;
  RunCounts runs_;
  Snapshot published_;
};

// One-shot detection: a Pipeline run once.
core::Result<core::Segmentation> detectSurfaces(const core::Cloud& cloud, const core::DetectParams& params,
                                                const core::Progress& progress = core::Progress());

}  // namespace arsurf::segment
