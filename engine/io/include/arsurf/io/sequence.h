// Recorded streams: a folder of frames played back in order (PCD/PLY files as PCL's PCDGrabber plays them, RGB-D
// image pairs with an association file, PCL grabber depth images), and recording a stream as such a folder.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::io {

// A recorded stream with random access: frame k is loaded when asked for, so seeking costs one load and a long
// recording is never held in memory. Copyable; loads are independent of each other (any thread, any order).
class Sequence {
 public:
  struct Frame {
    std::string name;   // what messages call the frame: its file name ("frame_000012.pcd", "depth/00003.png")
    double time = 0.0;  // seconds from the first frame
  };
  using Loader = std::function<core::Result<core::Cloud>(std::size_t k)>;

  // `frames` non-empty, their times non-decreasing; `timed`: the times were recorded (file names, association
  // file), not laid out at `nominalFps`.
  Sequence(std::string name, std::vector<Frame> frames, Loader load, bool timed, double nominalFps = 30.0);

  const std::string& name() const { return name_; }  // the folder (or spec) as the user gave it
  std::size_t size() const { return frames_.size(); }
  const Frame& frame(std::size_t k) const { return frames_.at(k); }
  bool timed() const { return timed_; }
  // Frames per second over the whole recording (its nominal rate when untimed or of one frame).
  double frameRate() const;

  // Loads frame k (k < size()). Errors name the frame; an exception while loading (out of memory) is one too.
  core::Result<core::Cloud> load(std::size_t k) const;

 private:
  std::string name_;
  std::vector<Frame> frames_;
  Loader load_;
  bool timed_ = false;
  double nominalFps_ = 30.0;
};

// Opens a folder as a sequence, by what it holds:
//   - an association file: `rgbd.match` (Redwood: "depth/00000.png color/00000.jpg" per line, untimed) or
//     `associations.txt` / `associate.txt` (TUM: "t_rgb rgb/….png t_depth depth/….png", timed by t_depth); every
//     file it names must be in the folder (an absolute path or a ".." is an error naming the line; a symbolic link
//     out of the folder makes its frame unreadable), as must every frame file and intrinsics file;
//     intrinsics from `rgbd`, else from the folder's Open3D JSON or PCL XML intrinsics file;
//   - else `*.pcd` / `*.ply` files, in file-name order;
//   - else PCL grabber depth images `NAME_depth.{png,tif,tiff,pgm}` (with NAME_rgb and NAME_intrinsics.xml beside
//     them), in file-name order.
// Frames named by PCL's recorders, "…YYYYMMDDTHHMMSS.ffffff…" (as `record` below writes them), are timed by their
// names; other frames are laid out at `fps`. An `intrinsics.json` beside PCD/PLY frames gives organized frames their
// camera. Errors: not a folder, no frames, a bad association line (named by its line), a bad `fps`.
core::Result<Sequence> openSequence(const std::filesystem::path& folder, const RgbdOptions& rgbd = {},
                                    double fps = 30.0);

// Writes a stream into a folder that `openSequence` plays back: frame_YYYYMMDDTHHMMSS.ffffff.pcd (binary, organized
// layout and colours kept; the time in the name is the recording's start plus the frame's time) and, from the
// first frame that has intrinsics, intrinsics.json. Each frame is written atomically.
class SequenceRecorder {
 public:
  // Creates `folder` if needed. Refused: a path that is a file, or a folder already holding frames (a second
  // recording would interleave with the first).
  static core::Result<SequenceRecorder> create(const std::filesystem::path& folder);

  // Writes `cloud` as the frame at `time` seconds from the start of the recording (times must not decrease).
  core::Status write(const core::Cloud& cloud, double time);
  std::size_t written() const { return written_; }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  double startSeconds_ = 0.0;  // seconds since 1970-01-01 (UTC) of the first frame
  double lastTime_ = 0.0;
  std::size_t written_ = 0;
  bool wroteIntrinsics_ = false;
};

// PCD, binary: x y z [rgb] per point, organized layout and missing points kept (what a recording holds).
core::Status writeCloudPcd(const std::filesystem::path& path, const core::Cloud& cloud);

// Seconds since 1970-01-01 (UTC) of a "YYYYMMDDTHHMMSS[.ffffff]" stamp anywhere in `name` (PCL's recorders name
// their frames so), or a negative value when there is none.
double stampSeconds(const std::string& name);
// The stamp for `seconds` since 1970-01-01 (UTC), microseconds: "20121214T142255.814212".
std::string formatStamp(double seconds);

}  // namespace arsurf::io
