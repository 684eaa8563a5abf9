// Wall-clock milliseconds since a point in time: the stage times of the pipeline, the commands, the viewer and the
// benchmarks, all measured the same way.
#pragma once

#include <chrono>

namespace arsurf::core {

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace arsurf::core
