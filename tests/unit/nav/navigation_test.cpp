// Paths: they never cross an obstacle or leave the walkable graph; blocking the only corridor gives "no path" and
// unblocking it restores the path; D* Lite's paths are as short as A*'s over many random queries, obstacle changes
// and moves of the agent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "arsurf/nav/navigation.h"
#include "nav_fixtures.h"

namespace arsurf::nav {
namespace {

// Two 2 × 2 m rooms side by side, split by a 1 m wall along x = 2 with a 60 cm door at y in [0.9, 1.5].
core::Cloud twoRoomsWithADoor() {
  core::Rng rng(21);
  core::Cloud c;
  test::addRect(c, Eigen::Vector3f::Zero(), {4, 0, 0}, {0, 2, 0}, 0.01f, 0.002f, rng);
  for (const auto& [y0, y1] : {std::pair{0.0f, 0.9f}, std::pair{1.5f, 2.0f}}) {
    test::addRect(c, Eigen::Vector3f(1.98f, y0, 0), {0, y1 - y0, 0}, {0, 0, 1}, 0.01f, 0.002f, rng);
    test::addRect(c, Eigen::Vector3f(2.02f, y0, 0), {0, y1 - y0, 0}, {0, 0, 1}, 0.01f, 0.002f, rng);
  }
  c.up = Eigen::Vector3f::UnitZ();
  return c;
}

bool isEdge(const WalkGraph& g, std::uint32_t a, std::uint32_t b) {
  for (const Edge& e : g.neighbours(a))
    if (e.to == b) return true;
  return false;
}

void expectValid(const WalkGraph& g, const Path& p, std::uint32_t s, std::uint32_t t,
                 const std::vector<std::uint8_t>& blocked) {
  ASSERT_FALSE(p.nodes.empty());
  EXPECT_EQ(p.nodes.front(), s);
  EXPECT_EQ(p.nodes.back(), t);
  for (std::size_t k = 0; k < p.nodes.size(); ++k) {
    EXPECT_TRUE(blocked.empty() || !blocked[p.nodes[k]]) << "the path crosses a blocked node";
    EXPECT_TRUE(k == 0 || isEdge(g, p.nodes[k - 1], p.nodes[k])) << "the path leaves the walkable graph";
  }
}

TEST(Navigation, BlockingTheOnlyDoorGivesNoPathAndUnblockingItRestoresThePath) {
  auto map = buildNavMap(twoRoomsWithADoor(), nullptr, NavParams{});
  ASSERT_TRUE(map.ok()) << map.error().message;
  const WalkGraph& g = map->graph;
  const auto s = map->nearestNode({1.0f, 1.0f, 0.0f}, 0.1f), t = map->nearestNode({3.0f, 1.0f, 0.0f}, 0.1f);
  ASSERT_TRUE(s && t);
  auto open = aStar(g, *s, *t);
  ASSERT_TRUE(open.has_value());
  expectValid(g, *open, *s, *t, {});
  bool throughDoor = false;
  for (std::uint32_t n : open->nodes) {
    const Eigen::Vector3f& x = g.position[n];
    if (std::abs(x.x() - 2.0f) < 0.05f) throughDoor = x.y() > 0.9f && x.y() < 1.5f;
  }
  EXPECT_TRUE(throughDoor);
  EXPECT_GT(open->lengthM, 2.0) << "no shorter than the straight line";
  EXPECT_LT(open->lengthM, 2.0 * 1.15);

  // A tower in the door (20 cm radius; with the agent's 10 cm, 30 cm each way: the whole 60 cm door).
  const Obstacle tower{{2.0f, 1.2f, 0.0f}, 0.2f};
  std::vector<std::uint8_t> blocked(g.nodes(), 0);
  for (std::uint32_t n : nodesBlockedBy(*map, tower)) blocked[n] = 1;
  EXPECT_FALSE(aStar(g, *s, *t, blocked).has_value()) << "A*: no path";
  DStarLite d(g, *s, *t);
  ASSERT_TRUE(d.plan().has_value());
  for (std::uint32_t n : nodesBlockedBy(*map, tower)) d.setBlocked(n, true);
  EXPECT_FALSE(d.plan().has_value()) << "D* Lite: no path";
  for (std::uint32_t n : nodesBlockedBy(*map, tower)) d.setBlocked(n, false);
  auto back = d.plan();
  ASSERT_TRUE(back.has_value()) << "the path is back once the tower is gone";
  EXPECT_NEAR(back->cost, open->cost, 1e-6 * open->cost);
  expectValid(g, *back, *s, *t, {});

  // A smaller tower beside the path: the new path goes around it, never within its reach.
  const Obstacle small{{1.5f, 1.0f, 0.0f}, 0.1f};
  std::vector<std::uint8_t> b2(g.nodes(), 0);
  for (std::uint32_t n : nodesBlockedBy(*map, small)) b2[n] = 1, d.setBlocked(n, true);
  auto around = d.plan();
  ASSERT_TRUE(around.has_value());
  expectValid(g, *around, *s, *t, b2);
  for (std::uint32_t n : around->nodes) {
    const Eigen::Vector3f dxy = g.position[n] - small.base;
    EXPECT_GE(std::hypot(dxy.x(), dxy.y()), small.radiusM + map->params.agentRadiusM - 1e-4f);
  }
  EXPECT_GT(around->cost, open->cost);

  // Pulled straight: the same ends, fewer corners, no longer, and every point of every segment still over
  // unblocked ground: clear of the tower's reach to within the voxels' half-diagonal (the test is per voxel).
  const Path straight = smoothPath(map.value(), *around, b2);
  EXPECT_EQ(straight.nodes.front(), around->nodes.front());
  EXPECT_EQ(straight.nodes.back(), around->nodes.back());
  EXPECT_LT(straight.nodes.size(), around->nodes.size() / 2);
  EXPECT_LE(straight.lengthM, around->lengthM + 1e-9);
  EXPECT_GE(straight.lengthM, double((g.position[*t] - g.position[*s]).norm()));
  const float slack = 0.5f * std::sqrt(2.0f) * map->params.voxelM;
  for (std::size_t k = 1; k < straight.nodes.size(); ++k) {
    const Eigen::Vector3f a = g.position[straight.nodes[k - 1]], b = g.position[straight.nodes[k]];
    for (int i = 0; i <= 50; ++i) {
      const Eigen::Vector3f q = a + (b - a) * (float(i) / 50.0f);
      EXPECT_GE(std::hypot(q.x() - small.base.x(), q.y() - small.base.y()),
                small.radiusM + map->params.agentRadiusM - slack);
      EXPECT_TRUE(map->nearestNode(q, 0.05f).has_value()) << "over walkable ground: " << q.transpose();
    }
  }
  std::printf("around the tower: %zu graph nodes, %.3f m; pulled straight: %zu corners, %.3f m\n",
              around->nodes.size(), around->lengthM, straight.nodes.size(), straight.lengthM);
}

// A grid graph (8-connected, unit and √2 steps) with random walls: cheap enough for thousands of queries.
WalkGraph grid(int w, int h, double wallShare, core::Rng& rng, std::vector<std::uint8_t>& walls) {
  WalkGraph g;
  walls.assign(std::size_t(w * h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      g.position.emplace_back(float(x), float(y), 0.0f);
      walls[std::size_t(y * w + x)] = rng.uniform() < wallShare ? 1 : 0;
    }
  g.edgeStart.push_back(0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx || dy) && nx >= 0 && ny >= 0 && nx < w && ny < h)
            g.edges.push_back({std::uint32_t(ny * w + nx), float(std::hypot(dx, dy))});
        }
      g.edgeStart.push_back(std::uint32_t(g.edges.size()));
    }
  return g;
}

TEST(Navigation, DStarLiteMatchesAStarOverRandomQueriesObstacleChangesAndMoves) {
  core::Rng rng(42);
  std::vector<std::uint8_t> walls;
  const WalkGraph g = grid(40, 40, 0.40, rng, walls);  // near the percolation threshold: some queries have no path
  const auto n = static_cast<std::uint32_t>(g.nodes());
  int compared = 0, noPath = 0;
  for (int q = 0; q < 200; ++q) {
    std::uint32_t s = rng.below(n), t = rng.below(n);
    std::vector<std::uint8_t> blocked = walls;
    blocked[s] = blocked[t] = 0;
    DStarLite d(g, s, t);
    for (std::uint32_t v = 0; v < n; ++v)
      if (blocked[v]) d.setBlocked(v, true);
    for (int step = 0; step < 25; ++step) {
      const auto a = aStar(g, s, t, blocked);
      const auto b = d.plan();
      ASSERT_EQ(a.has_value(), b.has_value()) << "query " << q << " step " << step;
      ++compared;
      if (!a) {
        ++noPath;
      } else {
        ASSERT_NEAR(a->cost, b->cost, 1e-9 * std::max(1.0, a->cost)) << "query " << q << " step " << step;
        expectValid(g, *b, s, t, blocked);
      }
      // Change the world: toggle a few random nodes (never the goal or the agent's node), and move the agent one
      // node along its path when there is one.
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t v = rng.below(n);
        if (v == s || v == t) continue;
        blocked[v] = blocked[v] ? 0 : 1;
        d.setBlocked(v, blocked[v] != 0);
      }
      if (b && b->nodes.size() > 1 && !blocked[b->nodes[1]]) {
        s = b->nodes[1];
        d.setStart(s);
      }
    }
  }
  std::printf("%d comparisons, %d without a path\n", compared, noPath);
  EXPECT_GT(noPath, 0) << "some cases must have no path, or 'no path' is untested";
  EXPECT_GT(compared - noPath, compared / 2);
}

TEST(Navigation, OnARealMapDStarLiteMatchesAStar) {
  auto map = buildNavMap(twoRoomsWithADoor(), nullptr, NavParams{});
  ASSERT_TRUE(map.ok());
  const WalkGraph& g = map->graph;
  core::Rng rng(5);
  const auto n = static_cast<std::uint32_t>(g.nodes());
  for (int q = 0; q < 40; ++q) {
    const std::uint32_t s = rng.below(n), t = rng.below(n);
    const auto a = aStar(g, s, t);
    DStarLite d(g, s, t);
    const auto b = d.plan();
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      EXPECT_NEAR(a->cost, b->cost, 1e-6 * std::max(1.0, a->cost));
    }
  }
}

}  // namespace
}  // namespace arsurf::nav
