// The walkable map (docs/method.md §7): voxels whose Hough normal is within a slope of "up", with free space above
// them for the agent and enough walkable ground around them for its radius, joined into a graph where neighbouring
// voxels within a step height are edges. The paths of navigation.h run over it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/progress.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/nav/hough.h"
#include "arsurf/nav/voxels.h"

namespace arsurf::nav {

struct NavParams {
  float voxelM = 0.05f;         // voxel edge, m (the least one, with adaptVoxel on a model)
  // On a cloud without a sensor (a prebuilt model, a laser scan), the voxel is enlarged where voxelM would leave its
  // floor in holes: a scan's floor thins with the square of the range (groundVoxel). Off: exactly voxelM.
  bool adaptVoxel = true;
  float maxSlopeDeg = 30.0f;    // a walkable voxel's normal is within this angle of up, degrees
  float agentHeightM = 0.30f;   // free space needed above a walkable voxel, m (the walker is 0.30 m tall)
  float agentRadiusM = 0.10f;   // free, walkable ground needed around it, m
  float stepHeightM = 0.05f;    // the largest rise between neighbouring walkable voxels, m
  float slopePenalty = 0.0f;    // edge cost = length × (1 + slopePenalty × sin(slope of the edge)); ≥ 0
  float supportRatio = 0.75f;   // share of the agent's footprint that must be walkable ground (holes in the data
                                // are tolerated up to 1 − this), in (0, 1]
  bool onSurfacesOnly = true;   // with a segmentation: voxels whose points are mostly unlabelled are not ground
  std::optional<Eigen::Vector3f> up;  // overrides chooseUp
  HoughParams hough;
  bool operator==(const NavParams&) const = default;
};

// Refuses a parameter out of range with a message naming it and its range.
core::Status validate(const NavParams& p);

struct Up {
  Eigen::Vector3f direction = -Eigen::Vector3f::UnitY();  // unit, cloud frame
  std::string source;  // "given", "floor (surface #N)", "the cloud's own", "the sensor's -y"
  std::string_view word;  // the same in the JSON's words (docs/json.md): "parameter", "floor", "cloud", "sensor"
  std::uint32_t floor = 0;  // the floor's surface id (the largest horizontal-up plane), 0 without one
};

// "Up": params.up when given; else the normal of the detected floor — the largest horizontal-up plane of `seg` —
// when there is one; else the cloud's own up (built-in scenes, IMU); else the sensor's −y.
Up chooseUp(const core::Cloud& cloud, const core::Segmentation* seg, const NavParams& params);

// The voxel size at which a floor is solid enough to walk on: the smallest of voxelM × 2^(k/2), k = 0, 1, ... up to
// the agent's width (2 × agentRadiusM; coarser voxels would hide what it walks around), at which at least
// kSolidShare (80 %) of the floor surface's points lie in voxels holding hough.minPoints of them (enough for a
// normal), and empty voxels between occupied ones (across a row, as between two scan lines) are at most 5 % of the
// occupied (a row of them cuts the walkable graph, which joins neighbouring voxels only); the agent's width when
// none is. A depth frame's floor is solid at 5 cm; a lidar scan's, whose scan lines are 10–20 cm apart a few metres out,
// at 14–20 cm (pcl_room_scan1). `floor` is the floor's label in `seg`; its points are taken in the plane across
// `up`, every k-th of a floor of more than 2^17 (each standing for k): 13–14 ms on the 1.8 M floor points of a
// 4 M-point model.
float groundVoxel(const core::Cloud& cloud, const core::Segmentation& seg, std::uint32_t floor,
                  const Eigen::Vector3f& up, const NavParams& params);

struct Edge {
  std::uint32_t to = 0;
  float cost = 0.0f;  // m (× the slope penalty)
};

// The graph the searches run on: nodes with positions, undirected edges stored both ways (CSR).
struct WalkGraph {
  std::vector<Eigen::Vector3f> position;  // per node: on the surface (the mean of its voxel's points), cloud frame
  std::vector<std::uint32_t> edgeStart;   // node n's edges: edges[edgeStart[n] .. edgeStart[n + 1])
  std::vector<Edge> edges;
  std::size_t nodes() const { return position.size(); }
  std::span<const Edge> neighbours(std::uint32_t n) const {
    return {edges.data() + edgeStart[n], edges.data() + edgeStart[n + 1]};
  }
};

// How many voxels passed each test, for telling a user why ground is missing.
struct NavStats {
  std::size_t voxels = 0, withNormal = 0, ground = 0, standable = 0, walkable = 0;
};

struct NavMap {
  NavParams params;
  NavStats stats;
  Up up;
  VoxelGrid grid;
  std::vector<Eigen::Vector3f> normals;  // per voxel (NaN: too few points)
  std::vector<std::uint32_t> surface;    // per voxel: the surface label most of its points carry (0 = none)
  std::vector<std::uint32_t> nodeVoxel;  // per walkable node: its voxel
  std::vector<std::int32_t> voxelNode;   // per voxel: its walkable node, −1 when it is not walkable
  WalkGraph graph;

  // The walkable node nearest to p (cloud frame) within maxDistanceM, if any.
  std::optional<std::uint32_t> nearestNode(const Eigen::Vector3f& p, float maxDistanceM) const;
  // The height of p above / below node n along up, and its distance across.
  float heightAbove(std::uint32_t n, const Eigen::Vector3f& p) const;
};

// Voxelizes, estimates the voxels' normals, finds the walkable ones and joins them. `seg` (optional) supplies the
// floor for "up" and the voxels' surfaces. Errors: bad parameters (validate), an empty cloud, a cloud too large
// for the voxel size, cancellation.
core::Result<NavMap> buildNavMap(const core::Cloud& cloud, const core::Segmentation* seg, const NavParams& params,
                                 const core::Progress* progress = nullptr);

}  // namespace arsurf::nav
