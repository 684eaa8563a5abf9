// The viewer's document (document.h): the state behind the panels, and every change a user makes to it.
#include "document.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "arsurf/ar/spots.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/io/gltf_writer.h"
#include "arsurf/io/png.h"
#include "arsurf/io/surfaces_json.h"
#include "arsurf/io/text_file.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/scene/models.h"
#include "arsurf/segment/boundary.h"
#include "arsurf/segment/description.h"
#include "arsurf/segment/tracking.h"
#include "ar_scene.h"
#include "file_chooser.h"
#include "input.h"

namespace arsurf::app {
namespace {

constexpr std::size_t kMaxRecent = 8;
constexpr std::size_t kMaxRecentLength = 1023;  // the Open panel's path box holds no more

}  // namespace

Document::Document(DetectRequest start, std::string configDir)
    : configDir_(std::move(configDir)), wanted_(std::move(start)), history_(DocumentState{wanted_.params, {}}) {
  loadRecent();
}

Document::~Document() { closeLive(); }

const core::Surface* Document::surface(std::uint32_t id) const {
  if (!scene_.segmentation || id == 0 || id > scene_.segmentation->surfaces.size()) return nullptr;
  return &scene_.segmentation->surfaces[id - 1];
}

void Document::say(std::string text, bool error) {
  message_ = std::move(text);
  messageIsError_ = error;
}

// --- recent files ---------------------------------------------------------------------------------------------

void Document::loadRecent() {
  if (configDir_.empty()) return;
  // Read as every input is: a FIFO or a device in its place is passed over, never waited on (a window that hangs
  // before it opens cannot even be closed), and a huge file is not read.
  auto text = io::readTextFile(std::filesystem::path(configDir_) / "recent.txt", 64 * 1024);
  if (!text) return;
  std::istringstream in(text.value());
  for (std::string line; std::getline(in, line) && recent_.size() < kMaxRecent;)
    if (!line.empty() && line.size() <= kMaxRecentLength) recent_.push_back(line);
}

void Document::remember(const std::string& input) {
  if (scene::isBuiltinSpec(input)) return;
  std::vector<std::string> next{input};  // newest first, each once
  for (const auto& r : recent_)
    if (r != input && next.size() < kMaxRecent) next.push_back(r);
  recent_ = std::move(next);
  if (configDir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(configDir_, ec);
  (void)io::writeAtomically(std::filesystem::path(configDir_) / "recent.txt", [&](std::ostream& os) -> core::Status {
    for (const auto& r : recent_) os << r << "\n";
    return {};
  });
}

// --- opening and detecting ------------------------------------------------------------------------------------

// New parameters or input: to the live session (from its next frame on) or to the worker.
void Document::ask() {
  if (live_) {
    if (auto st = live_->setParams(wanted_.params); !st) say(st.error().message, true);
    return;
  }
  lastGeneration_ = worker_.request(wanted_);
}

void Document::open(const std::string& input) {
  closeLive();
  wanted_.input = input;
  ask();
}

core::Status Document::setParams(const core::DetectParams& params) {
  // As the panel does with a value typed into a slider (Ctrl+click takes any number): refused, nothing asked.
  if (auto bad = core::validate(params)) {
    say(*bad, true);
    return core::makeError(*bad);
  }
  wanted_.params = params;
  history_.setParams(params, "detection parameters");
  ask();
  return {};
}

void Document::paramsEdited(bool rerun, bool finished) {
  const auto bad = core::validate(wanted_.params);
  if (finished && !bad) history_.setParams(wanted_.params, "detection parameters");
  if (!rerun) return;
  if (bad)
    say(*bad, true);
  else if (hasScene_ || worker_.status().busy)
    ask();
}

void Document::resetParams() {
  wanted_.params = core::DetectParams{};
  history_.setParams(wanted_.params, "reset to defaults");
}

void Document::forgetCloud() {
  selection_.clear();
  history_ = History(DocumentState{history_.current().params, {}});  // edits and their undo belong to the old cloud
  placed_.clear();  // so do the models standing on it
  pending_.reset();
  placedSelected_ = -1;
  scene_.overlays = nullptr;
  ++cloudVersion_;
}

void Document::takeNews() {
  finishPlacing();
  if (live_) {
    (void)worker_.poll();  // an answer from before the stream opened is not news any more
    takeLive();
    return;
  }
  auto out = worker_.poll();
  if (!out) return;
  if (!out->ok) {
    if (out->error != "cancelled") {
      // The readers' errors already start with the file's name; the detector's ("supervoxels: …") do not.
      const std::string& input = out->request.input;
      say(out->error.rfind(input + ": ", 0) == 0 ? out->error : input + ": " + out->error, true);
    } else if (out->generation == lastGeneration_) {
      say("cancelled; the previous scene stays", false);
    }
    // a failed open leaves the input box on what is still shown
    if (hasScene_) wanted_.input = shown_.request.input, wanted_.rgbd = shown_.request.rgbd;
    return;
  }
  const bool newCloud = !hasScene_ || out->snapshot.cloud != scene_.cloud;
  scene_.cloud = out->snapshot.cloud;
  scene_.supervoxels = out->snapshot.supervoxels;
  detected_ = out->snapshot.result;
  shown_ = std::move(*out);
  hasScene_ = true;
  if (newCloud) {
    remember(shown_.request.input);
    message_.clear();
    forgetCloud();
  }
  applyEdits();
}

// The newest frame of the live stream: shown with its tracked surfaces; from the second frame on, the placed
// models, the selection and the navigation follow their surfaces (by key) and the camera's motion, estimated from
// the planes both frames show.
void Document::takeLive() {
  auto f = live_->poll();
  if (!f) return;
  const bool first = liveFirst_ || !hasScene_;
  liveFirst_ = false;
  const auto seg = f->snapshot.result;
  Eigen::Isometry3f motion = Eigen::Isometry3f::Identity();
  std::vector<std::uint32_t> selectedKeys;
  if (!first && detected_) {
    if (auto m = segment::planeMotion(detected_->surfaces, seg->surfaces)) {
      motion.linear() = m->rotation;
      motion.translation() = m->translation;
    }
    for (std::uint32_t id : selection_)
      if (const core::Surface* sf = surface(id)) selectedKeys.push_back(sf->key);
  }
  scene_.cloud = f->snapshot.cloud;
  scene_.supervoxels = f->snapshot.supervoxels;
  scene_.segmentation = detected_ = seg;
  shown_.ok = true;
  shown_.request = wanted_;
  shown_.request.input = liveSource_;
  shown_.snapshot = f->snapshot;
  shown_.runs = f->runs;
  hasScene_ = true;
  liveLatencyMs_ = f->latencyMs;
  liveFrame_ = std::move(f->frame);
  if (first) {
    forgetCloud();
    navigation_.setScene(scene_.cloud, seg);
  } else {
    selection_.clear();
    for (std::uint32_t key : selectedKeys)
      for (const auto& sf : seg->surfaces)
        if (sf.key == key) selection_.push_back(sf.id);
    for (PlacedModel& p : placed_) {
      // A model on a surface another absorbed moves to the one that absorbed it (the tracker's subsumption).
      for (const auto& [absorbed, parent] : seg->subsumed)
        if (p.surfaceKey == absorbed) p.surfaceKey = parent;
      p.surface = 0;
      for (const auto& sf : seg->surfaces)
        if (sf.key == p.surfaceKey) p.surface = sf.id;
      p.placement = ar::followSurface(p.placement, motion, surface(p.surface));
    }
    navigation_.followScene(scene_.cloud, seg, motion);
  }
  changed();
  placedChanged();
}

// The shown segmentation: the detection with the document's edits on top — when the detection is the one the
// edits were made on (same parameters); while a slider is dragged the edits wait.
void Document::applyEdits() {
  if (!detected_ || live_) return;  // a live stream shows each frame as detected (the edit tools are off)
  // The planes' polygons (the outlines layer, the exports) are traced once a result, a few ms: the detection's when
  // it arrives (kept, so that undoing every edit shows the detection itself), an edit's when it is made.
  const auto outlined = [&](core::Segmentation s) {
    segment::outlinePlanes(*scene_.cloud, s);
    return std::make_shared<const core::Segmentation>(std::move(s));
  };
  if (!segment::planesOutlined(*detected_)) detected_ = outlined(*detected_);
  std::shared_ptr<const core::Segmentation> seg = detected_;
  const DocumentState& doc = history_.current();
  if (!doc.edits.empty() && shown_.request.params == doc.params) {
    auto r = segment::applyEdits(*scene_.cloud, *scene_.supervoxels, *detected_, doc.edits, doc.params.describe);
    if (r)
      seg = outlined(std::move(r.value()));
    else
      say(r.error().message, true);
  }
  scene_.segmentation = seg;
  std::erase_if(selection_, [&](std::uint32_t id) { return id > seg->surfaces.size(); });
  navigation_.setScene(scene_.cloud, scene_.segmentation);
  changed();
}

bool Document::settle(double timeoutSeconds) {
  if (live_) return waitLive(1, timeoutSeconds);  // a stream: its first frame at least
  bool idle = worker_.waitIdle(timeoutSeconds);
  takeNews();
  if (pending_) {
    idle = models_.wait(pending_->what, timeoutSeconds) && idle;
    finishPlacing();
  }
  if (navigation_.enabled()) {
    idle = navigation_.waitIdle(timeoutSeconds) && idle;
    refreshOverlays();
  }
  return idle;
}

// --- editing --------------------------------------------------------------------------------------------------

core::Status Document::edit(const segment::Edit& e) {
  if (!scene_.segmentation) return core::makeError("nothing to edit: no surfaces are shown yet");
  // Validate against what is shown before it enters the history.
  auto r = segment::applyEdit(*scene_.cloud, *scene_.supervoxels, *scene_.segmentation, e,
                              history_.current().params.describe);
  if (!r) {
    say(r.error().message, true);
    return r.error();
  }
  history_.addEdit(e);
  say(segment::describe(e), false);
  selection_.clear();
  applyEdits();
  return {};
}

// Undo and redo restore the parameters too: a detection runs when they differ from what is shown.
bool Document::stepHistory(bool forward) {
  if (!(forward ? history_.redo() : history_.undo())) return false;
  wanted_.params = history_.current().params;
  if (!(shown_.request.params == wanted_.params)) ask();
  selection_.clear();
  applyEdits();
  return true;
}

void Document::select(std::uint32_t id, bool add) {
  if (!add) {
    selection_.clear();
    if (id) selection_.push_back(id);
    return;
  }
  if (id == 0) return;
  if (auto it = std::find(selection_.begin(), selection_.end(), id); it != selection_.end())
    selection_.erase(it);
  else
    selection_.push_back(id);
}

bool Document::isSelected(std::uint32_t id) const {
  return std::find(selection_.begin(), selection_.end(), id) != selection_.end();
}

// --- AR models ------------------------------------------------------------------------------------------------

PlacedModel* Document::selectedPlaced() {
  if (placedSelected_ < 0 || placedSelected_ >= static_cast<int>(placed_.size())) return nullptr;
  return &placed_[static_cast<std::size_t>(placedSelected_)];
}

void Document::choosePlaceWhat(const std::string& model) {
  placeWhat_ = model;
  models_.request(placeWhat_);
}

void Document::placeAt(std::optional<std::uint32_t> point, const Eigen::Vector3f& eye, bool move) {
  PlacedModel* moving = move ? selectedPlaced() : nullptr;
  const std::uint32_t id = point && scene_.segmentation ? scene_.segmentation->labels[*point] : 0;
  if (id == 0) return say("click on a surface to place a model", true);
  auto fit = ar::placeOnSurface(*scene_.cloud, *scene_.segmentation, id, scene_.cloud->positions[*point], eye);
  if (!fit) return say(fit.error().message, true);
  const std::uint32_t key = scene_.segmentation->surfaces[id - 1].key;
  if (moving) {
    moving->placement = fit.value();
    moving->surface = id;
    moving->surfaceKey = key;
    message_.clear();
    placedChanged();
    return;
  }
  // The model stands there as soon as it has loaded (off the UI thread: finishPlacing, every frame). One that
  // failed to load is not tried again by the click: its message is shown again.
  models_.request(placeWhat_, false);
  pending_ = PendingPlace{placeWhat_, fit.value(), id, key};
  finishPlacing();
}

// A placement waiting for its model: done when the model has loaded, a message when it failed (a broken model
// changes nothing else), "loading" meanwhile.
void Document::finishPlacing() {
  if (!pending_) return;
  const auto entry = models_.get(pending_->what);
  if (entry && !entry->done) return say("loading " + pending_->what + " ...", false);
  PendingPlace p = std::move(*pending_);
  pending_.reset();
  if (!entry || !entry->model) return say(entry ? entry->error : p.what + ": not loaded", true);
  placed_.push_back({p.what, entry->model, p.fit, p.surface, 0.0f, 0.0f, p.surfaceKey});
  placedSelected_ = static_cast<int>(placed_.size()) - 1;
  message_.clear();
  placedChanged();
}

bool Document::refitSelected(const PlacedModel& before, const Eigen::Vector3f& eye) {
  PlacedModel* p = selectedPlaced();
  if (!p) return false;
  auto fit = ar::placeOnSurface(*scene_.cloud, *scene_.segmentation, p->surface, p->placement.position, eye);
  const bool ok = bool(fit);
  if (ok) {
    p->placement = fit.value();
    message_.clear();
  } else {
    *p = before;
    say(fit.error().message + "; the model went back", true);
  }
  placedChanged();
  return ok;
}

bool Document::removePlaced(std::size_t k) {
  if (k >= placed_.size()) return false;
  placed_.erase(placed_.begin() + static_cast<std::ptrdiff_t>(k));
  placedSelected_ = -1;
  placedChanged();
  return true;
}

// The towers the enemies go around are every placed model but the walkers, each a cylinder as wide as its
// footprint.
void Document::placedChanged() {
  std::vector<nav::Obstacle> towers;
  for (const PlacedModel& p : placed_)
    if (p.name != "builtin:walker")
      towers.push_back({p.placement.position, ar::footprintRadius(*p.model, p.heightM)});
  navigation_.setObstacles(std::move(towers));
  refreshOverlays();
}

void Document::placeDemo(const Eigen::Vector3f& eye, const Eigen::Vector3f& target) {
  if (!scene_.segmentation) return;
  const core::Segmentation& seg = *scene_.segmentation;
  const core::Cloud& cloud = *scene_.cloud;
  const std::uint32_t floor =
      ar::largestHorizontalSurface(seg, seg.up);
  const std::uint32_t raised = ar::largestRaisedSurface(seg, floor);
  const Eigen::Vector3f ahead = (target - eye).normalized();
  auto stand = [&](std::uint32_t id, const char* what, float heightM, float yawDeg) {
    if (id == 0) return;
    auto fit = ar::placeOnSurface(cloud, seg, id, ar::spotInView(cloud, seg, id, eye, ahead), eye);
    auto model = loadModel(what);
    if (!fit || !model) return;
    placed_.push_back({what, std::make_shared<const core::Model>(std::move(model.value())), fit.value(), id, heightM,
                       yawDeg, seg.surfaces[id - 1].key});
  };
  stand(raised, "builtin:tower", 0.3f, 0.0f);
  stand(floor, "builtin:walker", 0.3f, 180.0f);
  placedChanged();
}

// --- navigation -----------------------------------------------------------------------------------------------

void Document::enableNavigation(bool on) {
  navigation_.enable(on);
  refreshOverlays();
}

void Document::setShowWalkable(bool show) {
  showWalkable_ = show;
  refreshOverlays();
}

void Document::setNavigationEnd(bool spawn, std::optional<std::uint32_t> point) {
  if (!point || !scene_.cloud)
    return say("click on the ground to set the " + std::string(spawn ? "spawn" : "goal"), true);
  const Eigen::Vector3f& p = scene_.cloud->positions[*point];
  auto st = spawn ? navigation_.setSpawn(p) : navigation_.setGoal(p);
  say(st ? std::string() : st.error().message, !st);
  refreshOverlays();
}

core::Status Document::setNavigation(const Eigen::Vector3f& spawn, const Eigen::Vector3f& goal) {
  navigation_.enable(true);
  navigation_.waitIdle(600.0);
  if (auto st = navigation_.setSpawn(spawn); !st) return st;
  if (auto st = navigation_.setGoal(goal); !st) return st;
  refreshOverlays();
  return {};
}

void Document::setNavParams(const nav::NavParams& params) {
  if (auto st = nav::validate(params); st)
    navigation_.setParams(params);
  else
    say(st.error().message, true);
}

void Document::walk(double dtSeconds) {
  navigation_.update(dtSeconds);
  refreshOverlays();
}

void Document::refreshOverlays() {
  auto o = std::make_shared<render::Overlays>();
  for (const PlacedModel& p : placed_)
    o->models.push_back({p.model, ar::modelPose(*p.model, p.placement, p.heightM, p.yawDeg)});
  if (navigation_.enabled()) navigation_.addOverlays(*o, showWalkable_);
  scene_.overlays = o->models.empty() && o->paths.empty() && o->markers.empty() ? nullptr : o;
  changed();
}

// --- a live stream --------------------------------------------------------------------------------------------

core::Status Document::openLive(const LiveRequest& l) {
  auto source = openSource(l.source, l.options);
  if (!source) {
    say(source.error().message, true);  // the scene shown stays
    return source.error();
  }
  auto* p = dynamic_cast<SequencePlayer*>(source.value().get());
  if (p && l.paused) p->pause(), p->seek(0);
  LiveOptions lo;
  lo.params = wanted_.params;
  if (!l.record.empty()) lo.record = l.record;
  auto session = LiveSession::start(std::move(source.value()), std::move(lo));
  if (!session) {
    say(session.error().message, true);
    return session.error();
  }
  closeLive();
  worker_.cancel();
  live_ = std::move(session.value());
  player_ = p;
  liveSource_ = l.source;
  liveFirst_ = true;
  message_.clear();
  return {};
}

// Ends the stream without waiting for it: the session's threads may be inside one frame (a large frame read or ray
// cast, or VCCS on it), so the session is stopped and destroyed on a thread of its own. It owns its source and
// calls back into nothing of the document's.
void Document::closeLive() {
  if (live_) std::thread([session = std::move(live_)]() mutable { session.reset(); }).detach();
  player_ = nullptr;
  liveFrame_.reset();
}

bool Document::waitLive(std::uint64_t frames, double timeoutSeconds) {
  if (!live_) return false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (live_->stats().processed < frames) {
    if (std::chrono::steady_clock::now() > until || live_->stats().ended) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  takeNews();
  if (navigation_.enabled()) navigation_.waitIdle(timeoutSeconds), refreshOverlays();
  return true;
}

// --- files ----------------------------------------------------------------------------------------------------

namespace {

// Refuses to replace `file` without leave: the error the viewer answers by asking.
core::Status refuseToReplace(const std::string& file, bool overwrite) {
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(file, ec))
    return core::makeError(std::string(Document::kExists) + ": " + file + " is there already");
  return {};
}

}  // namespace

core::Status Document::exportTo(const std::string& file, bool overwrite) {
  if (!hasScene_) return core::makeError("nothing to export: no scene is shown yet");
  const std::string format = exportFormat(file);
  core::Status st = refuseToReplace(file, overwrite);
  if (!st) return st;  // not said: the viewer asks
  if (format == "ply") {
    st = io::writeLabelledPly(file, *scene_.cloud, *scene_.segmentation);
  } else if (format == "pcd") {
    st = io::writeLabelledPcd(file, *scene_.cloud, *scene_.segmentation);
  } else if (format == "json") {
    io::DetectionInfo info{shown_.request.input, std::string(core::toString(shown_.request.params.supervoxels.method)),
                           scene_.cloud->size(), scene_.cloud->validCount()};
    st = io::writeSurfacesJson(file, info, shown_.request.params, *scene_.segmentation);
  } else if (format == "glb") {  // the AR scene, as `arsurf place --out` writes it
    std::vector<io::PlacedModel> models;
    for (const PlacedModel& p : placed_)
      models.push_back({p.model.get(), ar::modelPose(*p.model, p.placement, p.heightM, p.yawDeg)});
    st = io::writeGlb(file, arScene(*scene_.cloud, *scene_.segmentation, std::move(models)));
  } else {
    st = core::makeError(file + ": the scene is exported as .ply, .pcd, .json or .glb (the view as .png)");
  }
  say(st ? "wrote " + file : st.error().message, !st);
  return st;
}

core::Status Document::exportPicture(const std::string& file, const core::Image& picture, bool overwrite) {
  core::Status st = refuseToReplace(file, overwrite);
  if (!st) return st;
  st = exportFormat(file) == "png" ? io::writePng(file, picture) : core::makeError(file + ": the view is a .png");
  say(st ? "wrote " + file : st.error().message, !st);
  return st;
}

}  // namespace arsurf::app
