// Compressed rows for the builders' graph steps, by counting sorts: an edge list's rows, and the point lists.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

struct EdgeRows {
  std::vector<std::uint32_t> start;  // the row of i: all[start[i] .. start[i + 1]), in the list's order
  std::vector<std::uint32_t> all;
};

// An edge list as rows, each edge in both of its ends' rows, in the list's order. Every end must be below m;
// duplicates stay.
inline EdgeRows bothWayRows(std::size_t m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  EdgeRows r;
  r.start.assign(m + 1, 0);
  for (auto [a, b] : edges) ++r.start[a + 1], ++r.start[b + 1];
  for (std::size_t i = 0; i < m; ++i) r.start[i + 1] += r.start[i];
  r.all.resize(r.start[m]);
  std::vector<std::uint32_t> fill(r.start.begin(), r.start.end() - 1);
  for (auto [a, b] : edges) r.all[fill[a]++] = b, r.all[fill[b]++] = a;
  return r;
}

// g's point lists (pointOffsets, pointIndices) from its per-point assignment to m supervoxels, each list in
// cloud order.
inline void listPoints(SupervoxelGraph& g, std::size_t m) {
  const std::vector<std::int32_t>& a = g.pointToSupervoxel;
  g.pointOffsets.assign(m + 1, 0);
  for (std::int32_t s : a)
    if (s >= 0) ++g.pointOffsets[std::size_t(s) + 1];
  for (std::size_t s = 0; s < m; ++s) g.pointOffsets[s + 1] += g.pointOffsets[s];
  g.pointIndices.resize(g.pointOffsets[m]);
  std::vector<std::uint32_t> fill(g.pointOffsets.begin(), g.pointOffsets.end() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] >= 0) g.pointIndices[fill[std::size_t(a[i])]++] = std::uint32_t(i);
}

}  // namespace arsurf::segment
