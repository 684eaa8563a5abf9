// A benchmarked segmentation method: an untimed preparation of its input, then timed runs giving labels per point.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "arsurf/core/clock.h"
#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/result.h"

namespace arsurf::bench {

using Clock = std::chrono::steady_clock;
using core::msSince;
// The upper median (the middle one of an odd count); 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

struct StageTime {
  std::string name;  // "supervoxels", "vccs", "normals", ...
  double ms = 0.0;   // wall-clock milliseconds
};

struct MethodRun {
  std::vector<StageTime> stages;      // in the order the method runs them
  std::vector<std::uint32_t> labels;  // one per cloud point (missing points included); 0 = in no segment
  std::uint32_t segments = 0;         // distinct non-zero labels
  std::string note;                   // what else is worth printing ("2871 supervoxels, 64 seeds")
};

class Method {
 public:
  virtual ~Method() = default;
  // Turns the cloud into the method's own input (PCL clouds for PCL's methods). Not timed: for a PCL user this is
  // what loading a file gives, just as arsurf's loaded core::Cloud is for ours. The cloud outlives the method.
  virtual core::Status prepare(const core::Cloud& cloud) = 0;
  // One complete, timed run on the prepared input. Every run starts from scratch (nothing cached between runs).
  virtual core::Result<MethodRun> run() = 0;
  // Measurements of other kinds, after the timed runs (not in their totals), appended to the note.
  virtual std::string afterRuns() { return {}; }
};

struct MethodInfo {
  std::string key;             // the --methods name: "ours", "lccp", "omps", "rg"
  std::string label;           // the tables' name: "ours", "VCCS+LCCP", ...
  bool organizedOnly = false;  // needs an image grid (integral images)
};

// Every method, in table order; "ours" first, so that the others can be compared with it.
const std::vector<MethodInfo>& methodCatalogue();
const MethodInfo* findMethod(std::string_view key);

// The arsurf pipeline at default parameters (core::DetectParams{}) but for the supervoxel builder and the
// description's threads.
std::unique_ptr<Method> makeOurs(core::SupervoxelParams::Method supervoxels, int threads);
// PCL's VCCS with `supervoxels` (ours' defaults, so both start from the same over-segmentation), then
// pcl::LCCPSegmentation (Stein et al. 2014) with the PCL tutorial's settings.
std::unique_ptr<Method> makeVccsLccp(const core::SupervoxelParams& supervoxels);
// pcl::IntegralImageNormalEstimation + pcl::OrganizedMultiPlaneSegmentation (planes only; organized clouds).
std::unique_ptr<Method> makeOrganizedMultiPlane();
// pcl::NormalEstimation (k nearest) + pcl::RegionGrowing, as in PCL's region growing tutorial.
std::unique_ptr<Method> makeRegionGrowing();
// One of the above by key; nullptr for an unknown key.
std::unique_ptr<Method> makeMethod(std::string_view key);

// "PCL 1.13.0", for the report header.
std::string pclVersion();

}  // namespace arsurf::bench
