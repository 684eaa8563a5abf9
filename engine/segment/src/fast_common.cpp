// Small-supervoxel absorption, shared by the fast builders.
#include "fast_common.h"

#include "graph_rows.h"

namespace arsurf::segment::fast {

std::vector<std::uint32_t> absorptionTargets(const std::vector<core::Moments>& moments, const Edges& edges,
                                             double smallPoints,
                                             const std::function<double(const core::Moments&)>& maxMeanSquaredDistance) {
  const std::size_t m = moments.size();
  const EdgeRows rows = bothWayRows(m, edges);
  // A host's plane is fitted when a small neighbour first asks for it: most hosts have none.
  std::vector<core::Plane> planes(m);
  std::vector<char> host(m), fitted(m, 0);
  for (std::size_t s = 0; s < m; ++s) host[s] = moments[s].weight() >= smallPoints;
  std::vector<std::uint32_t> into(m);
  for (std::size_t s = 0; s < m; ++s) {
    into[s] = std::uint32_t(s);
    if (host[s]) continue;
    double best = maxMeanSquaredDistance(moments[s]);
    for (std::uint32_t k = rows.start[s]; k < rows.start[s + 1]; ++k) {
      const std::uint32_t t = rows.all[k];
      if (!host[t]) continue;
      if (!fitted[t]) planes[t] = moments[t].pca().plane(), fitted[t] = 1;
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
