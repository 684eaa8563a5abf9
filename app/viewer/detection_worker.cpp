// The detection worker thread: newest request wins, cancellation between stages, one pipeline kept warm.
#include "detection_worker.h"

#include <chrono>

#include "../input.h"

namespace arsurf::app {

DetectionWorker::DetectionWorker(std::unique_ptr<segment::SupervoxelBuilder> builder)
    : pipeline_(std::move(builder)), thread_([this] { run(); }) {}

DetectionWorker::~DetectionWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.reset();
    if (running_) running_->cancel();
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t DetectionWorker::request(DetectRequest r) {
  std::uint64_t generation;
  {
    std::lock_guard lock(mutex_);
    generation = nextGeneration_++;
    pending_ = std::move(r);
    pendingGeneration_ = generation;
    if (running_) running_->cancel();  // superseded: stop at the next stage boundary
  }
  wake_.notify_all();
  return generation;
}

void DetectionWorker::cancel() {
  std::lock_guard lock(mutex_);
  pending_.reset();
  if (running_) running_->cancel();
}

std::optional<DetectOutcome> DetectionWorker::poll() {
  std::lock_guard lock(mutex_);
  std::optional<DetectOutcome> out = std::move(finished_);
  finished_.reset();
  return out;
}

DetectionWorker::Status DetectionWorker::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

bool DetectionWorker::waitIdle(double timeoutSeconds) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                        [&] { return !status_.busy && !pending_; });
}

void DetectionWorker::run() {
  for (;;) {
    DetectRequest req;
    std::uint64_t generation = 0;
    {
      std::unique_lock lock(mutex_);
      idle_.notify_all();
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      req = std::move(*pending_);
      pending_.reset();
      generation = pendingGeneration_;
      status_ = {true, "loading", 0.0f, generation};
    }

    core::Progress progress([this](std::string_view stage, float fraction) {
      std::lock_guard lock(mutex_);
      status_.stage = std::string(stage);
      status_.fraction = fraction;
    });
    {
      std::lock_guard lock(mutex_);
      running_ = &progress;
    }

    DetectOutcome out;
    out.generation = generation;
    out.request = req;
    // A new input (or new RGB-D options) is loaded; the same input keeps its cloud, so the pipeline keeps its
    // supervoxels when only the detection parameters changed.
    if (!cloud_ || req.input != loadedInput_ || !(req.rgbd == loadedRgbd_)) {
      const auto t0 = std::chrono::steady_clock::now();
      auto loaded = loadInput(req.input, req.rgbd);
      out.loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!loaded) {
        out.error = loaded.error().message;
      } else {
        cloud_ = std::make_shared<const core::Cloud>(std::move(loaded.value()));
        loadedInput_ = req.input;
        loadedRgbd_ = req.rgbd;
        pipeline_.setCloud(cloud_);
      }
    }
    if (out.error.empty()) {
      {
        std::lock_guard lock(mutex_);
        status_.stage = "detecting";
      }
      pipeline_.setParams(req.params);
      if (auto s = pipeline_.update(progress); !s) {
        out.error = s.error().message;
      } else {
        out.ok = true;
        out.snapshot = pipeline_.snapshot();
      }
    }
    out.runs = pipeline_.runCounts();

    std::lock_guard lock(mutex_);
    running_ = nullptr;
    status_ = {false, "", 0.0f, generation};
    // A superseded request's cancellation is not news: the newer request's answer follows.
    const bool superseded = pending_.has_value() && !out.ok;
    if (!superseded) finished_ = std::move(out);
  }
}

}  // namespace arsurf::app
