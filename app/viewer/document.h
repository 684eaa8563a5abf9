// The viewer's document: what a user opens, detects, edits, places and walks, without a window, ImGui or GL — the
// scene shown (the last detection with the user's edits on top), what is asked of the detection worker, the undo
// history, the selection, the AR models standing on the surfaces, the navigation over them, a live stream being
// followed, and the recent files. The viewer's panels (panels/*.cpp) and its mouse and keys (interaction.cpp) show
// it and act on it through these methods; tests drive it without a window (tests/unit/app/document_test.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arsurf/ar/placement.h"
#include "arsurf/core/image.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"
#include "arsurf/render/scene.h"
#include "arsurf/segment/edits.h"
#include "detection_worker.h"
#include "history.h"
#include "live/live_session.h"
#include "model_loader.h"
#include "navigation.h"

namespace arsurf::app {

// A live source to open (`arsurf live SOURCE`, the Open panel's "Open live"): detected frame after frame with the
// document's parameters, the models and paths following their surfaces.
struct LiveRequest {
  std::string source;     // a folder of frames, builtin:NAME (its camera walk), openni2[:URI]
  SourceOptions options;  // pace, loop, RGB-D options, the rate of untimed recordings
  std::string record;     // record every frame into this folder from the start; empty = not
  bool paused = false;    // a recording starts paused on its first frame
};

// An AR model standing on a surface: its fit, and its size and turn (render-only: a pose change).
struct PlacedModel {
  std::string name;  // as asked: builtin:tower, a .glb
  std::shared_ptr<const core::Model> model;
  ar::Placement placement;
  std::uint32_t surface = 0;  // its surface's id in the shown segmentation; 0 when this frame does not show it
  float heightM = 0.0f, yawDeg = 0.0f;
  std::uint32_t surfaceKey = 0;  // the surface's tracked key: which surface it stands on in a live stream's frames
};

class Document {
 public:
  // `configDir`: where the recent files persist (empty: nowhere).
  Document(DetectRequest start, std::string configDir);
  ~Document();  // closes a live stream without waiting for it
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // --- what is shown ----------------------------------------------------------------------------------------
  // The scene the renderer draws: cloud, supervoxels, the segmentation with the edits, the overlays (models,
  // path, walkable ground). `sceneVersion` grows with every change of it, so a view knows when to draw it anew.
  const render::Scene& scene() const { return scene_; }
  std::uint64_t sceneVersion() const { return sceneVersion_; }
  bool hasScene() const { return hasScene_; }
  const DetectOutcome& shown() const { return shown_; }  // the answer shown: its request, stage timings and runs
  const core::Surface* surface(std::uint32_t id) const;  // of the shown segmentation; null when there is none

  // The last message for the user: an error naming what failed, or what was done ("wrote room.ply").
  const std::string& message() const { return message_; }
  bool messageIsError() const { return messageIsError_; }
  void say(std::string text, bool error);

  // --- opening and detecting --------------------------------------------------------------------------------
  // The parameters and input asked for. The Detect panel's sliders edit `wanted().params` in place and then call
  // paramsEdited(); everything else goes through setParams().
  DetectRequest& wanted() { return wanted_; }
  const DetectionWorker& worker() const { return worker_; }
  void cancel() { worker_.cancel(); }
  // Opens a file or built-in scene (closing a live stream); the current scene stays until the new one has loaded.
  void open(const std::string& input);
  // New parameters: refused with a message naming the one out of range; else a history step and a detection.
  core::Status setParams(const core::DetectParams& params);
  // The sliders moved `wanted().params`: when `rerun`, detect with them (refused while one is out of range);
  // when `finished` (the mouse or Enter released), one history step for the whole movement.
  void paramsEdited(bool rerun, bool finished);
  void resetParams();  // the defaults, as a history step, detected
  // Takes the worker's (or the live stream's) answer. A new cloud (cloudVersion() grows: the view fits its camera
  // to it) drops the edits, selection and models of the old one.
  void takeNews();
  std::uint64_t cloudVersion() const { return cloudVersion_; }
  // Waits until the worker, a model still loading and the navigation's map have answered (screenshots, tests).
  bool settle(double timeoutSeconds);

  // --- editing ----------------------------------------------------------------------------------------------
  const History& history() const { return history_; }
  // An edit of the shown surfaces, refused (with the message) when it does not apply; the selection clears.
  core::Status edit(const segment::Edit& e);
  // Undo (false) or redo (true) of an edit or a parameter change; false when there is nothing to step to.
  bool stepHistory(bool forward);
  const std::vector<std::uint32_t>& selection() const { return selection_; }
  // A click selects one surface (0: clears); with `add` (Ctrl) it adds or removes one.
  void select(std::uint32_t id, bool add);
  bool isSelected(std::uint32_t id) const;
  void clearSelection() { selection_.clear(); }

  // --- AR models --------------------------------------------------------------------------------------------
  const std::vector<PlacedModel>& placed() const { return placed_; }
  int placedSelected() const { return placedSelected_; }
  void selectPlaced(int k) { placedSelected_ = k; }
  PlacedModel* selectedPlaced();  // null when none is selected
  ModelLoader& models() { return models_; }
  const std::string& placeWhat() const { return placeWhat_; }
  void choosePlaceWhat(const std::string& model);  // and starts loading it
  // Stands `placeWhat` (or, with `move`, the selected model) on the surface under the shown cloud's point
  // `point`, fitted around it (ar::placeOnSurface) with the viewer at `eye`. A new model stands as soon as it has
  // loaded (finishPlacing). Refusals (no surface there, too few points, a model that failed to load) are
  // messages.
  void placeAt(std::optional<std::uint32_t> point, const Eigen::Vector3f& eye, bool move);
  bool placing() const { return pending_.has_value(); }  // a placed model still loading
  void finishPlacing();
  // The selected model refitted where it now stands (after a slide); false, and back to `before`, when that is off
  // its surface.
  bool refitSelected(const PlacedModel& before, const Eigen::Vector3f& eye);
  bool removePlaced(std::size_t k);
  // The placed models changed (moved, resized, turned): the navigation's towers and the overlays follow.
  void placedChanged();
  // The AR demo: the built-in tower, 0.3 m tall, on the largest raised horizontal surface (builtin:room's table)
  // and the walker, 0.3 m tall and facing the camera, on the floor (with the cloud's up as the detector knows
  // it), each where its surface is nearest the view axis, pulled 10 cm toward its centre (ar::spotInView). A scene
  // without them gets none: the demo is a courtesy, never an error.
  void placeDemo(const Eigen::Vector3f& eye, const Eigen::Vector3f& target);

  // --- navigation -------------------------------------------------------------------------------------------
  Navigation& navigation() { return navigation_; }
  const Navigation& navigation() const { return navigation_; }
  void enableNavigation(bool on);
  bool showWalkable() const { return showWalkable_; }
  void setShowWalkable(bool show);
  // The spawn (or the goal) at the shown cloud's point `point`, snapped to the walkable ground.
  void setNavigationEnd(bool spawn, std::optional<std::uint32_t> point);
  core::Status setNavigation(const Eigen::Vector3f& spawn, const Eigen::Vector3f& goal);
  void setNavParams(const nav::NavParams& params);  // refused with a message when out of range
  // The walker walks `dtSeconds` (a pose change of the overlays; nothing else is rebuilt).
  void walk(double dtSeconds);
  // The overlays as they are now: the models, the navigation's tiles, path, markers and walker.
  void refreshOverlays();

  // --- a live stream ----------------------------------------------------------------------------------------
  // Opens it (the shown scene stays until its first frame; an error is also the message).
  core::Status openLive(const LiveRequest& request);
  void closeLive();
  LiveSession* live() { return live_.get(); }
  const LiveSession* live() const { return live_.get(); }
  SequencePlayer* player() { return player_; }  // a recording's controls; null for other sources
  const std::optional<SourceFrame>& liveFrame() const { return liveFrame_; }
  double liveLatencyMs() const { return liveLatencyMs_; }
  // Waits until `frames` frames have been detected, then shows the newest.
  bool waitLive(std::uint64_t frames, double timeoutSeconds);

  // --- files ------------------------------------------------------------------------------------------------
  const std::vector<std::string>& recent() const { return recent_; }  // newest first
  // Writes the shown scene to `file`, in the format its extension names: .ply, .pcd, .json or, with the placed
  // models, the AR scene as .glb (docs/formats.md). A file that exists is replaced only with `overwrite` (the
  // viewer asks first): otherwise the error is kExists. The message says what was written or what failed.
  core::Status exportTo(const std::string& file, bool overwrite);
  // Writes `picture` (the view) to the PNG `file`, replacing one only with `overwrite`, as exportTo.
  core::Status exportPicture(const std::string& file, const core::Image& picture, bool overwrite);
  // The start of exportTo's error when the file exists and `overwrite` is false.
  static constexpr const char* kExists = "exists";

 private:
  void ask();
  void takeLive();
  void applyEdits();
  void changed() { ++sceneVersion_; }
  void forgetCloud();  // a new cloud: the edits, selection and models of the old one go, cloudVersion_ grows
  void loadRecent();
  void remember(const std::string& input);

  std::string configDir_;
  DetectionWorker worker_;
  render::Scene scene_;
  std::uint64_t sceneVersion_ = 0, cloudVersion_ = 0;
  DetectOutcome shown_;
  bool hasScene_ = false;
  std::shared_ptr<const core::Segmentation> detected_;  // the worker's answer, before the edits
  std::string message_;
  bool messageIsError_ = false;

  DetectRequest wanted_;
  std::uint64_t lastGeneration_ = 0;
  History history_;
  std::vector<std::uint32_t> selection_;  // surface ids clicked (Ctrl+click adds), in click order

  std::vector<PlacedModel> placed_;
  int placedSelected_ = -1;
  std::string placeWhat_ = "builtin:tower";
  ModelLoader models_;  // every model the user picks, loaded off the UI thread
  struct PendingPlace {  // a click that placed a model still loading
    std::string what;
    ar::Placement fit;
    std::uint32_t surface = 0, surfaceKey = 0;
  };
  std::optional<PendingPlace> pending_;

  Navigation navigation_;
  bool showWalkable_ = true;

  std::unique_ptr<LiveSession> live_;
  SequencePlayer* player_ = nullptr;
  std::string liveSource_;
  std::optional<SourceFrame> liveFrame_;
  double liveLatencyMs_ = 0.0;
  bool liveFirst_ = false;

  std::vector<std::string> recent_;
};

}  // namespace arsurf::app
