// DetectionWorker: loading and detection off the UI thread. The newest request wins: a new request cancels the
// running one (between stages) and replaces any pending one, so a dragged slider never queues work. The staged
// pipeline lives on the worker, so a new μ re-runs growing and later stages only. GL-free, tested without a window.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "arsurf/core/params.h"
#include "arsurf/core/progress.h"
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
  segment::Pipeline::RunCounts runs;     // cumulative per-stage run counts of the worker's pipeline
  double loadMs = 0.0;                   // 0 when the input was already loaded
};

class DetectionWorker {
 public:
  explicit DetectionWorker(std::unique_ptr<segment::SupervoxelBuilder> builder = segment::makeVccsBuilder());
  ~DetectionWorker();  // cancels and joins
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Queues `r` as the one pending request (replacing any other) and cancels the running one; returns its
  // generation number.
  std::uint64_t request(DetectRequest r);
  // Cancels the running and the pending request. The worker answers the running one with "cancelled".
  void cancel();

  // The newest finished outcome not taken yet, if any (older finished ones are dropped).
  std::optional<DetectOutcome> poll();

  struct Status {
    bool busy = false;
    std::string stage;      // "loading", "supervoxels", … while busy
    float fraction = 0.0f;  // of that stage, when it reports one
    std::uint64_t generation = 0;
  };
  Status status() const;

  // Blocks until the worker is idle with nothing pending (tests, the --screenshot path). Returns false on timeout.
  bool waitIdle(double timeoutSeconds);

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<DetectRequest> pending_;
  std::uint64_t pendingGeneration_ = 0, nextGeneration_ = 1;
  std::optional<DetectOutcome> finished_;
  Status status_;
  core::Progress* running_ = nullptr;  // the running job's progress, to cancel it
  bool stop_ = false;

  // Worker-thread state.
  segment::Pipeline pipeline_;
  std::shared_ptr<const core::Cloud> cloud_;
  std::string loadedInput_;
  io::RgbdOptions loadedRgbd_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace arsurf::app
