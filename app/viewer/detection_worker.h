// DetectionWorker: loading and detection off the UI thread, answering at once whatever the job is doing.
//
// The newest request wins. A request for the input the running job holds (a dragged slider) cancels that job at
// its next stage boundary and runs after it on the same warm pipeline, so a new μ re-runs growing and later
// stages only and a slider never queues work. A request for another input, cancel() and the worker's destruction
// instead *abandon* the running job: it is answered (or dropped) at once and left to stop on its own thread,
// which owns everything it uses. That is what makes cancelling and closing immediate even inside a stage that
// cannot be interrupted (PCL's VCCS on 10 M points runs 7 s in one call; reading a large file is one call too).
// The cost is memory, so at most two jobs run at a time: a request that would start a third waits for an
// abandoned one to stop. A request for the input an abandoned job is still loading or detecting waits for that
// job instead and takes over its pipeline, rather than loading it and building its supervoxels a second time.
// GL-free, tested without a window.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "arsurf/core/params.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf::app {

struct DetectRequest {
  std::string input;  // a file path or builtin:NAME
  io::RgbdOptions rgbd;
  core::DetectParams params;
};

struct DetectOutcome {
  std::uint64_t generation = 0;  // of the request this answers
  DetectRequest request;
  bool ok = false;
  std::string error;  // when !ok: what went wrong ("cancelled" when cancelled); the previous scene stays
  segment::Pipeline::Snapshot snapshot;  // when ok: cloud, supervoxels, growing, refinement, result
  segment::Pipeline::RunCounts runs;     // cumulative per-stage run counts of the pipeline that answered
  double loadMs = 0.0;                   // 0 when the input was already loaded
};

class DetectionWorker {
 public:
  using BuilderFactory = std::function<std::unique_ptr<segment::SupervoxelBuilder>()>;
  // `makeBuilder` makes the supervoxel builder of each pipeline (a new one after an abandoned job kept the old).
  explicit DetectionWorker(BuilderFactory makeBuilder = segment::makeSupervoxelBuilder);
  ~DetectionWorker();  // abandons the running job and returns at once
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Queues `r` as the one pending request (replacing any other) and cancels or abandons the running job (see
  // above); returns its generation number.
  std::uint64_t request(DetectRequest r);
  // Drops the pending request and abandons the running job, which is answered "cancelled" at once.
  void cancel();

  // The newest finished outcome not taken yet, if any (older finished ones are dropped).
  std::optional<DetectOutcome> poll();

  struct Status {
    bool busy = false;
    std::string stage;      // "loading", "supervoxels", … while busy
    float fraction = 0.0f;  // of that stage, when it reports one
    std::uint64_t generation = 0;
    int jobs = 0;  // job threads running, abandoned ones included (at most two)
  };
  Status status() const;

  // Blocks until the worker is idle with nothing pending (tests, the --screenshot path). Returns false on timeout.
  bool waitIdle(double timeoutSeconds);
  // Blocks until no job thread runs any more, abandoned ones included (tests). Returns false on timeout.
  bool waitStopped(double timeoutSeconds);

  struct State;  // shared with the job threads, which may outlive the worker

 private:
  std::shared_ptr<State> s_;
};

}  // namespace arsurf::app
