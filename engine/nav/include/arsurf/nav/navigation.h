// Paths over the walkable graph: A* for one-off queries, D* Lite (Koenig & Likhachev 2002, the optimized version of
// their Fig. 4) for agents that move and re-plan when obstacles come and go. Both use the straight-line distance as
// the heuristic, which never overestimates (an edge costs at least its length), so both find shortest paths.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "arsurf/nav/navmap.h"

namespace arsurf::nav {

struct Path {
  std::vector<std::uint32_t> nodes;  // start … goal
  double cost = 0.0;                 // sum of the edge costs (m, when there is no slope penalty)
  double lengthM = 0.0;              // sum of the straight segments between the nodes' positions
};

// Node n is passable unless blocked[n] (blocked may be empty: nothing blocked). nullopt: no path.
std::optional<Path> aStar(const WalkGraph& g, std::uint32_t start, std::uint32_t goal,
                          const std::vector<std::uint8_t>& blocked = {});

// The path pulled straight where the ground allows (string pulling): a subsequence of its nodes — the start, the
// corners, the goal — such that each straight segment between them runs over walkable, unblocked voxels within a
// step of the line's height all along (checked every quarter voxel). Never longer than the path; what an agent
// walks and a viewer draws, where the graph path zigzags along the voxels' eight directions.
Path smoothPath(const NavMap& map, const Path& path, const std::vector<std::uint8_t>& blocked = {});

// An obstacle standing on the walkable ground: a vertical cylinder (along up) of `radiusM` whose base is at `base`.
struct Obstacle {
  Eigen::Vector3f base = Eigen::Vector3f::Zero();
  float radiusM = 0.1f;
};

// The nodes an obstacle takes away: those whose position is within radius + the agent's radius of its axis, and
// within the agent's height of its base along up.
std::vector<std::uint32_t> nodesBlockedBy(const NavMap& map, const Obstacle& o);

// All the obstacles' nodes as a mask over the map's nodes (1 = blocked), as aStar and smoothPath take it.
std::vector<std::uint8_t> blockedMask(const NavMap& map, const std::vector<Obstacle>& obstacles);

// D* Lite: plans from the goal back, so that when the agent moves (setStart) and nodes are blocked or unblocked
// (setBlocked) only the affected part of the search is repaired by plan().
class DStarLite {
 public:
  DStarLite(const WalkGraph& g, std::uint32_t start, std::uint32_t goal);

  void setStart(std::uint32_t start);
  void setBlocked(std::uint32_t node, bool blocked);
  bool blocked(std::uint32_t node) const { return blocked_[node] != 0; }
  // Repairs the search; nullopt when the goal cannot be reached from the start.
  std::optional<Path> plan();
  std::size_t expansions() const { return expansions_; }  // nodes expanded by all plan() calls so far

 private:
  struct Key {
    double k1, k2;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  };
  double cost(std::uint32_t u, const Edge& e) const;
  double h(std::uint32_t a, std::uint32_t b) const;
  Key key(std::uint32_t s) const;
  void updateVertex(std::uint32_t u);
  double bestRhs(std::uint32_t u) const;
  void push(std::uint32_t u, Key k);
  void erase(std::uint32_t u);
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);

  const WalkGraph& g_;
  std::uint32_t start_, goal_, last_;
  double km_ = 0.0;
  std::vector<double> gv_, rhs_;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::pair<Key, std::uint32_t>> heap_;  // binary min-heap on Key
  std::vector<std::int64_t> where_;                  // node → heap position, −1 when not queued
  std::size_t expansions_ = 0;
  bool pending_ = true;  // something changed since the last plan()
};

}  // namespace arsurf::nav
