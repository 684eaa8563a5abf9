// LiveSession: a stream detected frame after frame. A reader thread takes frames from the source (and records
// them); a detection thread runs the pipeline and the surface tracker on the newest one. Frames are dropped, never
// queued without bound: one frame waits at most, and a newer one replaces it — except from a lossless source (a
// recording played as fast as possible), which waits for the detector instead. GL-free, tested without a window.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "arsurf/core/params.h"
#include "arsurf/io/sequence.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/tracking.h"
#include "frame_source.h"

namespace arsurf::app {

// One processed frame: the source's frame, its detection with tracked keys (Surface::key) and its timings.
struct LiveFrame {
  SourceFrame frame;
  segment::Pipeline::Snapshot snapshot;  // cloud, supervoxels, …, result (the tracked segmentation)
  std::uint64_t sequence = 0;            // 1, 2, …: the order of processing
  double latencyMs = 0.0;                // from the frame's arrival to its result
  double detectMs = 0.0;                 // the detection alone
  segment::Pipeline::RunCounts runs;     // the session pipeline's stage runs so far
};

struct LiveStats {
  std::uint64_t received = 0;   // frames the source gave
  std::uint64_t processed = 0;  // frames detected
  std::uint64_t dropped = 0;    // replaced by a newer frame before the detector took them
  std::uint64_t skipped = 0;    // frames that could not be read or detected (see errors)
  double inputFps = 0.0, processedFps = 0.0;  // over the last second or so
  double latencyMs = 0.0;                     // of the last processed frame
  bool ended = false;                         // the source ended and every frame it gave is answered
  std::string endMessage;                     // why it ended, when not at the end of a recording
  std::vector<std::string> errors;            // the last few skipped frames' messages, oldest first
};

struct LiveOptions {
  core::DetectParams params;
  segment::TrackingParams tracking;
  std::optional<std::filesystem::path> record;  // write every received frame there (io::SequenceRecorder)
  // The supervoxel builder of the session's pipeline (tests give their own); default: the one params choose.
  std::function<std::unique_ptr<segment::SupervoxelBuilder>()> builder = [] { return segment::makeSupervoxelBuilder(); };
  // Called on the detection thread with every processed frame, in order (the headless command collects them).
  std::function<void(const LiveFrame&)> onFrame;
  // Called with the message of every frame skipped (unreadable, or no surface could be detected), as it happens.
  std::function<void(const std::string&)> onSkipped;
};

class LiveSession {
 public:
  // Starts reading and detecting at once. Fails (starting nothing) on bad parameters or a record folder refused.
  static core::Result<std::unique_ptr<LiveSession>> start(std::unique_ptr<FrameSource> source, LiveOptions options);
  ~LiveSession();  // stops the source, joins both threads
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  FrameSource& source() { return *source_; }
  // The newest processed frame not taken yet (older ones are dropped: the viewer shows the newest).
  std::optional<LiveFrame> poll();
  LiveStats stats() const;
  // New detection parameters: the next frame is detected with them. Refused (with the message) when invalid.
  core::Status setParams(const core::DetectParams& params);
  // Recording from now on into `folder` (a new or empty one; refused, changing nothing, otherwise), and its end.
  // Times in the recording start from its first frame.
  core::Status startRecording(const std::filesystem::path& folder);
  void stopRecording();
  std::optional<std::filesystem::path> recording() const;
  // Stops the source and both threads; idempotent.
  void stop();
  // Blocks until the source ended and every frame is answered, or `timeoutSeconds` pass; true when it ended.
  bool waitEnded(double timeoutSeconds);

 private:
  LiveSession(std::unique_ptr<FrameSource> source, LiveOptions options);
  using Clock = std::chrono::steady_clock;
  struct Pending {
    SourceFrame frame;
    Clock::time_point arrived;
  };
  void read();
  void detect();
  void skip(const std::string& message);  // with mutex_ held

  std::unique_ptr<FrameSource> source_;
  LiveOptions options_;
  mutable std::mutex mutex_;
  std::optional<io::SequenceRecorder> recorder_;  // guarded by mutex_; written by the reader only
  std::condition_variable wake_;     // a frame waits, the source ended, or stop
  std::condition_variable taken_;    // the waiting frame was taken (lossless sources wait on it)
  std::condition_variable ended_;
  std::optional<Pending> waiting_;
  std::optional<LiveFrame> newest_;
  bool readerDone_ = false, stopping_ = false, detecting_ = false;
  double recordStart_ = -1.0;  // the source time of the recording's first frame (-1: none yet)
  bool stopRecording_ = false;  // stopRecording() came during a write
  std::optional<std::filesystem::path> recordingTo_;
  core::DetectParams params_;
  LiveStats stats_;
  std::deque<Clock::time_point> arrivals_, answers_;  // for the rates

  std::thread reader_, detector_;
};

}  // namespace arsurf::app
