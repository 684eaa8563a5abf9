// The detection worker: one detached thread per job, each owning what it uses, so that a job can be abandoned.
#include "detection_worker.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "../input.h"
#include "arsurf/core/clock.h"
#include "arsurf/core/progress.h"

namespace arsurf::app {
namespace {

// Two jobs at most: the running one and one abandoned job still stopping. Each may hold a large cloud and its
// supervoxels (1.1 GB for 10 M points), so a third waits.
constexpr std::size_t kMaxJobs = 2;

// What a pipeline carries from job to job: the loaded cloud, and the stages computed from it.
struct Warm {
  explicit Warm(std::unique_ptr<segment::SupervoxelBuilder> builder) : pipeline(std::move(builder)) {}
  segment::Pipeline pipeline;
  std::shared_ptr<const core::Cloud> cloud;
  std::string input;
  io::RgbdOptions rgbd;
};

bool sameInput(const DetectRequest& a, const DetectRequest& b) { return a.input == b.input && a.rgbd == b.rgbd; }

struct Job {
  explicit Job(DetectionWorker::State* s);
  DetectionWorker::State* state;  // alive while the job's thread runs: the thread holds it
  DetectRequest request;
  std::uint64_t generation = 0;
  std::shared_ptr<Warm> warm;
  bool abandoned = false;  // under the state's mutex
  core::Progress progress;
};

}  // namespace

struct DetectionWorker::State {
  BuilderFactory makeBuilder;
  mutable std::mutex mutex;
  std::condition_variable changed;  // a job started or ended
  std::optional<DetectRequest> pending;
  std::uint64_t pendingGeneration = 0, nextGeneration = 1;
  std::optional<DetectOutcome> finished;
  std::shared_ptr<Job> active;                   // the job whose answer is wanted
  std::vector<std::shared_ptr<Job>> abandoned;   // abandoned jobs still running
  std::shared_ptr<Warm> warm;                    // the next job's pipeline; null when an abandoned job took it
  Status status;
  bool stopped = false;                          // the worker is gone: start nothing more
};

namespace {

Job::Job(DetectionWorker::State* s)
    : state(s), progress([this](std::string_view stage, float fraction) {
        std::lock_guard lock(state->mutex);
        if (state->active.get() != this) return;  // abandoned: nobody is watching
        state->status.stage = std::string(stage);
        state->status.fraction = fraction;
      }) {}

// Loads the input when the pipeline does not hold it yet, then brings the pipeline up to date. No lock held.
DetectOutcome executeUnguarded(Job& job) {
  Warm& w = *job.warm;
  const DetectRequest& req = job.request;
  DetectOutcome out;
  out.generation = job.generation;
  out.request = req;
  // A new input (or new RGB-D options) is loaded; the same input keeps its cloud, so the pipeline keeps its
  // supervoxels when only the detection parameters changed.
  if (!w.cloud || req.input != w.input || !(req.rgbd == w.rgbd)) {
    const auto t0 = std::chrono::steady_clock::now();
    auto loaded = loadInput(req.input, req.rgbd);
    out.loadMs = core::msSince(t0);
    if (!loaded) {
      out.error = loaded.error().message;
    } else {
      w.cloud = std::make_shared<const core::Cloud>(std::move(loaded.value()));
      w.input = req.input;
      w.rgbd = req.rgbd;
      w.pipeline.setCloud(w.cloud);
    }
  }
  if (out.error.empty()) {
    job.progress.report("detecting", 0.0f);
    w.pipeline.setParams(req.params);
    if (auto st = w.pipeline.update(job.progress); !st) {
      out.error = st.error().message;
    } else {
      out.ok = true;
      out.snapshot = w.pipeline.snapshot();
    }
  }
  out.runs = w.pipeline.runCounts();
  return out;
}

// executeUnguarded, with what escapes it (out of memory on a huge input, a library's exception) as the job's error
// shown in the panel, where the previous scene stays: a job thread must never end the process. The warm pipeline
// is dropped with its cloud, since a stage left half-done by the exception is no cache to keep.
DetectOutcome execute(Job& job) {
  std::string error;
  try {
    return executeUnguarded(job);
  } catch (const std::bad_alloc&) {
    error = job.request.input + ": out of memory (the input asks for more than this machine can give)";
  } catch (const std::exception& e) {
    error = job.request.input + ": " + e.what();
  }
  DetectOutcome out;
  out.generation = job.generation;
  out.request = job.request;
  out.error = error;
  job.warm->cloud.reset();
  job.warm->input.clear();
  return out;
}

void runJob(const std::shared_ptr<DetectionWorker::State>& s, const std::shared_ptr<Job>& job);

// Starts the pending request when nothing runs that it must wait for. Called with the mutex held.
void startNextLocked(const std::shared_ptr<DetectionWorker::State>& s) {
  if (s->stopped || s->active || !s->pending) return;
  const bool heldByAbandoned = std::any_of(s->abandoned.begin(), s->abandoned.end(),
                                           [&](const auto& j) { return sameInput(j->request, *s->pending); });
  if (heldByAbandoned || s->abandoned.size() >= kMaxJobs) {
    // Not answered yet, but not running either: the UI shows it as waiting (and can cancel it).
    s->status = {true, heldByAbandoned ? "waiting for the cancelled run of this input" : "waiting for a cancelled run",
                 0.0f, s->pendingGeneration, 0};
    return;
  }
  auto job = std::make_shared<Job>(s.get());
  job->request = std::move(*s->pending);
  job->generation = s->pendingGeneration;
  s->pending.reset();
  if (!s->warm) s->warm = std::make_shared<Warm>(s->makeBuilder());
  job->warm = s->warm;
  s->active = job;
  s->status = {true, "loading", 0.0f, job->generation, 0};
  std::thread([s, job] { runJob(s, job); }).detach();
}

// Moves the running job to the abandoned list: its answer is no longer wanted and it keeps its pipeline.
void abandonLocked(DetectionWorker::State& s) {
  if (!s.active) return;
  s.active->abandoned = true;
  s.active->progress.cancel();  // it still stops early where it can
  if (s.warm == s.active->warm) s.warm.reset();
  s.abandoned.push_back(std::move(s.active));
  s.status = {false, "", 0.0f, s.status.generation, 0};
}

void runJob(const std::shared_ptr<DetectionWorker::State>& s, const std::shared_ptr<Job>& job) {
  DetectOutcome out = execute(*job);
  std::lock_guard lock(s->mutex);
  if (job->abandoned) {
    s->abandoned.erase(std::find(s->abandoned.begin(), s->abandoned.end(), job));
    // Its pipeline is consistent (an update that fails publishes nothing): it becomes the next job's when that
    // job asks for its input, or when no other pipeline is left.
    if ((!s->active && s->pending && sameInput(*s->pending, job->request)) || !s->warm) s->warm = job->warm;
  } else {
    s->active.reset();
    // A job cancelled for a newer request of the same input is not news: the newer answer follows.
    if (!(s->pending && !out.ok)) s->finished = std::move(out);
    s->status = {false, "", 0.0f, job->generation, 0};
  }
  startNextLocked(s);
  s->changed.notify_all();
}

}  // namespace

DetectionWorker::DetectionWorker(BuilderFactory makeBuilder) : s_(std::make_shared<State>()) {
  s_->makeBuilder = std::move(makeBuilder);
}

DetectionWorker::~DetectionWorker() {
  std::lock_guard lock(s_->mutex);
  s_->stopped = true;
  s_->pending.reset();
  abandonLocked(*s_);
}

std::uint64_t DetectionWorker::request(DetectRequest r) {
  std::lock_guard lock(s_->mutex);
  const std::uint64_t generation = s_->nextGeneration++;
  const bool sameAsRunning = s_->active && sameInput(s_->active->request, r);
  s_->pending = std::move(r);
  s_->pendingGeneration = generation;
  if (sameAsRunning) {
    s_->active->progress.cancel();  // stops at its next stage boundary; the new request then runs on its pipeline
  } else {
    abandonLocked(*s_);  // another input: not worth waiting for
    startNextLocked(s_);
  }
  return generation;
}

void DetectionWorker::cancel() {
  std::lock_guard lock(s_->mutex);
  // What is cancelled: the running job, or a request still waiting for an abandoned one to stop.
  DetectOutcome out;
  out.error = "cancelled";
  if (s_->active) {
    out.generation = s_->active->generation;
    out.request = s_->active->request;
  } else if (s_->pending) {
    out.generation = s_->pendingGeneration;
    out.request = std::move(*s_->pending);
  } else {
    return;
  }
  s_->pending.reset();
  abandonLocked(*s_);
  s_->status = {false, "", 0.0f, out.generation, 0};
  s_->finished = std::move(out);
  s_->changed.notify_all();
}

std::optional<DetectOutcome> DetectionWorker::poll() {
  std::lock_guard lock(s_->mutex);
  std::optional<DetectOutcome> out = std::move(s_->finished);
  s_->finished.reset();
  return out;
}

DetectionWorker::Status DetectionWorker::status() const {
  std::lock_guard lock(s_->mutex);
  Status st = s_->status;
  st.jobs = int(s_->abandoned.size()) + (s_->active ? 1 : 0);
  return st;
}

bool DetectionWorker::waitIdle(double timeoutSeconds) {
  std::unique_lock lock(s_->mutex);
  return s_->changed.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                              [&] { return !s_->active && !s_->pending; });
}

bool DetectionWorker::waitStopped(double timeoutSeconds) {
  std::unique_lock lock(s_->mutex);
  return s_->changed.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                              [&] { return !s_->active && !s_->pending && s_->abandoned.empty(); });
}

}  // namespace arsurf::app
