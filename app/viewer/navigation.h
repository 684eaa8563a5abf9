// The viewer's navigation: the walkable map of the shown scene built on a worker thread, a spawn and a goal, the
// enemies' path re-planned by D* Lite whenever a tower (any placed model but a walker) is added, moved or removed,
// and a walker that walks the path. Platform- and ImGui-free: the viewer's panel drives it and draws what it gives.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/progress.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/nav/navigation.h"
#include "arsurf/render/scene.h"

namespace arsurf::app {

class Navigation {
 public:
  Navigation();
  ~Navigation();  // cancels a build in progress (its thread stops on its own)
  Navigation(const Navigation&) = delete;
  Navigation& operator=(const Navigation&) = delete;

  // Turns the navigation on (the first use builds the map) or off.
  void enable(bool on);
  bool enabled() const { return enabled_; }
  // The shown scene: when it changes (a new cloud, new surfaces), the map is rebuilt in the background and the
  // spawn and goal snap again onto the new map.
  void setScene(std::shared_ptr<const core::Cloud> cloud, std::shared_ptr<const core::Segmentation> seg);
  // A new frame of a live stream: the same world, the camera moved by `motion` (the previous frame's camera
  // coordinates → this one's). The spawn and goal move with it and stay; a map build in progress is not cancelled:
  // the newest frame waits for it (older ones are dropped), so the map follows as fast as it can be built, and
  // until then the last map is drawn where the motion puts it.
  void followScene(std::shared_ptr<const core::Cloud> cloud, std::shared_ptr<const core::Segmentation> seg,
                   const Eigen::Isometry3f& motion);
  void setParams(const nav::NavParams& params);
  const nav::NavParams& params() const { return params_; }

  // Spawn and goal, snapped to the nearest walkable voxel within 0.5 m; an error says when there is none.
  core::Status setSpawn(const Eigen::Vector3f& p) { return setEnd(true, p); }
  core::Status setGoal(const Eigen::Vector3f& p) { return setEnd(false, p); }
  // The towers standing on the ground: the nodes they cover are blocked, the path re-planned (D* Lite).
  void setObstacles(std::vector<nav::Obstacle> obstacles);

  // Takes a finished map; moves the walker `dt` seconds along the path (it walks from the spawn to the goal and
  // starts again; when the path changes it goes on from where it is).
  void update(double dtSeconds);
  // Waits for a build in progress (tests, screenshots).
  bool waitIdle(double timeoutSeconds);

  struct Status {
    bool building = false;
    const nav::NavMap* map = nullptr;  // null until built
    std::optional<nav::Path> path;     // with a spawn and a goal: the path, or none ("no path")
    std::optional<nav::Path> walked;   // the path pulled straight: what the walker walks and the line shows
    bool hasEnds = false;              // spawn and goal both set
    std::string error;                 // the last build's error
    std::size_t replans = 0, expansions = 0;  // D* Lite re-plans and the nodes they expanded
    // Where the spawn and goal are asked for, in the current frame, and where the map's frame is in it (a live
    // stream's map is of the frame its build started on; identity otherwise).
    std::optional<Eigen::Vector3f> spawnAt, goalAt;
    Eigen::Isometry3f mapToCurrent = Eigen::Isometry3f::Identity();
  };
  Status status() const;

  // The walkable tiles, the path, the spawn and goal markers and the walker.
  void addOverlays(render::Overlays& o, bool showWalkable) const;

 private:
  core::Status setEnd(bool spawn, const Eigen::Vector3f& p);
  void clearMap();
  std::vector<std::uint8_t> blockedBy(const std::vector<nav::Obstacle>& obstacles) const;  // per node of map_
  void startBuild();
  void takeBuilt();
  void replan(bool fresh);
  std::optional<std::uint32_t> snap(const Eigen::Vector3f& p) const;
  std::pair<Eigen::Vector3f, Eigen::Vector3f> walkerPosition() const;

  bool enabled_ = false;
  nav::NavParams params_;
  std::shared_ptr<const core::Cloud> cloud_;
  std::shared_ptr<const core::Segmentation> seg_;
  std::shared_ptr<const nav::NavMap> map_;
  std::string error_;

  // The background build. A newer build cancels the older one without waiting for it (the UI thread never joins
  // a thread): each build runs on a detached thread that owns what it uses and hands its map over through this
  // mailbox, shared with it; only the newest build may deliver.
  struct Mailbox {
    std::mutex mutex;
    std::condition_variable done;
    std::uint64_t newest = 0;  // the newest build's number
    std::shared_ptr<const nav::NavMap> built;
    std::string error;
    bool building = false, delivered = false;
    Eigen::Isometry3f sinceBuild = Eigen::Isometry3f::Identity();  // the motion since the newest build started
  };
  std::shared_ptr<Mailbox> mail_ = std::make_shared<Mailbox>();
  std::shared_ptr<core::Progress> progress_;  // the newest build's
  // Live streams: the map's frame → the current frame; whether a newer frame waits for the build in progress.
  Eigen::Isometry3f mapToCurrent_ = Eigen::Isometry3f::Identity();
  bool scenePending_ = false;

  std::optional<Eigen::Vector3f> spawnAt_, goalAt_;  // as the user gave them (kept across rebuilds)
  std::optional<std::uint32_t> spawn_, goal_;
  std::vector<nav::Obstacle> obstacles_;
  std::vector<std::uint8_t> blocked_;
  std::unique_ptr<nav::DStarLite> planner_;
  std::optional<nav::Path> path_, smooth_;  // the graph's path and the one pulled straight
  std::size_t replans_ = 0;
  mutable std::shared_ptr<const core::Model> tiles_;  // a cache of what map_ and blocked_ determine
  std::shared_ptr<const core::Model> walker_;
  void setPath(std::optional<nav::Path> p);
  double walked_ = 0.0;                 // metres along smooth_
};

}  // namespace arsurf::app
