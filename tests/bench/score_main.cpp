// arsurf_score: the detector's quality on whole sets of clouds with ground truth, default parameters, one row per
// set and supervoxel builder — the README's quality tables — and a line per prebuilt model of data/scenes/. Not a test (the tests assert the targets; this prints
// the figures they come from, and per-frame lines with --frames).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "arsurf/core/clock.h"
#include "arsurf/core/memory.h"
#include "arsurf/core/params.h"
#include "arsurf/eval/metrics.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf {
namespace {

using Method = core::SupervoxelParams::Method;

// One cloud of a set: where it comes from and which ground-truth label is the table (0 = none).
struct Item {
  std::string name;
  core::Cloud cloud;
  std::vector<std::uint32_t> truth;
  std::uint32_t table = 0;
  std::vector<std::string> names;  // built-in scenes: the ground-truth surface of each label
};

struct Set {
  std::string name;
  bool mosd = false;  // mOSD's truth is whole objects: Hoover and F1 there are not surface scores
  std::vector<std::string> sources;
};

core::Result<Item> load(const std::string& source, const std::filesystem::path& data) {
  Item item;
  item.name = source;
  if (scene::isBuiltinSpec(source)) {
    auto s = scene::makeBuiltin(source.substr(8));
    if (!s) return s.error();
    item.cloud = std::move(s->cloud);
    item.truth = item.cloud.labels;
    for (const auto& g : s->surfaces) {
      if (g.name == "table-top") item.table = g.label;
      if (item.names.size() <= g.label) item.names.resize(g.label + 1);
      item.names[g.label] = g.name;
    }
    return item;
  }
  auto c = io::readCloud(data / source);
  if (!c) return c.error();
  item.cloud = std::move(c).value();
  item.truth = eval::mergeMosdParts(item.cloud.labels);  // the table's parts become label 1
  item.table = 1;
  item.name = std::filesystem::path(source).stem().string();
  return item;
}

std::vector<Set> sets(int seeds) {
  std::vector<Set> out;
  Set learn{"mOSD learn", true, {}}, test{"mOSD test", true, {}};
  for (int k = 0; k < 45; ++k) learn.sources.push_back("organized/mosd/learn" + std::to_string(k) + ".pcd");
  for (int k = 1; k <= 63; k += 2) test.sources.push_back("organized/mosd/test" + std::to_string(k) + ".pcd");
  Set clutter{"builtin:clutter", false, {}}, others{"built-in others", false, {}};
  for (int s = 1; s <= seeds; ++s) clutter.sources.push_back("builtin:clutter?seed=" + std::to_string(s));
  for (int s = 1; s <= 5; ++s) others.sources.push_back("builtin:room?seed=" + std::to_string(s));
  for (const char* n : {"builtin:occluded", "builtin:sphere", "builtin:cylinder", "builtin:twins"})
    others.sources.push_back(n);
  out.push_back(std::move(learn));
  out.push_back(std::move(test));
  out.push_back(std::move(clutter));
  out.push_back(std::move(others));
  return out;
}

// The prebuilt models and scans of data/scenes/: a line each. Their truth, where they have one (the NavVis
// offices), is object parts with the room's structure unlabelled: Hoover and F1 over those parts; the share of the
// points on a surface and how many surfaces are curved say the rest (a wall that comes out curved or as noise is
// what the scale and noise of a model decide). "On planes": of the points on a surface, the share on planes; of the
// offices' unlabelled points (their structure: walls, cupboards, shelves) on a surface, the share on planes.
// The growing's seeds are random (the method's), and on the offices the parts found whole depend on them: the last
// column runs the growing seeds 1..kSceneSeeds (1 is the default, the row's own) and gives the range and the mean.
constexpr int kSceneSeeds = 6;
constexpr const char* kScenes[] = {"scenes/bobkov_room1_gt_fine.pcd", "scenes/bobkov_room2_gt_fine.pcd",
                                   "scenes/open3d_redwood_livingroom1_fragment.pcd", "scenes/pcl_room_scan1.pcd"};

void scoreScenes(const std::filesystem::path& data, const std::vector<std::string>& methods, float mu) {
  std::printf("\n| scene | builder | valid points | surfaces (planes + curved) | on a surface | on planes | structure on "
              "planes | Hoover correct (T = 0.8) | IoU F1 | ms | seeds 1–%d: Hoover correct, IoU F1 |\n"
              "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n", kSceneSeeds);
  for (const char* src : kScenes) {
    auto c = io::readCloud(data / src);
    if (!c) {
      std::fprintf(stderr, "%s: skipped: %s\n", src, c.error().message.c_str());
      continue;
    }
    const core::Cloud& cloud = c.value();
    for (const auto& m : methods) {
      core::DetectParams params;
      params.supervoxels.method = m == "vccs" ? Method::Vccs : Method::Fast;
      params.growing.mu = mu;
      const auto t0 = std::chrono::steady_clock::now();
      auto seg = segment::detectSurfaces(cloud, params);
      const double ms = core::msSince(t0);
      if (!seg) {
        std::fprintf(stderr, "%s: %s\n", src, seg.error().message.c_str());
        continue;
      }
      std::size_t planes = 0, labelled = 0, onPlanes = 0, structure = 0, structureOnPlanes = 0;
      for (const auto& sf : seg->surfaces) planes += sf.type == core::SurfaceType::Plane ? 1 : 0;
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (!cloud.isValid(i) || seg->labels[i] == 0) continue;
        const bool plane = seg->surfaces[seg->labels[i] - 1].type == core::SurfaceType::Plane;
        ++labelled, onPlanes += plane ? 1 : 0;
        if (cloud.hasLabels() && cloud.labels[i] == 0) ++structure, structureOnPlanes += plane ? 1 : 0;
      }
      const auto share = [](std::size_t a, std::size_t b) { return 100.0 * double(a) / double(std::max<std::size_t>(b, 1)); };
      std::printf("| %s | %s | %zu | %zu (%zu + %zu) | %.1f %% | %.1f %% | ", std::filesystem::path(src).stem().c_str(),
                  m.c_str(), cloud.validCount(), seg->surfaces.size(), planes, seg->surfaces.size() - planes,
                  share(labelled, cloud.validCount()), share(onPlanes, labelled));
      if (cloud.hasLabels()) std::printf("%.1f %% | ", share(structureOnPlanes, structure));
      else std::printf("— | ");
      if (cloud.hasLabels()) {
        const eval::EvalReport r = eval::evaluate(cloud.labels, seg->labels, eval::EvalOptions{});
        std::printf("%d of %d | %.3f | %.0f | ", r.hoover.correct, r.hoover.groundTruthRegions, r.match.f1, ms);
        int lo = r.hoover.correct, hi = lo, sum = lo;
        double f1lo = r.match.f1, f1hi = f1lo, f1sum = f1lo;
        for (int s = 2; s <= kSceneSeeds; ++s) {
          core::DetectParams other = params;
          other.growing.seed = static_cast<std::uint32_t>(s);
          auto o = segment::detectSurfaces(cloud, other);
          if (!o) continue;
          const eval::EvalReport e = eval::evaluate(cloud.labels, o->labels, eval::EvalOptions{});
          lo = std::min(lo, e.hoover.correct), hi = std::max(hi, e.hoover.correct), sum += e.hoover.correct;
          f1lo = std::min(f1lo, e.match.f1), f1hi = std::max(f1hi, e.match.f1), f1sum += e.match.f1;
        }
        std::printf("%d–%d (mean %.1f), %.3f–%.3f (mean %.3f) |\n", lo, hi, double(sum) / kSceneSeeds, f1lo, f1hi,
                    f1sum / kSceneSeeds);
      } else {
        std::printf("— | — | %.0f | — |\n", ms);
      }
      std::fflush(stdout);
    }
  }
}

// Generated models with exact truth: the built-in scenes taken as laser-scanned models (their valid points in one
// row, no camera; laser=SIGMA: constant noise along the ray, density falling with the square of the range), seeds
// 1..seeds. Scored over the surfaces holding at least 0.5 % of the points: Hoover correct (T = 0.8), and the type of
// the detected surface that holds most of each one's points against its primitive (a plane typed plane; a sphere,
// cylinder typed curved).
void scoreLaserModels(const std::vector<std::string>& methods, float mu, int seeds, bool frames) {
  std::printf("\n| generated laser models | builder | models | Hoover correct (T = 0.8) | planes typed plane | curved "
              "typed curved | median ms |\n|---|---|---:|---:|---:|---:|---:|\n");
  for (const char* sigma : {"0.002", "0.005"})
    for (const auto& m : methods) {
      int models = 0, correct = 0, regions = 0, planes = 0, planesRight = 0, curved = 0, curvedRight = 0;
      std::vector<double> ms;
      for (const char* name : {"room", "occluded", "twins", "sphere", "cylinder"})
        for (int seed = 1; seed <= seeds; ++seed) {
          const std::string spec = std::string(name) + "?seed=" + std::to_string(seed) + "&laser=" + sigma;
          auto scene = scene::makeBuiltin(spec);
          if (!scene) {
            std::fprintf(stderr, "%s: %s\n", spec.c_str(), scene.error().message.c_str());
            continue;
          }
          const core::Cloud model = scene::asModel(scene->cloud);
          core::DetectParams params;
          params.supervoxels.method = m == "vccs" ? Method::Vccs : Method::Fast;
          params.growing.mu = mu;
          const auto t0 = std::chrono::steady_clock::now();
          auto seg = segment::detectSurfaces(model, params);
          ms.push_back(core::msSince(t0));
          if (!seg) {
            std::fprintf(stderr, "%s: %s\n", spec.c_str(), seg.error().message.c_str());
            continue;
          }
          eval::EvalOptions opt;
          opt.minRegionPoints = std::uint32_t(0.005 * double(model.size()));
          const eval::EvalReport r = eval::evaluate(model.labels, seg->labels, opt);
          ++models;
          correct += r.hoover.correct;
          regions += r.hoover.groundTruthRegions;
          for (const auto& g : r.regions) {
            const scene::GroundTruthSurface* truth = nullptr;
            for (const auto& t : scene->surfaces)
              if (t.label == g.label) truth = &t;
            if (!truth) continue;
            const bool isPlane = truth->primitive == scene::Primitive::Plane;
            const bool typedPlane =
                g.bestMachine > 0 && seg->surfaces[g.bestMachine - 1].type == core::SurfaceType::Plane;
            const bool typedCurved =
                g.bestMachine > 0 && seg->surfaces[g.bestMachine - 1].type == core::SurfaceType::Curved;
            (isPlane ? planes : curved) += 1;
            (isPlane ? planesRight : curvedRight) += (isPlane ? typedPlane : typedCurved) ? 1 : 0;
            if (frames && (!g.correct || (isPlane ? !typedPlane : !typedCurved)))
              std::fprintf(stderr, "%-5s %-34s %-14s %6u points, best IoU %.2f, %s\n", m.c_str(), spec.c_str(),
                           truth->name.c_str(), g.points, g.bestIou,
                           g.bestMachine == 0 ? "no surface" : (typedPlane ? "typed plane" : "typed curved"));
          }
        }
      std::sort(ms.begin(), ms.end());
      std::printf("| σ = %s m | %s | %d | %d of %d | %d of %d | %d of %d | %.0f |\n", sigma, m.c_str(), models, correct,
                  regions, planesRight, planes, curvedRight, curved, ms.empty() ? 0.0 : ms[ms.size() / 2]);
      std::fflush(stdout);
    }
}

struct Totals {
  int clouds = 0, tables = 0, goodTables = 0, correct = 0, regions = 0;
  double tableIou = 0, f1 = 0, overlap = 0;
  std::vector<double> ms;
};

}  // namespace
}  // namespace arsurf

int main(int argc, char** argv) {
  using namespace arsurf;
  CLI::App app{"arsurf_score: detection quality on the sets with ground truth"};
  std::string dataDir = ARSURF_DATA_DIR_DEFAULT, only;
  std::vector<std::string> methods{"fast", "vccs"};
  float mu = 0.2f;
  bool frames = false;
  int seeds = 10;
  app.add_option("--data", dataDir, "the shared data folder");
  app.add_option("--methods", methods, "supervoxel builders: fast, vccs")->delimiter(',');
  app.add_option("--mu", mu, "curved weighting");
  app.add_option("--only", only, "only the sets whose name contains this (\"scenes\": the prebuilt models' table; \"laser\": the generated laser models')");
  app.add_option("--seeds", seeds, "builtin:clutter seeds 1..N");
  app.add_flag("--frames", frames, "a line per cloud");
  CLI11_PARSE(app, argc, argv);
  core::keepFreedMemory();

  bool header = false;
  for (const Set& set : sets(seeds)) {
    if (!only.empty() && set.name.find(only) == std::string::npos) continue;
    if (!std::exchange(header, true))
      std::printf("| set | builder | clouds | table IoU mean | table a plane with IoU >= 0.95 | Hoover correct (T = "
                  "0.8) | mean IoU F1 | weighted overlap | median ms |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    std::vector<Item> items;
    for (const auto& src : set.sources) {
      auto it = load(src, dataDir);
      if (!it) {
        std::fprintf(stderr, "%s: skipped: %s\n", src.c_str(), it.error().message.c_str());
        continue;
      }
      items.push_back(std::move(it).value());
    }
    for (const auto& m : methods) {
      Totals t;
      for (const Item& item : items) {
        core::DetectParams params;
        params.supervoxels.method = m == "vccs" ? Method::Vccs : Method::Fast;
        params.growing.mu = mu;
        const auto t0 = std::chrono::steady_clock::now();
        auto seg = segment::detectSurfaces(item.cloud, params);
        t.ms.push_back(core::msSince(t0));
        if (!seg) {
          std::fprintf(stderr, "%s: %s\n", item.name.c_str(), seg.error().message.c_str());
          continue;
        }
        // Built-in truth is surfaces: regions under 0.5 % of the valid points are left out (the bar);
        // mOSD's is whole objects, all kept.
        eval::EvalOptions opt;
        if (!set.mosd) opt.minRegionPoints = std::uint32_t(0.005 * double(item.cloud.validCount()));
        const eval::EvalReport r = eval::evaluate(item.truth, seg->labels, opt);
        ++t.clouds;
        t.correct += r.hoover.correct;
        t.regions += r.hoover.groundTruthRegions;
        t.f1 += r.match.f1;
        t.overlap += r.weightedOverlap;
        double iou = -1;
        bool plane = false;
        if (item.table) {
          for (const auto& g : r.regions)
            if (g.label == item.table) {
              iou = g.bestIou;
              plane = g.bestMachine > 0 && seg->surfaces[g.bestMachine - 1].type == core::SurfaceType::Plane;
            }
          ++t.tables;
          t.tableIou += std::max(iou, 0.0);
          t.goodTables += (iou >= 0.95 && plane) ? 1 : 0;
        }
        if (frames)
          std::fprintf(stderr, "%-10s %-26s surfaces %3zu  hoover %2d/%2d  F1 %.3f  table IoU %.3f %s  %.1f ms\n",
                       m.c_str(), item.name.c_str(), seg->surfaces.size(), r.hoover.correct,
                       r.hoover.groundTruthRegions, r.match.f1, iou, plane ? "plane" : "NOT PLANE", t.ms.back());
        if (frames && !item.names.empty())
          for (const auto& g : r.regions)
            if (!g.correct)
              std::fprintf(stderr, "    missed %s (%u points, best IoU %.2f)\n", item.names[g.label].c_str(), g.points,
                           g.bestIou);
      }
      std::sort(t.ms.begin(), t.ms.end());
      const double median = t.ms.empty() ? 0.0 : t.ms[t.ms.size() / 2];
      std::printf("| %s | %s | %d | ", set.name.c_str(), m.c_str(), t.clouds);
      if (t.tables)
        std::printf("%.3f | %d of %d | ", t.tableIou / t.tables, t.goodTables, t.tables);
      else
        std::printf("— | — | ");
      std::printf("%d of %d | %.3f | %.3f | %.1f |\n", t.correct, t.regions, t.f1 / std::max(t.clouds, 1),
                  t.overlap / std::max(t.clouds, 1), median);
      std::fflush(stdout);
    }
  }
  if (only.empty() || std::string("scenes").find(only) != std::string::npos) scoreScenes(dataDir, methods, mu);
  if (only.empty() || std::string("laser models").find(only) != std::string::npos)
    scoreLaserModels(methods, mu, seeds, frames);
  return 0;
}
