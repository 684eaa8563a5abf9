// LiveSession: the reader and detection threads and the one-frame hand-over between them.
#include "live_session.h"

#include <new>

namespace arsurf::app {

namespace {

constexpr std::size_t kKeptErrors = 8;
constexpr auto kRateWindow = std::chrono::seconds(2);

double rateOf(const std::deque<std::chrono::steady_clock::time_point>& t) {
  if (t.size() < 2) return 0.0;
  const double span = std::chrono::duration<double>(t.back() - t.front()).count();
  return span > 0.0 ? double(t.size() - 1) / span : 0.0;
}

void pushTime(std::deque<std::chrono::steady_clock::time_point>& t, std::chrono::steady_clock::time_point now) {
  t.push_back(now);
  while (t.size() > 2 && now - t.front() > kRateWindow) t.pop_front();
}

}  // namespace

LiveSession::LiveSession(std::unique_ptr<FrameSource> source, LiveOptions options)
    : source_(std::move(source)), options_(std::move(options)), params_(options_.params) {}

core::Result<std::unique_ptr<LiveSession>> LiveSession::start(std::unique_ptr<FrameSource> source,
                                                              LiveOptions options) {
  if (auto bad = core::validate(options.params)) return core::makeError(*bad);
  std::unique_ptr<LiveSession> s(new LiveSession(std::move(source), std::move(options)));
  if (s->options_.record)
    if (auto r = s->startRecording(*s->options_.record); !r) return r.error();
  s->reader_ = std::thread([p = s.get()] { p->read(); });
  s->detector_ = std::thread([p = s.get()] { p->detect(); });
  return s;
}

LiveSession::~LiveSession() { stop(); }

void LiveSession::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  source_->stop();
  wake_.notify_all();
  taken_.notify_all();
  if (reader_.joinable()) reader_.join();
  if (detector_.joinable()) detector_.join();
}

void LiveSession::skip(const std::string& message) {
  if (options_.onSkipped) options_.onSkipped(message);
  ++stats_.skipped;
  stats_.errors.push_back(message);
  if (stats_.errors.size() > kKeptErrors) stats_.errors.erase(stats_.errors.begin());
}

void LiveSession::read() {
  for (;;) {
    SourceEvent e = source_->next();
    std::unique_lock lock(mutex_);
    if (stopping_) break;
    if (e.kind == SourceEvent::Kind::End) {
      stats_.endMessage = e.message;
      break;
    }
    if (e.kind == SourceEvent::Kind::Skipped) {
      // The reader's message names the frame's file already; the frame's name only when it does not.
      skip(e.message.find(e.frame.name) != std::string::npos ? e.message : e.frame.name + ": " + e.message);
      continue;
    }
    const auto now = Clock::now();
    ++stats_.received;
    pushTime(arrivals_, now);
    if (recorder_) {
      if (recordStart_ < 0.0) recordStart_ = e.frame.time;
      // Writing a frame takes milliseconds: the detector may take the waiting frame meanwhile. The recorder is
      // only ever written here, on the reader, and only replaced under the lock by start/stopRecording, which
      // wait for no write: the write goes to the recorder it started with.
      std::optional<io::SequenceRecorder> rec = std::move(recorder_);
      recorder_.reset();  // (a moved-from optional still holds a value)
      const double at = e.frame.time - recordStart_;
      lock.unlock();
      auto written = rec->write(*e.frame.cloud, at);
      lock.lock();
      if (!recorder_ && !stopRecording_) recorder_ = std::move(rec);  // not stopped or replaced meanwhile
      stopRecording_ = false;
      if (!written) {  // a recording that cannot be written stops the stream: what was shown must not be lost
        stats_.endMessage = "recording stopped: " + written.error().message;
        recorder_.reset();
        recordingTo_.reset();
        break;
      }
    }
    if (source_->lossless()) taken_.wait(lock, [&] { return stopping_ || !waiting_; });
    if (stopping_) break;
    if (waiting_) ++stats_.dropped;  // the newest frame wins
    waiting_ = Pending{std::move(e.frame), now};
    wake_.notify_all();
  }
  std::lock_guard lock(mutex_);
  readerDone_ = true;
  wake_.notify_all();
  ended_.notify_all();
}

void LiveSession::detect() {
  segment::Pipeline pipeline(options_.builder());
  segment::SurfaceTracker tracker(options_.tracking);
  std::uint64_t sequence = 0;
  for (;;) {
    Pending job;
    core::DetectParams params;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || waiting_ || readerDone_; });
      if (stopping_ || !waiting_) break;  // stopped, or the source ended with nothing waiting
      job = std::move(*waiting_);
      waiting_.reset();
      detecting_ = true;
      params = params_;
      taken_.notify_all();
    }
    const auto t0 = Clock::now();
    LiveFrame out;
    core::Status status;
    // A frame whose detection throws (out of memory on a huge frame) is skipped as an unreadable one is: the
    // stream goes on, and the thread never ends the process.
    try {
      pipeline.setCloud(job.frame.cloud);
      pipeline.setParams(params);
      status = pipeline.update();
      if (status) {
        // The tracked keys go into a copy the session owns; the pipeline's own result stays as it described it.
        auto seg = std::make_shared<core::Segmentation>(pipeline.takeResult());
        status = tracker.track(*job.frame.cloud, *seg);
        out.snapshot = pipeline.snapshot();
        out.snapshot.result = std::move(seg);
        out.runs = pipeline.runCounts();
      }
    } catch (const std::bad_alloc&) {
      status = core::makeError("out of memory while detecting the frame");
    } catch (const std::exception& e) {
      status = core::makeError(e.what());
    }
    const auto t1 = Clock::now();
    if (status) {
      out.frame = std::move(job.frame);
      out.sequence = ++sequence;
      out.detectMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
      out.latencyMs = std::chrono::duration<double, std::milli>(t1 - job.arrived).count();
      if (options_.onFrame) options_.onFrame(out);
    }
    std::lock_guard lock(mutex_);
    detecting_ = false;
    if (status) {
      ++stats_.processed;
      stats_.latencyMs = out.latencyMs;
      pushTime(answers_, t1);
      newest_ = std::move(out);
    } else {
      skip(job.frame.name + ": " + status.error().message);
    }
    ended_.notify_all();
  }
  std::lock_guard lock(mutex_);
  detecting_ = false;
  ended_.notify_all();
}

std::optional<LiveFrame> LiveSession::poll() {
  std::lock_guard lock(mutex_);
  std::optional<LiveFrame> out = std::move(newest_);
  newest_.reset();
  return out;
}

LiveStats LiveSession::stats() const {
  std::lock_guard lock(mutex_);
  LiveStats s = stats_;
  s.inputFps = rateOf(arrivals_);
  s.processedFps = rateOf(answers_);
  s.ended = readerDone_ && !waiting_ && !detecting_;
  return s;
}

core::Status LiveSession::setParams(const core::DetectParams& params) {
  if (auto bad = core::validate(params)) return core::makeError(*bad);
  std::lock_guard lock(mutex_);
  params_ = params;
  return {};
}

core::Status LiveSession::startRecording(const std::filesystem::path& folder) {
  auto r = io::SequenceRecorder::create(folder);
  if (!r) return r.error();
  std::lock_guard lock(mutex_);
  recorder_ = std::move(r.value());
  recordingTo_ = folder;
  recordStart_ = -1.0;
  stopRecording_ = false;
  return {};
}

void LiveSession::stopRecording() {
  std::lock_guard lock(mutex_);
  recordingTo_.reset();
  if (recorder_) recorder_.reset();
  else stopRecording_ = true;  // a write in progress: its recorder is not put back
}

std::optional<std::filesystem::path> LiveSession::recording() const {
  std::lock_guard lock(mutex_);
  return recordingTo_;
}

bool LiveSession::waitEnded(double timeoutSeconds) {
  std::unique_lock lock(mutex_);
  return ended_.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                         [&] { return readerDone_ && !waiting_ && !detecting_; });
}

}  // namespace arsurf::app
