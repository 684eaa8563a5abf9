// SurfaceTracker: stable surface identities over a stream. Each frame's surfaces get the key (Surface::key, which the
// renderer colours by) of the surface they continue, so labels do not flicker from frame to frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::segment {

struct TrackingParams {
  // A surface continues a track when at least this share of its places, or of the track's last places, is
  // where the other is (places: pixels for organized frames of one size, else voxels).
  double minOverlap = 0.3;
  // …and, when both are planes, their normals are within maxAngleDeg and the surface's centroid lies within
  // maxOffset (m) of the track's plane. Frames are in the camera's frame: a hand-held camera at 30 fps turns under
  // a degree and moves a few centimetres a frame. 45° is halfway to the right angle at which a box's faces, or a
  // wall and the floor, meet, so a face never inherits its neighbour's key; a small plane's normal can swing by
  // 30° from frame to frame (a table leg found as one face, then as two faces together). The offset tells apart
  // parallel surfaces behind the same pixels (the floor seen past a table top's edge).
  double maxAngleDeg = 45.0;
  double maxOffset = 0.15;
  // A track not seen for more frames than this is retired; its key is never given again.
  int maxMissedFrames = 5;
  // Unorganized frames: the voxel (m) that stands for "the same place".
  double voxel = 0.05;
  bool operator==(const TrackingParams&) const = default;
};

class SurfaceTracker {
 public:
  explicit SurfaceTracker(TrackingParams params = {});

  // Sets every surface's key in `seg` (the detection of `cloud`, this stream's next frame): the key of the live
  // track it continues (matched greedily by the number of shared points, largest first: a surface that split keeps
  // its key in its larger part, two that merged keep the larger one's), else a new key. Ids and labels are
  // unchanged. A track that retires (missed for maxMissedFrames) while one that continued another track holds its
  // place was merged into it: seg.subsumed names both (ARCore's subsumption). A track's kind holds until the
  // rules give another for a few frames running (holdKind). Fails,
  // changing nothing, when `seg` does not belong to `cloud` or the parameters are out of range.
  core::Status track(const core::Cloud& cloud, core::Segmentation& seg);

  // Forgets every track (a seek, another source); keys still never repeat.
  void reset();

  struct Counts {
    std::uint32_t continued = 0, started = 0, retired = 0;  // in the last frame
    std::uint32_t live = 0;                                 // tracks alive after it
  };
  Counts lastCounts() const { return counts_; }

 private:
  struct Track {
    bool plane = false;
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();
    float offset = 0.0f;  // plane: normal·x + offset = 0
    std::uint64_t lastFrame = 0;
    // Where it was last seen: its points' pixel indices (organized frames of one size) or voxel keys (others).
    // Each track keeps its own, so a surface missed for a frame or two — its place taken by a neighbour meanwhile
    // — is still found where it was.
    std::vector<std::uint64_t> where;
    // Its kind, held over the stream: another kind takes over only once the rules have given it kKindFrames frames
    // running (a table seen half hidden for a frame does not become "other" and back).
    core::SurfaceKind kind = core::SurfaceKind::Unset;
    core::SurfaceKind pending = core::SurfaceKind::Unset;
    int pendingFrames = 0;
  };
  static constexpr int kKindFrames = 3;
  static constexpr double kSubsumedShare = 0.6;  // of an unmatched track's last places, for its subsumption
  // Gives `surface` its track's kind (a new track takes the surface's); a user's kind is the surface's own.
  static void holdKind(Track& t, bool started, core::Surface& surface);

  TrackingParams params_;
  std::uint64_t frame_ = 0;
  std::uint32_t nextKey_ = 1;
  std::unordered_map<std::uint32_t, Track> tracks_;
  std::uint32_t width_ = 0, height_ = 0;  // the frame size the tracks' pixels belong to (0: voxels)
  Counts counts_;
};

// The camera's motion between two frames of a stream, from the planes both frames show (the same key): the rigid
// transform taking points in the earlier frame's camera coordinates to the later one's. A plane n·x + d = 0 seen
// again as n'·x + d' = 0 gives n' = R n and d' = d − n'·t: the rotation is the weighted best fit of the normals
// (Kabsch), the translation the least-squares solution of n'·t = d − d'. Planes of at least `minPoints` points
// count, each weighted by its smaller point count; a plane that disagrees with the others' motion by more than
// 5° or 5 cm is dropped and the rest solved again (a wrong match, a plane refitted to a different part).
struct PlaneMotion {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  int planes = 0;  // planes used
  // Which parts the planes determine: the rotation needs two non-parallel normals (one leaves the turn about it
  // unknown), the translation three independent ones (with fewer, the motion along the unseen directions is taken
  // as none — the smallest motion that explains the planes).
  bool fullRotation = false, fullTranslation = false;
  Eigen::Vector3f apply(const Eigen::Vector3f& p) const { return rotation * p + translation; }
};
// Nullopt when the frames share no plane of `minPoints` points.
std::optional<PlaneMotion> planeMotion(const std::vector<core::Surface>& before, const std::vector<core::Surface>& after,
                                       std::uint32_t minPoints = 1000);

}  // namespace arsurf::segment
