#include "navigation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <limits>
#include <new>
#include <thread>

#include "arsurf/nav/display.h"
#include "arsurf/scene/models.h"

namespace arsurf::app {
namespace {

constexpr float kSnapM = 0.5f;        // a spawn or goal farther than this from walkable ground is refused
constexpr double kWalkerSpeed = 0.25;  // m/s: a small robot's pace

}  // namespace

Navigation::Navigation() {
  if (auto w = scene::builtinModel("walker")) walker_ = std::make_shared<const core::Model>(std::move(w.value()));
}

Navigation::~Navigation() {
  if (progress_) progress_->cancel();
}

void Navigation::enable(bool on) {
  enabled_ = on;
  if (!on || map_ || !cloud_) return;
  {
    std::lock_guard lock(mail_->mutex);
    if (mail_->building || mail_->delivered) return;  // a map is on its way
  }
  startBuild();
}

void Navigation::clearMap() {
  map_.reset();
  planner_.reset();
  path_.reset(), smooth_.reset();
  tiles_.reset();
}

void Navigation::setScene(std::shared_ptr<const core::Cloud> cloud, std::shared_ptr<const core::Segmentation> seg) {
  if (cloud == cloud_ && seg == seg_) return;
  const bool newCloud = cloud_ && cloud != cloud_;  // not the first scene: ends given before it still apply
  cloud_ = std::move(cloud);
  seg_ = std::move(seg);
  clearMap();
  mapToCurrent_ = Eigen::Isometry3f::Identity();
  spawn_.reset(), goal_.reset();
  if (newCloud) spawnAt_.reset(), goalAt_.reset(), obstacles_.clear();  // they belonged to the old cloud
  if (enabled_ && cloud_) startBuild();
}

void Navigation::followScene(std::shared_ptr<const core::Cloud> cloud, std::shared_ptr<const core::Segmentation> seg,
                             const Eigen::Isometry3f& motion) {
  if (cloud == cloud_ && seg == seg_) return;
  cloud_ = std::move(cloud);
  seg_ = std::move(seg);
  if (spawnAt_) spawnAt_ = motion * *spawnAt_;
  if (goalAt_) goalAt_ = motion * *goalAt_;
  for (auto& o : obstacles_) o.base = motion * o.base;
  mapToCurrent_ = motion * mapToCurrent_;
  tiles_.reset();
  bool building;
  {
    std::lock_guard lock(mail_->mutex);
    building = mail_->building || mail_->delivered;
    if (building) mail_->sinceBuild = motion * mail_->sinceBuild;
  }
  if (!enabled_ || !cloud_) return;
  if (building) scenePending_ = true;
  else startBuild();
}

void Navigation::setParams(const nav::NavParams& params) {
  if (params == params_) return;
  params_ = params;
  clearMap();
  if (enabled_ && cloud_) startBuild();
}

void Navigation::startBuild() {
  if (progress_) progress_->cancel();  // it stops at its next stage and delivers nothing
  auto progress = std::make_shared<core::Progress>();
  scenePending_ = false;
  std::uint64_t id;
  {
    std::lock_guard lock(mail_->mutex);
    id = ++mail_->newest;
    mail_->sinceBuild = Eigen::Isometry3f::Identity();
    mail_->building = true;
    mail_->delivered = false;
    mail_->built.reset();
    mail_->error.clear();
  }
  progress_ = progress;
  std::thread([mail = mail_, id, cloud = cloud_, seg = seg_, params = params_, progress] {
    // What escapes the build (out of memory on a huge cloud) is its error, shown in the panel: a thread of the
    // viewer's never ends the process.
    core::Result<nav::NavMap> r = core::makeError("");
    try {
      r = nav::buildNavMap(*cloud, seg.get(), params, progress.get());
    } catch (const std::bad_alloc&) {
      r = core::makeError("the walkable map: out of memory");
    } catch (const std::exception& e) {
      r = core::makeError(std::string("the walkable map: ") + e.what());
    }
    std::lock_guard lock(mail->mutex);
    if (id != mail->newest) return;  // superseded
    mail->building = false;
    if (!progress->cancelled()) {
      if (r) mail->built = std::make_shared<const nav::NavMap>(std::move(r.value()));
      else mail->error = r.error().message;
      mail->delivered = true;
    }
    mail->done.notify_all();
  }).detach();
}

void Navigation::takeBuilt() {
  {
    std::lock_guard lock(mail_->mutex);
    if (!mail_->delivered) return;
    mail_->delivered = false;
    map_ = std::move(mail_->built);
    error_ = mail_->error;
    mapToCurrent_ = mail_->sinceBuild;  // the map is of the frame the build started on
  }
  tiles_.reset();
  spawn_ = spawnAt_ ? snap(*spawnAt_) : std::nullopt;
  goal_ = goalAt_ ? snap(*goalAt_) : std::nullopt;
  blocked_ = blockedBy(obstacles_);
  replan(true);  // one plan on the new map, with the towers already blocked
  if (scenePending_ && enabled_ && cloud_) startBuild();  // a live stream's newest frame waited for this build
}

std::vector<std::uint8_t> Navigation::blockedBy(const std::vector<nav::Obstacle>& obstacles) const {
  if (!map_) return {};
  std::vector<nav::Obstacle> inMap = obstacles;  // the towers stand in the current frame; the map is of its own
  const Eigen::Isometry3f toMap = mapToCurrent_.inverse();
  for (auto& o : inMap) o.base = toMap * o.base;
  return nav::blockedMask(*map_, inMap);
}

bool Navigation::waitIdle(double timeoutSeconds) {
  bool idle = false;
  {
    std::unique_lock lock(mail_->mutex);
    idle = mail_->done.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), [&] { return !mail_->building; });
  }
  takeBuilt();
  return idle;
}

std::optional<std::uint32_t> Navigation::snap(const Eigen::Vector3f& p) const {
  return map_ ? map_->nearestNode(mapToCurrent_.inverse() * p, kSnapM) : std::nullopt;
}

core::Status Navigation::setEnd(bool spawn, const Eigen::Vector3f& p) {
  const char* what = spawn ? "spawn" : "goal";
  if (map_ && !snap(p)) return core::Error{std::string("no walkable ground within 0.5 m of that point for the ") + what};
  (spawn ? spawnAt_ : goalAt_) = p;
  (spawn ? spawn_ : goal_) = snap(p);
  replan(true);
  return {};
}

void Navigation::replan(bool fresh) {
  if (!map_ || !spawn_ || !goal_) {
    planner_.reset();
    path_.reset(), smooth_.reset();
    return;
  }
  if (fresh || !planner_) {
    planner_ = std::make_unique<nav::DStarLite>(map_->graph, *spawn_, *goal_);
    for (std::uint32_t n = 0; n < blocked_.size(); ++n)
      if (blocked_[n]) planner_->setBlocked(n, true);
  }
  setPath(planner_->plan());
}

void Navigation::setPath(std::optional<nav::Path> p) {
  path_ = std::move(p);
  smooth_ = path_ ? std::optional(nav::smoothPath(*map_, *path_, blocked_)) : std::nullopt;
  walked_ = 0.0;
}

void Navigation::setObstacles(std::vector<nav::Obstacle> obstacles) {
  obstacles_ = std::move(obstacles);
  if (!map_) return;
  std::vector<std::uint8_t> blocked = blockedBy(obstacles_);
  if (blocked == blocked_ && planner_) return;
  if (planner_ && blocked_.size() == blocked.size()) {
    // D* Lite: the walker goes on from the node of its path nearest to where it is; only the changed nodes are
    // repaired.
    std::uint32_t at = *spawn_;
    if (path_ && smooth_) {
      const Eigen::Vector3f here = walkerPosition().first;
      float best = std::numeric_limits<float>::max();
      for (std::uint32_t n : path_->nodes)
        if (const float d = (map_->graph.position[n] - here).squaredNorm(); d < best) best = d, at = n;
    }
    for (std::uint32_t n = 0; n < blocked.size(); ++n)
      if (blocked[n] != blocked_[n]) planner_->setBlocked(n, blocked[n] != 0);
    planner_->setStart(at);
    blocked_ = std::move(blocked);
    setPath(planner_->plan());
    ++replans_;
  } else {
    blocked_ = std::move(blocked);
    replan(true);
  }
  tiles_.reset();
}

void Navigation::update(double dt) {
  takeBuilt();
  if (!smooth_ || smooth_->lengthM <= 0.0) return;
  walked_ += kWalkerSpeed * dt;
  if (walked_ >= smooth_->lengthM && planner_ && spawn_) {  // at the goal: the next enemy starts at the spawn
    planner_->setStart(*spawn_);
    setPath(planner_->plan());
  }
}

// The walker: walked_ metres along the straightened path, and the way it is going (across up, unit).
std::pair<Eigen::Vector3f, Eigen::Vector3f> Navigation::walkerPosition() const {
  const auto& pos = map_->graph.position;
  const auto& nodes = smooth_->nodes;
  double along = 0.0;
  std::size_t k = 1;
  for (; k + 1 < nodes.size(); ++k) {
    const double seg = double((pos[nodes[k]] - pos[nodes[k - 1]]).norm());
    if (along + seg > walked_) break;
    along += seg;
  }
  const Eigen::Vector3f a = pos[nodes[k - 1]], b = pos[nodes[k]];
  const float segLen = (b - a).norm();
  const float t = segLen > 0.0f ? std::clamp(float((walked_ - along) / double(segLen)), 0.0f, 1.0f) : 0.0f;
  const Eigen::Vector3f up = map_->up.direction;
  Eigen::Vector3f dir = (b - a) - (b - a).dot(up) * up;
  if (dir.norm() < 1e-6f) dir = up.unitOrthogonal();
  return {a + t * (b - a), dir.normalized()};
}

Navigation::Status Navigation::status() const {
  Status s;
  {
    std::lock_guard lock(mail_->mutex);
    s.building = mail_->building;
  }
  s.map = map_.get();
  s.path = path_;
  s.walked = smooth_;
  s.hasEnds = spawn_ && goal_;
  s.error = error_;
  s.replans = replans_;
  s.expansions = planner_ ? planner_->expansions() : 0;
  s.spawnAt = spawnAt_;
  s.goalAt = goalAt_;
  s.mapToCurrent = mapToCurrent_;
  return s;
}

// Everything is drawn in the current frame: a live stream's map, built on an earlier frame, where the camera's
// motion since puts it.
void Navigation::addOverlays(render::Overlays& o, bool showWalkable) const {
  if (!map_) return;
  const Eigen::Isometry3f& m2c = mapToCurrent_;
  if (showWalkable) {
    if (!tiles_) tiles_ = std::make_shared<const core::Model>(nav::walkableTiles(*map_, blocked_));
    o.models.push_back({tiles_, m2c.matrix()});
  }
  const auto& pos = map_->graph.position;
  if (spawn_) o.markers.push_back({m2c * pos[*spawn_], {80, 220, 255}, 16.0f});
  if (goal_)
    o.markers.push_back({m2c * pos[*goal_], path_ || !spawn_ ? core::Rgb{255, 90, 60} : core::Rgb{255, 0, 0}, 16.0f});
  if (!smooth_ || smooth_->nodes.size() < 2) return;
  std::vector<Eigen::Vector3f> line = nav::pathPoints(*map_, *smooth_);
  for (auto& p : line) p = m2c * p;
  o.paths.push_back({std::move(line), {255, 196, 36}, 5.0f});
  if (!walker_) return;
  const auto [at, dir] = walkerPosition();
  const Eigen::Vector3f up = map_->up.direction;
  const auto [lo, hi] = core::modelBounds(*walker_);
  const float s = params_.agentHeightM / std::max(1e-6f, hi.y() - lo.y());
  Eigen::Matrix3f r;
  r.col(0) = up.cross(dir), r.col(1) = up, r.col(2) = dir;  // the walker faces +Z
  const Eigen::Vector3f base(0.5f * (lo.x() + hi.x()), lo.y(), 0.5f * (lo.z() + hi.z()));
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = s * r;
  m.block<3, 1>(0, 3) = at - s * (r * base);
  o.models.push_back({walker_, m2c.matrix() * m});
}

}  // namespace arsurf::app
