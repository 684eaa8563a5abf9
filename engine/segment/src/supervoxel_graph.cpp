// Building a SupervoxelGraph from any builder's per-point assignment and edges: renumbering, moments, normals.
#include "arsurf/segment/supervoxel_graph.h"

#include <algorithm>

#include "graph_rows.h"

namespace arsurf::segment {

SupervoxelGraph buildSupervoxelGraph(const core::Cloud& cloud, std::vector<std::int32_t> assignment,
                                     std::span<const std::pair<std::uint32_t, std::uint32_t>> edges,
                                     std::uint32_t minPoints) {
  SupervoxelGraph g;
  const std::size_t n = cloud.size();
  // Count points per raw id; ids may be sparse, so find the largest first.
  std::int32_t maxId = -1;
  for (std::int32_t a : assignment) maxId = std::max(maxId, a);
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(maxId + 1), 0);
  for (std::size_t i = 0; i < n; ++i)
    if (assignment[i] >= 0 && cloud.isValid(i)) ++counts[static_cast<std::size_t>(assignment[i])];
    else assignment[i] = -1;

  // Dense renumbering in order of first point, dropping supervoxels too small for a normal.
  std::vector<std::int32_t> remap(counts.size(), -1);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t a = assignment[i];
    if (a < 0) continue;
    if (remap[static_cast<std::size_t>(a)] == -1)
      remap[static_cast<std::size_t>(a)] = counts[static_cast<std::size_t>(a)] >= minPoints ? next++ : -2;
    assignment[i] = std::max<std::int32_t>(remap[static_cast<std::size_t>(a)], -1);
  }
  const auto m = static_cast<std::size_t>(next);

  g.pointToSupervoxel = std::move(assignment);
  listPoints(g, m);

  g.moments.resize(m);
  for (std::size_t sv = 0; sv < m; ++sv)
    for (std::uint32_t p : g.points(sv)) g.moments[sv].add(cloud.positions[p]);

  // Adjacency in the dense numbering: drop edges to dropped supervoxels.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  e.reserve(edges.size());
  for (auto [a, b] : edges) {
    if (a >= remap.size() || b >= remap.size()) continue;
    const std::int32_t ra = remap[a], rb = remap[b];
    if (ra < 0 || rb < 0) continue;
    e.emplace_back(static_cast<std::uint32_t>(ra), static_cast<std::uint32_t>(rb));
  }
  finishSupervoxelGraph(cloud, g, std::move(e));
  return g;
}

void finishSupervoxelGraph(const core::Cloud& cloud, SupervoxelGraph& g,
                           std::vector<std::pair<std::uint32_t, std::uint32_t>> edges) {
  const std::size_t m = g.moments.size();
  g.centroids.resize(m);
  g.normals.resize(m);
  g.inPlaneVariance.resize(m);
  g.planeVariance.resize(m);
  const auto origin = cloud.sensorOrigin();
  g.orientedNormals = origin.has_value();
  for (std::size_t s = 0; s < m; ++s) {
    const core::PcaFit fit = g.moments[s].pca();
    g.centroids[s] = fit.centroid;
    g.normals[s] = origin ? core::orientToward(fit.normal, fit.centroid, *origin) : fit.normal;
    g.inPlaneVariance[s] = fit.eigenvalues.y();
    g.planeVariance[s] = fit.eigenvalues.z();
  }

  // Adjacency: both directions of each edge in its rows (a counting sort by the first end, no global sort: builders
  // list an edge as often as their pieces touch), then each row sorted and its duplicates dropped.
  std::erase_if(edges, [m](const auto& e) { return e.first == e.second || e.first >= m || e.second >= m; });
  EdgeRows rows = bothWayRows(m, edges);
  g.adjOffsets.assign(m + 1, 0);
  g.adjIndices.clear();
  g.adjIndices.reserve(rows.all.size());
  for (std::size_t i = 0; i < m; ++i) {
    const auto row = rows.all.begin() + rows.start[i], end = rows.all.begin() + rows.start[i + 1];
    std::sort(row, end);
    g.adjIndices.insert(g.adjIndices.end(), row, std::unique(row, end));
    g.adjOffsets[i + 1] = static_cast<std::uint32_t>(g.adjIndices.size());
  }
  g.adjIndices.shrink_to_fit();
}

}  // namespace arsurf::segment
