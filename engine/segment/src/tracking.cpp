// SurfaceTracker: overlap with where each track was last seen, gated by plane similarity, matched greedily.
#include "arsurf/segment/tracking.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

namespace arsurf::segment {

namespace {

// A voxel's key: its integer coordinates, 21 bits each (±1 M voxels: ±52 km at 5 cm), packed — a bijection.
std::uint64_t voxelKey(const Eigen::Vector3f& p, double voxel) {
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(std::floor(double(p[a]) / voxel), -1048576.0, 1048575.0) + 1048576.0;
    key = (key << 21) | std::uint64_t(c);
  }
  return key;
}

}  // namespace

SurfaceTracker::SurfaceTracker(TrackingParams params) : params_(params) {}

void SurfaceTracker::reset() {
  tracks_.clear();
  width_ = height_ = 0;
  counts_ = {};
}

void SurfaceTracker::holdKind(Track& t, bool started, core::Surface& surface) {
  if (started || surface.kindByUser || t.kind == core::SurfaceKind::Unset) {
    t.kind = surface.kind, t.pending = core::SurfaceKind::Unset, t.pendingFrames = 0;
    return;
  }
  if (surface.kind == t.kind) {
    t.pending = core::SurfaceKind::Unset, t.pendingFrames = 0;
    return;
  }
  t.pendingFrames = surface.kind == t.pending ? t.pendingFrames + 1 : 1;
  t.pending = surface.kind;
  if (t.pendingFrames >= kKindFrames) {
    t.kind = surface.kind, t.pending = core::SurfaceKind::Unset, t.pendingFrames = 0;
    return;
  }
  surface.kind = t.kind;  // held, at the confidence of a threshold: this frame's rules said otherwise
  surface.kindConfidence = 0.5f;
}

core::Status SurfaceTracker::track(const core::Cloud& cloud, core::Segmentation& seg) {
  const TrackingParams& p = params_;
  if (!(p.minOverlap > 0.0 && p.minOverlap <= 1.0))
    return core::makeError("tracking: minOverlap must be in (0, 1] (got " + std::to_string(p.minOverlap) + ")");
  if (!(p.maxAngleDeg >= 0.0 && p.maxAngleDeg <= 180.0) || !(p.maxOffset >= 0.0) || p.maxMissedFrames < 0 ||
      !(p.voxel > 0.0))
    return core::makeError("tracking: maxAngleDeg must be in [0, 180], maxOffset >= 0, maxMissedFrames >= 0 and "
                           "voxel > 0");
  if (seg.labels.size() != cloud.size())
    return core::makeError("tracking: the segmentation has " + std::to_string(seg.labels.size()) +
                           " labels for a cloud of " + std::to_string(cloud.size()) + " points");
  const std::size_t nSurfaces = seg.surfaces.size();
  for (std::size_t s = 0; s < nSurfaces; ++s)
    if (seg.surfaces[s].id != s + 1) return core::makeError("tracking: surface ids are not 1..N in order");
  for (const std::uint32_t l : seg.labels)
    if (l > nSurfaces) return core::makeError("tracking: a label names no surface (" + std::to_string(l) + ")");

  ++frame_;
  const std::uint64_t oldest = frame_ > std::uint64_t(p.maxMissedFrames) + 1 ? frame_ - p.maxMissedFrames - 1 : 0;
  // Places are pixels for organized frames of one size, voxels otherwise. A change of kind or size leaves the
  // tracks nothing to overlap with, so they age out.
  const bool byPixel = cloud.organized() && std::size_t(cloud.width) * cloud.height == cloud.size();
  if (byPixel != (width_ > 0) || (byPixel && (cloud.width != width_ || cloud.height != height_))) {
    for (auto& [key, t] : tracks_) t.where.clear();
    width_ = byPixel ? cloud.width : 0;
    height_ = byPixel ? cloud.height : 0;
  }
  // This frame's label at a place: the point's own (pixels), or the voxel's first labelled point's (voxels).
  std::unordered_map<std::uint64_t, std::uint32_t> labelAt;
  // Each surface's size in places (its points, or its voxels), what overlaps are shares of.
  std::vector<std::uint32_t> places(nSurfaces, 0);
  if (byPixel)
    for (std::size_t s = 0; s < nSurfaces; ++s) places[s] = seg.surfaces[s].pointCount;
  std::vector<std::uint64_t> placeOf(byPixel ? 0 : cloud.size());  // voxels: each point's
  if (!byPixel) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud.isValid(i)) continue;
      placeOf[i] = voxelKey(cloud.positions[i], p.voxel);
      if (seg.labels[i] != 0 && labelAt.try_emplace(placeOf[i], seg.labels[i]).second) ++places[seg.labels[i] - 1];
    }
  }
  auto label = [&](std::uint64_t place) -> std::uint32_t {
    if (byPixel) return seg.labels[std::size_t(place)];
    const auto it = labelAt.find(place);
    return it == labelAt.end() ? 0 : it->second;
  };

  // The live tracks, numbered 0..T-1 for a dense overlap table (surfaces × tracks: a few thousand cells): how many
  // of each track's last places each surface now holds.
  std::vector<std::uint32_t> trackKeys;
  for (const auto& [key, t] : tracks_)
    if (t.lastFrame >= oldest) trackKeys.push_back(key);
  std::sort(trackKeys.begin(), trackKeys.end());
  const std::size_t nTracks = trackKeys.size();
  std::vector<std::uint32_t> overlap(nSurfaces * nTracks, 0);
  for (std::size_t c = 0; c < nTracks; ++c)
    for (const std::uint64_t place : tracks_.at(trackKeys[c]).where)
      if (const std::uint32_t l = label(place); l != 0) ++overlap[std::size_t(l - 1) * nTracks + c];

  // Greedy matching, largest overlap first; of equal ones, the track seen last (a surface that took a missed one's
  // place and is still there).
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> pairs;  // (count, surface, column)
  for (std::uint32_t s = 0; s < nSurfaces; ++s)
    for (std::uint32_t c = 0; c < nTracks; ++c)
      if (const std::uint32_t n = overlap[std::size_t(s) * nTracks + c]; n > 0) pairs.emplace_back(n, s, c);
  std::sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    const std::uint64_t la = tracks_.at(trackKeys[std::get<2>(a)]).lastFrame,
                        lb = tracks_.at(trackKeys[std::get<2>(b)]).lastFrame;
    if (la != lb) return la > lb;
    return std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  });
  const double cosMax = std::cos(p.maxAngleDeg * std::numbers::pi / 180.0);
  std::vector<std::uint32_t> keyOf(nSurfaces, 0);
  std::vector<char> columnTaken(nTracks, 0);
  counts_ = {};
  for (const auto& [n, s, c] : pairs) {
    if (keyOf[s] != 0 || columnTaken[c]) continue;
    const core::Surface& surface = seg.surfaces[s];
    const Track& t = tracks_.at(trackKeys[c]);
    if (double(n) < p.minOverlap * double(places[s]) && double(n) < p.minOverlap * double(t.where.size())) continue;
    if (t.plane && surface.type == core::SurfaceType::Plane) {
      // The offset is compared as the new centroid's distance to the track's plane: the planes' own offsets (their
      // distances from the camera) differ by metres for a few degrees of tilt of a small plane far away.
      const Eigen::Vector3f normal = surface.plane.head<3>();
      if (double(normal.dot(t.normal)) < cosMax ||
          std::abs(double(t.normal.dot(surface.centroid) + t.offset)) > p.maxOffset)
        continue;
    }
    keyOf[s] = trackKeys[c];
    columnTaken[c] = 1;
    ++counts_.continued;
  }
  // Subsumption: a track that retires this frame (missed for maxMissedFrames), most of whose last places
  // (kSubsumedShare) one surface holds that continued another track, was merged into that one (two planes joined
  // by the refinement, a wall seen whole at last). Planes must pass the same gates as a continuation. It names its
  // parent. Not before it retires: a surface missed for a frame or two, its place held by a neighbour meanwhile,
  // comes back with its key.
  seg.subsumed.clear();
  for (std::size_t c = 0; c < nTracks; ++c) {
    const Track& t = tracks_.at(trackKeys[c]);
    if (columnTaken[c] || t.lastFrame + std::uint64_t(p.maxMissedFrames) >= frame_) continue;
    std::uint32_t most = 0, by = 0;
    for (std::uint32_t s = 0; s < nSurfaces; ++s)
      if (overlap[std::size_t(s) * nTracks + c] > most) most = overlap[std::size_t(s) * nTracks + c], by = s;
    if (most == 0 || keyOf[by] == 0 || double(most) < kSubsumedShare * double(t.where.size())) continue;
    const core::Surface& surface = seg.surfaces[by];
    if (t.plane && surface.type == core::SurfaceType::Plane &&
        (double(surface.plane.head<3>().dot(t.normal)) < cosMax ||
         std::abs(double(t.normal.dot(surface.centroid) + t.offset)) > p.maxOffset))
      continue;
    seg.subsumed.emplace_back(trackKeys[c], keyOf[by]);
  }
  for (const auto& [absorbed, parent] : seg.subsumed) tracks_.erase(absorbed), ++counts_.retired;

  for (std::uint32_t s = 0; s < nSurfaces; ++s) {
    const bool started = keyOf[s] == 0;
    if (started) keyOf[s] = nextKey_++, ++counts_.started;
    core::Surface& surface = seg.surfaces[s];
    surface.key = keyOf[s];
    Track& t = tracks_[keyOf[s]];
    holdKind(t, started, surface);
    t.plane = surface.type == core::SurfaceType::Plane;
    t.normal = surface.plane.head<3>();
    t.offset = surface.plane.w();
    t.lastFrame = frame_;
  }
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (it->second.lastFrame + std::uint64_t(p.maxMissedFrames) < frame_) {
      it = tracks_.erase(it);
      ++counts_.retired;
    } else {
      ++it;
    }
  }
  counts_.live = std::uint32_t(tracks_.size());

  // Remember where each surface was seen in this frame (labels are 0 at missing points, so pixels need no check).
  std::vector<std::vector<std::uint64_t>*> whereOf(nSurfaces);
  for (std::uint32_t s = 0; s < nSurfaces; ++s) {
    whereOf[s] = &tracks_.at(keyOf[s]).where;
    whereOf[s]->clear();
    whereOf[s]->reserve(seg.surfaces[s].pointCount);
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::uint32_t l = seg.labels[i];
    if (l == 0) continue;
    if (byPixel) whereOf[l - 1]->push_back(i);
    else if (cloud.isValid(i)) whereOf[l - 1]->push_back(placeOf[i]);
  }
  if (!byPixel)
    for (auto* where : whereOf) {
      std::sort(where->begin(), where->end());
      where->erase(std::unique(where->begin(), where->end()), where->end());
    }
  return {};
}

std::optional<PlaneMotion> planeMotion(const std::vector<core::Surface>& before, const std::vector<core::Surface>& after,
                                       std::uint32_t minPoints) {
  struct Pair {
    Eigen::Vector3d n, m;  // the normal before and after
    double d = 0, e = 0;   // the offsets before and after
    double w = 0;
  };
  std::unordered_map<std::uint32_t, const core::Surface*> earlier;
  for (const auto& s : before)
    if (s.type == core::SurfaceType::Plane && s.pointCount >= minPoints) earlier[s.key] = &s;
  std::vector<Pair> pairs;
  for (const auto& s : after) {
    if (s.type != core::SurfaceType::Plane || s.pointCount < minPoints) continue;
    const auto it = earlier.find(s.key);
    if (it == earlier.end()) continue;
    const core::Surface& b = *it->second;
    pairs.push_back({b.plane.head<3>().cast<double>().normalized(), s.plane.head<3>().cast<double>().normalized(),
                     double(b.plane.w()), double(s.plane.w()), double(std::min(b.pointCount, s.pointCount))});
  }
  constexpr double kMaxAngle = 5.0 * std::numbers::pi / 180.0, kMaxOffset = 0.05;
  const double sinParallel = std::sin(10.0 * std::numbers::pi / 180.0);
  // Solves with the planes `use` marks; the worst plane's misfit, in units of the limits (≤ 1: all fit).
  auto solve = [&](const std::vector<char>& use, PlaneMotion& out) {
    out = PlaneMotion{};
    std::size_t heaviest = pairs.size();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (!use[i]) continue;
      ++out.planes;
      if (heaviest == pairs.size() || pairs[i].w > pairs[heaviest].w) heaviest = i;
    }
    const Pair& big = pairs[heaviest];
    // Rotation: Kabsch on the normals when two of them are far from parallel, else the shortest turn of the one.
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (!use[i]) continue;
      h += pairs[i].w * pairs[i].n * pairs[i].m.transpose();
      if (pairs[i].n.cross(big.n).norm() > sinParallel) out.fullRotation = true;
    }
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (out.fullRotation) {
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
      fix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
      r = svd.matrixV() * fix * svd.matrixU().transpose();
    } else {
      r = Eigen::Quaterniond::FromTwoVectors(big.n, big.m).toRotationMatrix();
    }
    // Translation: n'·t = d − d', weighted; the minimum-norm solution where the normals leave it open.
    Eigen::MatrixXd a(out.planes, 3);
    Eigen::VectorXd b(out.planes);
    for (std::size_t i = 0, row = 0; i < pairs.size(); ++i) {
      if (!use[i]) continue;
      const double sw = std::sqrt(pairs[i].w);
      a.row(Eigen::Index(row)) = sw * pairs[i].m.transpose();
      b(Eigen::Index(row++)) = sw * (pairs[i].d - pairs[i].e);
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(sinParallel);  // directions the normals barely see are left out
    const Eigen::Vector3d t = svd.solve(b);
    out.fullTranslation = svd.rank() == 3;
    out.rotation = r.cast<float>();
    out.translation = t.cast<float>();
    double worst = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (!use[i]) continue;
      const Pair& p = pairs[i];
      const double angle = std::acos(std::clamp((r * p.n).dot(p.m), -1.0, 1.0));
      const double offset = std::abs(p.d - p.m.dot(t) - p.e);
      worst = std::max(worst, std::max(angle / kMaxAngle, offset / kMaxOffset));
    }
    return worst;
  };
  // All planes; while some plane is off, drop one: of those whose leaving makes the rest fit, the one with the
  // fewest points (the least evidence lost; with four planes any three fit exactly, and two parallel planes that
  // disagree cannot both be right), else the one whose leaving makes the rest fit best.
  std::vector<char> use(pairs.size(), 1);
  for (std::size_t left = pairs.size(); left > 0; --left) {
    PlaneMotion out;
    if (solve(use, out) <= 1.0) return out;
    if (left == 1) break;
    double best = std::numeric_limits<double>::max();
    std::size_t drop = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (!use[i]) continue;
      use[i] = 0;
      PlaneMotion trial;
      const double misfit = solve(use, trial);
      use[i] = 1;
      const bool fits = misfit <= 1.0, bestFits = best <= 1.0;
      if (fits ? !bestFits || pairs[i].w < pairs[drop].w : !bestFits && misfit < best) best = misfit, drop = i;
    }
    use[drop] = 0;
  }
  return std::nullopt;
}

}  // namespace arsurf::segment
