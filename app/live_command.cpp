// `arsurf live`: a sequence, a built-in walk or a device detected frame after frame — headless here, or in the
// viewer — with the rates, the latency and (as JSON) every frame's tracked surface ids.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "arsurf/io/outputs.h"
#include "arsurf/io/surfaces_json.h"
#include "cli/command_line.h"
#include "commands.h"
#include "live/live_session.h"
#include "viewer/window.h"

namespace arsurf::app {

namespace {

std::atomic<bool> interrupted{false};
constexpr std::size_t kShownSkips = 20;
extern "C" void onInterrupt(int) { interrupted.store(true); }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

// A processed frame: its place in the stream, its times and its surfaces as `detect` writes them, each with the
// "track" that stays the same from frame to frame while "id" is the frame's own label.
io::Json frameJson(const LiveFrame& f) {
  io::Json surfaces = io::Json::array();
  for (const auto& s : f.snapshot.result->surfaces) {
    io::Json j = io::surfaceJson(s);
    j["track"] = s.key;
    surfaces.push_back(std::move(j));
  }
  io::Json subsumed = io::Json::array();
  for (const auto& [absorbed, parent] : f.snapshot.result->subsumed)
    subsumed.push_back({{"track", absorbed}, {"by", parent}});
  return {{"index", f.frame.index},
          {"name", f.frame.name},
          {"time_s", io::jsonNumber(f.frame.time)},
          {"latency_ms", io::jsonNumber(f.latencyMs)},
          {"detect_ms", io::jsonNumber(f.detectMs)},
          {"surfaces", std::move(surfaces)},
          {"subsumed", std::move(subsumed)}};
}

// The folder --record made, when this run made it and recorded nothing into it.
void removeIfEmptyAndNew(const std::string& folder, bool existed) {
  std::error_code ec;
  if (folder.empty() || existed || !std::filesystem::is_directory(folder, ec)) return;
  if (std::filesystem::is_empty(folder, ec)) std::filesystem::remove(folder, ec);
}

}  // namespace

int runLive(const LiveCommandOptions& o) {
  // The report is claimed before the stream starts (and before --record makes its folder), so that a report that
  // cannot be written stops the run before anything is recorded.
  io::OutputSet outputs;
  if (auto s = outputs.claim(o.json); !s) return fail(s.error().message);
  SourceOptions so;
  so.rgbd = o.detect.rgbd;
  so.fps = o.fps;
  so.pace = o.rate == "max" ? SequencePlayer::Pace::AsFastAsPossible : SequencePlayer::Pace::RealTime;
  so.loop = o.loop;
  std::error_code ec;
  const bool recordFolderExisted = !o.record.empty() && std::filesystem::exists(o.record, ec);
  auto source = openSource(o.detect.input, so);
  if (!source) return fail(source.error().message);
  const std::string described = source.value()->describe();

  // Every processed frame is kept (as JSON) for the report; the main thread is told when --frames are done.
  std::mutex mutex;
  std::condition_variable done;
  std::vector<io::Json> frames;
  std::shared_ptr<const core::Segmentation> last;  // the newest result: its up and normals, for the report's frame
  std::vector<double> latencies, detects;
  std::uint64_t count = 0;
  std::set<std::uint32_t> keys;
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<std::chrono::steady_clock::time_point> firstAnswer, lastAnswer;

  LiveOptions lo;
  lo.params = o.detect.params;
  if (!o.record.empty()) lo.record = o.record;
  lo.onFrame = [&](const LiveFrame& f) {
    std::lock_guard lock(mutex);
    if (o.frames > 0 && count >= std::uint64_t(o.frames)) return;
    ++count;
    latencies.push_back(f.latencyMs);
    detects.push_back(f.detectMs);
    for (const auto& s : f.snapshot.result->surfaces) keys.insert(s.key);
    if (!o.json.empty()) frames.push_back(frameJson(f));
    last = f.snapshot.result;
    const auto now = std::chrono::steady_clock::now();
    if (!firstAnswer) firstAnswer = now;
    lastAnswer = now;
    if (o.frames > 0 && count >= std::uint64_t(o.frames)) done.notify_all();
  };
  // The first skipped frames are each said; past kShownSkips (a folder of 5,000 broken files) the count at the end
  // says the rest.
  std::size_t skips = 0;
  lo.onSkipped = [&skips](const std::string& m) {
    if (++skips <= kShownSkips) std::fprintf(stderr, "arsurf: warning: %s (frame skipped)\n", m.c_str());
    if (skips == kShownSkips) std::fprintf(stderr, "arsurf: warning: further skipped frames are counted, not shown\n");
  };
  auto session = LiveSession::start(std::move(source.value()), std::move(lo));
  if (!session) return fail(session.error().message);
  std::printf("live: %s\n", described.c_str());
  std::fflush(stdout);

  interrupted.store(false);
  auto previous = std::signal(SIGINT, onInterrupt);
  for (;;) {
    {
      std::unique_lock lock(mutex);
      if (done.wait_for(lock, std::chrono::milliseconds(50), [&] { return o.frames > 0 && count >= std::uint64_t(o.frames); }))
        break;
    }
    if (interrupted.load() || session.value()->stats().ended) break;
  }
  session.value()->stop();
  std::signal(SIGINT, previous);
  const LiveStats st = session.value()->stats();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::lock_guard lock(mutex);
  // Rates over the whole run: the input's from the frames the source gave, the processed from first to last answer.
  const double inputFps = seconds > 0.0 ? double(st.received) / seconds : 0.0;
  const double span = firstAnswer ? std::chrono::duration<double>(*lastAnswer - *firstAnswer).count() : 0.0;
  const double processedFps = count > 1 && span > 0.0 ? double(count - 1) / span : 0.0;
  std::printf("processed %llu frames in %.2f s: input %.1f fps, processed %.1f fps; latency median %.1f ms, p95 %.1f "
              "ms; detection median %.1f ms; %llu dropped, %llu skipped; %zu surface ids\n",
              static_cast<unsigned long long>(count), seconds, inputFps, processedFps, percentile(latencies, 0.5),
              percentile(latencies, 0.95), percentile(detects, 0.5), static_cast<unsigned long long>(st.dropped),
              static_cast<unsigned long long>(st.skipped), keys.size());
  if (!o.record.empty()) std::printf("recorded %llu frames into %s\n", static_cast<unsigned long long>(st.received), o.record.c_str());
  const bool recordingFailed = st.endMessage.rfind("recording stopped", 0) == 0;
  if (recordingFailed) return fail(st.endMessage);
  if (count == 0) {
    removeIfEmptyAndNew(o.record, recordFolderExisted);  // a failed run leaves no empty recording behind
    return fail(o.detect.input + ": no frame could be processed" +
                (!st.endMessage.empty() && st.endMessage != "stopped" ? ": " + st.endMessage
                 : st.errors.empty()                                 ? std::string()
                                                                     : " (last: " + st.errors.back() + ")"));
  }

  if (!o.json.empty()) {
    io::Json j = io::jsonHeader("live", o.detect.input);
    io::addJsonFrame(j, last->up, last->upSource, last->normalsFace);  // count > 0 here: a frame was processed
    j["source"] = described;
    j["frames"] = frames;
    j["stats"] = {{"received", st.received},
                  {"processed", count},
                  {"dropped", st.dropped},
                  {"skipped", st.skipped},
                  {"input_fps", io::jsonNumber(inputFps)},
                  {"processed_fps", io::jsonNumber(processedFps)},
                  {"latency_median_ms", io::jsonNumber(percentile(latencies, 0.5))},
                  {"latency_p95_ms", io::jsonNumber(percentile(latencies, 0.95))},
                  {"detect_median_ms", io::jsonNumber(percentile(detects, 0.5))},
                  {"tracks", keys.size()}};
    j["errors"] = st.errors;
    if (auto s = outputs.write(o.json, io::textWriter(io::jsonText(j))); !s) return fail(s.error().message);
    if (auto s = outputs.commit(); !s) return fail(s.error().message);
    printWrote(o.json);
  }
  return 0;
}


cli::Command cli::addLiveCommand(CLI::App& app) {
  struct State {
    LiveCommandOptions o;
    DetectArgs args;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "live", "detect a recorded sequence, a built-in camera walk or a depth camera frame after frame, with stable "
              "surface ids");
  addDetectOptions(*cmd, st->o.detect, st->args,
                   "a folder of frames (PCD/PLY files, NAME_depth images, or RGB-D pairs with rgbd.match / "
                   "associations.txt), builtin:NAME (its camera walk), or openni2[:URI] (a depth camera)");
  cmd->add_option("--frames", st->o.frames, "stop after N processed frames (default: at the end of the source)");
  cmd->add_flag("--headless", st->o.headless, "no window: print the rates, write --json");
  cmd->add_option("--record", st->o.record, "record every frame the source gives into this (new or empty) folder");
  cmd->add_option("--json", st->o.json,
                  "each processed frame's surfaces and timings, and the rates, as JSON (docs/json.md); - for "
                  "standard output");
  cmd->add_option("--rate", st->o.rate, "realtime: play recordings at their own pace (the newest frame wins); "
                                    "max: every frame, as fast as possible")
      ->check(CLI::IsMember({"realtime", "max"}))
      ->capture_default_str();
  cmd->add_flag("--loop", st->o.loop, "play a recording over and over (the built-in walk always loops)");
  cmd->add_option("--fps", st->o.fps, "the pace of recordings without times, frames per second")->capture_default_str();
  cmd->footer(builtinList());
  return {cmd, [st] {
            LiveCommandOptions& o = st->o;
            if (auto bad = applyDetectArgs(st->args, o.detect)) return usage(*bad);
            if (o.frames < 0) return usage("--frames must be 0 (all) or more");
            if (!(o.fps > 0.0 && o.fps <= 1000.0)) return usage("--fps must be in (0, 1000] frames per second");
            if (o.headless) return runLive(o);
            if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
              return usage("no display to open the viewer on: run 'arsurf live " + o.detect.input +
                           " --headless' (add --frames N, --json FILE), or start it under xvfb-run");
            // In the viewer: the stream followed in its window.
            ViewerOptions vo;
            vo.start.input = o.detect.input;
            vo.start.params = o.detect.params;
            vo.configDir = defaultConfigDir();
            SourceOptions so;
            so.rgbd = o.detect.rgbd;
            so.fps = o.fps;
            so.pace = o.rate == "max" ? SequencePlayer::Pace::AsFastAsPossible : SequencePlayer::Pace::RealTime;
            so.loop = o.loop;
            vo.live = ViewerOptions::Live{o.detect.input, so, o.record, false};
            return runWindow(vo, ScreenshotOptions{});
          }};
}

}  // namespace arsurf::app
