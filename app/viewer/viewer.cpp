// The viewer's panels, camera handling and scene drawing. Heavy work goes to the DetectionWorker; the UI thread
// only polls it, so a frame never waits for detection.
#include "viewer.h"

#include "history.h"
#include "input.h"
#include "model_loader.h"

#include <imgui.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <limits>
#include <numbers>
#include <thread>

#include "arsurf/ar/placement.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/param_table.h"
#include "arsurf/nav/navmap.h"
#include "arsurf/core/parse.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/io/png.h"
#include "arsurf/io/text_file.h"
#include "arsurf/io/surfaces_json.h"
#include "arsurf/render/layers.h"
#include "arsurf/render/palette.h"
#include "arsurf/render/picking.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/scene/models.h"
#include "arsurf/segment/edits.h"
#include "arsurf/segment/tracking.h"

namespace arsurf::app {
namespace {

constexpr float kPanelWidth = 400.0f;
constexpr std::size_t kMaxRecent = 8;

ImVec4 toImVec(core::Rgb c) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f}; }

using core::formatVector;

}  // namespace

struct Viewer::State {
  ViewerOptions options;
  DetectionWorker worker;
  std::unique_ptr<render::Renderer> renderer;

  // What is shown: the last successful detection.
  render::Scene scene;
  DetectOutcome shown;
  bool hasScene = false;
  std::string message;  // the last error or export result
  bool messageIsError = false;

  // What is asked: the parameters the sliders edit, and the input.
  DetectRequest wanted;
  std::uint64_t lastGeneration = 0;

  render::Camera camera;
  render::ViewOptions view;
  int sceneX = 0, sceneW = 1, sceneH = 1;  // the scene's region of the framebuffer (x from the left)

  std::uint32_t hovered = 0;   // surface id under the mouse
  bool hoverStale = true;      // the camera or the surfaces changed since `hovered` was picked
  std::vector<std::uint32_t> selection;  // surface ids clicked (Ctrl+click adds), in click order
  History history;                       // parameters and edits, with undo/redo
  std::shared_ptr<const core::Segmentation> detected;  // the worker's answer, before the edits
  // AR models placed on the surfaces: each keeps its fit; size and turn are render-only (a pose change).
  struct Placed {
    std::string name;
    std::shared_ptr<const core::Model> model;
    ar::Placement placement;
    std::uint32_t surface = 0;
    float heightM = 0.0f, yawDeg = 0.0f;
    std::uint32_t surfaceKey = 0;  // the surface's tracked key: which surface it stands on in a live stream's frames
  };
  std::vector<Placed> placed;
  int placedSelected = -1;
  Placed slideStart;      // the selected model before a Shift+drag, to go back to
  bool sliding = false;
  bool placeMode = false;         // the next click on a surface places `placeWhat` (or moves the selected model)
  bool moveMode = false;
  std::string placeWhat = "builtin:tower";
  ModelLoader models;  // every model the user picks, loaded off the UI thread
  struct PendingPlace {  // a click that placed a model still loading
    std::string what;
    ar::Placement fit;
    std::uint32_t surface = 0, surfaceKey = 0;
  };
  std::optional<PendingPlace> pendingPlace;
  char modelPath[1024] = "";
  bool boxMode = false;                  // the next left drag in the scene selects a box to split off
  ImVec2 boxStart{0, 0};
  bool boxDragging = false;
  ImVec2 pressPos{0, 0};
  bool cameraPending = false;
  bool demoPending = false;  // options.demo, until the first scene has its camera
  Navigation navigation;
  bool showWalkable = true;
  enum class NavPick { None, Spawn, Goal } navPick = NavPick::None;
  nav::NavParams navParams;  // as the sliders set it; applied when a slider is released

  // A live stream, when one is open: its session, the player's controls (recordings), what the last shown frame was.
  std::unique_ptr<LiveSession> live;
  SequencePlayer* player = nullptr;
  std::string liveSource;
  std::optional<SourceFrame> liveFrame;
  double liveLatencyMs = 0.0;
  bool liveFirst = false;
  char recordPath[1024] = "arsurf-recording";

  char openPath[1024] = "";
  char exportStem[1024] = "arsurf-scene";
  std::vector<std::string> recent;
  bool showHelp = false;

  explicit State(ViewerOptions o)
      : options(std::move(o)), wanted(options.start), history(DocumentState{options.start.params, {}}) {
    loadRecent();
    std::snprintf(openPath, sizeof openPath, "%s", wanted.input.c_str());
    if (!options.placeModel.empty()) placeWhat = options.placeModel, placeMode = true, models.request(placeWhat);
    demoPending = options.demo;
    if (options.walkable || options.spawn || options.goal) navigation.enable(true);
    if (options.spawn) (void)navigation.setSpawn(*options.spawn);
    if (options.goal) (void)navigation.setGoal(*options.goal);
  }

  std::filesystem::path recentFile() const { return std::filesystem::path(options.configDir) / "recent.txt"; }
  void loadRecent() {
    if (options.configDir.empty()) return;
    // Read as every input is: a FIFO or a device in its place is passed over, never waited on (a window that
    // hangs before it opens cannot even be closed), and a huge file is not read.
    auto text = io::readTextFile(recentFile(), 64 * 1024);
    if (!text) return;
    std::istringstream in(text.value());
    for (std::string line; std::getline(in, line) && recent.size() < kMaxRecent;)
      if (!line.empty() && line.size() < sizeof openPath) recent.push_back(line);
  }
  void remember(const std::string& input) {
    if (scene::isBuiltinSpec(input)) return;
    std::vector<std::string> next{input};  // newest first, each once
    for (const auto& r : recent)
      if (r != input && next.size() < kMaxRecent) next.push_back(r);
    recent = std::move(next);
    if (options.configDir.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(options.configDir, ec);
    (void)io::writeAtomically(recentFile(), [&](std::ostream& os) -> core::Status {
      for (const auto& r : recent) os << r << "\n";
      return {};
    });
  }

  // New parameters or input: to the live session (from its next frame on) or to the worker.
  void ask() {
    if (live) {
      if (auto st = live->setParams(wanted.params); !st) message = st.error().message, messageIsError = true;
      return;
    }
    lastGeneration = worker.request(wanted);
  }

  core::Status openLive(const ViewerOptions::Live& l) {
    auto source = openSource(l.source, l.options);
    if (!source) {
      message = source.error().message;  // the scene shown stays
      messageIsError = true;
      return source.error();
    }
    auto* p = dynamic_cast<SequencePlayer*>(source.value().get());
    if (p && l.paused) p->pause(), p->seek(0);
    LiveOptions lo;
    lo.params = wanted.params;
    if (!l.record.empty()) lo.record = l.record;
    auto session = LiveSession::start(std::move(source.value()), std::move(lo));
    if (!session) {
      message = session.error().message;
      messageIsError = true;
      return session.error();
    }
    closeLive();
    worker.cancel();
    live = std::move(session.value());
    player = p;
    liveSource = l.source;
    liveFirst = true;
    std::snprintf(openPath, sizeof openPath, "%s", l.source.c_str());
    message.clear();
    return {};
  }

  // Ends the stream without waiting for it: the session's threads may be inside one frame (a large frame read or
  // ray cast, or VCCS on it), so the session is stopped and destroyed on a thread of its own. It owns its source
  // and calls back into nothing of the viewer's.
  void closeLive() {
    if (live) std::thread([session = std::move(live)]() mutable { session.reset(); }).detach();
    player = nullptr;
    liveFrame.reset();
  }

  // The newest frame of the live stream: shown with its tracked surfaces; from the second frame on, the placed
  // models, the selection and the navigation follow their surfaces (by key) and the camera's motion, estimated
  // from the planes both frames show.
  void takeLive() {
    auto f = live->poll();
    if (!f) return;
    const bool first = liveFirst || !hasScene;
    liveFirst = false;
    const auto seg = f->snapshot.result;
    Eigen::Isometry3f motion = Eigen::Isometry3f::Identity();
    std::vector<std::uint32_t> selectedKeys;
    if (!first && detected) {
      if (auto m = segment::planeMotion(detected->surfaces, seg->surfaces)) {
        motion.linear() = m->rotation;
        motion.translation() = m->translation;
      }
      for (std::uint32_t id : selection)
        if (const core::Surface* sf = surface(id)) selectedKeys.push_back(sf->key);
    }
    scene.cloud = f->snapshot.cloud;
    scene.supervoxels = f->snapshot.supervoxels;
    scene.segmentation = detected = seg;
    shown.ok = true;
    shown.request = wanted;
    shown.request.input = liveSource;
    shown.snapshot = f->snapshot;
    shown.runs = f->runs;
    hasScene = true;
    hoverStale = true;
    liveLatencyMs = f->latencyMs;
    liveFrame = std::move(f->frame);
    if (first) {
      cameraPending = true;
      hovered = 0;
      selection.clear();
      history = History(DocumentState{history.current().params, {}});
      placed.clear();
      pendingPlace.reset();
      placedSelected = -1;
      scene.overlays = nullptr;
      navigation.setScene(scene.cloud, seg);
    } else {
      selection.clear();
      for (std::uint32_t key : selectedKeys)
        for (const auto& sf : seg->surfaces)
          if (sf.key == key) selection.push_back(sf.id);
      for (Placed& p : placed) follow(p, motion, *seg);
      navigation.followScene(scene.cloud, seg, motion);
    }
    renderer->setScene(scene);
    updateOverlays();
  }

  // A placed model in a new frame: moved by the camera's motion, then set back onto its surface's plane (so the
  // motion's errors do not add up over the frames): shifted along the normal onto the plane and turned so its up
  // is the plane's normal. Its turn about the normal stays: it keeps facing the way it faced in the room. A model
  // whose surface this frame does not show stands where the motion puts it.
  void follow(Placed& p, const Eigen::Isometry3f& motion, const core::Segmentation& seg) {
    p.placement.pose = motion.matrix() * p.placement.pose;
    p.placement.position = motion * p.placement.position;
    p.placement.normal = (motion.linear() * p.placement.normal).normalized();
    p.surface = 0;
    for (const auto& sf : seg.surfaces)
      if (sf.key == p.surfaceKey) p.surface = sf.id;
    if (p.surface == 0) return;
    const core::Surface& sf = seg.surfaces[p.surface - 1];
    if (sf.type != core::SurfaceType::Plane) return;
    Eigen::Vector3f n = sf.plane.head<3>();
    float d = sf.plane.w();
    if (n.dot(p.placement.normal) < 0.0f) n = -n, d = -d;
    const Eigen::Vector3f at = p.placement.position;
    const Eigen::Vector3f onPlane = at - (n.dot(at) + d) * n;
    const Eigen::Matrix3f turn = Eigen::Quaternionf::FromTwoVectors(p.placement.normal, n).toRotationMatrix();
    Eigen::Matrix4f fix = Eigen::Matrix4f::Identity();
    fix.topLeftCorner<3, 3>() = turn;
    fix.block<3, 1>(0, 3) = onPlane - turn * at;
    p.placement.pose = fix * p.placement.pose;
    p.placement.position = onPlane;
    p.placement.normal = n;
  }

  void fitCamera() {
    if (!scene.cloud) return;
    camera = render::Camera::fit(*scene.cloud);
    hoverStale = true;
  }

  // The sensor's view for depth-camera frames (with points just big enough to close the image at this window's
  // size), a fitted view for everything else.
  void resetCamera() {
    if (!scene.cloud) return;
    hoverStale = true;
    if (scene.cloud->organized()) {
      camera = render::Camera::sensorView(*scene.cloud);
      const float pixelsPerPoint = float(sceneH) / float(scene.cloud->height);
      view.pointSizePx = std::clamp(std::ceil(pixelsPerPoint * 1.2f), 1.0f, 8.0f);
    } else {
      camera = render::Camera::fit(*scene.cloud);
    }
  }

  void takeNews() {
    finishPlacing();
    if (live) {
      (void)worker.poll();  // an answer from before the stream opened is not news any more
      takeLive();
      return;
    }
    auto out = worker.poll();
    if (!out) return;
    if (!out->ok) {
      if (out->error != "cancelled") {
        // The readers' errors already start with the file's name; the detector's ("supervoxels: …") do not.
        const std::string& input = out->request.input;
        message = out->error.rfind(input + ": ", 0) == 0 ? out->error : input + ": " + out->error;
        messageIsError = true;
      } else if (out->generation == lastGeneration) {
        message = "cancelled; the previous scene stays";
        messageIsError = false;
      }
      // a failed open leaves the input box on what is still shown
      if (hasScene) wanted.input = shown.request.input, wanted.rgbd = shown.request.rgbd;
      return;
    }
    const bool newCloud = !hasScene || out->snapshot.cloud != scene.cloud;
    scene.cloud = out->snapshot.cloud;
    scene.supervoxels = out->snapshot.supervoxels;
    detected = out->snapshot.result;
    shown = std::move(*out);
    hasScene = true;
    if (newCloud) {
      cameraPending = true;  // reset once the scene's region is known (frame())
      remember(shown.request.input);
      hovered = 0;
      selection.clear();
      message.clear();
      history = History(DocumentState{history.current().params, {}});  // edits and their undo belong to the old cloud
      placed.clear();  // so do the models standing on it
      pendingPlace.reset();
      placedSelected = -1;
      scene.overlays = nullptr;
    }
    applyEdits();
  }

  // The shown segmentation: the detection with the document's edits on top — when the detection is the one the
  // edits were made on (same parameters); while a slider is dragged the edits wait.
  void applyEdits() {
    if (!detected || live) return;  // a live stream shows each frame as detected (the edit tools are off)
    std::shared_ptr<const core::Segmentation> seg = detected;
    const DocumentState& doc = history.current();
    if (!doc.edits.empty() && shown.request.params == doc.params) {
      auto r = segment::applyEdits(*scene.cloud, *scene.supervoxels, *detected, doc.edits, doc.params.describe);
      if (r) {
        seg = std::make_shared<const core::Segmentation>(std::move(r.value()));
      } else {
        message = r.error().message;
        messageIsError = true;
      }
    }
    scene.segmentation = seg;
    hoverStale = true;
    std::erase_if(selection, [&](std::uint32_t id) { return id > seg->surfaces.size(); });
    navigation.setScene(scene.cloud, scene.segmentation);
    renderer->setScene(scene);
  }

  core::Status edit(segment::Edit e) {
    if (!scene.segmentation) return core::makeError("nothing to edit: no surfaces are shown yet");
    // Validate against what is shown before it enters the history.
    auto r = segment::applyEdit(*scene.cloud, *scene.supervoxels, *scene.segmentation, e, history.current().params.describe);
    if (!r) {
      message = r.error().message;
      messageIsError = true;
      return r.error();
    }
    history.addEdit(e);
    message = segment::describe(e);
    messageIsError = false;
    selection.clear();
    applyEdits();
    return {};
  }

  // Undo and redo restore the parameters too: a detection runs when they differ from what is shown.
  bool stepHistory(bool forward) {
    if (!(forward ? history.redo() : history.undo())) return false;
    wanted.params = history.current().params;
    if (!(shown.request.params == wanted.params)) ask();
    selection.clear();
    applyEdits();
    return true;
  }

  // A click selects one surface (or clears on empty space); Ctrl+click adds or removes one.
  void select(std::uint32_t id, bool add) {
    if (!add) {
      selection.clear();
      if (id) selection.push_back(id);
      return;
    }
    if (id == 0) return;
    if (auto it = std::find(selection.begin(), selection.end(), id); it != selection.end()) selection.erase(it);
    else selection.push_back(id);
  }
  bool isSelected(std::uint32_t id) const { return std::find(selection.begin(), selection.end(), id) != selection.end(); }

  const core::Surface* surface(std::uint32_t id) const {
    if (!scene.segmentation || id == 0 || id > scene.segmentation->surfaces.size()) return nullptr;
    return &scene.segmentation->surfaces[id - 1];
  }

  void handleMouse() {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 m = io.MousePos;
    const bool inScene = m.x >= float(sceneX) && m.x < float(sceneX + sceneW) && m.y >= 0 && m.y < float(sceneH);
    if (options.ignoreMouse || io.WantCaptureMouse || !inScene) {
      hovered = 0;
      hoverStale = true;
      return;
    }
    const float scale = 1.0f / float(std::max(sceneH, 1));
    if (boxMode) {  // a rectangle to split the selected surface by, instead of orbiting
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) boxStart = m, boxDragging = true;
      if (boxDragging) {
        ImGui::GetForegroundDrawList()->AddRect(boxStart, m, IM_COL32(255, 220, 60, 255), 0.0f, 0, 2.0f);
        if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
          boxDragging = boxMode = false;
          if (selection.size() == 1 && scene.cloud) {
            auto pts = render::pointsInRect(*scene.cloud, camera, sceneW, sceneH, boxStart.x - float(sceneX),
                                            boxStart.y, m.x - float(sceneX), m.y);
            (void)edit({segment::Edit::Op::Split, {selection[0]}, std::move(pts), {}});  // errors show in the panel
          }
        }
      }
      return;
    }
    if (io.KeyShift && placedSelected >= 0 && placedSelected < static_cast<int>(placed.size())) {
      slideSelected(m);
      return;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f))
      camera.orbit(-io.MouseDelta.x * scale * 3.0f, -io.MouseDelta.y * scale * 3.0f);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 2.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 2.0f))
      camera.pan(-io.MouseDelta.x * scale, io.MouseDelta.y * scale);
    if (io.MouseWheel != 0.0f) {
      camera.dolly(std::pow(0.85f, io.MouseWheel));
      hoverStale = true;
    }

    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) pressPos = m;
    // Picking projects every point: only when the mouse, the camera or the surfaces changed, not every frame.
    if (ImGui::IsAnyMouseDown()) {
      hovered = 0;
      hoverStale = true;
    } else if (hoverStale || io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      hoverStale = false;
      hovered = 0;
      if (scene.cloud && scene.segmentation)
        if (auto p = render::pickPoint(*scene.cloud, camera, sceneW, sceneH, m.x - float(sceneX), m.y))
          hovered = scene.segmentation->labels[*p];
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
      const float dx = m.x - pressPos.x, dy = m.y - pressPos.y;
      if (dx * dx + dy * dy < 9.0f && scene.cloud && scene.segmentation) {  // a click, not a drag
        auto p = render::pickPoint(*scene.cloud, camera, sceneW, sceneH, m.x - float(sceneX), m.y);
        if (navPick != NavPick::None) pickNavigation(p);
        else if (placeMode || moveMode) placeAt(p);
        else select(p ? scene.segmentation->labels[*p] : 0, io.KeyCtrl);
      }
    }
    if (hovered) {
      if (const core::Surface* s = surface(hovered)) {
        ImGui::BeginTooltip();
        ImGui::ColorButton("##c", toImVec(render::surfaceColor(*s)), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        ImGui::SameLine();
        ImGui::Text("#%u %s, %s", s->id, std::string(core::toString(s->type)).c_str(),
                    std::string(core::toString(s->orientation)).c_str());
        ImGui::Text("%u points, %.2f m², curvature %.2f 1/m", s->pointCount, double(s->area), double(s->curvature));
        ImGui::EndTooltip();
      }
    }
  }

  // Shortcuts from typed characters (Dear ImGui 1.86 names only navigation keys), so they work with any keyboard
  // layout and in any platform layer; not while a text field has the keyboard.
  void handleKeys() {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      if (worker.status().busy) worker.cancel();
      else if (boxMode) boxMode = boxDragging = false;
      else selection.clear();
    }
    if (io.WantTextInput) return;
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) stepHistory(io.KeyShift);
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) stepHistory(true);
    if (io.WantCaptureKeyboard) return;
    for (const ImWchar ch : io.InputQueueCharacters) {
      switch (ch) {
        case 'f': case 'F': fitCamera(); break;
        case 's': case 'S': resetCamera(); break;
        case '1': view.color = render::ColorMode::Rgb; break;
        case '2': view.color = render::ColorMode::Supervoxels, view.supervoxelGraph = true; break;
        case '3': view.color = render::ColorMode::Labels; break;
        case '4': view.color = render::ColorMode::Curvature; break;
        case 'o': case 'O': view.outlines = !view.outlines; break;
        case 'n': case 'N': view.normals = !view.normals; break;
        case 'g': case 'G': view.supervoxelGraph = !view.supervoxelGraph; break;
        case 'l': case 'L': view.legend = !view.legend; break;
        case 'h': case 'H': case '?': showHelp = !showHelp; break;
        default: break;
      }
    }
  }

  // --- panels -------------------------------------------------------------------------------------------------

  void statusLine() {
    const auto st = worker.status();
    if (st.busy) {
      ImGui::ProgressBar(st.fraction > 0 ? st.fraction : -1.0f * float(ImGui::GetTime()), ImVec2(-70, 0),
                         st.stage.c_str());
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) worker.cancel();
    } else if (live) {
      ImGui::TextWrapped("live: %s", live->source().describe().c_str());
    } else if (hasScene) {
      ImGui::TextDisabled("%s", shown.request.input.c_str());
    } else {
      ImGui::TextDisabled("nothing loaded");
    }
    if (!message.empty()) {
      if (messageIsError) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
      ImGui::TextWrapped("%s", message.c_str());
      if (messageIsError) ImGui::PopStyleColor();
    }
  }

  void openPanel() {
    if (!ImGui::CollapsingHeader("Open")) return;
    ImGui::SetNextItemWidth(-60);
    const bool enter = ImGui::InputText("##path", openPath, sizeof openPath, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Open") || enter) openInput(openPath);
    ImGui::TextDisabled(".pcd .ply, a depth image, or drop a file on the window");
    if (ImGui::Button("Open live")) {
      // A live stream needs the fast supervoxels' few milliseconds a frame.
      wanted.params.supervoxels.method = core::SupervoxelParams::Method::Fast;
      (void)openLive({openPath, {}, "", false});  // an error shows in the panel
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("play the path above as a stream: a folder of frames, builtin:NAME (its camera walk) or openni2");
    ImGui::TextUnformatted("Built-in:");
    for (const auto& b : scene::builtinScenes()) {
      ImGui::SameLine();
      if (ImGui::SmallButton(b.name.c_str())) openInput("builtin:" + b.name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", b.description.c_str());
    }
    if (!recent.empty()) {
      ImGui::TextUnformatted("Recent:");
      for (const auto& r : recent)
        if (ImGui::Selectable(r.c_str())) openInput(r);
    }
  }

  void openInput(const std::string& input) {
    closeLive();
    std::snprintf(openPath, sizeof openPath, "%s", input.c_str());
    wanted.input = input;
    ask();
  }

  void detectPanel() {
    if (!ImGui::CollapsingHeader("Detect", ImGuiTreeNodeFlags_DefaultOpen)) return;
    auto& p = wanted.params;
    bool cheap = false, heavy = false;
    // The controls come from the parameter table (core/param_table.h), in its order: first the cheap stages'
    // (growing, refinement: re-run while a slider moves), then the supervoxels' (re-run when it is released).
    const auto control = [&](const core::ParamSpec& spec) {
      const auto& c = spec.control;
      const std::string label(c.label), format(c.format);
      bool& flag = spec.stage == core::Stage::Supervoxels ? heavy : cheap;
      if (spec.real) {
        ImGui::SliderFloat(label.c_str(), spec.real(p), c.lo, c.hi, format.c_str(),
                           c.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
      } else if (spec.integer) {
        ImGui::SliderInt(label.c_str(), spec.integer(p), int(c.lo), int(c.hi));
      } else if (spec.count) {
        int v = static_cast<int>(*spec.count(p));
        if (ImGui::InputInt(label.c_str(), &v) && v >= 0) *spec.count(p) = static_cast<std::uint64_t>(v), flag = true;
      } else if (spec.setWord) {
        // A builder that cannot take the cloud says so and the last result stays.
        for (std::size_t k = 0; k < spec.words.size(); ++k) {
          if (k > 0) ImGui::SameLine();
          const std::string wordLabel(k < c.wordLabels.size() ? c.wordLabels[k] : spec.words[k]);
          if (ImGui::RadioButton(wordLabel.c_str(), spec.word(p) == spec.words[k]))
            spec.setWord(p, spec.words[k]), flag = true;
        }
      }
      if (!c.tooltip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(c.tooltip).c_str());
      if (spec.real || spec.integer) {
        if (spec.stage == core::Stage::Supervoxels)
          heavy = heavy || ImGui::IsItemDeactivatedAfterEdit();
        else
          cheap = cheap || ImGui::IsItemEdited();
      }
    };
    for (const core::ParamSpec& spec : core::detectParamTable())
      if (!spec.control.label.empty() && spec.stage != core::Stage::Supervoxels) control(spec);
    ImGui::Separator();
    ImGui::TextDisabled("supervoxels (re-run when the slider is released)");
    for (const core::ParamSpec& spec : core::detectParamTable())
      if (!spec.control.label.empty() && spec.stage == core::Stage::Supervoxels) control(spec);
    if (ImGui::Button("Reset to defaults")) {
      p = core::DetectParams{};
      history.setParams(p, "reset to defaults");
      cheap = true;
    }
    // The history gets one step per finished slider movement, not one per dragged frame.
    const bool finished = heavy || ImGui::IsMouseReleased(ImGuiMouseButton_Left) || ImGui::IsKeyReleased(ImGui::GetKeyIndex(ImGuiKey_Enter));
    if (finished && !core::validate(p)) history.setParams(p, "detection parameters");
    if (cheap || heavy) {
      if (auto bad = core::validate(p)) {
        message = *bad;
        messageIsError = true;
      } else if (hasScene || worker.status().busy) {
        ask();
      }
    }
    if (hasScene) {
      const auto& seg = *scene.segmentation;
      // One row per stage: its last time and how often it has run (a μ change must not re-run supervoxels).
      if (ImGui::BeginTable("stages", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("stage", ImGuiTableColumnFlags_WidthFixed, 110.0f);
        ImGui::TableSetupColumn("ms", ImGuiTableColumnFlags_WidthFixed, 70.0f);
        ImGui::TableSetupColumn("runs", ImGuiTableColumnFlags_WidthFixed, 50.0f);
        ImGui::TableHeadersRow();
        const int runs[4] = {shown.runs.supervoxels, shown.runs.growing, shown.runs.refinement,
                             shown.runs.description};
        for (std::size_t k = 0; k < seg.timings.size(); ++k) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(seg.timings[k].stage.c_str());
          ImGui::TableNextColumn();
          ImGui::Text("%7.1f", seg.timings[k].ms);
          ImGui::TableNextColumn();
          ImGui::Text("%d", k < 4 ? runs[k] : 0);
        }
        ImGui::EndTable();
      }
    }
  }

  void viewPanel() {
    if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int mode = static_cast<int>(view.color);
    ImGui::RadioButton("cloud", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("supervoxels", &mode, 1);
    ImGui::SameLine();
    ImGui::RadioButton("labels", &mode, 2);
    ImGui::SameLine();
    ImGui::RadioButton("curvature", &mode, 3);
    if (mode != static_cast<int>(view.color)) {
      view.color = static_cast<render::ColorMode>(mode);
      if (view.color == render::ColorMode::Supervoxels) view.supervoxelGraph = true;
    }
    ImGui::Checkbox("outlines", &view.outlines);
    ImGui::SameLine();
    ImGui::Checkbox("normals", &view.normals);
    ImGui::SameLine();
    ImGui::Checkbox("frames", &view.frames);
    ImGui::Checkbox("graph", &view.supervoxelGraph);
    ImGui::SameLine();
    ImGui::Checkbox("legend", &view.legend);
    ImGui::SliderFloat("point size (px)", &view.pointSizePx, 1.0f, 8.0f, "%.1f");
    if (view.color == render::ColorMode::Curvature)
      ImGui::SliderFloat("curvature top (1/m)", &view.curvatureMaxPerM, 0.0f, 20.0f, view.curvatureMaxPerM > 0 ? "%.2f" : "auto");
    if (view.normals) ImGui::SliderFloat("normal length (m)", &view.normalLengthM, 0.01f, 0.2f, "%.3f");
    float bg[3] = {view.background.r / 255.0f, view.background.g / 255.0f, view.background.b / 255.0f};
    if (ImGui::ColorEdit3("background", bg, ImGuiColorEditFlags_NoInputs))
      view.background = {static_cast<std::uint8_t>(bg[0] * 255), static_cast<std::uint8_t>(bg[1] * 255),
                         static_cast<std::uint8_t>(bg[2] * 255)};
    if (ImGui::Button("Fit (F)")) fitCamera();
    ImGui::SameLine();
    if (ImGui::Button("Sensor view (S)")) resetCamera();
  }

  void scenePanel() {
    if (!hasScene || !ImGui::CollapsingHeader("Surfaces", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const auto& seg = *scene.segmentation;
    const core::Cloud& c = *scene.cloud;
    std::size_t planes = 0;
    for (const auto& s : seg.surfaces) planes += s.type == core::SurfaceType::Plane;
    ImGui::Text("%zu points (%zu valid)%s", c.size(), c.validCount(),
                c.organized() ? (", " + std::to_string(c.width) + "x" + std::to_string(c.height)).c_str() : "");
    ImGui::Text("%u supervoxels, %u seeds, %zu surfaces: %zu planes, %zu curved", seg.stats.supervoxels,
                seg.stats.seeds, seg.surfaces.size(), planes, seg.surfaces.size() - planes);
    editTools();
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;
    if (ImGui::BeginTable("surfaces", 8, flags, ImVec2(0, 240))) {
      ImGui::TableSetupScrollFreeze(1, 1);
      for (const char* h : {"id", "type", "points", "m²", "1/m", "orientation", "normal", "kind"})
        ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      for (const auto& s : seg.surfaces) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::ColorButton("##c", toImVec(render::surfaceColor(s)), ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
        ImGui::SameLine();
        char label[32];
        std::snprintf(label, sizeof label, "%u", s.id);
        if (ImGui::Selectable(label, isSelected(s.id) || hovered == s.id, ImGuiSelectableFlags_SpanAllColumns))
          select(isSelected(s.id) && !ImGui::GetIO().KeyCtrl ? 0 : s.id, ImGui::GetIO().KeyCtrl);
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("centroid %s m\nrms %.1f mm against a noise sigma of %.1f mm, %u supervoxels",
                            formatVector(s.centroid).c_str(), double(s.rms) * 1000.0, double(s.noiseSigma) * 1000.0,
                            s.supervoxelCount);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(std::string(core::toString(s.type)).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%u", s.pointCount);
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", double(s.area));
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", double(s.curvature));
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(std::string(core::toString(s.orientation)).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(formatVector(s.normal).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(std::string(core::toString(s.kind)).c_str());
      }
      ImGui::EndTable();
    }
  }

  // Merge, delete, kind, split by box, and undo/redo — on the selection (click a surface, Ctrl+click for more).
  void editTools() {
    using Op = segment::Edit::Op;
    if (live) {
      ImGui::TextDisabled("editing works on a still cloud: a live stream is detected afresh every frame");
      return;
    }
    if (selection.empty()) {
      ImGui::TextDisabled("click a surface to select it, Ctrl+click for more");
    } else {
      std::string sel = "selected:";
      for (std::uint32_t id : selection) sel += " #" + std::to_string(id);
      ImGui::TextUnformatted(sel.c_str());
    }
    const bool one = selection.size() == 1, some = !selection.empty();
    ImGui::BeginDisabled(selection.size() < 2);
    if (ImGui::Button("Merge")) (void)edit({Op::Merge, selection, {}, {}});  // errors show in the panel
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!some);
    if (ImGui::Button("Delete")) (void)edit({Op::Delete, selection, {}, {}});
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!one);
    if (ImGui::Button(boxMode ? "Drag a box..." : "Split by box")) boxMode = !boxMode;
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("drag a rectangle in the view: the selected surface's points inside it become a new surface");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!some);
    ImGui::SetNextItemWidth(-1);
    static const char* kKinds[] = {"kind...", "floor", "wall", "table", "other"};
    int kind = 0;
    if (ImGui::Combo("##kind", &kind, kKinds, 5) && kind > 0)
      (void)edit({Op::SetKind, selection, {}, static_cast<core::SurfaceKind>(kind)});
    ImGui::EndDisabled();

    ImGui::BeginDisabled(!history.canUndo());
    if (ImGui::Button("Undo")) stepHistory(false);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && history.canUndo())
      ImGui::SetTooltip("undo %s (Ctrl+Z)", history.undoLabel().c_str());
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!history.canRedo());
    if (ImGui::Button("Redo")) stepHistory(true);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && history.canRedo())
      ImGui::SetTooltip("redo %s (Ctrl+Y)", history.redoLabel().c_str());
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%zu edits", history.current().edits.size());
  }

  // A click in place mode: fit the clicked surface around the clicked point and stand the model there (or move the
  // selected one there). Refusals (no surface, too few points) show in the panel.
  void placeAt(std::optional<std::uint32_t> point) {
    const bool moving = moveMode && placedSelected >= 0;
    placeMode = moveMode = false;
    const std::uint32_t id = point ? scene.segmentation->labels[*point] : 0;
    if (id == 0) {
      message = "click on a surface to place a model";
      messageIsError = true;
      return;
    }
    auto fit = ar::placeOnSurface(*scene.cloud, *scene.segmentation, id, scene.cloud->positions[*point], camera.eye());
    if (!fit) {
      message = fit.error().message;
      messageIsError = true;
      return;
    }
    if (moving) {
      placed[static_cast<std::size_t>(placedSelected)].placement = fit.value();
      placed[static_cast<std::size_t>(placedSelected)].surface = id;
      placed[static_cast<std::size_t>(placedSelected)].surfaceKey = scene.segmentation->surfaces[id - 1].key;
    } else {
      // The model stands there as soon as it has loaded (off the UI thread: finishPlacing, every frame). One that
      // failed to load is not tried again by the click: its message is shown again.
      models.request(placeWhat, false);
      pendingPlace = PendingPlace{placeWhat, fit.value(), id, scene.segmentation->surfaces[id - 1].key};
      finishPlacing();
      return;
    }
    message.clear();
    updateOverlays();
  }

  // A placement waiting for its model: done when the model has loaded, a message when it failed (a broken model
  // changes nothing else), "loading" meanwhile.
  void finishPlacing() {
    if (!pendingPlace) return;
    const auto entry = models.get(pendingPlace->what);
    if (entry && !entry->done) {
      message = "loading " + pendingPlace->what + " ...";
      messageIsError = false;
      return;
    }
    PendingPlace p = std::move(*pendingPlace);
    pendingPlace.reset();
    if (!entry || !entry->model) {
      message = entry ? entry->error : p.what + ": not loaded";
      messageIsError = true;
      return;
    }
    placed.push_back({p.what, entry->model, p.fit, p.surface});
    placed.back().surfaceKey = p.surfaceKey;
    placedSelected = static_cast<int>(placed.size()) - 1;
    message.clear();
    updateOverlays();
  }

  // Shift + left drag slides the selected model along its fitted plane under the mouse (cheap: no refit while
  // dragging); on release the plane is fitted again at the new spot, or the model goes back if that is off the
  // surface.
  void slideSelected(const ImVec2& m) {
    Placed& p = placed[static_cast<std::size_t>(placedSelected)];
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) slideStart = p, sliding = false;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) {
      const Eigen::Matrix4f inv =
          (camera.projection(float(sceneW) / float(sceneH)) * camera.view()).inverse();
      const float x = 2.0f * (m.x - float(sceneX)) / float(sceneW) - 1.0f, y = 1.0f - 2.0f * m.y / float(sceneH);
      const Eigen::Vector3f a = (inv * Eigen::Vector4f(x, y, -1, 1)).hnormalized();
      const Eigen::Vector3f b = (inv * Eigen::Vector4f(x, y, 1, 1)).hnormalized();
      const Eigen::Vector3f n = p.placement.normal, dir = b - a;
      const float along = n.dot(dir);
      if (std::abs(along) > 1e-6f) {
        const float t = n.dot(p.placement.position - a) / along;
        if (t > 0.0f) {
          const Eigen::Vector3f hit = a + t * dir;
          p.placement.pose.block<3, 1>(0, 3) += hit - p.placement.position;
          p.placement.position = hit;
          sliding = true;
          updateOverlays();
        }
      }
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && sliding) {
      sliding = false;
      auto fit = ar::placeOnSurface(*scene.cloud, *scene.segmentation, p.surface, p.placement.position, camera.eye());
      if (fit) {
        p.placement = fit.value();
        message.clear();
      } else {
        p = slideStart;
        message = fit.error().message + "; the model went back";
        messageIsError = true;
      }
      updateOverlays();
    }
  }

  // The AR demo (the viewer opened without an input): the tower, 0.3 m tall, on the largest horizontal-up surface
  // that is not the floor (on builtin:room, the table), and the walker, 0.3 m tall and facing the camera, on the
  // floor. Each stands where its surface is nearest the middle of the view (so it is in sight), pulled 10 cm toward
  // the surface's centre (so it is not on an edge). A scene without such surfaces gets none: the demo is a courtesy,
  // never an error.
  void placeDemo() {
    const core::Segmentation& seg = *scene.segmentation;
    const core::Cloud& cloud = *scene.cloud;
    const std::uint32_t floor = ar::largestHorizontalSurface(seg);
    std::uint32_t raised = 0;
    for (const core::Surface& f : seg.surfaces)
      if (f.id != floor && f.type == core::SurfaceType::Plane && f.orientation == core::Orientation::HorizontalUp &&
          (raised == 0 || f.pointCount > seg.surfaces[raised - 1].pointCount))
        raised = f.id;
    const Eigen::Vector3f eye = camera.eye(), ahead = (camera.target() - eye).normalized();
    auto spot = [&](std::uint32_t id) {
      float best = std::numeric_limits<float>::max();
      Eigen::Vector3f at = Eigen::Vector3f::Zero();
      for (std::size_t i = 0; i < cloud.positions.size(); ++i) {
        if (seg.labels[i] != id) continue;
        const Eigen::Vector3f d = cloud.positions[i] - eye;
        const float offAxis = (d - d.dot(ahead) * ahead).squaredNorm();
        if (offAxis < best) best = offAxis, at = cloud.positions[i];
      }
      const Eigen::Vector3f toCentre = seg.surfaces[id - 1].centroid - at;
      return Eigen::Vector3f(at + std::min(0.1f, toCentre.norm()) * toCentre.normalized());
    };
    auto stand = [&](std::uint32_t id, const char* what, float heightM, float yawDeg) {
      if (id == 0) return;
      auto fit = ar::placeOnSurface(cloud, seg, id, spot(id), eye);
      auto model = loadModel(what);
      if (!fit || !model) return;
      placed.push_back({what, std::make_shared<const core::Model>(std::move(model.value())), fit.value(), id, heightM,
                        yawDeg, seg.surfaces[id - 1].key});
    };
    stand(raised, "builtin:tower", 0.3f, 0.0f);
    stand(floor, "builtin:walker", 0.3f, 180.0f);
    updateOverlays();
  }

  // The towers the enemies go around: every placed model but the walkers, as a cylinder as wide as its footprint.
  std::vector<nav::Obstacle> towers() const {
    std::vector<nav::Obstacle> out;
    for (const Placed& p : placed) {
      if (p.name == "builtin:walker") continue;
      const auto [lo, hi] = core::modelBounds(*p.model);
      const float height = hi.y() - lo.y();
      const float scale = p.heightM > 0.0f && height > 0.0f ? p.heightM / height : 1.0f;
      out.push_back({p.placement.position, 0.5f * scale * std::max(hi.x() - lo.x(), hi.z() - lo.z())});
    }
    return out;
  }

  // The placed models changed: they are the navigation's towers too. Then draw.
  void updateOverlays() {
    navigation.setObstacles(towers());
    drawOverlays();
  }

  // The overlays as they are now (the walker moves every frame; the towers have not changed).
  void drawOverlays() {
    auto o = std::make_shared<render::Overlays>();
    for (const Placed& p : placed)
      o->models.push_back({p.model, ar::modelPose(*p.model, p.placement, p.heightM, p.yawDeg)});
    if (navigation.enabled()) navigation.addOverlays(*o, showWalkable);
    scene.overlays = o->models.empty() && o->paths.empty() && o->markers.empty() ? nullptr : o;
    renderer->setScene(scene);
  }

  // A click while picking the spawn or the goal: the picked point, snapped to the walkable ground.
  void pickNavigation(std::optional<std::uint32_t> point) {
    const NavPick what = navPick;
    navPick = NavPick::None;
    if (!point) {
      message = "click on the ground to set the " + std::string(what == NavPick::Spawn ? "spawn" : "goal");
      messageIsError = true;
      return;
    }
    const Eigen::Vector3f& p = scene.cloud->positions[*point];
    auto st = what == NavPick::Spawn ? navigation.setSpawn(p) : navigation.setGoal(p);
    message = st ? std::string() : st.error().message;
    messageIsError = !st;
    drawOverlays();
  }

  void navPanel() {
    if (!ImGui::CollapsingHeader("Navigation")) return;
    bool on = navigation.enabled();
    if (ImGui::Checkbox("navigation", &on)) navigation.enable(on), drawOverlays();
    ImGui::SameLine();
    if (ImGui::Checkbox("walkable ground", &showWalkable)) drawOverlays();
    ImGui::BeginDisabled(!hasScene);
    if (ImGui::Button(navPick == NavPick::Spawn ? "Click the spawn..." : "Spawn"))
      navPick = navPick == NavPick::Spawn ? NavPick::None : NavPick::Spawn, navigation.enable(true);
    ImGui::SameLine();
    if (ImGui::Button(navPick == NavPick::Goal ? "Click the goal..." : "Goal"))
      navPick = navPick == NavPick::Goal ? NavPick::None : NavPick::Goal, navigation.enable(true);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("towers: the AR models");
    bool rebuild = false;
    ImGui::SliderFloat("agent height (m)", &navParams.agentHeightM, 0.05f, 2.0f, "%.2f");
    rebuild |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SliderFloat("agent radius (m)", &navParams.agentRadiusM, 0.0f, 0.5f, "%.2f");
    rebuild |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SliderFloat("max slope (deg)", &navParams.maxSlopeDeg, 0.0f, 60.0f, "%.0f");
    rebuild |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SliderFloat("step (m)", &navParams.stepHeightM, 0.0f, 0.3f, "%.2f");
    rebuild |= ImGui::IsItemDeactivatedAfterEdit();
    // On a model the map's voxel may be larger than the slider's (NavParams::adaptVoxel) until the slider is moved.
    ImGui::SliderFloat("voxel (m)", &navParams.voxelM, 0.02f, 0.2f, "%.3f");
    if (ImGui::IsItemDeactivatedAfterEdit()) rebuild = true, navParams.adaptVoxel = false;
    if (rebuild) {
      if (auto st = nav::validate(navParams); st) navigation.setParams(navParams);
      else message = st.error().message, messageIsError = true;
    }
    const Navigation::Status st = navigation.status();
    if (!navigation.enabled()) return;
    if (st.building) {
      ImGui::TextDisabled("finding the walkable ground...");
    } else if (!st.error.empty()) {
      ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", st.error.c_str());
    } else if (st.map) {
      const nav::NavStats& n = st.map->stats;
      ImGui::TextDisabled("%zu walkable voxels of %zu (%.0f mm); up from %s", n.walkable, n.voxels,
                          1000.0 * double(st.map->params.voxelM), st.map->up.source.c_str());
    }
    if (st.hasEnds && st.map) {
      if (st.path) {
        ImGui::Text("path %.2f m (%.2f m pulled straight); %zu re-plans", st.path->lengthM,
                    st.walked ? st.walked->lengthM : st.path->lengthM, st.replans);
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("%zu voxels on the graph's path; D* Lite has expanded %zu nodes in all", st.path->nodes.size(),
                            st.expansions);
      } else {
        ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.2f, 1.0f), "NO PATH: the towers block every way to the goal");
      }
    } else if (st.map) {
      ImGui::TextDisabled("pick a spawn and a goal on the ground");
    }
  }

  void arPanel() {
    if (!ImGui::CollapsingHeader("AR models")) return;
    const char* current = placeWhat.c_str();
    if (ImGui::BeginCombo("model", current)) {
      for (const std::string& n : scene::builtinModelNames())
        if (ImGui::Selectable(("builtin:" + n).c_str(), placeWhat == "builtin:" + n))
          placeWhat = "builtin:" + n, models.request(placeWhat);
      ImGui::EndCombo();
    }
    ImGui::SetNextItemWidth(-60);
    ImGui::InputText("##model", modelPath, sizeof modelPath);
    ImGui::SameLine();
    if (ImGui::Button("Use") && modelPath[0]) placeWhat = modelPath, models.request(placeWhat);
    ImGui::BeginDisabled(!hasScene);
    if (ImGui::Button(placeMode ? "Click a surface..." : "Place")) placeMode = !placeMode, moveMode = false;
    ImGui::EndDisabled();
    const bool sel = placedSelected >= 0 && placedSelected < static_cast<int>(placed.size());
    ImGui::SameLine();
    ImGui::BeginDisabled(!sel);
    if (ImGui::Button(moveMode ? "Click the new spot..." : "Move")) moveMode = !moveMode, placeMode = false;
    ImGui::SameLine();
    if (ImGui::Button("Remove")) {
      placed.erase(placed.begin() + placedSelected);
      placedSelected = -1;
      updateOverlays();
    }
    ImGui::EndDisabled();
    for (std::size_t k = 0; k < placed.size(); ++k) {
      char label[96];
      std::snprintf(label, sizeof label, "%zu  %s on #%u", k + 1, placed[k].model->name.c_str(), placed[k].surface);
      if (ImGui::Selectable(label, placedSelected == static_cast<int>(k))) placedSelected = static_cast<int>(k);
    }
    if (sel) {
      Placed& p = placed[static_cast<std::size_t>(placedSelected)];
      bool changed = ImGui::SliderFloat("height (m)", &p.heightM, 0.0f, 2.0f, p.heightM > 0 ? "%.2f" : "own size");
      changed |= ImGui::SliderFloat("turn (deg)", &p.yawDeg, -180.0f, 180.0f, "%.0f");
      if (changed) updateOverlays();  // a pose change: nothing is uploaded again
      const ar::Placement& f = p.placement;
      ImGui::TextDisabled("at %s m, normal %s", formatVector(f.position).c_str(), formatVector(f.normal).c_str());
      ImGui::TextDisabled("RANSAC: %.1f %% inliers of %zu points, RMS %.2f mm%s", 100.0 * double(f.inlierRatio),
                          f.pointsFitted, 1000.0 * double(f.rmsM), f.local ? ", local fit" : "");
    }
  }

  // The stream: rates and latency, the player's controls for recordings, recording.
  void livePanel() {
    if (!live || !ImGui::CollapsingHeader("Live", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const LiveStats st = live->stats();
    if (liveFrame) ImGui::Text("frame %zu  %s", liveFrame->index, liveFrame->name.c_str());
    ImGui::Text("input %.1f fps, processed %.1f fps, latency %.0f ms", st.inputFps, st.processedFps, liveLatencyMs);
    ImGui::TextDisabled("%llu frames, %llu processed, %llu dropped, %llu skipped",
                        static_cast<unsigned long long>(st.received), static_cast<unsigned long long>(st.processed),
                        static_cast<unsigned long long>(st.dropped), static_cast<unsigned long long>(st.skipped));
    if (!st.errors.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", st.errors.back().c_str());
    if (st.ended) ImGui::TextDisabled("%s", st.endMessage.empty() ? "the recording has ended" : st.endMessage.c_str());
    if (player) {
      const SequencePlayer::State ps = player->state();
      if (ImGui::Button(ps.paused ? "Play" : "Pause")) ps.paused ? player->play() : player->pause();
      ImGui::SameLine();
      ImGui::BeginDisabled(!ps.paused);
      if (ImGui::Button("Step")) player->step();
      ImGui::EndDisabled();
      ImGui::SameLine();
      bool loop = ps.loop;
      if (ImGui::Checkbox("loop", &loop)) player->setLoop(loop);
      int at = static_cast<int>(liveFrame ? liveFrame->index : 0);
      ImGui::SliderInt("frame", &at, 0, static_cast<int>(ps.length) - 1);
      if (ImGui::IsItemDeactivatedAfterEdit()) player->seek(static_cast<std::size_t>(at));
    }
    if (const auto rec = live->recording()) {
      ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "recording into %s", rec->string().c_str());
      ImGui::SameLine();
      if (ImGui::Button("Stop recording")) live->stopRecording();
    } else {
      ImGui::SetNextItemWidth(-70);
      ImGui::InputText("##record", recordPath, sizeof recordPath);
      ImGui::SameLine();
      if (ImGui::Button("Record")) {
        if (auto r = live->startRecording(recordPath); !r) message = r.error().message, messageIsError = true;
      }
    }
  }

  void exportPanel() {
    if (!ImGui::CollapsingHeader("Export")) return;
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##stem", exportStem, sizeof exportStem);
    ImGui::TextDisabled("written as <name>.ply / .pcd / .json / .png");
    const bool can = hasScene;
    if (!can) ImGui::BeginDisabled();
    const std::string stem = exportStem;
    auto report = [&](const std::string& file, const core::Status& st) {
      message = st ? "wrote " + file : st.error().message;
      messageIsError = !st;
    };
    if (ImGui::Button("PLY")) report(stem + ".ply", io::writeLabelledPly(stem + ".ply", *scene.cloud, *scene.segmentation));
    ImGui::SameLine();
    if (ImGui::Button("PCD")) report(stem + ".pcd", io::writeLabelledPcd(stem + ".pcd", *scene.cloud, *scene.segmentation));
    ImGui::SameLine();
    if (ImGui::Button("JSON")) {
      io::DetectionInfo info{shown.request.input, std::string(core::toString(shown.request.params.supervoxels.method)),
                            scene.cloud->size(), scene.cloud->validCount()};
      report(stem + ".json", io::writeSurfacesJson(stem + ".json", info, shown.request.params, *scene.segmentation));
    }
    ImGui::SameLine();
    if (ImGui::Button("Screenshot")) report(stem + ".png", io::writePng(stem + ".png", renderer->readPixels()));
    if (!can) ImGui::EndDisabled();
  }

  void helpWindow() {
    if (!showHelp) return;
    ImGui::SetNextWindowPos(ImVec2(float(sceneX) + 20, 60), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Help", &showHelp, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted(
          "left drag      orbit\n"
          "right drag     pan (middle drag too)\n"
          "wheel          dolly\n"
          "click          select a surface (Ctrl+click: more; Esc clears)\n"
          "Shift+drag     slide the selected AR model along its surface\n"
          "Ctrl+Z Ctrl+Y  undo, redo (edits and parameters)\n"
          "F              fit the cloud\n"
          "S              the sensor's view\n"
          "1 2 3 4        cloud, supervoxels, labels, curvature\n"
          "O N G L        outlines, normals, graph, legend\n"
          "Esc            cancel detection\n"
          "H or ?         this help");
    }
    ImGui::End();
  }
};

Viewer::Viewer(ViewerOptions options) : s_(std::make_unique<State>(std::move(options))) {}
Viewer::~Viewer() { s_->closeLive(); }

core::Status Viewer::init(render::GlProcLoader load) {
  auto r = render::Renderer::create(load);
  if (!r) return r.error();
  s_->renderer = std::move(r.value());
  if (s_->options.live) return s_->openLive(*s_->options.live);
  s_->ask();
  return {};
}

void Viewer::open(const std::string& input) { s_->openInput(input); }

DetectionWorker::Status Viewer::work() const { return s_->worker.status(); }
void Viewer::cancel() { s_->worker.cancel(); }
std::string Viewer::message() const { return s_->message; }
std::string Viewer::shownInput() const { return s_->hasScene ? s_->shown.request.input : std::string(); }

std::shared_ptr<const core::Segmentation> Viewer::shown() const { return s_->scene.segmentation; }
core::Status Viewer::edit(const segment::Edit& e) { return s_->edit(e); }
bool Viewer::undo() { return s_->stepHistory(false); }
bool Viewer::redo() { return s_->stepHistory(true); }
segment::Pipeline::RunCounts Viewer::runCounts() const { return s_->shown.runs; }

core::Status Viewer::setParams(const core::DetectParams& params) {
  // As the panel does with a value typed into a slider (Ctrl+click takes any number): refused, nothing asked.
  if (auto bad = core::validate(params)) {
    s_->message = *bad;
    s_->messageIsError = true;
    return core::makeError(*bad);
  }
  s_->wanted.params = params;
  s_->history.setParams(params, "detection parameters");
  s_->ask();
  return {};
}

bool Viewer::settle(double timeoutSeconds) {
  if (s_->live) return waitLive(1, timeoutSeconds);  // a stream: its first frame at least
  bool idle = s_->worker.waitIdle(timeoutSeconds);
  s_->takeNews();
  if (s_->pendingPlace) {
    idle = s_->models.wait(s_->pendingPlace->what, timeoutSeconds) && idle;
    s_->finishPlacing();
  }
  if (s_->navigation.enabled()) {
    idle = s_->navigation.waitIdle(timeoutSeconds) && idle;
    s_->drawOverlays();
  }
  return idle;
}

core::Status Viewer::setNavigation(const Eigen::Vector3f& spawn, const Eigen::Vector3f& goal) {
  State& s = *s_;
  s.navigation.enable(true);
  s.navigation.waitIdle(600.0);
  if (auto st = s.navigation.setSpawn(spawn); !st) return st;
  if (auto st = s.navigation.setGoal(goal); !st) return st;
  s.drawOverlays();
  return {};
}

core::Status Viewer::placeModel(const std::string& model, const Eigen::Vector3f& at) {
  State& s = *s_;
  if (!s.scene.cloud) return core::Error{"no scene yet"};
  std::optional<std::uint32_t> nearest;
  float best = std::numeric_limits<float>::max();
  for (std::uint32_t i = 0; i < s.scene.cloud->size(); ++i) {
    if (!s.scene.cloud->isValid(i)) continue;
    const float d = (s.scene.cloud->positions[i] - at).squaredNorm();
    if (d < best) best = d, nearest = i;
  }
  s.placeWhat = model;
  s.placeMode = true;
  s.moveMode = false;
  s.models.request(model);
  s.models.wait(model, 600.0);
  const std::size_t before = s.placed.size();
  s.placeAt(nearest);
  if (s.placed.size() == before) return core::Error{s.message};
  return {};
}

bool Viewer::removeModel(std::size_t k) {
  State& s = *s_;
  if (k >= s.placed.size()) return false;
  s.placed.erase(s.placed.begin() + static_cast<std::ptrdiff_t>(k));
  s.placedSelected = -1;
  s.updateOverlays();
  return true;
}

Navigation::Status Viewer::navigation() const { return s_->navigation.status(); }

core::Status Viewer::openLive(const ViewerOptions::Live& live) { return s_->openLive(live); }

std::optional<LiveStats> Viewer::liveStats() const {
  if (!s_->live) return std::nullopt;
  return s_->live->stats();
}

bool Viewer::livePlay(bool play) {
  if (!s_->player) return false;
  play ? s_->player->play() : s_->player->pause();
  return true;
}

bool Viewer::liveStep() {
  if (!s_->player) return false;
  s_->player->step();
  return true;
}

bool Viewer::waitLive(std::uint64_t frames, double timeoutSeconds) {
  State& s = *s_;
  if (!s.live) return false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (s.live->stats().processed < frames) {
    if (std::chrono::steady_clock::now() > until || s.live->stats().ended) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  s.takeNews();
  if (s.navigation.enabled()) s.navigation.waitIdle(timeoutSeconds), s.drawOverlays();
  return true;
}

std::vector<Viewer::PlacedModel> Viewer::placedModels() const {
  std::vector<PlacedModel> out;
  for (const auto& p : s_->placed) out.push_back({p.name, p.surface, p.surfaceKey, p.placement});
  return out;
}

void Viewer::frame(int width, int height) {
  State& s = *s_;
  s.takeNews();

  // The panel sits at the left edge unless the user moved it; the scene takes the rest of the window.
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(height)), ImGuiCond_FirstUseEver);
  ImGui::Begin("arsurf", nullptr, ImGuiWindowFlags_NoCollapse);
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  ImGui::PushItemWidth(-170.0f);  // room for the labels right of the sliders
  s.statusLine();
  s.livePanel();
  s.openPanel();
  s.detectPanel();
  s.viewPanel();
  s.scenePanel();
  s.arPanel();
  s.navPanel();
  s.exportPanel();
  if (ImGui::CollapsingHeader("Help")) s.showHelp = true;
  ImGui::PopItemWidth();
  ImGui::End();
  s.helpWindow();

  const bool docked = pos.x < 4.0f && size.x < float(width) * 0.6f;
  s.sceneX = docked ? static_cast<int>(pos.x + size.x) : 0;
  s.sceneW = std::max(1, width - s.sceneX);
  s.sceneH = std::max(1, height);
  if (s.cameraPending) {
    s.resetCamera();
    s.cameraPending = false;
    if (s.demoPending) s.placeDemo(), s.demoPending = false;
  }
  s.handleMouse();
  s.handleKeys();
  if (s.navigation.enabled()) {  // the walker walks: a pose change each frame, nothing uploaded again
    s.navigation.update(double(ImGui::GetIO().DeltaTime));
    s.drawOverlays();
  }

  auto v = s.view;
  v.highlight = s.selection;
  if (v.highlight.empty() && s.hovered) v.highlight.push_back(s.hovered);
  if (auto st = s.renderer->draw(s.camera, v, s.sceneW, s.sceneH); !st) {
    s.message = st.error().message;
    s.messageIsError = true;
    return;
  }
  s.renderer->blitTo(0, s.sceneX, 0, s.sceneW, s.sceneH);
}

}  // namespace arsurf::app
