// Surface: one detected surface and what a user (or the AR and navigation modules) needs to know about it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace arsurf::core {

enum class SurfaceType { Plane, Curved };
enum class Orientation { HorizontalUp, HorizontalDown, Vertical, Sloped };
// What a user says a surface is (the viewer's editor); the detector leaves it Unset.
enum class SurfaceKind { Unset, Floor, Wall, Table, Other };

std::string_view toString(SurfaceType t);
std::string_view toString(Orientation o);
std::string_view toString(SurfaceKind k);  // "", "floor", "wall", "table", "other"

struct Surface {
  std::uint32_t id = 0;  // the label of its points, 1..N (0 = no surface)
  // A stable identity: equal to id after detection; edits keep it when ids are renumbered (a merge keeps the
  // target's, a split part gets a new one), so colours do not jump. The renderer colours by it.
  std::uint32_t key = 0;
  SurfaceKind kind = SurfaceKind::Unset;
  SurfaceType type = SurfaceType::Plane;
  std::uint32_t pointCount = 0;
  std::uint32_t supervoxelCount = 0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // m, cloud frame
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();   // unit, of the least-squares plane, toward the sensor
  Eigen::Vector4f plane = Eigen::Vector4f::Zero();     // (a, b, c, d), a·x + b·y + c·z + d = 0; planes only
  float rms = 0.0f;        // m, RMS distance of the points to the least-squares plane
  // m, the noise σ its plane test measured it against: its supervoxels' median σ, by points (the sensor's at their
  // range, the fixed σ, or the σ measured from the data; RefineParams::noiseSigma)
  float noiseSigma = 0.0f;
  float curvature = 0.0f;  // 1/m, |mean of (n_j − n_i)·(c_j − c_i)/|c_j − c_i|²| over its supervoxel adjacencies
  float area = 0.0f;       // m²
  Eigen::Vector3f extent = Eigen::Vector3f::Zero();  // m, along the principal axes, largest first
  Orientation orientation = Orientation::Sloped;     // relative to "up"
};

}  // namespace arsurf::core
