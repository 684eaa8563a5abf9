// Viewer: the application a user opens — its document (document.h: the scene, detection, edits, models,
// navigation, a live stream) drawn by the renderer, with the Dear ImGui panels (panels/) and the mouse and keys
// (interaction.cpp) over it. Platform-free: a GLFW window (window.cpp) or an off-screen context feeds it frames,
// so the full app can be drawn and tested without a display. The methods below are what scripts and tests drive.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arsurf/core/result.h"
#include "arsurf/render/renderer.h"
#include "arsurf/segment/edits.h"
#include "arsurf/ar/placement.h"
#include "document.h"

namespace arsurf::app {

struct ViewerOptions {
  DetectRequest start;    // what to open first (builtin:room by default)
  std::string configDir;  // where the layout (imgui.ini) and recent files persist; empty = nothing persisted
  bool ignoreMouse = false;  // screenshots: the pointer's position (e.g. Xvfb's, mid-screen) must not hover
  bool stillClocks = false;  // screenshots: wall-clock values (the stages' times, a stream's rates and latency) are
                             // drawn as "-", so the same input gives the same picture every run
  std::string placeModel;    // start in place mode with this model (builtin:tower, a .glb): the first click places it
  bool walkable = false;     // start with the navigation on: the walkable ground shown
  std::optional<Eigen::Vector3f> spawn, goal;  // start with these enemy spawn and goal points (navigation on)
  bool demo = false;         // the AR demo: once the first scene is detected, stand the built-in tower on the largest
                             // raised horizontal surface (the table) and the walker on the floor (Viewer::placeDemo)
  // A live source to open instead of `start.input` (`arsurf live SOURCE`): detected frame after frame with
  // `start.params`, the models and paths following their surfaces.
  using Live = LiveRequest;
  std::optional<Live> live;
};

class Viewer {
 public:
  explicit Viewer(ViewerOptions options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // With the GL context current and an ImGui context created: makes the renderer, starts loading the first input.
  core::Status init(render::GlProcLoader load);

  // One frame, between ImGui::NewFrame() and ImGui::Render(): takes the worker's news, moves the camera, draws the
  // scene into the current framebuffer (width × height pixels) and builds the panels over it.
  void frame(int width, int height);

  // Opens a file or built-in scene (drag-and-drop, the Open panel); the current scene stays until it has loaded.
  void open(const std::string& input);

  // Waits until the worker has answered everything asked so far and takes the answer (for --screenshot).
  bool settle(double timeoutSeconds);

  // The status line, for scripts and tests: whether loading or detection runs (and its stage), what Cancel and
  // Esc do (answered at once: the job is abandoned when it cannot stop), and the message shown under it (an
  // error naming the input, "cancelled; the previous scene stays", …). The input of the scene shown.
  DetectionWorker::Status work() const;
  void cancel();
  std::string message() const;
  std::string shownInput() const;
  // The scene's camera and point size as the mouse and keys left them (the scripted screenshots report them).
  render::Camera camera() const;
  float pointSizePx() const;

  // What the panels do, for scripts and tests: the segmentation shown (the detection with the edits applied), an
  // edit (refused with a message when it does not apply), undo/redo, new parameters (a history step and a
  // detection), and the stage run counts of the last answer.
  std::shared_ptr<const core::Segmentation> shown() const;
  core::Status edit(const segment::Edit& e);
  bool undo();
  bool redo();
  core::Status setParams(const core::DetectParams& params);  // out of range: refused, the message names it
  segment::Pipeline::RunCounts runCounts() const;

  // Navigation, as its panel drives it: turn it on with a spawn and a goal (snapped to the walkable ground); stand
  // a model at a point of the cloud as the AR panel's click does (any model but the walker is a tower the enemies
  // go around); remove the k-th placed model; what the navigation shows now. settle() also waits for its map.
  core::Status setNavigation(const Eigen::Vector3f& spawn, const Eigen::Vector3f& goal);
  core::Status placeModel(const std::string& model, const Eigen::Vector3f& at);
  bool removeModel(std::size_t k);
  Navigation::Status navigation() const;

  // Live streams, as the Live panel drives them: open one (the shown scene stays until its first frame), the
  // session's rates, the player's controls (recordings only; false otherwise), and waiting until `frames` frames
  // have been detected, then showing the newest (tests, screenshots).
  core::Status openLive(const ViewerOptions::Live& live);
  std::optional<LiveStats> liveStats() const;
  bool livePlay(bool play);
  bool liveStep();
  bool waitLive(std::uint64_t frames, double timeoutSeconds);
  // The placed AR models: the surface each stands on (its id in the shown frame, 0 when that surface is not in it;
  // its tracked key) and where.
  struct PlacedModel {
    std::string model;
    std::uint32_t surface = 0, surfaceKey = 0;
    ar::Placement placement;
  };
  std::vector<PlacedModel> placedModels() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace arsurf::app
