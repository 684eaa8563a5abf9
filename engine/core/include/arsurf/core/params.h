// The detector's parameters, stage by stage, with units and defaults. Plain values: equal params = same result.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "arsurf/core/sensor_noise.h"

namespace arsurf::core {

// Stage 1, supervoxels (VCCS, Papon et al. 2013; docs/method.md §1).
struct SupervoxelParams {
  enum class CameraTransform { Auto, On, Off };
  // Fast (the default): image-space cells split where not planar for organized clouds, an octree of hashed cells
  // for the others — 10–30 times faster than VCCS, and it scores at least as well on every set with ground truth
  // (README, "What it measures"). Vccs: PCL's VCCS, the paper's supervoxels, kept as the reference.
  enum class Method { Vccs, Fast };
  Method method = Method::Fast;
  float voxelResolution = 0.015f;  // m, octree leaf size (in VCCS's camera space: ≈ 1.5 % of the depth)
  float seedResolution = 0.08f;    // m, spacing of the supervoxel seeds (camera space: ≈ 40 px apart)
  float colorWeight = 0.0f;       // the paper: 0, surfaces can be colourful
  float spatialWeight = 1.0f;
  float normalWeight = 4.0f;
  // VCCS's "single camera transform" (x/z, y/z, ln z) for depth-camera clouds; Auto = on for organized clouds.
  CameraTransform cameraTransform = CameraTransform::Auto;
  bool operator==(const SupervoxelParams&) const = default;
};

// "vccs" or "fast", as --supervoxels and the JSON's supervoxel_builder name them.
inline std::string_view toString(SupervoxelParams::Method m) { return m == SupervoxelParams::Method::Fast ? "fast" : "vccs"; }

// Stage 2, non-duplicated random seeds and agglomerative growing (docs/method.md §2–3).
struct GrowingParams {
  float mu = 0.2f;          // curved weighting μ in [0, 1]: 0 = planar, larger lets surfaces bend
  // Threshold angle; t = cos(angle) in N·N_adj > t. Why so wide: with N_clus−edge the mean of the whole cluster,
  // a cluster grown from a seed at the middle of a cap can only reach the normals within about
  // angle / (1 − μ) of its mean, so covering 80 % of a sphere's visible points (a cap of ≈ 63°) at μ = 0.2 needs
  // an angle near 60°. Perpendicular surfaces (90°) still never join at μ ≤ 0.3; at μ ≈ 0.5 edges between them
  // begin to connect — the paper's "object-like" mode.
  float angleDeg = 60.0f;
  std::uint64_t seed = 1;   // random seed of the seed picking; printed with every result
  bool operator==(const GrowingParams&) const = default;
};

// Stage 3, noise removal, plane/curved classification, planar recombination (docs/method.md §4).
struct RefineParams {
  int minSupervoxels = 3;          // candidates with fewer supervoxels are noise (label 0); the paper's 3
  float mergeAngleDeg = 10.0f;     // planes are recombined when their normals are closer than this ...
  float mergeDistance = 0.05f;     // ... and each centroid is closer than this to the other plane (m)
  // A surface is a plane when the spread of its points' distances to their least-squares plane, each divided by the
  // sensor's σ at that point's depth, is at most planeRmsSigmas (a robust spread: 1.4826 × the median), and its supervoxel normals stay within
  // planeNormalSpreadDeg of the plane normal (90th percentile, weighted by points). On a plane the RMS is about
  // 0.5–0.8 σ (the noise is along the ray, the distance along the normal); the visible half of a cylinder of
  // radius r departs from its plane by ≈ 0.3 r, which is > 2 σ for r = 0.15 m up to ≈ 3.5 m away. Supervoxel
  // normals at 3–4 m are noisy (10–25° spread on a plane), so the spread test only catches gross cases.
  float planeRmsSigmas = 2.0f;
  float planeNormalSpreadDeg = 35.0f;
  DepthNoise noise;                // σ(depth) for camera clouds
  // Clouds without a sensor (prebuilt models): their noise is measured from the data, per region
  // (segment/noise.h), and never taken under this σ (m). 5 mm: a surface within 5 mm of its plane is flat enough
  // to stand a model on, whatever finer noise the scanner has; on the generated laser models (σ = 2 mm) a floor of
  // 5 mm types 216 of 217 planes right, measured alone 215 (arsurf_score). 0: as measured.
  float noiseSigma = 0.005f;
  bool operator==(const RefineParams&) const = default;
};

// Stage 4, per-surface description (docs/method.md §5 and the surface record).
struct DescribeParams {
  std::optional<Eigen::Vector3f> up;  // overrides the cloud's "up" (default: its own, else the sensor's −y)
  float orientationToleranceDeg = 15.0f;  // horizontal / vertical within this many degrees
  // Threads for the per-point pass (labels, curvature, extents, areas), 1..8: the same result with any number.
  int threads = 1;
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
