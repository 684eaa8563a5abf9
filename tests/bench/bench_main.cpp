// arsurf_bench: ours against PCL's VCCS+LCCP, OrganizedMultiPlane and RegionGrowing on the same clouds, in one run.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "arsurf/core/memory.h"
#include "arsurf/io/cloud_io.h"
#include "bench_clouds.h"
#include "bench_method.h"
#include "bench_report.h"
#include "isolated_run.h"

namespace {

using namespace arsurf;
using namespace arsurf::bench;

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

std::string methodKeys() {
  std::vector<std::string> keys;
  for (const auto& m : methodCatalogue()) keys.push_back(m.key);
  return join(keys);
}

}  // namespace

int main(int argc, char** argv) {
  // Belt and braces for "single-threaded": none of the classes used spawns threads, but a PCL or Eigen built with
  // OpenMP would read this before its first parallel region.
  setenv("OMP_NUM_THREADS", "1", 1);
  // Every method, ours and PCL's, runs with the allocator keeping freed memory (see keepFreedMemory): repeated
  // runs then measure the work, not this virtual machine's page faults.
  arsurf::core::keepFreedMemory();

  CLI::App app{"arsurf_bench: times ours and PCL's segmentations on the same clouds, with peak memory and quality"};
  int repeats = 5;
  bool quick = false;
  std::string clouds = join(defaultCloudNames());
  std::string methods = methodKeys();
  const char* env = std::getenv("ARSURF_DATA");
  std::string dataDir = (env && *env) ? env : ARSURF_DATA_DIR_DEFAULT;
  std::string markdown;
  app.add_option("--repeat", repeats, "runs per (cloud, method); the median is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--quick", quick, "one run each (same as --repeat 1)");
  app.add_option("--clouds", clouds,
                 "comma-separated: names of the default set, learnN, builtin:SPEC, or cloud file paths")
      ->capture_default_str();
  app.add_option("--methods", methods, "comma-separated, from " + methodKeys())->capture_default_str();
  app.add_option("--data", dataDir, "the shared data folder (default: $ARSURF_DATA, else the CMake ARSURF_DATA_DIR)")
      ->capture_default_str();
  app.add_option("--markdown", markdown, "also write the Markdown table to this file");
  CLI11_PARSE(app, argc, argv);
  if (quick) repeats = 1;
  dataDir = std::filesystem::path(dataDir).lexically_normal().string();

  std::vector<MethodInfo> chosen;
  for (const auto& key : splitList(methods)) {
    const MethodInfo* m = findMethod(key);
    if (!m) {
      std::cerr << "arsurf_bench: error: --methods: unknown method '" << key << "' (methods: " << methodKeys() << ")\n";
      return 2;
    }
    chosen.push_back(*m);
  }
  const auto cloudNames = splitList(clouds);
  if (chosen.empty() || cloudNames.empty()) {
    std::cerr << "arsurf_bench: error: nothing to run (--clouds and --methods must name at least one each)\n";
    return 2;
  }

  const auto machine = machineLines(repeats);
  for (const auto& line : machine) std::cout << line << "\n";
  std::cout << "Data: " << dataDir << "\n\n";

  // Progress on a terminal only, so that a redirected report stays clean.
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::vector<CloudResult> results;
  for (const auto& name : cloudNames) {
    CloudResult r{resolveCloud(name, dataDir), {}, {}};
    if (auto why = unavailable(r.cloud)) {
      r.skipped = *why;
    } else {
      for (const auto& m : chosen) {
        if (tty) std::cerr << "  " << r.cloud.name << ": " << m.label << " ×" << repeats << " ...\n";
        r.methods.push_back({m, measureIsolated(r.cloud, m, repeats)});
      }
    }
    printCloudBlock(std::cout, r);
    results.push_back(std::move(r));
  }

  const std::string table = markdownTable(results, machine);
  std::cout << "--- Markdown table ---\n\n" << table << std::flush;
  if (!markdown.empty()) {
    const auto s = io::writeAtomically(
        markdown,
        [&](std::ostream& o) -> core::Status {
          o << table;
          if (!o) return core::makeError(markdown + ": write failed");
          return {};
        });
    if (!s) {
      std::cerr << "arsurf_bench: error: " << s.error().message << "\n";
      return 1;
    }
    std::cout << "\nwrote " << markdown << "\n";
  }
  return 0;
}
