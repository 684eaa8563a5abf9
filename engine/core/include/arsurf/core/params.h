// The detector's parameters, stage by stage, with units and defaults. Plain values: equal params = same result.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "arsurf/core/sensor_noise.h"

namespace arsurf::core {

// Stage 1, supervoxels (VCCS, Papon et al. 2013; METHOD.md §1).
struct SupervoxelParams {
  enum class CameraTransform { Auto, On, Off };
  float voxelResolution = 0.01f;  // m, octree leaf size
  float seedResolution = 0.08f;   // m, spacing of the supervoxel seeds
  float colorWeight = 0.0f;       // the paper: 0, surfaces can be colourful
  float spatialWeight = 1.0f;
  float normalWeight = 4.0f;
  // VCCS's "single camera transform" (x/z, y/z, ln z) for depth-camera clouds; Auto = on for organized clouds.
  CameraTransform cameraTransform = CameraTransform::Auto;
  bool operator==(const SupervoxelParams&) const = default;
};

// Stage 2, non-duplicated random seeds and agglomerative growing (METHOD.md §2–3).
struct GrowingParams {
  float mu = 0.2f;          // curved weighting μ in [0, 1]: 0 = planar, larger lets surfaces bend
  float angleDeg = 20.0f;   // threshold angle; t = cos(angle) in N·N_adj > t
  std::uint64_t seed = 1;   // random seed of the seed picking; printed with every result
  bool operator==(const GrowingParams&) const = default;
};

// Stage 3, noise removal, plane/curved classification, planar recombination (METHOD.md §4).
struct RefineParams {
  int minSupervoxels = 3;          // candidates with fewer supervoxels are noise (label 0); the paper's 3
  float mergeAngleDeg = 10.0f;     // planes are recombined when their normals are closer than this ...
  float mergeDistance = 0.05f;     // ... and each centroid is closer than this to the other plane (m)
  // A surface is a plane when the RMS of its points' distances to their least-squares plane, each divided by the
  // sensor's σ at that point's depth, is at most planeRmsSigmas, and its supervoxel normals stay within
  // planeNormalSpreadDeg of the plane normal (90th percentile, weighted by points).
  float planeRmsSigmas = 3.0f;
  float planeNormalSpreadDeg = 12.0f;
  DepthNoise noise;                // σ(depth) for camera clouds
  float noiseSigma = 0.005f;       // σ in m for clouds without a sensor (prebuilt models)
  bool operator==(const RefineParams&) const = default;
};

// Stage 4, per-surface description (METHOD.md §5 and the surface record).
struct DescribeParams {
  std::optional<Eigen::Vector3f> up;  // overrides the cloud's "up" (default: its own, else the sensor's −y)
  float orientationToleranceDeg = 15.0f;  // horizontal / vertical within this many degrees
  bool operator==(const DescribeParams&) const = default;
};

struct DetectParams {
  SupervoxelParams supervoxels;
  GrowingParams growing;
  RefineParams refine;
  DescribeParams describe;
  bool operator==(const DetectParams&) const = default;
};

// Checks every parameter against its valid range; the message names the parameter and the range.
std::optional<std::string> validate(const DetectParams& p);

}  // namespace arsurf::core
