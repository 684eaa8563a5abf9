// The benchmark's output: a block per cloud for reading, and one Markdown table for the README.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "bench_clouds.h"
#include "bench_method.h"
#include "isolated_run.h"

namespace arsurf::bench {

// printf-style formatting (GCC 12 has no std::format), up to 511 characters.
[[gnu::format(printf, 1, 2)]] std::string fmt(const char* f, ...);

struct MethodResult {
  MethodInfo method;
  Measurement measurement;
};

struct CloudResult {
  CloudSpec cloud;
  std::string skipped;                // non-empty: why no method was run on it
  std::vector<MethodResult> methods;  // in --methods order
};

// The machine, one line each: CPU model (/proc/cpuinfo), logical CPUs, load average; system, compiler, PCL, build.
std::vector<std::string> systemLines();

// The machine and the settings, one line each: CPU model (/proc/cpuinfo), logical CPUs, load average, build, PCL,
// repeats.
std::vector<std::string> machineLines(int repeats);

// Every method's stage times, total (with the ratio to ours), peak memory and quality on one cloud.
void printCloudBlock(std::ostream& out, const CloudResult& result);

// One row per cloud × method, preceded by `machine` (machineLines() from the start of the run); for the README.
std::string markdownTable(const std::vector<CloudResult>& results, const std::vector<std::string>& machine);

}  // namespace arsurf::bench
