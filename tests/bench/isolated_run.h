// One (cloud, method) measured in a fork()ed child process: median times, peak memory of its own, and quality.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench_clouds.h"
#include "bench_method.h"

namespace arsurf::bench {

// Scores against the ground truth (eval::evaluate), for the method's labels of the last repeat.
struct Quality {
  int groundTruthRegions = 0;
  int machineRegions = 0;
  int correct = 0;                 // Hoover correct detections at T = 0.8
  double f1 = 0.0;                 // IoU-matched F1 at IoU >= 0.75
  std::optional<double> tableIou;  // mOSD: best IoU of any segment with the whole table (GT labels 1–9)
};

struct Measurement {
  std::string error;  // empty when the method ran; else why not (load failure, method error, crash)
  std::uint32_t width = 0, height = 0;
  std::uint64_t validPoints = 0;
  int repeats = 0;
  std::vector<StageTime> stages;  // each stage's median over the repeats, in the method's order
  double totalMs = 0.0;           // median of the per-repeat wall-clock totals (the whole run(), not a sum of medians)
  double fastestMs = 0.0, slowestMs = 0.0;
  double loadedMb = 0.0;             // VmRSS once the cloud was loaded and prepared: the baseline "the loaded cloud"
  double peakMb = 0.0;               // ru_maxrss over the runs (the high-water mark is reset after loading, see .cpp)
  bool peakIncludesLoading = false;  // the reset failed: peakMb may be the loader's own peak
  std::uint32_t segments = 0;
  std::string note;
  std::optional<Quality> quality;  // when the cloud carries ground truth

  bool ok() const { return error.empty(); }
  double peakAboveCloudMb() const { return peakMb - loadedMb; }
};

// Runs `method` `repeats` times on `cloud` in a child process, which loads the cloud itself, so that the parent
// never holds a cloud and each child's peak memory is its own. A child that crashes is reported as an error
// (with its signal), not a crash of the benchmark.
Measurement measureIsolated(const CloudSpec& cloud, const MethodInfo& method, int repeats);

}  // namespace arsurf::bench
