// FrameSource: where a live stream's frames come from, behind one interface as PCL's pcl::Grabber — a recorded
// sequence played back (SequencePlayer: pause, step, loop, seek, real time or as fast as possible) or a device.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/io/device.h"
#include "arsurf/io/sequence.h"

namespace arsurf::app {

struct SourceFrame {
  std::shared_ptr<const core::Cloud> cloud;
  std::size_t index = 0;  // the frame's position in its recording; for a device, its count from 0
  std::string name;       // for messages: the frame's file, or "frame N"
  double time = 0.0;      // s: the recording's time, or since the device started
};

// What next() gives: a frame, a frame that could not be read (the stream goes on past it), or the end.
struct SourceEvent {
  enum class Kind { Frame, Skipped, End } kind = Kind::End;
  SourceFrame frame;    // Frame: the frame; Skipped: its index and name
  std::string message;  // Skipped: what was wrong; End: why it ended when not at the end of a recording
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::string describe() const = 0;  // "recording examples/seq (120 frames, 30 fps)"
  // Blocks until the next frame is due (a recording at its pace, a device's next frame). Thread-safe with the
  // controls and with stop(), which makes a blocked next() return End at once.
  virtual SourceEvent next() = 0;
  virtual void stop() = 0;
  // Whether the consumer should process every frame rather than the newest: a recording played as fast as possible.
  virtual bool lossless() const { return false; }
  virtual double frameRate() const = 0;  // nominal frames per second
};

// A recorded sequence, played from frame 0. Real time: frame k is due at its recorded time after the start (a slow
// load delays it, and the clock then carries on from there rather than rushing to catch up), except that a pause in
// the recording longer than core::limits::kMaxFrameGapSeconds is played as that long, and a frame that cannot be
// read is reported at once. As fast as possible: each frame as soon as asked for. A whole lap of frames that cannot
// be read ends the stream (with why), rather than looping over them for ever.
class SequencePlayer final : public FrameSource {
 public:
  enum class Pace { RealTime, AsFastAsPossible };
  SequencePlayer(io::Sequence sequence, Pace pace, bool loop);

  std::string describe() const override;
  SourceEvent next() override;
  void stop() override;
  bool lossless() const override { return pace_ == Pace::AsFastAsPossible; }
  double frameRate() const override { return sequence_.frameRate(); }

  const io::Sequence& sequence() const { return sequence_; }
  // Controls, from any thread. While paused next() waits; step() lets one frame through; seek(k) makes k the next
  // frame (and shows it when paused).
  void pause();
  void play();
  void step();
  void seek(std::size_t k);
  void setLoop(bool loop);
  struct State {
    bool paused = false, loop = false;
    std::size_t position = 0;  // the next frame
    std::size_t length = 0;
  };
  State state() const;

 private:
  using Clock = std::chrono::steady_clock;
  io::Sequence sequence_;
  const Pace pace_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool paused_ = false, loop_ = false, stopped_ = false;
  int steps_ = 0;
  std::size_t position_ = 0;
  std::uint64_t epoch_ = 0;  // bumped by every control: a wait for a due time starts over
  // The real-time clock: frame `anchorFrame_` was (or is) due at `anchor_`.
  std::optional<Clock::time_point> anchor_;
  std::size_t anchorFrame_ = 0;
  std::vector<double> playTime_;   // s: each frame's time as played (long pauses shortened)
  std::size_t shortenedGaps_ = 0;
  std::size_t unreadable_ = 0;     // frames in a row that could not be read
};

// A device (io::Device), its frames handed over from its own thread; the newest one wins.
class DeviceSource final : public FrameSource {
 public:
  // Starts the device's stream. Errors: the device's.
  static core::Result<std::unique_ptr<DeviceSource>> open(std::unique_ptr<io::Device> device);
  ~DeviceSource() override;

  std::string describe() const override { return name_; }
  SourceEvent next() override;
  void stop() override;
  double frameRate() const override { return 30.0; }

 private:
  explicit DeviceSource(std::unique_ptr<io::Device> device);
  std::unique_ptr<io::Device> device_;
  std::string name_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<core::Cloud> latest_;
  std::size_t count_ = 0;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point start_;
};

// Opens what `arsurf live` and the viewer's live mode name: a folder (io::openSequence), builtin:NAME (its camera
// walk, io::Sequence of `walk=K` frames, 120 of them, looped), or a device (openni2, openni2:URI). `fps`: the rate
// of untimed recordings.
struct SourceOptions {
  io::RgbdOptions rgbd;
  double fps = 30.0;
  SequencePlayer::Pace pace = SequencePlayer::Pace::RealTime;
  bool loop = false;
};
core::Result<std::unique_ptr<FrameSource>> openSource(const std::string& spec, const SourceOptions& options);

// The frames of a built-in scene's camera walk (one period: its 120 frames; `walk=K` in builtin.h).
core::Result<io::Sequence> builtinWalk(const std::string& spec, double fps);

}  // namespace arsurf::app
