// The whole app, panels included: drawn off screen (a golden image, fixed size, no ini file, fixed frame time) and
// in a real window under Xvfb (it opens the built-in room, shows its surfaces and exits cleanly).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <thread>

#include "arsurf/io/png.h"
#include "arsurf/render/headless_context.h"
#include "arsurf_test/board.h"
#include "arsurf_test/corpus.h"
#include "arsurf_test/data.h"
#include "arsurf_test/golden.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/tracking.h"
#include "viewer/window.h"

namespace arsurf::test {
namespace {

constexpr int kAppWidth = 1280, kAppHeight = 800;

app::ViewerOptions roomViewer() {
  app::ViewerOptions o;
  o.start.input = "builtin:room";
  o.ignoreMouse = true;
  o.stillClocks = true;  // as --screenshot draws: no wall-clock values, the same picture every run
  return o;  // configDir empty: no ini file, no recent files
}

// The viewer on a live source with the fast supervoxels, as fast as it can be read, paused on its first frame (a
// test steps it with liveStep).
app::ViewerOptions pausedLiveViewer(const std::string& source) {
  app::ViewerOptions o = roomViewer();
  o.start.params.supervoxels.method = core::SupervoxelParams::Method::Fast;
  app::SourceOptions so;
  so.pace = app::SequencePlayer::Pace::AsFastAsPossible;
  o.live = app::ViewerOptions::Live{source, so, "", true};
  return o;
}

core::Image offscreenApp(const std::filesystem::path& png) {
  app::ScreenshotOptions shot;
  shot.path = png.string();
  shot.frames = 3;
  shot.width = kAppWidth;
  shot.height = kAppHeight;
  app::ViewerOptions o = roomViewer();
  o.demo = true;  // as `arsurf` without an input opens
  EXPECT_EQ(app::runOffscreen(o, shot), 0);
  auto img = io::readPng(png);
  EXPECT_TRUE(img.ok());
  return img.ok() ? img.value() : core::Image{};
}

// The whole app as `arsurf --screenshot` draws it: no wall-clock value on it (ViewerOptions::stillClocks), so every
// pixel is deterministic and the 0.2 % budget is left for the GL driver's rounding.
TEST(AppGolden, FullAppOffscreenMatchesGolden) {
  const auto dir = scratchDir("app-golden");
  EXPECT_TRUE(matchesGolden(offscreenApp(dir / "app.png"), "app", "viewer_room"));
}

// Records frames first, first + step, … of the built-in room's camera walk (640×480) into `dir`, at 30 fps.
void recordWalk(const std::filesystem::path& dir, int frames, int step) {
  auto rec = io::SequenceRecorder::create(dir);
  ASSERT_TRUE(rec) << rec.error().message;
  for (int k = 0; k < frames; ++k) {
    auto s = scene::makeBuiltin("room?walk=" + std::to_string(k * step));
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_TRUE(rec->write(s->cloud, k / 30.0));
  }
}

// The viewer on a live stream, paused on its first frame (the built-in walk: the same frame every run): the Live
// panel, the stream's surfaces in their tracked colours; the rates, latency and stage times drawn as "-".
TEST(AppGolden, LiveStreamOffscreenMatchesGolden) {
  const auto dir = scratchDir("app-live-golden");
  app::ScreenshotOptions shot;
  shot.path = (dir / "app.png").string();
  shot.width = kAppWidth;
  shot.height = kAppHeight;
  app::ViewerOptions o = pausedLiveViewer("builtin:room");
  ASSERT_EQ(app::runOffscreen(o, shot), 0);
  auto img = io::readPng(dir / "app.png");
  ASSERT_TRUE(img.ok());
  EXPECT_TRUE(matchesGolden(img.value(), "app", "viewer_live"));
}

// The camera's true motion from frame `a` to frame `b` of the walk, from the ground truth's floor and walls (three
// independent planes: planeMotion recovers a rigid motion from them exactly).
segment::PlaneMotion trueMotion(int a, int b) {
  auto planes = [](int k) {
    std::vector<core::Surface> out;
    auto s = scene::makeBuiltin("room?noise=0&walk=" + std::to_string(k));
    EXPECT_TRUE(s);
    std::uint32_t key = 0;
    for (const char* name : {"floor", "wall-left", "wall-right"}) {
      ++key;
      for (const auto& g : s->surfaces)
        if (g.name == name) {
          core::Surface f;
          f.id = f.key = key;
          f.pointCount = 100000;
          f.plane << g.normal, g.d;
          out.push_back(f);
        }
    }
    return out;
  };
  auto m = segment::planeMotion(planes(a), planes(b));
  EXPECT_TRUE(m && m->fullRotation && m->fullTranslation);
  return m ? *m : segment::PlaneMotion{};
}

// A tower stood on the table and the enemies' path on the floor stay where they are in the room while the camera
// walks: checked against the camera's true motion, frame after frame of a recording played step by step.
TEST(AppLive, ModelsFollowTheirSurfacesAsTheCameraMoves) {
  const auto dir = scratchDir("app-live");
  constexpr int kFrames = 8, kStep = 3;  // walk frames 0, 3, … 21: 6 cm and 1.3° a step at most
  recordWalk(dir / "walk", kFrames, kStep);
  auto ctx = render::HeadlessContext::create(64, 64);
  ASSERT_TRUE(ctx.ok());
  app::ViewerOptions o = pausedLiveViewer((dir / "walk").string());
  app::Viewer v(o);
  ASSERT_TRUE(v.init(render::HeadlessContext::procLoader()).ok());
  ASSERT_TRUE(v.waitLive(1, 120.0));

  // The tower on the table, where the ground truth puts the table top's centre in the first frame.
  auto first = scene::makeBuiltin("room?walk=0");
  ASSERT_TRUE(first);
  Eigen::Vector3f tableCentre = Eigen::Vector3f::Zero();
  std::size_t n = 0;
  for (const auto& g : first->surfaces)
    if (g.name == "table-top")
      for (std::size_t i = 0; i < first->cloud.size(); ++i)
        if (first->cloud.labels[i] == g.label) tableCentre += first->cloud.positions[i], ++n;
  ASSERT_GT(n, 0u);
  tableCentre /= float(n);
  ASSERT_TRUE(v.placeModel("builtin:tower", tableCentre).ok());
  const app::Viewer::PlacedModel start = v.placedModels().at(0);
  // The enemies' spawn and goal on the floor (the points of AppNavigation's path, in the walk's first frame).
  const Eigen::Vector3f spawn0(0.88f, 0.578f, 2.03f), goal0(-0.89f, -0.015f, 3.10f);
  ASSERT_TRUE(v.setNavigation(spawn0, goal0).ok());
  ASSERT_TRUE(v.navigation().path.has_value());

  for (int k = 1; k < kFrames; ++k) {
    ASSERT_TRUE(v.liveStep());
    ASSERT_TRUE(v.waitLive(std::uint64_t(k + 1), 120.0));
    const app::Viewer::PlacedModel now = v.placedModels().at(0);
    EXPECT_EQ(now.surfaceKey, start.surfaceKey) << "frame " << k;
    ASSERT_NE(now.surface, 0u) << "the table is not in frame " << k;
    EXPECT_EQ(v.shown()->surfaces[now.surface - 1].key, start.surfaceKey);
    // Where the tower should be: its first position moved by the camera's true motion.
    const Eigen::Vector3f want = trueMotion(0, k * kStep).apply(start.placement.position);
    std::printf("frame %d: the tower is %.1f cm from where the room holds it (the camera moved %.1f cm)\n", k,
                100.0 * double((now.placement.position - want).norm()),
                100.0 * double((want - start.placement.position).norm()));
    EXPECT_LT((now.placement.position - want).norm(), 0.02f) << "frame " << k;
    // The spawn and goal move with the room too, and the path is planned again on this frame's floor: it starts
    // at the spawn's node (within a 5 cm voxel's diagonal of the spawn).
    const auto nav = v.navigation();
    ASSERT_TRUE(nav.spawnAt && nav.goalAt && nav.map && nav.path) << "frame " << k;
    const segment::PlaneMotion truth = trueMotion(0, k * kStep);
    EXPECT_LT((*nav.spawnAt - truth.apply(spawn0)).norm(), 0.02f) << "frame " << k;
    EXPECT_LT((*nav.goalAt - truth.apply(goal0)).norm(), 0.02f) << "frame " << k;
    const Eigen::Vector3f pathStart = nav.mapToCurrent * nav.map->graph.position[nav.path->nodes.front()];
    EXPECT_LT((pathStart - *nav.spawnAt).norm(), 0.09f) << "frame " << k;
  }
}

// A tower stood on the smaller of two box tops that a board then joins into one surface: while the joined surface
// holds the smaller top's place, its track is kept (it may come back); once it retires, the tracker says which
// surface subsumed it (ARCore's subsumption) and the tower moves to that surface, where it stood (a still camera).
TEST(AppLive, AModelOnASurfaceAnotherAbsorbsMovesToIt) {
  const auto dir = scratchDir("app-live-subsumed");
  auto twins = scene::makeBuiltin("twins");
  ASSERT_TRUE(twins) << twins.error().message;
  constexpr int kApart = 2, kJoined = 8;  // the smaller top's track retires after 5 frames missed
  {
    auto rec = io::SequenceRecorder::create(dir / "board");
    ASSERT_TRUE(rec) << rec.error().message;
    const std::optional<core::Cloud> joined = twinsWithABoard(twins.value());
    ASSERT_TRUE(joined);
    for (int k = 0; k < kApart + kJoined; ++k) ASSERT_TRUE(rec->write(k < kApart ? twins->cloud : *joined, k / 30.0));
  }
  auto ctx = render::HeadlessContext::create(64, 64);
  ASSERT_TRUE(ctx.ok());
  app::ViewerOptions o = pausedLiveViewer((dir / "board").string());
  app::Viewer v(o);
  ASSERT_TRUE(v.init(render::HeadlessContext::procLoader()).ok());
  ASSERT_TRUE(v.waitLive(1, 120.0));

  // The two tops as detected: the surfaces most of each top's points have.
  const auto surfaceOf = [&](const core::Segmentation& seg, const core::Cloud& cloud, const char* name) {
    std::map<std::uint32_t, std::size_t> votes;
    for (const auto& g : twins->surfaces)
      if (g.name == name)
        for (std::size_t i = 0; i < cloud.size(); ++i)
          if (cloud.labels[i] == g.label && seg.labels[i] != 0) ++votes[seg.labels[i]];
    std::pair<std::uint32_t, std::size_t> best{0, 0};
    for (const auto& kv : votes)
      if (kv.second > best.second) best = kv;
    return best.first;
  };
  const auto first = v.shown();
  const std::uint32_t top1 = surfaceOf(*first, twins->cloud, "box1-top");
  const std::uint32_t top2 = surfaceOf(*first, twins->cloud, "box2-top");
  ASSERT_TRUE(top1 != 0 && top2 != 0 && top1 != top2) << "the tops are two surfaces before the board";
  const core::Surface& small =
      first->surfaces[(first->surfaces[top1 - 1].pointCount < first->surfaces[top2 - 1].pointCount ? top1 : top2) - 1];
  const core::Surface& large = first->surfaces[(small.id == top1 ? top2 : top1) - 1];
  ASSERT_TRUE(v.placeModel("builtin:tower", small.centroid).ok());
  const app::Viewer::PlacedModel start = v.placedModels().at(0);
  ASSERT_EQ(start.surfaceKey, small.key);

  for (int k = 1; k < kApart + kJoined; ++k) {
    ASSERT_TRUE(v.liveStep());
    ASSERT_TRUE(v.waitLive(std::uint64_t(k + 1), 120.0));
    const app::Viewer::PlacedModel now = v.placedModels().at(0);
    EXPECT_LT((now.placement.position - start.placement.position).norm(), 0.02f) << "frame " << k;
    if (k < kApart) {
      EXPECT_EQ(now.surfaceKey, small.key) << "frame " << k;
      continue;
    }
    const auto seg = v.shown();
    const std::uint32_t joined = surfaceOf(*seg, twins->cloud, "box1-top");
    ASSERT_NE(joined, 0u) << "frame " << k;
    ASSERT_EQ(joined, surfaceOf(*seg, twins->cloud, "box2-top")) << "frame " << k << ": the board joins the tops";
    EXPECT_EQ(seg->surfaces[joined - 1].key, large.key) << "frame " << k << ": the larger top's track goes on";
    if (now.surfaceKey == small.key) {
      EXPECT_EQ(now.surface, 0u) << "frame " << k << ": its surface is not in this frame";
      continue;
    }
    std::printf("frame %d: the tower moved to the surface that subsumed its own\n", k);
    EXPECT_GE(k, kApart + 5) << "not before the smaller track retires";
    EXPECT_EQ(now.surfaceKey, large.key) << "frame " << k;
    EXPECT_EQ(now.surface, joined) << "frame " << k;
  }
  const app::Viewer::PlacedModel last = v.placedModels().at(0);
  EXPECT_EQ(last.surfaceKey, large.key) << "the tower follows the surface that absorbed its own";
  EXPECT_GT(std::abs(last.placement.normal.dot(small.normal)), std::cos(3.0f * 3.14159265f / 180.0f));
}

// Run by ctest under xvfb-run: the real executable opens a GLFW window on the built-in room, draws three frames,
// saves the window and exits 0 — and the window shows what the off-screen app shows.
TEST(AppWindow, OpensTheRoomShowsItsSurfacesAndExitsCleanly) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this under xvfb-run)";
  const auto dir = scratchDir("app-window");
  const auto png = dir / "window.png";
  const std::string cmd = std::string("'") + ARSURF_CLI_PATH + "' --screenshot '" + png.string() +
                          "' --frames 3 --width " + std::to_string(kAppWidth) + " --height " +
                          std::to_string(kAppHeight) + " > '" + (dir / "log.txt").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "see " << (dir / "log.txt");
  auto shown = io::readPng(png);
  ASSERT_TRUE(shown.ok()) << shown.error().message;
  const core::Image offscreen = offscreenApp(dir / "offscreen.png");
  const ImageDiff d = compareImages(shown.value(), offscreen, GoldenTolerance{}.channel);
  ASSERT_FALSE(d.sizeMismatch);
  std::printf("window vs off-screen app: %zu of %zu pixels differ (largest %d)\n", d.failing, d.total, d.maxDelta);
  EXPECT_LE(d.share(), GoldenTolerance{}.failingShare);
}

// The viewer's edits, undo/redo and re-detection wired together, through the same calls its buttons make (a real
// renderer off screen; the detector is VCCS as in the app, on a 320×240 room to keep it quick).
TEST(AppEditing, EditsUndoAndNewParametersWorkTogether) {
  auto ctx = render::HeadlessContext::create(64, 64);
  ASSERT_TRUE(ctx.ok());
  app::ViewerOptions o = roomViewer();
  o.start.input = "builtin:room?width=320&height=240";
  app::Viewer v(o);
  ASSERT_TRUE(v.init(render::HeadlessContext::procLoader()).ok());
  ASSERT_TRUE(v.settle(120.0));
  const auto base = v.shown();
  ASSERT_NE(base, nullptr);
  const std::size_t n = base->surfaces.size();
  ASSERT_GE(n, 4u);
  using Op = segment::Edit::Op;

  ASSERT_TRUE(v.edit({Op::Merge, {2, 3}, {}, {}}).ok());
  EXPECT_EQ(v.shown()->surfaces.size(), n - 1);
  ASSERT_TRUE(v.edit({Op::Delete, {1}, {}, {}}).ok());
  EXPECT_EQ(v.shown()->surfaces.size(), n - 2);
  EXPECT_FALSE(v.edit({Op::Delete, {99}, {}, {}}).ok()) << "an edit that does not apply is refused";
  EXPECT_EQ(v.shown()->surfaces.size(), n - 2) << "and changes nothing";

  ASSERT_TRUE(v.undo());
  EXPECT_EQ(v.shown()->surfaces.size(), n - 1);
  ASSERT_TRUE(v.undo());
  EXPECT_EQ(v.shown(), base) << "undoing every edit shows the detection itself";
  ASSERT_TRUE(v.redo());
  EXPECT_EQ(v.shown()->surfaces.size(), n - 1);

  // New parameters: a detection that re-runs growing and later stages only, without the edits.
  core::DetectParams p;
  p.growing.mu = 0.5f;
  ASSERT_TRUE(v.setParams(p).ok());
  ASSERT_TRUE(v.settle(120.0));
  EXPECT_EQ(v.runCounts(), (segment::Pipeline::RunCounts{1, 2, 2, 2}));
  // Undo: back to μ = 0.2 with the merge, re-detected (growing again, supervoxels still once).
  ASSERT_TRUE(v.undo());
  ASSERT_TRUE(v.settle(120.0));
  EXPECT_EQ(v.runCounts(), (segment::Pipeline::RunCounts{1, 3, 3, 3}));
  EXPECT_EQ(v.shown()->surfaces.size(), n - 1);
}

// The viewer's navigation through the calls its panel makes, on the full-size room: a path from the spawn to the
// goal; a tower put on it makes D* Lite re-plan around it; removing the tower brings the first path back; a tower on
// the goal leaves no path; a spawn in the air is refused.
TEST(AppNavigation, TowersMakeTheEnemiesPathReplanAndBlockingTheGoalLeavesNone) {
  auto ctx = render::HeadlessContext::create(64, 64);
  ASSERT_TRUE(ctx.ok());
  app::Viewer v(roomViewer());
  ASSERT_TRUE(v.init(render::HeadlessContext::procLoader()).ok());
  ASSERT_TRUE(v.settle(120.0));
  const Eigen::Vector3f spawn(0.88f, 0.578f, 2.03f), goal(-0.89f, -0.015f, 3.10f);
  ASSERT_TRUE(v.setNavigation(spawn, goal).ok());
  const auto open = v.navigation();
  ASSERT_NE(open.map, nullptr);
  ASSERT_TRUE(open.path.has_value());
  const nav::Path first = *open.path;

  const Eigen::Vector3f towerAt = open.map->graph.position[first.nodes[first.nodes.size() / 3]];
  ASSERT_TRUE(v.placeModel("builtin:tower", towerAt).ok());
  const auto around = v.navigation();
  ASSERT_TRUE(around.path.has_value());
  EXPECT_EQ(around.replans, 1u) << "one D* Lite re-plan";
  EXPECT_GT(around.path->lengthM, first.lengthM);
  const Eigen::Vector3f up = around.map->up.direction;
  for (std::uint32_t n : around.path->nodes) {  // the built-in tower is 0.17 m across: 0.085 + the walker's 0.10
    const Eigen::Vector3f d = around.map->graph.position[n] - towerAt;
    EXPECT_GE((d - d.dot(up) * up).norm(), 0.085f + 0.10f - 0.03f) << "clear of the tower (3 cm: its fitted base)";
  }

  ASSERT_TRUE(v.removeModel(0));
  const auto back = v.navigation();
  ASSERT_TRUE(back.path.has_value());
  EXPECT_NEAR(back.path->cost, first.cost, 1e-6 * first.cost) << "the first path, once the tower is gone";

  ASSERT_TRUE(v.placeModel("builtin:tower", goal).ok());
  EXPECT_FALSE(v.navigation().path.has_value()) << "a tower on the goal: no path";
  EXPECT_FALSE(v.setNavigation(Eigen::Vector3f(0.0f, -2.0f, 2.0f), goal).ok()) << "a spawn in the air is refused";
}

// --- Reliability: the viewer never hangs, and bad input leaves the scene as it was ---------------------------------

// A 2560×1920 room: 4.9 M points. Here its ray casting ("loading") takes about 2.5 s and PCL's VCCS 2.6 s more,
// and neither can be interrupted: one call each.
constexpr const char* kHugeRoom = "builtin:room?width=2560&height=1920";
constexpr const char* kSmallRoom = "builtin:room?width=160&height=120";

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Polls the status line until the worker reports `stage` (false after `timeout` seconds).
bool waitStage(const app::Viewer& v, const std::string& stage, double timeout) {
  const auto t0 = Clock::now();
  while (v.work().stage != stage)
    if (secondsSince(t0) > timeout) return false;
    else std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return true;
}

// The viewer on a small room, its first detection shown: where each reliability test starts.
class AppReliability : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx_.ok());
    app::ViewerOptions o = roomViewer();
    o.start.input = kSmallRoom;
    v = std::make_unique<app::Viewer>(o);
    ASSERT_TRUE(v->init(render::HeadlessContext::procLoader()).ok());
    ASSERT_TRUE(v->settle(120.0));
    before = v->shown();
    ASSERT_NE(before, nullptr);
  }
  // Destroys the viewer, as closing the window does, and says how long that took.
  double closeViewer(const char* during) {
    const auto t0 = Clock::now();
    v.reset();
    const double seconds = secondsSince(t0);
    std::printf("closing the viewer during %s took %.3f s\n", during, seconds);
    return seconds;
  }
  decltype(render::HeadlessContext::create(64, 64)) ctx_ = render::HeadlessContext::create(64, 64);
  std::unique_ptr<app::Viewer> v;  // after the context: it goes first
  std::shared_ptr<const core::Segmentation> before;
};

// Cancel while a huge cloud loads, and again inside VCCS: each time the status line is idle and says so at once,
// while the abandoned job is still running (so the answer did not wait for it), and the scene shown is the one
// from before. Then the viewer is destroyed (the window closed) while VCCS still runs, and that does not wait either.
TEST_F(AppReliability, CancellingAHugeCloudAnswersAtOnceAndClosingDoesNotWait) {

  for (const std::string stage : {"loading", "supervoxels"}) {
    v->open(kHugeRoom);  // the second time it waits for the abandoned load, then takes over its cloud
    ASSERT_TRUE(waitStage(*v, stage, 300.0)) << stage;
    v->cancel();
    const app::DetectionWorker::Status now = v->work();
    EXPECT_FALSE(now.busy) << stage;
    EXPECT_EQ(now.jobs, 1) << stage << ": the abandoned job is still running, and the answer did not wait for it";
    ASSERT_TRUE(v->settle(0.0)) << stage;
    EXPECT_EQ(v->message(), "cancelled; the previous scene stays") << stage;
    EXPECT_EQ(v->shown(), before) << stage;
    EXPECT_EQ(v->shownInput(), kSmallRoom) << stage;
  }
  ASSERT_EQ(v->work().jobs, 1) << "VCCS on the huge room still runs";
  EXPECT_LT(closeViewer("VCCS on 4.9 M points"), 1.0) << "VCCS alone takes seconds on this cloud: the viewer must not wait for it";
}

// Closing the viewer while a live stream is inside a frame it cannot leave (the huge room's walk: each frame is
// ray cast for about 1 s in one call, then detected) does not wait for that frame either. Joining the session's
// threads, as the viewer did, took 0.9 s here; closing now takes about a millisecond.
TEST_F(AppReliability, ClosingDuringAHugeLiveFrameDoesNotWait) {
  app::SourceOptions so;
  so.pace = app::SequencePlayer::Pace::AsFastAsPossible;
  ASSERT_TRUE(v->openLive(app::ViewerOptions::Live{kHugeRoom, so, "", false}).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto stats = v->liveStats();
  ASSERT_TRUE(stats.has_value());
  ASSERT_EQ(stats->processed, 0u) << "the first frame is still being made";
  EXPECT_LT(closeViewer("a 4.9 M point live frame"), 0.25) << "the frame takes about a second: the viewer must not wait for it";
}

// Every file of the bad-input corpus opened in the viewer: a message naming the file and what is wrong with it
// (the word after "--" in its name), and the scene shown stays. The glTF files are AR models: placing one is
// refused the same way and places nothing.
TEST_F(AppReliability, EveryBadInputOfTheCorpusIsAMessageAndTheSceneStays) {
  const Eigen::Vector3f onTheFloor = before->surfaces.at(0).centroid;
  std::map<std::string, int> cases;
  for (const auto& c : corpusCases(ARSURF_CORPUS_DIR)) {
    if (c.accepted) continue;  // the command-line test reads those; here only refusals are the viewer's concern
    SCOPED_TRACE(c.input.string());
    ++cases[c.kind];
    if (c.kind == "gltf") {
      const core::Status st = v->placeModel(c.input.string(), onTheFloor);
      ASSERT_FALSE(st.ok());
      EXPECT_TRUE(saysWord(st.error().message, c)) << st.error().message;
      EXPECT_TRUE(v->placedModels().empty());
      continue;
    }
    v->open(c.input.string());
    ASSERT_TRUE(v->settle(120.0));
    const std::string m = v->message();
    EXPECT_NE(m.find(c.input.filename().string()), std::string::npos) << m;
    const std::string twice = c.input.string() + ": " + c.input.string();
    EXPECT_NE(m.rfind(twice, 0), 0u) << "the file is named once: " << m;
    EXPECT_TRUE(saysWord(m, c)) << m;
    EXPECT_EQ(v->shown(), before);
    EXPECT_EQ(v->shownInput(), kSmallRoom);
  }
  EXPECT_GE(cases["pcd"], 20);
  EXPECT_GE(cases["ply"], 16);
  EXPECT_GE(cases["depth"], 10);
  EXPECT_GE(cases["gltf"], 15);
}

// Parameters out of range, typed into the panel (a slider takes any number after Ctrl+click) or set by a script:
// refused with a message naming the parameter and its range (core::validate's, the same as the command line's),
// nothing re-detected and the scene kept.
TEST_F(AppReliability, ParametersOutOfRangeAreRefusedNamingTheirRange) {
  const auto runs = v->runCounts();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    const char* what;
    void (*set)(core::DetectParams&, float);
    float value;
    const char* says;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"mu below 0", [](core::DetectParams& p, float x) { p.growing.mu = x; }, -0.1f, "mu must be in [0, 1]"},
           {"mu above 1", [](core::DetectParams& p, float x) { p.growing.mu = x; }, 1.5f, "mu must be in [0, 1]"},
           {"mu NaN", [](core::DetectParams& p, float x) { p.growing.mu = x; }, nan, "mu must be in [0, 1]"},
           {"voxel 0", [](core::DetectParams& p, float x) { p.supervoxels.voxelResolution = x; }, 0.0f,
            "voxel resolution must be in [0.0001, 10] m"},
           {"voxel negative", [](core::DetectParams& p, float x) { p.supervoxels.voxelResolution = x; }, -0.01f,
            "voxel resolution must be in [0.0001, 10] m"},
           {"seed resolution NaN", [](core::DetectParams& p, float x) { p.supervoxels.seedResolution = x; }, nan,
            "seed resolution must be in [0.0001, 100] m"},
           {"angle infinite", [](core::DetectParams& p, float x) { p.growing.angleDeg = x; },
            std::numeric_limits<float>::infinity(), "angle must be in [0, 90] degrees"},
       }) {
    core::DetectParams p;
    c.set(p, c.value);
    const core::Status st = v->setParams(p);
    ASSERT_FALSE(st.ok()) << c.what;
    EXPECT_NE(st.error().message.find(c.says), std::string::npos) << c.what << ": " << st.error().message;
    EXPECT_EQ(v->message(), st.error().message) << c.what;
    EXPECT_FALSE(v->work().busy) << c.what << ": nothing is asked of the worker";
    ASSERT_TRUE(v->settle(60.0));
    EXPECT_EQ(v->shown(), before) << c.what;
    EXPECT_EQ(v->runCounts(), runs) << c.what;
  }
}

// The real executable, started on `input` with its config folder under `dir` (XDG_CONFIG_HOME) and its output in
// dir/log.txt, as a desktop session starts it.
pid_t startViewer(const std::filesystem::path& dir, const char* input) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
    const std::string log = (dir / "log.txt").string();
    if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) _exit(127);
    execl(ARSURF_CLI_PATH, ARSURF_CLI_PATH, input, static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Sends SIGTERM (as a closing session does; Ctrl-C does the same) and returns the seconds until the process exited;
// `status` is its wait status, `done` whether it exited before `limit` seconds (else it is killed).
double terminateViewer(pid_t pid, double limit, int& status, bool& done) {
  EXPECT_EQ(kill(pid, SIGTERM), 0);
  const auto t0 = Clock::now();
  pid_t waited = 0;
  while ((waited = waitpid(pid, &status, WNOHANG)) == 0 && secondsSince(t0) < limit)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (waited == 0) kill(pid, SIGKILL), waitpid(pid, &status, 0);
  done = waited == pid;
  const double exiting = secondsSince(t0);
  std::printf("the viewer exited %.3f s after SIGTERM\n", exiting);
  return exiting;
}

// Run under xvfb-run: the real executable opening the huge room gets SIGTERM while it loads, and exits 0 at once,
// its layout saved, without waiting for the load and VCCS.
TEST(AppWindow, ClosingDuringAHugeDetectionExitsAtOnce) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this under xvfb-run)";
  const auto dir = scratchDir("app-window-close");
  const pid_t pid = startViewer(dir, kHugeRoom);
  ASSERT_GE(pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the window is up; the room is being ray cast
  int status = 0;
  bool done = false;
  const double exiting = terminateViewer(pid, 60.0, status, done);
  ASSERT_TRUE(done) << "still running a minute after SIGTERM";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "see " << (dir / "log.txt");
  EXPECT_LT(exiting, 2.0) << "loading and VCCS take 5 s on this cloud: the viewer must not wait for them";
  EXPECT_TRUE(std::filesystem::exists(dir / "arsurf" / "imgui.ini")) << "the layout is saved as on a normal close";
}

// The viewer's own files in its config folder are inputs too. A recent-files list and a layout that are FIFOs
// (opening one for reading waits for a writer for ever, which kept the window from opening and SIGTERM from
// closing it) are passed over: the window opens, and SIGTERM closes it at once; the FIFOs stay FIFOs.
TEST(AppWindow, ConfigFilesThatAreFifosHangNeitherTheWindowNorItsClosing) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this under xvfb-run)";
  const auto dir = scratchDir("app-window-fifo");
  std::filesystem::create_directories(dir / "arsurf");
  for (const char* f : {"recent.txt", "imgui.ini"}) ASSERT_EQ(mkfifo((dir / "arsurf" / f).c_str(), 0600), 0) << f;
  const pid_t pid = startViewer(dir, kSmallRoom);
  ASSERT_GE(pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the viewer stopped on its own; see " << (dir / "log.txt");
  bool done = false;
  const double exiting = terminateViewer(pid, 30.0, status, done);
  ASSERT_TRUE(done) << "still running 30 s after SIGTERM";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "see " << (dir / "log.txt");
  EXPECT_LT(exiting, 2.0);
  for (const char* f : {"recent.txt", "imgui.ini"}) EXPECT_TRUE(std::filesystem::is_fifo(dir / "arsurf" / f)) << f;
}

}  // namespace
}  // namespace arsurf::test
