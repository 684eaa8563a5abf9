// Live streams without a window: a recording played through with every frame processed, the newest frame winning
// over a slow detector, broken frames skipped with a message, the player's controls, and devices (a fake one, and
// the "no device" answer).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "../segment/tile_builder.h"
#include "arsurf/scene/builtin.h"
#include "arsurf_test/data.h"
#include "live/live_session.h"

namespace arsurf::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The small room, frame k of its walk: 160 × 120 keeps each detection to milliseconds.
core::Cloud walkFrame(int k) {
  auto s = scene::makeBuiltin("room?width=160&height=120&walk=" + std::to_string(k));
  EXPECT_TRUE(s) << s.error().message;
  return s ? std::move(s->cloud) : core::Cloud{};
}

// Records frames 0..n-1 of the walk into `dir` at 30 fps.
void record(const fs::path& dir, int n) {
  auto rec = io::SequenceRecorder::create(dir);
  ASSERT_TRUE(rec) << rec.error().message;
  for (int k = 0; k < n; ++k) ASSERT_TRUE(rec->write(walkFrame(k), k / 30.0));
}

// The same points, missing ones included.
void expectSamePoints(const core::Cloud& a, const core::Cloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.isValid(i), b.isValid(i)) << i;
    if (a.isValid(i)) {
      ASSERT_EQ(a.positions[i], b.positions[i]) << i;
    }
  }
}

std::unique_ptr<FrameSource> play(const fs::path& dir, SequencePlayer::Pace pace) {
  auto seq = io::openSequence(dir);
  EXPECT_TRUE(seq) << seq.error().message;
  return std::make_unique<SequencePlayer>(std::move(seq.value()), pace, false);
}

LiveOptions tiles() {
  LiveOptions o;
  o.builder = [] { return std::make_unique<segment::testing::TileBuilder>(8); };
  return o;
}

TEST(Live, ARecordingPlayedAsFastAsPossibleHasEveryFrameProcessedInOrder) {
  const auto dir = test::scratchDir("live_all");
  record(dir, 10);
  std::vector<std::size_t> seen;
  LiveOptions o = tiles();
  o.onFrame = [&](const LiveFrame& f) { seen.push_back(f.frame.index); };
  auto s = LiveSession::start(play(dir, SequencePlayer::Pace::AsFastAsPossible), o);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_TRUE(s.value()->waitEnded(60.0));
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  const LiveStats st = s.value()->stats();
  EXPECT_EQ(st.received, 10u);
  EXPECT_EQ(st.processed, 10u);
  EXPECT_EQ(st.dropped, 0u);
  EXPECT_TRUE(st.ended);
  EXPECT_EQ(st.endMessage, "");  // the end of the recording, not a failure
}

// "<prefix><k>", appended piece by piece (GCC 12 warns, wrongly, on "b" + std::to_string(k)).
std::string numbered(const char* prefix, int k) {
  std::string s = prefix;
  s += std::to_string(k);
  return s;
}

// Tiles held at a gate until it opens: a detector slower than the source. `entered` is set once it holds a frame.
struct Gate {
  std::atomic<bool> open{false}, entered{false};
};
class Gated final : public segment::SupervoxelBuilder {
 public:
  explicit Gated(std::shared_ptr<Gate> gate) : gate_(std::move(gate)) {}
  std::string_view name() const override { return "gated tiles"; }
  core::Result<segment::SupervoxelGraph> build(const core::Cloud& c, const core::SupervoxelParams& p,
                                               const core::Progress& progress) const override {
    gate_->entered = true;
    while (!gate_->open.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return tiles_.build(c, p, progress);
  }

 private:
  std::shared_ptr<Gate> gate_;
  segment::testing::TileBuilder tiles_{8};
};

// A source that gives frame 0, then — once the detector holds it — `n` − 1 more at once, as fast as next() is
// called (a camera far faster than the detector).
class Burst final : public FrameSource {
 public:
  Burst(int n, std::shared_ptr<Gate> gate)
      : n_(n), gate_(std::move(gate)), frame_(std::make_shared<const core::Cloud>(walkFrame(0))) {}
  std::string describe() const override { return "burst"; }
  SourceEvent next() override {
    SourceEvent e;
    if (k_ >= n_) return e;
    while (k_ == 1 && !gate_->entered.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    e.kind = SourceEvent::Kind::Frame;
    e.frame.cloud = frame_;
    e.frame.index = std::size_t(k_);
    e.frame.name = numbered("b", k_);
    ++k_;
    return e;
  }
  void stop() override {}
  double frameRate() const override { return 1000.0; }

 private:
  int n_, k_ = 0;
  std::shared_ptr<Gate> gate_;
  std::shared_ptr<const core::Cloud> frame_;
};

TEST(Live, TheNewestFrameWinsOverASlowDetectorAndNothingQueues) {
  auto gate = std::make_shared<Gate>();
  std::vector<std::size_t> seen;
  LiveOptions o;
  o.builder = [gate] { return std::make_unique<Gated>(gate); };
  o.onFrame = [&](const LiveFrame& f) { seen.push_back(f.frame.index); };
  auto s = LiveSession::start(std::make_unique<Burst>(50, gate), o);
  ASSERT_TRUE(s);
  // The detector holds frame 0 at the gate while the other 49 arrive; each replaces the one waiting.
  const auto t0 = Clock::now();
  while (s.value()->stats().received < 50 && Clock::now() - t0 < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  gate->open = true;
  ASSERT_TRUE(s.value()->waitEnded(60.0));
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 49}));  // the first, then the newest
  const LiveStats st = s.value()->stats();
  EXPECT_EQ(st.received, 50u);
  EXPECT_EQ(st.processed, 2u);
  EXPECT_EQ(st.dropped, 48u);
}

TEST(Live, ABrokenFrameIsSkippedWithAMessageNamingItAndTheStreamGoesOn) {
  const auto dir = test::scratchDir("live_broken");
  record(dir, 4);
  // Truncate the third frame (in name order) as a recording cut off mid-write would be.
  std::vector<fs::path> frames;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".pcd") frames.push_back(e.path());
  std::sort(frames.begin(), frames.end());
  ASSERT_EQ(frames.size(), 4u);
  fs::resize_file(frames[2], fs::file_size(frames[2]) / 2);

  std::vector<std::size_t> seen;
  std::vector<std::string> skipped;
  LiveOptions o = tiles();
  o.onFrame = [&](const LiveFrame& f) { seen.push_back(f.frame.index); };
  o.onSkipped = [&](const std::string& m) { skipped.push_back(m); };
  auto s = LiveSession::start(play(dir, SequencePlayer::Pace::AsFastAsPossible), o);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s.value()->waitEnded(60.0));
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 3}));
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find(frames[2].filename().string()), std::string::npos) << skipped[0];
  EXPECT_EQ(s.value()->stats().skipped, 1u);
}

TEST(Live, RecordingWritesEveryFrameTheSourceGaveAsAPlayableSequence) {
  const auto dir = test::scratchDir("live_record");
  record(dir / "in", 5);
  LiveOptions o = tiles();
  o.record = dir / "out";
  auto s = LiveSession::start(play(dir / "in", SequencePlayer::Pace::AsFastAsPossible), o);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s.value()->waitEnded(60.0));
  auto again = io::openSequence(dir / "out");
  ASSERT_TRUE(again) << again.error().message;
  ASSERT_EQ(again->size(), 5u);
  EXPECT_NEAR(again->frame(4).time, 4 / 30.0, 2e-6);  // the recording's own times
  auto c = again->load(4);
  ASSERT_TRUE(c);
  const core::Cloud want = walkFrame(4);
  ASSERT_EQ(c->size(), want.size());
  expectSamePoints(*c, want);
  // Recording into a folder that already holds frames is refused before anything starts.
  auto refused = LiveSession::start(play(dir / "in", SequencePlayer::Pace::AsFastAsPossible), o);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("already holds frames"), std::string::npos) << refused.error().message;
}

// Waits until `s` has processed `n` frames (false after 30 s).
bool waitProcessed(LiveSession& s, std::uint64_t n) {
  const auto t0 = Clock::now();
  while (s.stats().processed < n)
    if (Clock::now() - t0 > std::chrono::seconds(30)) return false;
    else std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return true;
}

TEST(Live, RecordingCanStartAndStopWhileTheStreamRuns) {
  const auto dir = test::scratchDir("live_record_mid");
  record(dir / "in", 6);
  auto seq = io::openSequence(dir / "in");
  ASSERT_TRUE(seq);
  auto player = std::make_unique<SequencePlayer>(std::move(seq.value()), SequencePlayer::Pace::AsFastAsPossible, false);
  SequencePlayer* p = player.get();
  p->pause();
  p->seek(0);
  auto s = LiveSession::start(std::move(player), tiles());
  ASSERT_TRUE(s);
  ASSERT_TRUE(waitProcessed(*s.value(), 1));
  p->step();
  ASSERT_TRUE(waitProcessed(*s.value(), 2));  // frames 0 and 1 shown, not recorded
  ASSERT_TRUE(s.value()->startRecording(dir / "rec"));
  EXPECT_EQ(s.value()->recording(), dir / "rec");
  for (std::uint64_t k = 3; k <= 5; ++k) {
    p->step();
    ASSERT_TRUE(waitProcessed(*s.value(), k));  // frames 2, 3, 4 recorded
  }
  s.value()->stopRecording();
  EXPECT_FALSE(s.value()->recording().has_value());
  p->step();
  ASSERT_TRUE(waitProcessed(*s.value(), 6));
  auto rec = io::openSequence(dir / "rec");
  ASSERT_TRUE(rec) << rec.error().message;
  ASSERT_EQ(rec->size(), 3u);
  EXPECT_NEAR(rec->frame(0).time, 0.0, 1e-9);  // the recording's own clock starts at its first frame
  EXPECT_NEAR(rec->frame(2).time, 2 / 30.0, 2e-6);
  auto c = rec->load(0);
  ASSERT_TRUE(c);
  expectSamePoints(*c, walkFrame(2));
}

// A sequence of n untimed frames at `fps` whose loads are counted.
io::Sequence counted(int n, double fps, std::shared_ptr<std::atomic<int>> loads) {
  std::vector<io::Sequence::Frame> frames;
  for (int k = 0; k < n; ++k) frames.push_back({numbered("f", k), k / fps});
  return io::Sequence("counted", frames, [loads](std::size_t) -> core::Result<core::Cloud> {
    ++*loads;
    core::Cloud c;
    c.width = 1;
    c.positions.emplace_back(0.0f, 0.0f, 1.0f);
    return c;
  }, false, fps);
}

TEST(SequencePlayer, PauseStepSeekAndLoop) {
  auto loads = std::make_shared<std::atomic<int>>(0);
  SequencePlayer p(counted(5, 30.0, loads), SequencePlayer::Pace::AsFastAsPossible, false);
  EXPECT_EQ(p.next().frame.index, 0u);
  p.pause();
  auto pending = std::async(std::launch::async, [&] { return p.next(); });
  EXPECT_EQ(pending.wait_for(std::chrono::milliseconds(100)), std::future_status::timeout);  // paused: it waits
  p.step();
  EXPECT_EQ(pending.get().frame.index, 1u);  // one step, one frame
  p.seek(4);  // paused: the frame sought is shown
  EXPECT_EQ(p.next().frame.index, 4u);
  EXPECT_EQ(p.state().position, 5u);
  p.play();
  EXPECT_EQ(p.next().kind, SourceEvent::Kind::End);  // the end, without loop
  p.setLoop(true);
  EXPECT_EQ(p.next().frame.index, 0u);  // looped
  // stop() ends a blocked next() at once.
  p.pause();
  auto blocked = std::async(std::launch::async, [&] { return p.next(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  p.stop();
  ASSERT_EQ(blocked.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  EXPECT_EQ(blocked.get().kind, SourceEvent::Kind::End);
}

TEST(SequencePlayer, RealTimePlaysAtTheRecordingsOwnPace) {
  // 6 frames recorded at 20 fps span 5 × 50 ms: played in real time they cannot all come out sooner.
  auto loads = std::make_shared<std::atomic<int>>(0);
  SequencePlayer p(counted(6, 20.0, loads), SequencePlayer::Pace::RealTime, false);
  const auto t0 = Clock::now();
  for (int k = 0; k < 6; ++k) ASSERT_EQ(p.next().frame.index, std::size_t(k));
  EXPECT_GE(Clock::now() - t0, std::chrono::milliseconds(249));
  EXPECT_EQ(loads->load(), 6);  // each frame loaded once
}

// A device that streams frames from its own thread until stopped.
class FakeDevice final : public io::Device {
 public:
  std::string name() const override { return "fake"; }
  core::Status start(std::function<void(core::Cloud)> onFrame) override {
    thread_ = std::thread([this, onFrame] {
      while (!stop_) {
        onFrame(walkFrame(0));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
    return {};
  }
  void stop() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(LiveDevice, ADeviceStreamsIntoTheSessionUntilStopped) {
  auto src = DeviceSource::open(std::make_unique<FakeDevice>());
  ASSERT_TRUE(src);
  auto s = LiveSession::start(std::move(src.value()), tiles());
  ASSERT_TRUE(s);
  const auto t0 = Clock::now();
  while (s.value()->stats().processed < 3 && Clock::now() - t0 < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_GE(s.value()->stats().processed, 3u);
  s.value()->stop();  // returns: the device and both threads are stopped
  const auto n = s.value()->stats().processed;
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(s.value()->stats().processed, n);
}

TEST(LiveDevice, NoDeviceConnectedSaysSoAtOnce) {
  const auto t0 = Clock::now();
  auto src = openSource("openni2", {});
  if (src) GTEST_SKIP() << "an OpenNI2 device is connected to this machine";
  EXPECT_NE(src.error().message.find("no device found"), std::string::npos) << src.error().message;
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(10));  // an answer, not a hang
}

TEST(LiveSource, BuiltinScenesPlayTheirWalkAndBadSpecsAreRefused) {
  auto walk = builtinWalk("builtin:room?width=160&height=120", 30.0);
  ASSERT_TRUE(walk) << walk.error().message;
  EXPECT_EQ(walk->size(), 120u);
  auto f = walk->load(30);
  ASSERT_TRUE(f);
  expectSamePoints(*f, walkFrame(30));
  auto typo = builtinWalk("builtin:room?widht=160", 30.0);
  ASSERT_FALSE(typo);
  EXPECT_NE(typo.error().message.find("widht"), std::string::npos) << typo.error().message;
  EXPECT_FALSE(builtinWalk("builtin:room?walk=3", 30.0));
  auto folder = openSource("/nonexistent/take", {});
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("no such folder"), std::string::npos) << folder.error().message;
}

}  // namespace
}  // namespace arsurf::app
