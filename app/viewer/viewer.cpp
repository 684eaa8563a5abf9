// The viewer: its document and its view (the camera, the panels, the mouse), and the renderer drawing the
// document's scene. Heavy work goes to the document's workers; the UI thread only polls them, so a frame never
// waits for detection.
#include "viewer.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arsurf/ar/spots.h"
#include "interaction.h"
#include "panels/panels.h"
#include "ui.h"

namespace arsurf::app {
namespace {

constexpr float kPanelWidth = 400.0f;

}  // namespace

void Ui::resetCamera(const core::Cloud& cloud) {
  hoverStale = true;
  if (cloud.organized()) {
    camera = render::Camera::sensorView(cloud);
    const float pixelsPerPoint = float(sceneH) / float(cloud.height);
    view.pointSizePx = std::clamp(std::ceil(pixelsPerPoint * 1.2f), 1.0f, 8.0f);
  } else {
    camera = render::Camera::fit(cloud);
  }
}

struct Viewer::State {
  ViewerOptions options;
  Document doc;
  Ui ui;
  std::unique_ptr<render::Renderer> renderer;
  std::uint64_t drawnScene = 0;  // the document's sceneVersion() the renderer has
  std::uint64_t seenCloud = 0;   // its cloudVersion() the camera was fitted to
  std::shared_ptr<const core::Segmentation> hoveredOn;  // the segmentation `ui.hovered` was picked on
  bool cameraPending = false;    // a new cloud: its camera is set once the scene's region is known (frame())
  bool demoPending = false;      // options.demo, until the first scene has its camera

  explicit State(ViewerOptions o) : options(std::move(o)), doc(options.start, options.configDir) {
    ui.ignoreMouse = options.ignoreMouse;
    ui.stillClocks = options.stillClocks;
    std::snprintf(ui.openPath, sizeof ui.openPath, "%s", options.start.input.c_str());
    if (!options.placeModel.empty()) doc.choosePlaceWhat(options.placeModel), ui.placeMode = true;
    demoPending = options.demo;
    if (options.walkable || options.spawn || options.goal) doc.navigation().enable(true);
    if (options.spawn) (void)doc.navigation().setSpawn(*options.spawn);
    if (options.goal) (void)doc.navigation().setGoal(*options.goal);
  }

  core::Status openLive(const ViewerOptions::Live& l) {
    auto st = doc.openLive(l);
    if (st) std::snprintf(ui.openPath, sizeof ui.openPath, "%s", l.source.c_str());
    return st;
  }

  // What the document changed since the last look: a new cloud (its camera, once the region is known; nothing
  // hovered), new surfaces (the hover is picked again).
  void follow() {
    if (doc.cloudVersion() != seenCloud) {
      seenCloud = doc.cloudVersion();
      cameraPending = true;
      ui.hovered = 0;
    }
    if (doc.scene().segmentation != hoveredOn) hoveredOn = doc.scene().segmentation, ui.hoverStale = true;
  }

  // The renderer draws the document's scene as it is now (uploading only what changed: renderer.h).
  void syncRenderer() {
    if (doc.sceneVersion() == drawnScene) return;
    drawnScene = doc.sceneVersion();
    renderer->setScene(doc.scene());
  }
};

Viewer::Viewer(ViewerOptions options) : s_(std::make_unique<State>(std::move(options))) {}
Viewer::~Viewer() = default;

core::Status Viewer::init(render::GlProcLoader load) {
  auto r = render::Renderer::create(load);
  if (!r) return r.error();
  s_->renderer = std::move(r.value());
  if (s_->options.live) return s_->openLive(*s_->options.live);
  s_->doc.open(s_->options.start.input);
  return {};
}

void Viewer::open(const std::string& input) {
  std::snprintf(s_->ui.openPath, sizeof s_->ui.openPath, "%s", input.c_str());
  s_->doc.open(input);
}

DetectionWorker::Status Viewer::work() const { return s_->doc.worker().status(); }
void Viewer::cancel() { s_->doc.cancel(); }
std::string Viewer::message() const { return s_->doc.message(); }
render::Camera Viewer::camera() const { return s_->ui.camera; }
float Viewer::pointSizePx() const { return s_->ui.view.pointSizePx; }
std::string Viewer::shownInput() const { return s_->doc.hasScene() ? s_->doc.shown().request.input : std::string(); }

std::shared_ptr<const core::Segmentation> Viewer::shown() const { return s_->doc.scene().segmentation; }
core::Status Viewer::edit(const segment::Edit& e) { return s_->doc.edit(e); }
bool Viewer::undo() { return s_->doc.stepHistory(false); }
bool Viewer::redo() { return s_->doc.stepHistory(true); }
segment::Pipeline::RunCounts Viewer::runCounts() const { return s_->doc.shown().runs; }
core::Status Viewer::setParams(const core::DetectParams& params) { return s_->doc.setParams(params); }
bool Viewer::settle(double timeoutSeconds) { return s_->doc.settle(timeoutSeconds); }

core::Status Viewer::setNavigation(const Eigen::Vector3f& spawn, const Eigen::Vector3f& goal) {
  return s_->doc.setNavigation(spawn, goal);
}

// As the AR panel's click does, at the valid point nearest `at`.
core::Status Viewer::placeModel(const std::string& model, const Eigen::Vector3f& at) {
  Document& doc = s_->doc;
  if (!doc.scene().cloud) return core::Error{"no scene yet"};
  const auto nearest = ar::nearestValidPoint(*doc.scene().cloud, at);
  doc.choosePlaceWhat(model);
  s_->ui.placeMode = s_->ui.moveMode = false;
  doc.models().wait(model, 600.0);
  const std::size_t before = doc.placed().size();
  doc.placeAt(nearest, s_->ui.camera.eye(), false);
  if (doc.placed().size() == before) return core::Error{doc.message()};
  return {};
}

bool Viewer::removeModel(std::size_t k) { return s_->doc.removePlaced(k); }
Navigation::Status Viewer::navigation() const { return s_->doc.navigation().status(); }
core::Status Viewer::openLive(const ViewerOptions::Live& live) { return s_->openLive(live); }

std::optional<LiveStats> Viewer::liveStats() const {
  if (!s_->doc.live()) return std::nullopt;
  return s_->doc.live()->stats();
}

bool Viewer::livePlay(bool play) {
  SequencePlayer* player = s_->doc.player();
  if (!player) return false;
  play ? player->play() : player->pause();
  return true;
}

bool Viewer::liveStep() {
  SequencePlayer* player = s_->doc.player();
  if (!player) return false;
  player->step();
  return true;
}

bool Viewer::waitLive(std::uint64_t frames, double timeoutSeconds) { return s_->doc.waitLive(frames, timeoutSeconds); }

std::vector<Viewer::PlacedModel> Viewer::placedModels() const {
  std::vector<PlacedModel> out;
  for (const auto& p : s_->doc.placed()) out.push_back({p.name, p.surface, p.surfaceKey, p.placement});
  return out;
}

void Viewer::frame(int width, int height) {
  State& s = *s_;
  Document& doc = s.doc;
  Ui& ui = s.ui;
  doc.takeNews();
  s.follow();

  // The panel sits at the left edge unless the user moved it; the scene takes the rest of the window.
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(height)), ImGuiCond_FirstUseEver);
  ImGui::Begin("arsurf", nullptr, ImGuiWindowFlags_NoCollapse);
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  ImGui::PushItemWidth(-170.0f);  // room for the labels right of the sliders
  panels::statusLine(doc, ui);
  panels::livePanel(doc, ui);
  panels::openPanel(doc, ui);
  panels::detectPanel(doc, ui);
  panels::viewPanel(doc, ui);
  panels::surfacesPanel(doc, ui);
  panels::arPanel(doc, ui);
  panels::navigationPanel(doc, ui);
  panels::exportPanel(doc, ui, *s.renderer);
  if (ImGui::CollapsingHeader("Help")) ui.showHelp = true;
  ImGui::PopItemWidth();
  ImGui::End();
  panels::helpWindow(ui);
  panels::fileDialog(doc, ui, *s.renderer);
  panels::replaceQuestion(doc, ui, *s.renderer);

  const bool docked = pos.x < 4.0f && size.x < float(width) * 0.6f;
  ui.sceneX = docked ? static_cast<int>(pos.x + size.x) : 0;
  ui.sceneW = std::max(1, width - ui.sceneX);
  ui.sceneH = std::max(1, height);
  s.follow();
  if (s.cameraPending && doc.scene().cloud) {
    ui.resetCamera(*doc.scene().cloud);
    s.cameraPending = false;
    if (s.demoPending) doc.placeDemo(ui.camera.eye(), ui.camera.target()), s.demoPending = false;
  }
  handleMouse(doc, ui);
  handleKeys(doc, ui);
  if (doc.navigation().enabled()) doc.walk(double(ImGui::GetIO().DeltaTime));  // the walker walks: a pose change

  s.syncRenderer();
  auto v = ui.view;
  v.highlight = doc.selection();
  if (v.highlight.empty() && ui.hovered) v.highlight.push_back(ui.hovered);
  if (auto st = s.renderer->draw(ui.camera, v, ui.sceneW, ui.sceneH); !st) {
    doc.say(st.error().message, true);
    return;
  }
  s.renderer->blitTo(0, s.ui.sceneX, 0, ui.sceneW, ui.sceneH);
}

}  // namespace arsurf::app
