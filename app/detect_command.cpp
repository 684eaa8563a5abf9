// `arsurf detect`: load, detect, summarize, export.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "arsurf/core/clock.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/io/outputs.h"
#include "arsurf/io/surfaces_json.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/boundary.h"
#include "arsurf/segment/pipeline.h"
#include "cli/command_line.h"
#include "cli/progress.h"
#include "commands.h"
#include "input.h"

namespace arsurf::app {
namespace {

using core::msSince;

struct DetectedFile {
  core::Cloud cloud;
  core::Segmentation seg;
  double loadMs = 0.0;
};

// Loads `input` and detects its surfaces with o's parameters, reporting to `bar`; errors name the input.
core::Result<DetectedFile> detectFile(const DetectOptions& o, const std::string& input, cli::TerminalProgress& bar) {
  bar.report("loading");
  const auto t0 = std::chrono::steady_clock::now();
  auto cloud = loadInput(input, o.rgbd);
  if (!cloud) return cloud.error();
  const double loadMs = msSince(t0);
  auto detected = segment::detectSurfaces(cloud.value(), o.params, core::Progress(bar.callback()));
  if (!detected) return core::makeError(input + ": " + detected.error().message);
  segment::outlinePlanes(cloud.value(), detected.value());  // the planes' polygons, for the JSON
  return DetectedFile{std::move(cloud).value(), std::move(detected).value(), loadMs};
}

// Writes the labelled cloud and the JSON of `d` into `outputs` (claimed before) when they are named.
core::Status writeDetection(const DetectOptions& o, const std::string& input, const DetectedFile& d,
                            io::OutputSet& outputs, const std::string& cloudOut, const std::string& jsonOut) {
  if (!cloudOut.empty()) {
    auto writer = io::labelledCloud(cloudOut, d.cloud, d.seg);
    if (!writer) return writer.error();
    if (auto s = outputs.write(cloudOut, writer.value()); !s) return s;
  }
  if (!jsonOut.empty()) {
    const io::DetectionInfo info{input, std::string(core::toString(o.params.supervoxels.method)), d.cloud.size(),
                                 d.cloud.validCount()};
    if (auto s = outputs.write(jsonOut, io::textWriter(io::surfacesJson(info, o.params, d.seg))); !s) return s;
  }
  return {};
}

// One input of a batch and the names of its outputs in --out-dir.
struct BatchItem {
  std::string input, cloud, json;
};

}  // namespace

std::optional<std::string> cloudOutputError(const std::string& path) {
  const std::string ext = io::lowerExtension(path);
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
  auto detected = detectFile(o, o.input, bar);
  bar.done();
  if (!detected) return fail(detected.error().message);
  const core::Cloud& c = detected->cloud;
  const core::Segmentation& seg = detected->seg;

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

  const auto t0 = std::chrono::steady_clock::now();
  if (auto st = writeDetection(o, o.input, *detected, outputs, o.out, o.json); !st) return fail(st.error().message);
  if (auto s = outputs.commit(); !s) return fail(s.error().message);
  const double writeMs = msSince(t0);
  for (const std::string& out : {o.out, o.json}) printWrote(out);
  if (o.timings) {
    std::printf("%-12s %10s\n", "stage", "ms");
    std::printf("%-12s %10.2f\n", "load", detected->loadMs);
    for (const auto& t : seg.timings) std::printf("%-12s %10.2f\n", t.stage.c_str(), t.ms);
    std::printf("%-12s %10.2f\n", "detect", seg.totalMs());
    if (!o.out.empty() || !o.json.empty()) std::printf("%-12s %10.2f\n", "write", writeMs);
  }
  return 0;
}

namespace {

// The batch's inputs, folders listed, each with its outputs' names; an error when a folder cannot be listed or holds
// no cloud, or when two inputs would write the same outputs.
core::Result<std::vector<BatchItem>> batchItems(const std::vector<std::string>& inputs, const std::string& format) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (scene::isBuiltinSpec(input) || !fs::is_directory(input, ec)) {
      files.push_back(input);
      continue;
    }
    // A folder: its clouds (.pcd, .ply), by name; not its subfolders, nor its depth images (which need --color and
    // --intrinsics of their own).
    std::vector<std::string> found;
    for (fs::directory_iterator it(input, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string ext = io::lowerExtension(it->path());
      std::error_code fileEc;
      if ((ext == ".pcd" || ext == ".ply") && fs::is_regular_file(it->path(), fileEc)) found.push_back(it->path());
    }
    if (ec) return core::makeError(input + ": the folder cannot be listed: " + ec.message());
    if (found.empty()) return core::makeError(input + ": a directory with no .pcd or .ply file in it");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  // Each input's outputs are named after it; two inputs of one name would write over each other.
  std::map<std::string, std::string> byStem;
  std::vector<BatchItem> items;
  for (const std::string& f : files) {
    std::string stem;
    if (scene::isBuiltinSpec(f)) {
      stem = f.substr(8);
      for (char& ch : stem)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') ch = '_';
    } else {
      stem = fs::path(f).stem().string();
    }
    if (stem.empty() || stem == "." || stem == "..") stem = "input";
    auto [it, fresh] = byStem.emplace(stem, f);
    if (!fresh)
      return core::makeError(it->second + " and " + f + " would both write " + stem + ".* into --out-dir: rename one");
    items.push_back({f, stem + "." + format, stem + ".json"});
  }
  return items;
}

}  // namespace

int runDetectBatch(const DetectOptions& o, const std::vector<std::string>& inputs, const BatchOptions& b) {
  namespace fs = std::filesystem;
  auto items = batchItems(inputs, b.format);
  if (!items) return fail(items.error().message);
  std::error_code ec;
  if (!b.outDir.empty() && !fs::is_directory(b.outDir, ec) && !fs::create_directories(b.outDir, ec))
    return fail(b.outDir + ": the output folder cannot be made: " + ec.message());

  std::vector<std::string> failed;
  std::size_t surfaces = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < items->size(); ++k) {
    const BatchItem& item = (*items)[k];
    // One input's outputs are all written or none; a bad input stops nothing but itself.
    auto one = [&]() -> core::Result<std::size_t> {
      io::OutputSet outputs;
      const std::string cloudOut = b.outDir.empty() ? "" : (fs::path(b.outDir) / item.cloud).string();
      const std::string jsonOut = b.outDir.empty() ? "" : (fs::path(b.outDir) / item.json).string();
      for (const std::string& out : {cloudOut, jsonOut})
        if (auto st = outputs.claim(out); !st) return st.error();
      cli::TerminalProgress bar("[" + std::to_string(k + 1) + "/" + std::to_string(items->size()) + "] " +
                                item.input);
      auto detected = detectFile(o, item.input, bar);
      bar.done();
      if (!detected) return detected.error();
      if (auto st = writeDetection(o, item.input, *detected, outputs, cloudOut, jsonOut); !st) return st.error();
      if (auto st = outputs.commit(); !st) return st.error();
      const core::Segmentation& seg = detected->seg;
      int planes = 0;
      for (const auto& s : seg.surfaces) planes += s.type == core::SurfaceType::Plane;
      std::printf("%s: %zu surfaces: %d planes, %d curved (%.1f ms)\n", item.input.c_str(), seg.surfaces.size(),
                  planes, int(seg.surfaces.size()) - planes, seg.totalMs());
      std::fflush(stdout);
      return seg.surfaces.size();
    };
    auto done = one();
    if (done) {
      surfaces += *done;
    } else {
      fail(done.error().message);  // names the input (the readers' and writers' messages start with the file)
      failed.push_back(item.input);
    }
  }
  std::printf("detect: %zu input%s in %.1f s: %zu done (%zu surfaces), %zu failed%s", items->size(),
              items->size() == 1 ? "" : "s", msSince(t0) / 1000.0, items->size() - failed.size(), surfaces,
              failed.size(), failed.empty() ? "" : ":");
  for (const std::string& f : failed) std::printf(" %s", f.c_str());
  std::printf("\n");
  if (!b.outDir.empty()) std::printf("wrote %s\n", b.outDir.c_str());
  return failed.empty() ? kExitDone : kExitError;
}

cli::Command cli::addDetectCommand(CLI::App& app) {
  struct State {
    DetectOptions o;
    DetectArgs args;
    std::vector<std::string> inputs;
    BatchOptions batch;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("detect", "detect the surfaces of a cloud, or of many, and export them");
  addDetectOptions(*cmd, st->o, st->args,
                   "clouds (.pcd .ply), depth images (.png .tif .tiff .pgm), builtin:NAME, or folders of clouds "
                   "(their .pcd and .ply files); several, or a folder, make a batch (--out-dir)",
                   &st->inputs);
  cmd->add_option("-o,--out", st->o.out,
                  "labelled cloud: .ply or .pcd (x y z, colour, normals, label, curvature in 1/m: docs/formats.md)");
  cmd->add_option("--json", st->o.json,
                  "per-surface records, parameters and timings as JSON (docs/json.md); - for standard output");
  cmd->add_option("--out-dir", st->batch.outDir,
                  "a batch: write each input's labelled cloud and JSON here as NAME.ply (or --format) and NAME.json, "
                  "go on past an input that fails, and exit 1 if any did");
  cmd->add_option("--format", st->batch.format, "the batch's labelled clouds: ply or pcd")
      ->check(CLI::IsMember({"ply", "pcd"}))
      ->capture_default_str();
  cmd->add_flag("--timings", st->o.timings, "print a per-stage timing table");
  cmd->footer(builtinList());
  return {cmd, [st] {
            if (auto bad = applyDetectArgs(st->args, st->o)) return usage(*bad);
            DetectOptions& o = st->o;
            if (!st->inputs.empty()) o.input = st->inputs.front();
            std::error_code ec;
            const bool folder = !scene::isBuiltinSpec(o.input) && std::filesystem::is_directory(o.input, ec);
            if (st->inputs.size() <= 1 && !folder && st->batch.outDir.empty()) return runDetect(o);
            if ((!o.out.empty() || !o.json.empty()) && st->inputs.size() <= 1 && folder)
              return fail(o.input + ": is a directory, and -o and --json name one cloud's outputs; a folder of "
                                    "clouds is a batch: give --out-dir DIR");
            if (!o.out.empty() || !o.json.empty())
              return usage("-o and --json name one input's outputs; a batch writes each input's into --out-dir DIR");
            if (o.timings) return usage("--timings is for one input; a batch prints each input's time");
            if (st->inputs.empty()) st->inputs.push_back(o.input);
            return runDetectBatch(o, st->inputs, st->batch);
          }};
}

}  // namespace arsurf::app
