// The frame sources: a recording's player with its clock and controls, a device's hand-over, and openSource.
#include "frame_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arsurf/core/limits.h"
#include "arsurf/core/parse.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::app {

namespace {

constexpr int kWalkFrames = 120;  // one period of the built-in camera walk (scene/builtin.cpp)
constexpr std::chrono::milliseconds kMaxLag{100};

std::string rate(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g fps", fps);
  return buf;
}

}  // namespace

// --- SequencePlayer ---------------------------------------------------------------------------------------------

SequencePlayer::SequencePlayer(io::Sequence sequence, Pace pace, bool loop)
    : sequence_(std::move(sequence)), pace_(pace), loop_(loop) {
  // The recording's times with every gap longer than kMaxFrameGapSeconds (a paused recording: 1,000 s between two
  // frames would be 1,000 s of a window that seems hung) cut to that long.
  playTime_.resize(sequence_.size(), 0.0);
  for (std::size_t k = 1; k < sequence_.size(); ++k) {
    const double gap = sequence_.frame(k).time - sequence_.frame(k - 1).time;
    if (gap > core::limits::kMaxFrameGapSeconds) ++shortenedGaps_;
    playTime_[k] = playTime_[k - 1] + std::min(gap, core::limits::kMaxFrameGapSeconds);
  }
}

std::string SequencePlayer::describe() const {
  std::string gaps;
  if (shortenedGaps_ > 0 && pace_ == Pace::RealTime)
    gaps = ", " + std::to_string(shortenedGaps_) + (shortenedGaps_ == 1 ? " pause" : " pauses") + " longer than " +
           core::formatNumber(core::limits::kMaxFrameGapSeconds) + " s played as " +
           core::formatNumber(core::limits::kMaxFrameGapSeconds) + " s";
  return sequence_.name() + " (" + std::to_string(sequence_.size()) + " frames, " + rate(sequence_.frameRate()) +
         (pace_ == Pace::AsFastAsPossible ? ", played as fast as possible" : "") + gaps + ")";
}

SourceEvent SequencePlayer::next() {
  std::unique_lock lock(mutex_);
  // The frame is loaded before it is due (unlocked, so the controls answer at once), then held back until then.
  std::optional<std::pair<std::size_t, core::Result<core::Cloud>>> loaded;
  for (;;) {
    wake_.wait(lock, [&] { return stopped_ || !paused_ || steps_ > 0; });
    if (stopped_) return {SourceEvent::Kind::End, {}, "stopped"};
    if (position_ >= sequence_.size()) {
      if (!loop_) return {SourceEvent::Kind::End, {}, ""};
      position_ = 0;
      anchor_.reset();  // a new lap starts its clock afresh
    }
    const std::size_t k = position_;
    if (!loaded || loaded->first != k) {
      const std::uint64_t epoch = epoch_;
      lock.unlock();
      auto cloud = sequence_.load(k);
      lock.lock();
      loaded.emplace(k, std::move(cloud));
      if (epoch_ != epoch) continue;  // a control meanwhile: look again (the load is kept while k is still next)
    }
    // A frame that could not be read is reported at once rather than at its time: a folder of 5,000 broken
    // frames says so in a moment, not after their 167 s of recorded time.
    if (pace_ == Pace::RealTime && !paused_ && loaded->second.ok()) {
      // Frame k is due at the anchor plus its recorded time after the anchor frame. Behind by more than kMaxLag
      // (slow loads), the clock carries on from now rather than rushing to catch up.
      const auto now = Clock::now();
      if (!anchor_ || k < anchorFrame_) anchor_ = now, anchorFrame_ = k;
      const double after = playTime_[k] - playTime_[anchorFrame_];
      auto due = *anchor_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(after));
      if (due + kMaxLag < now) anchor_ = due = now, anchorFrame_ = k;
      const std::uint64_t epoch = epoch_;
      wake_.wait_until(lock, due, [&] { return stopped_ || epoch_ != epoch; });
      if (stopped_ || epoch_ != epoch) continue;
    }
    break;
  }
  if (steps_ > 0) --steps_;
  ++position_;
  const std::size_t k = loaded->first;
  SourceEvent e;
  e.frame.index = k;
  e.frame.name = sequence_.frame(k).name;
  e.frame.time = sequence_.frame(k).time;
  if (!loaded->second) {
    // A whole lap of frames none of which could be read: a looping recording would report them for ever.
    if (++unreadable_ >= sequence_.size())
      return {SourceEvent::Kind::End, {}, "none of the recording's " + std::to_string(sequence_.size()) +
                                              " frames could be read (the last: " + loaded->second.error().message + ")"};
    e.kind = SourceEvent::Kind::Skipped;
    e.message = loaded->second.error().message;
    return e;
  }
  unreadable_ = 0;
  e.kind = SourceEvent::Kind::Frame;
  e.frame.cloud = std::make_shared<const core::Cloud>(std::move(loaded->second.value()));
  return e;
}

void SequencePlayer::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    ++epoch_;
  }
  wake_.notify_all();
}

void SequencePlayer::pause() {
  {
    std::lock_guard lock(mutex_);
    paused_ = true;
    anchor_.reset();
    ++epoch_;
  }
  wake_.notify_all();
}

void SequencePlayer::play() {
  {
    std::lock_guard lock(mutex_);
    paused_ = false;
    steps_ = 0;
    anchor_.reset();
    ++epoch_;
  }
  wake_.notify_all();
}

void SequencePlayer::step() {
  {
    std::lock_guard lock(mutex_);
    if (paused_) ++steps_;
    ++epoch_;
  }
  wake_.notify_all();
}

void SequencePlayer::seek(std::size_t k) {
  {
    std::lock_guard lock(mutex_);
    position_ = std::min(k, sequence_.size() - 1);
    anchor_.reset();
    if (paused_) steps_ = 1;  // show the frame sought
    ++epoch_;
  }
  wake_.notify_all();
}

void SequencePlayer::setLoop(bool loop) {
  std::lock_guard lock(mutex_);
  loop_ = loop;
}

SequencePlayer::State SequencePlayer::state() const {
  std::lock_guard lock(mutex_);
  return {paused_, loop_, position_, sequence_.size()};
}

// --- DeviceSource -----------------------------------------------------------------------------------------------

DeviceSource::DeviceSource(std::unique_ptr<io::Device> device) : device_(std::move(device)), name_(device_->name()) {}

core::Result<std::unique_ptr<DeviceSource>> DeviceSource::open(std::unique_ptr<io::Device> device) {
  std::unique_ptr<DeviceSource> s(new DeviceSource(std::move(device)));
  s->start_ = std::chrono::steady_clock::now();
  DeviceSource* self = s.get();
  auto started = s->device_->start([self](core::Cloud c) {
    {
      std::lock_guard lock(self->mutex_);
      self->latest_ = std::move(c);  // the newest frame wins; one not taken yet is dropped
    }
    self->wake_.notify_all();
  });
  if (!started) return started.error();
  return s;
}

DeviceSource::~DeviceSource() {
  DeviceSource::stop();
  device_->stop();
}

SourceEvent DeviceSource::next() {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [&] { return stopped_ || latest_.has_value(); });
  if (stopped_) return {SourceEvent::Kind::End, {}, "stopped"};
  SourceEvent e;
  e.kind = SourceEvent::Kind::Frame;
  e.frame.cloud = std::make_shared<const core::Cloud>(std::move(*latest_));
  latest_.reset();
  e.frame.index = count_++;
  e.frame.name = "frame " + std::to_string(e.frame.index);
  e.frame.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return e;
}

void DeviceSource::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  wake_.notify_all();
}

// --- openSource -------------------------------------------------------------------------------------------------

core::Result<io::Sequence> builtinWalk(const std::string& spec, double fps) {
  if (spec.find("walk=") != std::string::npos)
    return core::makeError(spec + ": a live built-in scene plays its whole camera walk; leave out the walk key");
  if (!(std::isfinite(fps) && fps > 0.0 && fps <= 1000.0))
    return core::makeError(spec + ": the frame rate must be in (0, 1000] frames per second");
  const std::string base = spec.substr(8), join = base.find('?') == std::string::npos ? "?" : "&";
  // The spec is checked once, on its first frame, so that a typo fails here rather than frame after frame.
  if (auto first = scene::makeBuiltin(base); !first) return first.error();
  std::vector<io::Sequence::Frame> frames;
  for (int k = 0; k < kWalkFrames; ++k) frames.push_back({"walk " + std::to_string(k), double(k) / fps});
  auto load = [base, join](std::size_t k) -> core::Result<core::Cloud> {
    auto s = scene::makeBuiltin(base + join + "walk=" + std::to_string(k));
    if (!s) return s.error();
    return std::move(s->cloud);
  };
  return io::Sequence(spec, std::move(frames), std::move(load), false, fps);
}

core::Result<std::unique_ptr<FrameSource>> openSource(const std::string& spec, const SourceOptions& options) {
  if (io::isDeviceSpec(spec)) {
    auto device = io::openDevice(spec);
    if (!device) return device.error();
    auto source = DeviceSource::open(std::move(device.value()));
    if (!source) return source.error();
    return std::unique_ptr<FrameSource>(std::move(source.value()));
  }
  const bool walk = scene::isBuiltinSpec(spec);
  auto sequence = walk ? builtinWalk(spec, options.fps) : io::openSequence(spec, options.rgbd, options.fps);
  if (!sequence) return sequence.error();
  // A walk has no end: its period repeats.
  return std::unique_ptr<FrameSource>(
      std::make_unique<SequencePlayer>(std::move(sequence.value()), options.pace, options.loop || walk));
}

}  // namespace arsurf::app
