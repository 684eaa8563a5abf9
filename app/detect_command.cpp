// `arsurf detect`: load, detect, summarize, export.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "arsurf/io/cloud_io.h"
#include "arsurf/io/outputs.h"
#include "arsurf/io/surfaces_json.h"
#include "arsurf/segment/pipeline.h"
#include "cli/command_line.h"
#include "cli/progress.h"
#include "commands.h"
#include "input.h"

namespace arsurf::app {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::optional<std::string> cloudOutputError(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (path.empty() || ext == ".ply" || ext == ".pcd") return std::nullopt;
  return path + ": unknown output format '" + ext + "' (use .ply or .pcd)";
}

void printWrote(const std::string& path) {
  if (!path.empty() && path != "-") std::printf("wrote %s\n", path.c_str());
}

int fail(const std::string& message) {
  std::fprintf(stderr, "arsurf: error: %s\n", message.c_str());
  return 1;
}

int runDetect(const DetectOptions& o) {
  // Both outputs are claimed before any work: a run never spends its time and then fails to write, and never
  // leaves one output of the pair behind because the other could not be written.
  io::OutputSet outputs;
  if (auto bad = cloudOutputError(o.out)) return fail(*bad);
  for (const std::string& out : {o.out, o.json})
    if (auto s = outputs.claim(out); !s) return fail(s.error().message);

  cli::TerminalProgress bar(o.input);  // on a terminal, for work over a second
  bar.report("loading");
  auto t0 = std::chrono::steady_clock::now();
  auto cloud = loadInput(o.input, o.rgbd);
  if (!cloud) return bar.done(), fail(cloud.error().message);
  const double loadMs = msSince(t0);
  const core::Cloud& c = cloud.value();

  auto detected = segment::detectSurfaces(c, o.params, core::Progress(bar.callback()));
  bar.done();
  if (!detected) return fail(o.input + ": " + detected.error().message);
  const core::Segmentation& seg = detected.value();

  std::map<core::SurfaceType, int> byType;
  std::size_t labelled = 0;
  for (const auto& s : seg.surfaces) {
    ++byType[s.type];
    labelled += s.pointCount;
  }
  const std::size_t valid = c.validCount();
  std::printf("%s: %zu points (%zu valid%s), %u supervoxels, %u seeds\n", o.input.c_str(), c.size(), valid,
              c.organized() ? (", " + std::to_string(c.width) + "x" + std::to_string(c.height)).c_str() : "",
              seg.stats.supervoxels, seg.stats.seeds);
  std::printf("%zu surfaces: %d planes, %d curved; %.1f %% of valid points labelled (%u noise candidates, %u planes "
              "recombined)\n",
              seg.surfaces.size(), byType[core::SurfaceType::Plane], byType[core::SurfaceType::Curved],
              valid ? 100.0 * static_cast<double>(labelled) / static_cast<double>(valid) : 0.0,
              seg.stats.noiseCandidates, seg.stats.recombined);
  std::printf("mu %.2f, angle %.1f deg, seed %llu\n", static_cast<double>(o.params.growing.mu),
              static_cast<double>(o.params.growing.angleDeg), static_cast<unsigned long long>(seg.seed));
  std::printf("time (ms):");
  for (const auto& t : seg.timings) std::printf(" %s %.1f,", t.stage.c_str(), t.ms);
  std::printf(" total %.1f\n", seg.totalMs());

  t0 = std::chrono::steady_clock::now();
  if (!o.out.empty()) {
    auto writer = io::labelledCloud(o.out, c, seg);
    if (!writer) return fail(writer.error().message);
    if (auto s = outputs.write(o.out, writer.value()); !s) return fail(s.error().message);
  }
  if (!o.json.empty()) {
    io::DetectionInfo info{o.input, std::string(core::toString(o.params.supervoxels.method)), c.size(), valid};
    if (auto s = outputs.write(o.json, io::textWriter(io::surfacesJson(info, o.params, seg))); !s)
      return fail(s.error().message);
  }
  if (auto s = outputs.commit(); !s) return fail(s.error().message);
  const double writeMs = msSince(t0);
  for (const std::string& out : {o.out, o.json}) printWrote(out);
  if (o.timings) {
    std::printf("%-12s %10s\n", "stage", "ms");
    std::printf("%-12s %10.2f\n", "load", loadMs);
    for (const auto& t : seg.timings) std::printf("%-12s %10.2f\n", t.stage.c_str(), t.ms);
    std::printf("%-12s %10.2f\n", "detect", seg.totalMs());
    if (!o.out.empty() || !o.json.empty()) std::printf("%-12s %10.2f\n", "write", writeMs);
  }
  return 0;
}


cli::Command cli::addDetectCommand(CLI::App& app) {
  struct State {
    DetectOptions o;
    DetectArgs args;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("detect", "detect the surfaces of a cloud and export them");
  addDetectOptions(*cmd, st->o, st->args);
  cmd->add_option("-o,--out", st->o.out,
                  "labelled cloud: .ply or .pcd (x y z, colour, normals, label, curvature in 1/m: docs/formats.md)");
  cmd->add_option("--json", st->o.json,
                  "per-surface records, parameters and timings as JSON (docs/json.md); - for standard output");
  cmd->add_flag("--timings", st->o.timings, "print a per-stage timing table");
  cmd->footer(builtinList());
  return {cmd, [st] {
            if (auto bad = applyDetectArgs(st->args, st->o)) return usage(*bad);
            return runDetect(st->o);
          }};
}

}  // namespace arsurf::app
