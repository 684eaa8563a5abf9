#include "arsurf/nav/navmap.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace arsurf::nav {
namespace {

bool finite(float v) { return std::isfinite(v); }

core::Status range(bool ok, const char* name, const char* valid, float value) {
  if (ok) return {};
  char got[32];
  std::snprintf(got, sizeof got, "%g", double(value));
  return core::Error{std::string(name) + " must be " + valid + ", got " + got};
}

}  // namespace

core::Status validate(const NavParams& p) {
  const core::Status checks[] = {
      range(p.voxelM >= 0.002f && p.voxelM <= 10.0f, "voxel size", "in [0.002, 10] m", p.voxelM),
      range(p.maxSlopeDeg >= 0.0f && p.maxSlopeDeg < 90.0f, "max slope", "in [0, 90) degrees", p.maxSlopeDeg),
      range(p.agentHeightM >= 0.0f && p.agentHeightM <= 100.0f, "agent height", "in [0, 100] m",
                   p.agentHeightM),
      range(p.agentRadiusM >= 0.0f && p.agentRadiusM <= 100.0f, "agent radius", "in [0, 100] m",
                   p.agentRadiusM),
      range(p.stepHeightM >= 0.0f && p.stepHeightM <= 10.0f, "step height", "in [0, 10] m", p.stepHeightM),
      range(p.slopePenalty >= 0.0f && p.slopePenalty <= 1000.0f, "slope penalty", "in [0, 1000]",
                   p.slopePenalty),
      range(p.supportRatio > 0.0f && p.supportRatio <= 1.0f, "support ratio", "in (0, 1]", p.supportRatio),
      range(p.hough.triples >= 1 && p.hough.triples <= 100000, "Hough triples", "in [1, 100000]",
                   float(p.hough.triples)),
      range(p.hough.rotations >= 1 && p.hough.rotations <= 64, "Hough rotations", "in [1, 64]",
                   float(p.hough.rotations)),
      range(p.hough.rings >= 1 && p.hough.rings <= 90, "Hough rings", "in [1, 90]", float(p.hough.rings)),
      range(p.hough.minPoints >= 3 && p.hough.minPoints <= 100000, "Hough min points", "in [3, 100000]",
                   float(p.hough.minPoints)),
      range(p.hough.neighbourhood >= 0 && p.hough.neighbourhood <= 3, "Hough neighbourhood", "in [0, 3] voxels",
            float(p.hough.neighbourhood)),
  };
  for (const core::Status& st : checks)
    if (!st) return st;
  if (p.up && !(p.up->allFinite() && p.up->norm() > 1e-6f)) return core::Error{"up must be a non-zero x,y,z direction"};
  return {};
}

Up chooseUp(const core::Cloud& cloud, const core::Segmentation* seg, const NavParams& params) {
  const core::Surface* floor = nullptr;
  if (seg)
    for (const core::Surface& s : seg->surfaces)
      if (s.type == core::SurfaceType::Plane && s.orientation == core::Orientation::HorizontalUp &&
          (!floor || s.pointCount > floor->pointCount))
        floor = &s;
  if (params.up) return {params.up->normalized(), "given", "parameter", floor ? floor->id : 0};
  if (floor)
    return {floor->normal.normalized(), "floor (surface #" + std::to_string(floor->id) + ")", "floor", floor->id};
  if (cloud.up) return {cloud.up->normalized(), "the cloud's own", "cloud"};
  return {-Eigen::Vector3f::UnitY(), "the sensor's -y", "sensor"};
}

float groundVoxel(const core::Cloud& cloud, const core::Segmentation& seg, std::uint32_t floor,
                  const Eigen::Vector3f& up, const NavParams& params) {
  constexpr double kSolidShare = 0.8;
  // Gaps must be rare, not only within what the agent's footprint tolerates: the walkable graph joins neighbouring
  // voxels only, and a row of gaps between two scan lines cuts it in two.
  constexpr double kMaxGapShare = 0.05;
  // The ladder stops at the agent's width (2 × its radius, at least voxelM): coarser voxels would hide the
  // obstacles it must walk around; and at the largest voxel validate allows (10 m).
  const double largest = std::min(10.0, std::max(double(params.voxelM), 2.0 * double(params.agentRadiusM)));
  const int kSteps = int(std::floor(2.0 * std::log2(largest / double(params.voxelM)) + 1e-9));
  // The floor's points in the plane across up, as 2-D coordinates: every `stride`-th one of a floor of more than
  // kMaxSample points, each standing for `stride` (a dense floor is solid at the first size whichever are taken).
  constexpr std::size_t kMaxSample = std::size_t(1) << 17;
  const Eigen::Matrix3f R = rotationTaking(up);
  std::size_t onFloor = 0;
  for (std::size_t i = 0; i < cloud.size() && i < seg.labels.size(); ++i)
    onFloor += seg.labels[i] == floor && cloud.isValid(i) ? 1 : 0;
  if (onFloor == 0) return params.voxelM;
  const std::size_t stride = (onFloor + kMaxSample - 1) / kMaxSample;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(onFloor / stride + 1);
  for (std::size_t i = 0, seen = 0; i < cloud.size() && i < seg.labels.size(); ++i)
    if (seg.labels[i] == floor && cloud.isValid(i) && seen++ % stride == 0)
      pts.push_back((R * cloud.positions[i]).head<2>().cast<double>());
  const double minPts = double(params.hough.minPoints) / double(stride);
  // Cells as one key each, (x, y) biased into 32 bits apiece; a floor too wide for that at a size is left to
  // voxelize, which refuses it.
  constexpr double kReach = double(1 << 30);
  const auto key = [](std::int64_t x, std::int64_t y) {
    return (std::uint64_t(x + (std::int64_t(1) << 31)) << 32) | std::uint64_t(y + (std::int64_t(1) << 31));
  };
  std::vector<std::uint64_t> keys(pts.size());
  std::vector<std::pair<std::uint64_t, std::uint32_t>> cells;  // (key, points), sorted
  for (int k = 0; k <= kSteps; ++k) {
    const double size = double(params.voxelM) * std::pow(2.0, 0.5 * k);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double x = std::floor(pts[i].x() / size), y = std::floor(pts[i].y() / size);
      if (!(std::abs(x) < kReach && std::abs(y) < kReach)) return params.voxelM;
      keys[i] = key(std::int64_t(x), std::int64_t(y));
    }
    std::sort(keys.begin(), keys.end());
    cells.clear();
    for (std::size_t i = 0; i < keys.size();) {
      std::size_t e = i + 1;
      while (e < keys.size() && keys[e] == keys[i]) ++e;
      cells.emplace_back(keys[i], std::uint32_t(e - i));
      i = e;
    }
    const auto occupiedAt = [&](std::uint64_t c) {
      const auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(c, std::uint32_t(0)));
      return it != cells.end() && it->first == c;
    };
    // Solid: the floor's points in voxels with a normal's worth of them, and few gaps between its voxels — empty
    // voxels with occupied ones on two opposite sides (a row between two scan lines), not the floor's border.
    std::size_t solid = 0, gaps = 0;
    for (const auto& [c, n] : cells) {
      if (double(n) >= minPts) solid += n;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 0}, std::pair{0, -1}}) {
        // Keys are (x, y) biased, so a step in x is 2³², a step in y is 1 (within the bias's range, checked above).
        const std::uint64_t d = dx ? (std::uint64_t(1) << 32) : 1;
        const bool ahead = dx > 0 || dy > 0;
        const std::uint64_t one = ahead ? c + d : c - d, two = ahead ? c + 2 * d : c - 2 * d;
        if (!occupiedAt(one) && occupiedAt(two)) ++gaps;  // each gap seen from both sides
      }
    }
    const bool fewGaps = double(gaps) / 2.0 <= kMaxGapShare * double(cells.size());
    if (fewGaps && double(solid) >= kSolidShare * double(pts.size())) return float(size);
  }
  return float(double(params.voxelM) * std::pow(2.0, 0.5 * kSteps));
}

std::optional<std::uint32_t> NavMap::nearestNode(const Eigen::Vector3f& p, float maxDistanceM) const {
  std::optional<std::uint32_t> best;
  float bestD2 = maxDistanceM * maxDistanceM;
  for (std::uint32_t n = 0; n < graph.nodes(); ++n) {
    const float d2 = (graph.position[n] - p).squaredNorm();
    if (d2 <= bestD2) bestD2 = d2, best = n;
  }
  return best;
}

float NavMap::heightAbove(std::uint32_t n, const Eigen::Vector3f& p) const {
  return up.direction.dot(p - graph.position[n]);
}

core::Result<NavMap> buildNavMap(const core::Cloud& cloud, const core::Segmentation* seg, const NavParams& params,
                                 const core::Progress* progress) {
  if (auto st = validate(params); !st) return st.error();
  if (seg && seg->labels.size() != cloud.size())
    return core::Error{"the segmentation has " + std::to_string(seg->labels.size()) + " labels for " +
                       std::to_string(cloud.size()) + " points"};
  auto cancelled = [&](const char* stage, float f) {  // reports the next stage unless cancelled
    if (!progress) return false;
    if (progress->cancelled()) return true;
    progress->report(stage, f);
    return false;
  };
  NavMap map;
  map.params = params;
  map.up = chooseUp(cloud, seg, params);
  const Eigen::Vector3f up = map.up.direction;
  if (params.adaptVoxel && !cloud.sensorOrigin() && seg && map.up.floor)
    map.params.voxelM = groundVoxel(cloud, *seg, map.up.floor, up, params);
  auto grid = voxelize(cloud, map.params.voxelM, rotationTaking(up));
  if (!grid) return grid.error();
  map.grid = std::move(grid.value());
  const VoxelGrid& g = map.grid;
  if (cancelled("voxels", 0.05f)) return core::Error{"cancelled"};  // then houghNormals reports "normals", 0..1
  map.normals = houghNormals(cloud, g, params.hough, cloud.sensorOrigin(), progress);
  if (cancelled("walkable", 0.6f)) return core::Error{"cancelled"};

  // The surface of each voxel: the label most of its points carry.
  map.surface.assign(g.size(), 0);
  if (seg) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> counts;
    for (std::uint32_t v = 0; v < g.size(); ++v) {
      counts.clear();
      for (std::uint32_t k = g.start[v]; k < g.start[v + 1]; ++k) {
        const std::uint32_t l = seg->labels[g.points[k]];
        auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == l; });
        if (it == counts.end()) counts.emplace_back(l, 1); else ++it->second;
      }
      map.surface[v] = std::max_element(counts.begin(), counts.end(), [](const auto& a, const auto& b) {
                         return a.second < b.second;
                       })->first;
    }
  }

  const auto minPts = static_cast<std::uint32_t>(params.hough.minPoints);
  const float cell = map.params.voxelM;
  const int step = std::max(1, static_cast<int>(std::ceil(params.stepHeightM / cell - 1e-4f)));
  const int above = static_cast<int>(std::ceil(params.agentHeightM / cell)) + 1;  // levels the agent may reach into
  const float cosSlope = std::cos(params.maxSlopeDeg * std::numbers::pi_v<float> / 180.0f);
  // Heights along up (the grid's z) of every point, in the grid's point order, and each voxel's mean height.
  std::vector<float> z(g.points.size());
  std::vector<float> height(g.size());
  for (std::uint32_t v = 0; v < g.size(); ++v) {
    double sum = 0.0;
    for (std::uint32_t k = g.start[v]; k < g.start[v + 1]; ++k) {
      z[k] = (g.toGrid * cloud.positions[g.points[k]]).z();
      sum += double(z[k]);
    }
    height[v] = float(sum / double(g.count(v)));
  }
  // Is something in the way in column c between the heights lo and hi? At least minPoints points there (fewer are
  // stray measurements).
  auto obstructed = [&](const Eigen::Vector3i& c, int fromLevel, int toLevel, float lo, float hi) {
    std::uint32_t n = 0;
    for (int k = fromLevel; k <= toLevel; ++k) {
      const auto u = g.find({c.x(), c.y(), k});
      if (!u) continue;
      for (std::uint32_t i = g.start[*u]; i < g.start[*u + 1]; ++i) n += (z[i] > lo && z[i] <= hi) ? 1 : 0;
      if (n >= minPts) return true;
    }
    return false;
  };

  // Ground: a surface voxel facing up. Where noise spreads a surface over two levels, only the upper counts.
  std::vector<std::uint8_t> ground(g.size(), 0);
  for (std::uint32_t v = 0; v < g.size(); ++v) {
    const Eigen::Vector3f& n = map.normals[v];
    if (!finite(n.x()) || n.dot(up) < cosSlope) continue;
    if (params.onSurfacesOnly && seg && map.surface[v] == 0) continue;
    // A plane the detector faced down (a ceiling, a table's underside) is no ground, though its voxels' normals,
    // turned up where there is no sensor to turn them toward, say it is: on a prebuilt model the agent would
    // walk on top of the ceiling.
    if (seg && map.surface[v] != 0 && map.surface[v] <= seg->surfaces.size()) {
      const core::Surface& s = seg->surfaces[map.surface[v] - 1];
      if (s.type == core::SurfaceType::Plane && s.orientation == core::Orientation::HorizontalDown) continue;
    }
    ground[v] = 1;
    ++map.stats.ground;
  }
  // Standable: ground, the top of its surface, and nothing between a step above it and the agent's height.
  std::vector<std::uint8_t> standable(g.size(), 0);
  for (std::uint32_t v = 0; v < g.size(); ++v) {
    if (!ground[v]) continue;
    const Eigen::Vector3i c = g.coords[v];
    const auto up1 = g.find(c + Eigen::Vector3i(0, 0, 1));
    if (up1 && ground[*up1]) continue;
    const float h = height[v];
    standable[v] = obstructed(c, c.z(), c.z() + above, h + params.stepHeightM, h + params.agentHeightM) ? 0 : 1;
    map.stats.standable += standable[v];
  }

  // Walkable: standable, with standable ground within a step under the agent's footprint (all of it but holes in
  // the data, up to 1 − supportRatio), and nothing in the footprint's columns between a step above the ground and
  // the agent's height. The footprint is a disc of rows (row i spans columns −halfWidth[i]..halfWidth[i]); only its
  // part over the grid's columns is visited, since a column off the grid holds neither support nor obstacle, and a
  // voxel whose footprint lies too far off the grid to be supported is passed over at once. So a radius as large
  // as the room (any allowed value) costs at most the grid's area per voxel, and a larger one almost nothing.
  const int reach = static_cast<int>(std::floor(params.agentRadiusM / cell + 1e-4f));
  std::vector<int> halfWidth(std::size_t(2 * reach + 1), 0);
  double footprintCells = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    int w = 0;
    while (w < reach && float(i * i + (w + 1) * (w + 1)) * cell * cell <= params.agentRadiusM * params.agentRadiusM + 1e-9f)
      ++w;
    halfWidth[std::size_t(i + reach)] = w;
    footprintCells += double(2 * w + 1);
  }
  Eigen::Vector2i lo(std::numeric_limits<int>::max(), std::numeric_limits<int>::max()), hi = -lo;
  for (const Eigen::Vector3i& c : g.coords) lo = lo.cwiseMin(c.head<2>()), hi = hi.cwiseMax(c.head<2>());
  const double allowedUnsupported = (1.0 - double(params.supportRatio)) * footprintCells + 1e-4;
  const float maxRise = params.stepHeightM + 0.5f * cell;  // a step, plus the heights' quantization
  std::vector<std::int32_t> nodeOf(g.size(), -1);
  for (std::uint32_t v = 0; v < g.size(); ++v) {
    if (!standable[v]) continue;
    const Eigen::Vector3i c = g.coords[v];
    const float h = height[v];
    // The footprint's rows and columns over the grid.
    const int i0 = std::max(-reach, lo.x() - c.x()), i1 = std::min(reach, hi.x() - c.x());
    double onGrid = 0.0;
    for (int i = i0; i <= i1; ++i) {
      const int w = halfWidth[std::size_t(i + reach)];
      onGrid += double(std::max(0, std::min(w, hi.y() - c.y()) - std::max(-w, lo.y() - c.y()) + 1));
    }
    double unsupported = footprintCells - onGrid;
    bool blocked = unsupported > allowedUnsupported;
    for (int i = i0; i <= i1 && !blocked; ++i) {
      const int w = halfWidth[std::size_t(i + reach)];
      for (int j = std::max(-w, lo.y() - c.y()); j <= std::min(w, hi.y() - c.y()) && !blocked; ++j) {
        const Eigen::Vector3i col = c + Eigen::Vector3i(i, j, 0);
        bool support = false;
        for (int k = -step; k <= step && !support; ++k) {
          const auto u = g.find(col + Eigen::Vector3i(0, 0, k));
          support = u && standable[*u] && std::abs(height[*u] - h) <= maxRise;
        }
        unsupported += support ? 0.0 : 1.0;
        blocked = unsupported > allowedUnsupported ||
                  obstructed(col, c.z() - step, c.z() + above, h + params.stepHeightM, h + params.agentHeightM);
      }
    }
    if (blocked) continue;
    nodeOf[v] = static_cast<std::int32_t>(map.nodeVoxel.size());
    map.nodeVoxel.push_back(v);
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (std::uint32_t k = g.start[v]; k < g.start[v + 1]; ++k) mean += cloud.positions[g.points[k]];
    map.graph.position.push_back(mean / float(g.count(v)));
  }
  if (cancelled("graph", 0.9f)) return core::Error{"cancelled"};

  map.voxelNode = nodeOf;
  map.stats.voxels = g.size();
  map.stats.withNormal = static_cast<std::size_t>(
      std::count_if(map.normals.begin(), map.normals.end(), [](const Eigen::Vector3f& n) { return finite(n.x()); }));
  map.stats.walkable = map.graph.nodes();

  // Edges: the eight neighbouring columns, within a step up or down.
  WalkGraph& wg = map.graph;
  wg.edgeStart.assign(1, 0);
  for (std::uint32_t n = 0; n < wg.nodes(); ++n) {
    const Eigen::Vector3i c = g.coords[map.nodeVoxel[n]];
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) {
        if (i == 0 && j == 0) continue;
        for (int k = -step; k <= step; ++k) {
          const auto v = g.find(c + Eigen::Vector3i(i, j, k));
          if (!v || nodeOf[*v] < 0) continue;
          const auto m = static_cast<std::uint32_t>(nodeOf[*v]);
          const Eigen::Vector3f d = wg.position[m] - wg.position[n];
          const float rise = std::abs(up.dot(d)), len = d.norm();
          if (rise > maxRise || len <= 0.0f) continue;
          wg.edges.push_back({m, len * (1.0f + params.slopePenalty * rise / len)});
        }
      }
    wg.edgeStart.push_back(static_cast<std::uint32_t>(wg.edges.size()));
  }
  return map;
}

}  // namespace arsurf::nav
