// arsurf_live_bench: sustained frame rates on 640×480 sequences — ours (detection + tracking per frame) against
// PCL's OrganizedMultiPlaneSegmentation and VCCS+LCCP on the same frames, and the live session end to end (frames
// read from disk on one thread, detected on another). Not a test.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "arsurf/core/memory.h"
#include "arsurf/io/sequence.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/tracking.h"
#include "bench_method.h"
#include "live/frame_source.h"
#include "live/live_session.h"

namespace {

namespace fs = std::filesystem;
using namespace arsurf;
using bench::Clock;
using bench::median;
using bench::msSince;
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

struct Sequence {
  std::string name;
  io::Sequence frames;
};

// Ours, one thread: per frame the full pipeline (supervoxels to description, fast supervoxels) and the tracker;
// frames already in memory. Returns each frame's milliseconds, and the tracker's share in `tracking`.
std::vector<double> timeOurs(const std::vector<std::shared_ptr<const core::Cloud>>& clouds, int laps,
                             std::vector<double>& tracking) {
  core::DetectParams params;
  params.supervoxels.method = core::SupervoxelParams::Method::Fast;
  segment::Pipeline pipeline;
  pipeline.setParams(params);
  segment::SurfaceTracker tracker;
  std::vector<double> ms;
  for (int lap = 0; lap < laps; ++lap)
    for (const auto& c : clouds) {
      const auto t0 = Clock::now();
      pipeline.setCloud(c);
      if (!pipeline.update()) continue;
      core::Segmentation seg = pipeline.takeResult();
      const auto t1 = Clock::now();
      (void)tracker.track(*c, seg);
      tracking.push_back(msSince(t1));
      ms.push_back(msSince(t0));
    }
  return ms;
}

// A PCL method per frame, one thread, its input prepared untimed (as ours' loaded cloud is).
std::vector<double> timePcl(const std::string& key, const std::vector<std::shared_ptr<const core::Cloud>>& clouds,
                            int laps) {
  std::vector<double> ms;
  for (int lap = 0; lap < laps; ++lap)
    for (const auto& c : clouds) {
      auto m = bench::makeMethod(key);
      if (!m->prepare(*c)) continue;
      const auto t0 = Clock::now();
      if (m->run()) ms.push_back(msSince(t0));
    }
  return ms;
}

// The live session end to end on a recording on disk, as fast as possible: one thread reads and decodes the PCD
// frames, the other detects and tracks. Frames per second of wall clock from the first frame read to the last
// answered, and the median latency.
std::pair<double, double> timeSession(const fs::path& folder) {
  auto seq = io::openSequence(folder);
  if (!seq) return {0.0, 0.0};
  const std::size_t n = seq->size();
  app::LiveOptions o;
  o.params.supervoxels.method = core::SupervoxelParams::Method::Fast;
  std::vector<double> latency;
  o.onFrame = [&](const app::LiveFrame& f) { latency.push_back(f.latencyMs); };
  const auto t0 = Clock::now();
  auto s = app::LiveSession::start(
      std::make_unique<app::SequencePlayer>(std::move(seq.value()), app::SequencePlayer::Pace::AsFastAsPossible, false),
      o);
  if (!s || !s.value()->waitEnded(600.0)) return {0.0, 0.0};
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return {double(n) / seconds, median(latency)};
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);
  core::keepFreedMemory();
  CLI::App app{"arsurf_live_bench: sustained frame rates of ours and PCL's on 640x480 sequences"};
  const char* env = std::getenv("ARSURF_DATA");
  std::string dataDir = (env && *env) ? env : ARSURF_DATA_DIR_DEFAULT;
  int laps = 2;
  std::string markdown;
  app.add_option("--data", dataDir, "the shared data folder")->capture_default_str();
  app.add_option("--laps", laps, "passes over each sequence (the first warms the caches)")->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--markdown", markdown, "also write the Markdown table to this file");
  CLI11_PARSE(app, argc, argv);

  std::vector<Sequence> sequences;
  auto walk = app::builtinWalk("builtin:room", 30.0);
  if (walk) sequences.push_back({"builtin:room walk (120 frames)", std::move(walk.value())});
  if (auto redwood = io::openSequence(fs::path(dataDir) / "rgbd/redwood_livingroom1"))
    sequences.push_back({"Redwood living room 1 (5 frames)", std::move(redwood.value())});
  else
    std::cerr << "(skipping Redwood: " << redwood.error().message << ")\n";

  double load = 0.0;
  {
    std::ifstream in("/proc/loadavg");
    in >> load;
  }
  std::ostringstream md;
  md << "CPU: " << std::thread::hardware_concurrency() << " logical CPUs, load average " << load
     << " at the start; ours and PCL's single-threaded, frames in memory (loading excluded); "
     << laps << " passes, the first included.\n\n"
     << "| Sequence | ours: detect + track | of which tracking | fps | OrganizedMultiPlane | fps | × ours | VCCS+LCCP "
        "| fps | × ours |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (auto& s : sequences) {
    std::vector<std::shared_ptr<const core::Cloud>> clouds;
    for (std::size_t k = 0; k < s.frames.size(); ++k) {
      auto c = s.frames.load(k);
      if (c) clouds.push_back(std::make_shared<const core::Cloud>(std::move(c.value())));
    }
    std::cerr << s.name << ": " << clouds.size() << " frames loaded\n";
    std::vector<double> tracking;
    const auto ours = timeOurs(clouds, laps, tracking);
    const auto omps = timePcl("omps", clouds, laps);
    const auto lccp = timePcl("lccp", clouds, 1);
    const double o = mean(ours), p = mean(omps), l = mean(lccp);
    char row[400];
    std::snprintf(row, sizeof row,
                  "| %s | %.1f ms (median %.1f) | %.2f ms | **%.0f** | %.1f ms | %.0f | %.1f× | %.1f ms | %.1f | %.0f× |\n",
                  s.name.c_str(), o, median(ours), mean(tracking), 1000.0 / o, p, 1000.0 / p, p / o, l, 1000.0 / l,
                  l / o);
    md << row;
  }
  // End to end from disk: the walk recorded as PCD frames (what `arsurf live FOLDER --rate max` plays).
  const fs::path tmp = fs::temp_directory_path() / ("arsurf-live-bench-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  if (walk) {
    auto again = app::builtinWalk("builtin:room", 30.0);
    auto rec = io::SequenceRecorder::create(tmp);
    if (again && rec) {
      for (std::size_t k = 0; k < again->size(); ++k)
        if (auto c = again->load(k)) (void)rec->write(c.value(), double(k) / 30.0);
      // Reading alone, one thread, warm (each file read once before).
      auto seq = io::openSequence(tmp);
      std::vector<double> reads;
      for (int pass = 0; seq && pass < 2; ++pass)
        for (std::size_t k = 0; k < seq->size(); ++k) {
          const auto t0 = Clock::now();
          auto c = seq->load(k);
          if (pass == 1 && c) reads.push_back(msSince(t0));
        }
      const auto [fps, latency] = timeSession(tmp);
      char row[400];
      std::snprintf(row, sizeof row,
                    "\nEnd to end, `arsurf live` on the walk recorded as 120 binary PCD files, as fast as possible "
                    "(reading on one thread, detection and tracking on the other): **%.0f fps**, median latency "
                    "%.1f ms from a frame's arrival to its surfaces. Reading a frame alone: %.1f ms (median).\n",
                    fps, latency, median(reads));
      md << row;
    }
    fs::remove_all(tmp);
  }
  std::cout << md.str();
  if (!markdown.empty()) std::ofstream(markdown) << md.str();
  return 0;
}
