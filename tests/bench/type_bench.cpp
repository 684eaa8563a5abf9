// arsurf_type_bench: what each surface is, arsurf against CGAL's Efficient RANSAC, on the built-in scenes whose
// exact geometry says what every surface is. For each ground-truth surface of 2000 points or more, the region
// (arsurf's surface, CGAL's shape) that holds most of its points must have its shape, its radius within 5 %, its
// axis within 3° (a plane's normal within 10°) and a cone's half-angle within 5 % (eval::scoreTypes, the primitive
// tests' rule). Both run single-threaded in this process on the same clouds; the times are medians over the seeds.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>

#include "arsurf/core/memory.h"
#include "arsurf/eval/typing.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf_test/typed_shapes.h"
#include "bench_report.h"
#include "cgal_ransac.h"

namespace {

using namespace arsurf;
using bench::fmt;
using bench::median;
using bench::msSince;
using Clock = bench::Clock;

// One method's tallies over a scene's seeds.
struct Tally {
  int planes = 0, planesRight = 0, curved = 0, curvedRight = 0;
  std::vector<double> ms;
  std::map<std::string, std::pair<int, int>> byTruth;  // surface name → (right, scored)
  std::map<std::string, std::map<std::string, int>> wrong;  // surface name → what it was taken for → times

  void add(const eval::TypeReport& r, const scene::BuiltinScene& s) {
    planes += r.planes, planesRight += r.planesRight, curved += r.curved, curvedRight += r.curvedRight;
    for (const auto& v : r.surfaces) {
      const std::string& name = s.surfaces[v.truthLabel - 1].name;
      auto& t = byTruth[name];
      ++t.second;
      if (v.right) ++t.first;
      else ++wrong[name][v.why];
    }
  }
};

std::string ratio(int right, int all) { return fmt("%d/%d", right, all); }

std::string commonWhy(const std::map<std::string, int>& why) {  // the most frequent reason, with its count
  std::string best;
  int most = 0;
  for (const auto& [w, n] : why)
    if (n > most) most = n, best = w;
  return best.empty() ? "" : fmt("%s (%d×)", best.c_str(), most);
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);
  core::keepFreedMemory();

  CLI::App app{"arsurf_type_bench: arsurf's surface types against CGAL's Efficient RANSAC on the built-in scenes"};
  std::string scenes = "shapes,room,clutter,twins,sphere,cylinder";
  int seeds = 10;
  bool noCgal = false;
  std::string markdown;
  bench::CgalParams cgal;
  app.add_option("--scenes", scenes, "comma-separated built-in scene names")->capture_default_str();
  app.add_option("--seeds", seeds, "seeds 1..N of each scene")->check(CLI::Range(1, 100))->capture_default_str();
  app.add_flag("--no-cgal", noCgal, "arsurf alone");
  app.add_option("--cgal-epsilon", cgal.epsilon, "CGAL's epsilon (m)")->capture_default_str();
  app.add_option("--cgal-cluster-epsilon", cgal.clusterEpsilon, "CGAL's cluster_epsilon (m)")->capture_default_str();
  app.add_option("--cgal-min-points", cgal.minPoints, "CGAL's min_points")->capture_default_str();
  app.add_option("--markdown", markdown, "also write the Markdown table to this file");
  CLI11_PARSE(app, argc, argv);

  const bool tty = isatty(STDERR_FILENO) != 0;  // progress on a terminal only, so that a redirected report stays clean
  std::vector<std::string> names;
  {
    std::istringstream in(scenes);
    for (std::string s; std::getline(in, s, ',');)
      if (!s.empty()) names.push_back(s);
  }
  std::vector<std::string> header = bench::systemLines();
  header.push_back(bench::cgalVersion() +
                   fmt(": Efficient RANSAC (plane, sphere, cylinder, cone, torus), probability %.2f, min_points %zu, "
                       "epsilon %.3f m, cluster_epsilon %.3f m, normal_threshold %.2f; normals by "
                       "CGAL::pca_estimate_normals, k = %d; CGAL's generator seeded with the scene's seed",
                       cgal.probability, cgal.minPoints, cgal.epsilon, cgal.clusterEpsilon, cgal.normalThreshold,
                       cgal.normalNeighbours));
  header.push_back(fmt("arsurf: detectSurfaces at default parameters. Seeds 1-%d of each scene; single-threaded; "
                       "times are medians over the seeds.",
                       seeds));
  for (const auto& line : header) std::cout << line << "\n";
  std::cout << "\n";

  struct Row {
    std::string scene;
    Tally ours, theirs;
    std::vector<double> normalsMs;
    int cgalCounts[5] = {0, 0, 0, 0, 0};
  };
  std::vector<Row> rows;
  for (const auto& name : names) {
    Row row;
    row.scene = name;
    for (int seed = 1; seed <= seeds; ++seed) {
      const std::string spec = name + "?seed=" + std::to_string(seed);
      auto made = scene::makeBuiltin(spec);
      if (!made) {
        std::cerr << "arsurf_type_bench: error: " << spec << ": " << made.error().message << "\n";
        return 2;
      }
      const scene::BuiltinScene& s = made.value();
      const auto truth = test::truthShapes(s);

      auto t0 = Clock::now();
      auto seg = segment::detectSurfaces(s.cloud, {});
      const double ms = msSince(t0);
      if (!seg) {
        std::cerr << "arsurf_type_bench: error: " << spec << ": " << seg.error().message << "\n";
        return 1;
      }
      row.ours.ms.push_back(ms);
      row.ours.add(eval::scoreTypes(s.cloud.labels, seg.value().labels, truth, test::surfaceShapes(seg.value())), s);

      if (!noCgal) {
        cgal.seed = unsigned(seed);  // CGAL's draws, repeatable frame by frame
        auto found = bench::runCgalRansac(s.cloud, cgal);
        if (!found) {
          std::cerr << "arsurf_type_bench: error: " << spec << ": " << found.error().message << "\n";
          return 1;
        }
        const auto& f = found.value();
        row.theirs.ms.push_back(f.ransacMs);
        row.normalsMs.push_back(f.normalsMs);
        for (int k = 0; k < 5; ++k) row.cgalCounts[k] += f.counts[k];
        row.theirs.add(eval::scoreTypes(s.cloud.labels, f.labels, truth, f.shapes), s);
      }
      if (tty) std::cerr << "  " << spec << " done\n";
    }

    std::cout << "=== " << name << " (seeds 1-" << seeds << ")\n";
    std::cout << fmt("    arsurf: planes %s, curved %s right; %.1f ms a frame\n",
                     ratio(row.ours.planesRight, row.ours.planes).c_str(),
                     ratio(row.ours.curvedRight, row.ours.curved).c_str(), median(row.ours.ms));
    if (!noCgal)
      std::cout << fmt("    CGAL:   planes %s, curved %s right; %.0f ms a frame (+ %.0f ms normals); found %d planes, "
                       "%d spheres, %d cylinders, %d cones, %d tori\n",
                       ratio(row.theirs.planesRight, row.theirs.planes).c_str(),
                       ratio(row.theirs.curvedRight, row.theirs.curved).c_str(), median(row.theirs.ms),
                       median(row.normalsMs), row.cgalCounts[0], row.cgalCounts[1], row.cgalCounts[2],
                       row.cgalCounts[3], row.cgalCounts[4]);
    for (const auto& [truthName, t] : row.ours.byTruth) {
      const auto& c = row.theirs.byTruth[truthName];
      std::cout << fmt("    %-14s arsurf %-6s", truthName.c_str(), ratio(t.first, t.second).c_str());
      if (!noCgal) std::cout << fmt(" CGAL %-6s", ratio(c.first, c.second).c_str());
      std::string why = commonWhy(row.ours.wrong[truthName]);
      if (!why.empty()) std::cout << "  arsurf: " << why;
      why = noCgal ? "" : commonWhy(row.theirs.wrong[truthName]);
      if (why.rfind("a free-form", 0) == 0) why.replace(0, 11, "a torus");  // CGAL's only shape that is not ours
      if (!why.empty()) std::cout << "  CGAL: " << why;
      std::cout << "\n";
    }
    std::cout << "\n";
    rows.push_back(std::move(row));
  }

  // The README's table: one row per scene.
  std::ostringstream table;
  for (const auto& line : header) table << "<!-- " << line << " -->\n";
  table << "\n| scene | planes right, arsurf | CGAL | curved right, arsurf | CGAL | arsurf ms | CGAL ms (+ normals) |\n"
        << "|---|---|---|---|---|---|---|\n";
  Tally all, allCgal;
  for (const auto& r : rows) {
    table << "| " << r.scene << " | " << ratio(r.ours.planesRight, r.ours.planes) << " | "
          << ratio(r.theirs.planesRight, r.theirs.planes) << " | " << ratio(r.ours.curvedRight, r.ours.curved)
          << " | " << ratio(r.theirs.curvedRight, r.theirs.curved) << " | " << fmt("%.1f", median(r.ours.ms))
          << " | " << fmt("%.0f (+ %.0f)", median(r.theirs.ms), median(r.normalsMs)) << " |\n";
    all.planes += r.ours.planes, all.planesRight += r.ours.planesRight;
    all.curved += r.ours.curved, all.curvedRight += r.ours.curvedRight;
    allCgal.planes += r.theirs.planes, allCgal.planesRight += r.theirs.planesRight;
    allCgal.curved += r.theirs.curved, allCgal.curvedRight += r.theirs.curvedRight;
  }
  table << "| all | " << ratio(all.planesRight, all.planes) << " | " << ratio(allCgal.planesRight, allCgal.planes)
        << " | " << ratio(all.curvedRight, all.curved) << " | " << ratio(allCgal.curvedRight, allCgal.curved)
        << " | | |\n";
  std::cout << "--- Markdown table ---\n\n" << table.str() << std::flush;
  if (!markdown.empty()) {
    const auto written = io::writeAtomically(markdown, [&](std::ostream& o) -> core::Status {
      o << table.str();
      if (!o) return core::makeError(markdown + ": write failed");
      return {};
    });
    if (!written) {
      std::cerr << "arsurf_type_bench: error: " << written.error().message << "\n";
      return 1;
    }
  }
  return 0;
}
