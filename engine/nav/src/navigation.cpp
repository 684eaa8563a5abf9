#include "arsurf/nav/navigation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace arsurf::nav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double distance(const WalkGraph& g, std::uint32_t a, std::uint32_t b) {
  return double((g.position[a] - g.position[b]).norm());
}

void finish(const WalkGraph& g, Path& p) {
  p.lengthM = 0.0;
  for (std::size_t k = 1; k < p.nodes.size(); ++k) p.lengthM += distance(g, p.nodes[k - 1], p.nodes[k]);
}

}  // namespace

std::optional<Path> aStar(const WalkGraph& g, std::uint32_t start, std::uint32_t goal,
                          const std::vector<std::uint8_t>& blocked) {
  const std::size_t n = g.nodes();
  if (start >= n || goal >= n) return std::nullopt;
  auto isBlocked = [&](std::uint32_t v) { return !blocked.empty() && blocked[v]; };
  if (isBlocked(start) || isBlocked(goal)) return std::nullopt;
  std::vector<double> best(n, kInf);
  std::vector<std::uint32_t> from(n, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint8_t> closed(n, 0);
  using Item = std::pair<double, std::uint32_t>;  // (f = g + h, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  best[start] = 0.0;
  open.emplace(distance(g, start, goal), start);
  while (!open.empty()) {
    const std::uint32_t u = open.top().second;
    open.pop();
    if (closed[u]) continue;  // a stale entry
    if (u == goal) break;
    closed[u] = 1;
    for (const Edge& e : g.neighbours(u)) {
      if (closed[e.to] || isBlocked(e.to)) continue;
      const double c = best[u] + double(e.cost);
      if (c < best[e.to]) {
        best[e.to] = c, from[e.to] = u;
        open.emplace(c + distance(g, e.to, goal), e.to);
      }
    }
  }
  if (best[goal] == kInf) return std::nullopt;
  Path p;
  p.cost = best[goal];
  for (std::uint32_t v = goal; v != start; v = from[v]) p.nodes.push_back(v);
  p.nodes.push_back(start);
  std::reverse(p.nodes.begin(), p.nodes.end());
  finish(g, p);
  return p;
}

Path smoothPath(const NavMap& map, const Path& path, const std::vector<std::uint8_t>& blocked) {
  if (path.nodes.size() < 3) return path;
  const WalkGraph& g = map.graph;
  const VoxelGrid& grid = map.grid;
  const float maxRise = map.params.stepHeightM + 0.5f * grid.sizeM;
  const Eigen::Vector3f up = map.up.direction;
  // Is the straight segment from node a to node b over walkable ground all along?
  auto clear = [&](std::uint32_t a, std::uint32_t b) {
    const Eigen::Vector3f pa = g.position[a], pb = g.position[b];
    const int samples = std::max(1, static_cast<int>(std::ceil((pb - pa).norm() / (0.25f * grid.sizeM))));
    for (int k = 1; k < samples; ++k) {
      const Eigen::Vector3f q = pa + (pb - pa) * (float(k) / float(samples));
      const Eigen::Vector3i c = grid.coordOf(q);
      bool ground = false;
      for (int dz = -1; dz <= 1 && !ground; ++dz) {
        const auto v = grid.find(c + Eigen::Vector3i(0, 0, dz));
        if (!v || map.voxelNode[*v] < 0) continue;
        const auto n = static_cast<std::uint32_t>(map.voxelNode[*v]);
        ground = (blocked.empty() || !blocked[n]) && std::abs(up.dot(g.position[n] - q)) <= maxRise;
      }
      if (!ground) return false;
    }
    return true;
  };
  Path out;
  out.nodes.push_back(path.nodes.front());
  for (std::size_t i = 0; i + 1 < path.nodes.size();) {
    std::size_t j = i + 1;
    while (j + 1 < path.nodes.size() && clear(path.nodes[i], path.nodes[j + 1])) ++j;
    out.nodes.push_back(path.nodes[j]);
    i = j;
  }
  finish(g, out);
  out.cost = path.cost;  // the graph cost of the route it follows
  return out;
}

std::vector<std::uint32_t> nodesBlockedBy(const NavMap& map, const Obstacle& o) {
  std::vector<std::uint32_t> out;
  const Eigen::Vector3f up = map.up.direction;
  const float reach = o.radiusM + map.params.agentRadiusM;
  for (std::uint32_t n = 0; n < map.graph.nodes(); ++n) {
    const Eigen::Vector3f d = map.graph.position[n] - o.base;
    const float vertical = up.dot(d);
    const float across = (d - vertical * up).norm();
    if (across < reach && std::abs(vertical) <= map.params.agentHeightM) out.push_back(n);
  }
  return out;
}

std::vector<std::uint8_t> blockedMask(const NavMap& map, const std::vector<Obstacle>& obstacles) {
  std::vector<std::uint8_t> blocked(map.graph.nodes(), 0);
  for (const Obstacle& o : obstacles)
    for (std::uint32_t n : nodesBlockedBy(map, o)) blocked[n] = 1;
  return blocked;
}

// ---- D* Lite (Koenig & Likhachev 2002, Fig. 4): g and rhs are distances to the goal; the queue holds the
// inconsistent nodes (g ≠ rhs); km keeps old keys valid as the start moves.

DStarLite::DStarLite(const WalkGraph& g, std::uint32_t start, std::uint32_t goal)
    : g_(g), start_(start), goal_(goal), last_(start), gv_(g.nodes(), kInf), rhs_(g.nodes(), kInf),
      blocked_(g.nodes(), 0), where_(g.nodes(), -1) {
  rhs_[goal_] = 0.0;
  push(goal_, {h(start_, goal_), 0.0});
}

double DStarLite::h(std::uint32_t a, std::uint32_t b) const { return distance(g_, a, b); }

double DStarLite::cost(std::uint32_t u, const Edge& e) const {
  return blocked_[u] || blocked_[e.to] ? kInf : double(e.cost);
}

DStarLite::Key DStarLite::key(std::uint32_t s) const {
  const double m = std::min(gv_[s], rhs_[s]);
  return {m + h(start_, s) + km_, m};
}

double DStarLite::bestRhs(std::uint32_t u) const {
  double best = kInf;
  for (const Edge& e : g_.neighbours(u)) best = std::min(best, cost(u, e) + gv_[e.to]);
  return best;
}

void DStarLite::siftUp(std::size_t i) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!(heap_[i].first < heap_[parent].first)) break;
    std::swap(heap_[i], heap_[parent]);
    where_[heap_[i].second] = std::int64_t(i);
    where_[heap_[parent].second] = std::int64_t(parent);
    i = parent;
  }
}

void DStarLite::siftDown(std::size_t i) {
  for (;;) {
    std::size_t smallest = i;
    for (std::size_t c = 2 * i + 1; c <= 2 * i + 2 && c < heap_.size(); ++c)
      if (heap_[c].first < heap_[smallest].first) smallest = c;
    if (smallest == i) return;
    std::swap(heap_[i], heap_[smallest]);
    where_[heap_[i].second] = std::int64_t(i);
    where_[heap_[smallest].second] = std::int64_t(smallest);
    i = smallest;
  }
}

void DStarLite::push(std::uint32_t u, Key k) {
  heap_.push_back({k, u});
  where_[u] = std::int64_t(heap_.size() - 1);
  siftUp(heap_.size() - 1);
}

void DStarLite::erase(std::uint32_t u) {
  const auto i = static_cast<std::size_t>(where_[u]);
  where_[u] = -1;
  if (i + 1 != heap_.size()) {
    const std::uint32_t moved = heap_.back().second;
    heap_[i] = heap_.back();
    heap_.pop_back();
    where_[moved] = std::int64_t(i);
    siftUp(i);
    siftDown(static_cast<std::size_t>(where_[moved]));
  } else {
    heap_.pop_back();
  }
}

void DStarLite::updateVertex(std::uint32_t u) {
  const bool queued = where_[u] >= 0;
  if (gv_[u] != rhs_[u]) {
    if (queued) {
      const auto i = static_cast<std::size_t>(where_[u]);
      heap_[i].first = key(u);
      siftUp(i);
      siftDown(static_cast<std::size_t>(where_[u]));
    } else {
      push(u, key(u));
    }
  } else if (queued) {
    erase(u);
  }
}

void DStarLite::setStart(std::uint32_t start) {
  if (start == start_) return;
  // Keys in the queue were computed from the old start; adding the distance moved to km keeps them lower bounds of
  // the keys computed from the new one (the paper does this when it next sees a change; doing it on every move is
  // equally valid and does not depend on the order of moves and changes).
  start_ = start;
  km_ += h(last_, start_);
  last_ = start_;
  pending_ = true;
}

void DStarLite::setBlocked(std::uint32_t b, bool blocked) {
  if ((blocked_[b] != 0) == blocked) return;
  // Every edge touching b changes cost (both directions): note the old costs, flip, then repair the rhs values that
  // depended on them.
  std::vector<double> before;
  for (const Edge& e : g_.neighbours(b)) before.push_back(cost(b, e));
  blocked_[b] = blocked ? 1 : 0;
  std::size_t k = 0;
  for (const Edge& e : g_.neighbours(b)) {
    const double oldCost = before[k++], newCost = cost(b, e);
    if (oldCost == newCost) continue;
    const std::uint32_t n = e.to;
    for (const auto& [u, v] : {std::pair{n, b}, std::pair{b, n}}) {  // the edge u → v
      if (u == goal_) continue;
      if (oldCost > newCost) {
        rhs_[u] = std::min(rhs_[u], newCost + gv_[v]);
      } else if (rhs_[u] == oldCost + gv_[v]) {
        rhs_[u] = bestRhs(u);
      }
      updateVertex(u);
    }
  }
  pending_ = true;
}

std::optional<Path> DStarLite::plan() {
  if (pending_) {
    // ComputeShortestPath, run until no queued key is at or below the start's: the paper stops at "below", which
    // leaves nodes whose key ties the start's inconsistent — harmless for the agent's next step, but a grid with a
    // Euclidean heuristic ties often, and the whole path is walked below. Edge costs and distances are floats, so
    // the allowance for rounding is 1e-6 relative (tested against A* over thousands of grid queries).
    auto due = [&] {
      const Key ks = key(start_), top = heap_.front().first;
      return top.k1 <= ks.k1 + 1e-6 * std::max(1.0, std::abs(ks.k1)) || rhs_[start_] > gv_[start_];
    };
    while (!heap_.empty() && due()) {
      const std::uint32_t u = heap_.front().second;
      const Key oldKey = heap_.front().first, newKey = key(u);
      ++expansions_;
      if (oldKey < newKey) {
        heap_.front().first = newKey;
        siftDown(0);
      } else if (gv_[u] > rhs_[u]) {
        gv_[u] = rhs_[u];
        erase(u);
        for (const Edge& e : g_.neighbours(u))
          if (e.to != goal_) {
            rhs_[e.to] = std::min(rhs_[e.to], cost(e.to, Edge{u, e.cost}) + gv_[u]);
            updateVertex(e.to);
          }
      } else {
        const double oldG = gv_[u];
        gv_[u] = kInf;
        for (const Edge& e : g_.neighbours(u))
          if (e.to != goal_ && rhs_[e.to] == cost(e.to, Edge{u, e.cost}) + oldG) {
            rhs_[e.to] = bestRhs(e.to);
            updateVertex(e.to);
          }
        if (u != goal_) rhs_[u] = bestRhs(u);
        updateVertex(u);
      }
    }
    pending_ = false;
  }
  // The optimized version may stop with the start over-consistent (rhs < g = ∞): rhs(start) is its distance.
  if (blocked_[start_] || rhs_[start_] == kInf) return std::nullopt;
  // Walk down g: from each node to the neighbour minimizing c + g (a shortest path, by D* Lite's invariant).
  Path p;
  p.nodes.push_back(start_);
  for (std::uint32_t u = start_; u != goal_;) {
    double best = kInf;
    std::uint32_t next = u;
    for (const Edge& e : g_.neighbours(u)) {
      const double c = cost(u, e) + gv_[e.to];
      if (c < best) best = c, next = e.to;
    }
    if (best == kInf || p.nodes.size() > g_.nodes()) return std::nullopt;
    for (const Edge& e : g_.neighbours(u))
      if (e.to == next) {
        p.cost += double(e.cost);
        break;
      }
    u = next;
    p.nodes.push_back(u);
  }
  finish(g_, p);
  return p;
}

}  // namespace arsurf::nav
