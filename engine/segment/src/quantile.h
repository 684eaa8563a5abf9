// The point-weighted quantile that refinement and the noise measurement take over supervoxels.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace arsurf::segment {

// The point-weighted q-quantile of (value, points) pairs (the smallest value whose pairs up to it hold q of the
// points); reorders them. 0 when empty. By selection, not sorting (linear: nth_element on a shrinking range), as
// it runs for every surface and piece.
inline float weightedQuantile(std::vector<std::pair<float, std::uint32_t>>& v, std::uint64_t num, std::uint64_t den) {
  if (v.empty()) return 0.0f;
  std::uint64_t total = 0;
  for (const auto& e : v) total += e.second;
  const std::uint64_t target = total * num;  // the answer is where acc * den first reaches it
  auto lo = v.begin(), hi = v.end();
  std::uint64_t before = 0;  // the points of the pairs below lo
  for (;;) {
    const auto mid = lo + (hi - lo) / 2;
    std::nth_element(lo, mid, hi);
    std::uint64_t left = before;
    for (auto it = lo; it != mid; ++it) left += it->second;
    if (left * den >= target && mid != lo) {
      hi = mid;  // reached below mid
    } else if ((left + mid->second) * den >= target || mid + 1 == hi) {
      return mid->first;
    } else {
      before = left + mid->second;
      lo = mid + 1;
    }
  }
}

// The 10th, 50th and 90th point-weighted percentiles of (value, points) pairs.
struct Deciles {
  float p10 = 0.0f, median = 0.0f, p90 = 0.0f;
};
inline Deciles deciles(std::vector<std::pair<float, std::uint32_t>> v) {
  Deciles d;
  d.p10 = weightedQuantile(v, 1, 10);
  d.median = weightedQuantile(v, 1, 2);
  d.p90 = weightedQuantile(v, 9, 10);
  return d;
}

}  // namespace arsurf::segment
