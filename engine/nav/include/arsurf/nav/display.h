// The navigation as geometry to draw (no GL here: models and points the renderer takes as overlays), shared by
// `arsurf path`, the viewer and the golden tests: the walkable ground as tiles, a path as a line just above the
// ground, and towers standing where the obstacles are, sized to the ground they block.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "arsurf/core/mesh.h"
#include "arsurf/nav/navigation.h"

namespace arsurf::nav {

// One square tile per walkable voxel (except those marked in `hidden`, e.g. blocked by an obstacle), `fill` of the
// voxel's width, facing up, lifted `liftM` above the surface so that it shows over the points; unlit, in `color`.
// Gaps between the tiles let the surface show through, so the area reads as tinted.
core::Model walkableTiles(const NavMap& map, const std::vector<std::uint8_t>& hidden = {},
                          const Eigen::Vector4f& color = {0.35f, 0.95f, 0.55f, 1.0f}, float fill = 0.6f,
                          float liftM = 0.01f);

// The path's node positions, lifted `liftM` along up so the line is not hidden in the surface's own points.
std::vector<Eigen::Vector3f> pathPoints(const NavMap& map, const Path& path, float liftM = 0.02f);

// The pose that stands `tower` (+Y up, as glTF models are) on an obstacle's base, scaled so that its base is the
// obstacle's diameter across.
Eigen::Matrix4f obstaclePose(const core::Model& tower, const Obstacle& o, const Eigen::Vector3f& up);

}  // namespace arsurf::nav
