// Small-supervoxel absorption, shared by the fast builders.
#include "fast_common.h"

namespace arsurf::segment::fast {

std::vector<std::uint32_t> absorptionTargets(const std::vector<core::Moments>& moments, const Edges& edges,
                                             double smallPoints,
                                             const std::function<double(const core::Moments&)>& maxMeanSquaredDistance) {
  const std::size_t m = moments.size();
  // Adjacency as compressed rows, both directions.
  std::vector<std::uint32_t> offsets(m + 1, 0), adj(2 * edges.size());
  for (auto [a, b] : edges) ++offsets[a + 1], ++offsets[b + 1];
  for (std::size_t i = 0; i < m; ++i) offsets[i + 1] += offsets[i];
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (auto [a, b] : edges) adj[fill[a]++] = b, adj[fill[b]++] = a;
  }
  std::vector<core::Plane> planes(m);
  std::vector<bool> host(m);
  for (std::size_t s = 0; s < m; ++s) {
    host[s] = moments[s].weight() >= smallPoints;
    if (host[s]) planes[s] = moments[s].pca().plane();
  }
  std::vector<std::uint32_t> into(m);
  for (std::size_t s = 0; s < m; ++s) {
    into[s] = std::uint32_t(s);
    if (host[s]) continue;
    double best = maxMeanSquaredDistance(moments[s]);
    for (std::uint32_t k = offsets[s]; k < offsets[s + 1]; ++k) {
      const std::uint32_t t = adj[k];
      if (!host[t]) continue;
      const double d = moments[s].meanSquaredDistance(planes[t]);
      if (d <= best) best = d, into[s] = t;
    }
  }
  return into;
}

std::vector<std::int32_t> mergeAbsorbed(const std::vector<std::uint32_t>& into, std::vector<core::Moments>& moments,
                                        Edges& edges) {
  const std::size_t m = moments.size();
  std::vector<std::int32_t> id(m, -1);
  std::int32_t next = 0;
  for (std::size_t s = 0; s < m; ++s)
    if (into[s] == s) id[s] = next++;
  for (std::size_t s = 0; s < m; ++s) id[s] = id[into[s]];
  if (std::size_t(next) == m) return id;
  std::vector<core::Moments> merged(static_cast<std::size_t>(next));
  for (std::size_t s = 0; s < m; ++s) merged[std::size_t(id[s])].merge(moments[s]);
  moments = std::move(merged);
  for (auto& [x, y] : edges) x = std::uint32_t(id[x]), y = std::uint32_t(id[y]);
  return id;
}

}  // namespace arsurf::segment::fast
