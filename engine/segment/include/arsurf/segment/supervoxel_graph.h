// SupervoxelGraph: the over-segmentation every later stage works on — supervoxels, their points and adjacency.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/geometry.h"

namespace arsurf::segment {

// Supervoxel i has a centroid, a unit normal (PCA of its own points), its points (indices into the cloud) and its
// neighbours, both stored as compressed rows (offsets into one flat array) so that the graph is three allocations
// however many supervoxels there are.
struct SupervoxelGraph {
  std::vector<Eigen::Vector3f> centroids;  // m, cloud frame
  std::vector<Eigen::Vector3f> normals;    // unit; toward the sensor when `orientedNormals`
  std::vector<core::Moments> moments;      // first and second moments of each supervoxel's points
  std::vector<float> inPlaneVariance;      // the middle eigenvalue of each one's covariance (m²): its narrower spread
  std::vector<float> planeVariance;        // the smallest (m²): its points' mean squared distance to their own plane
  std::vector<std::uint32_t> pointOffsets{0}, pointIndices;  // points of i: [pointOffsets[i], pointOffsets[i+1])
  std::vector<std::uint32_t> adjOffsets{0}, adjIndices;      // neighbours of i, sorted, symmetric, no self loops
  std::vector<std::int32_t> pointToSupervoxel;               // per cloud point; -1 = in no supervoxel
  bool orientedNormals = false;  // false: normals are lines; compare them by |n_i · n_j|
  // The points of a full-sized supervoxel, for builders whose supervoxels are not of one size (the fast builder's
  // quadtree: a full cell); 0 when every supervoxel counts as one (VCCS). See supervoxelCount().
  double nominalPoints = 0.0;
  // Per supervoxel, the points of a full one where that differs between supervoxels (the octree builder's coarser
  // levels, for sparse parts of a scan); empty: nominalPoints for every one.
  std::vector<float> fullPoints;
  // Per supervoxel, the noise σ measured from the data (measureNoise, noise.h) for clouds without a sensor model;
  // empty: not measured (refinement measures it itself when it needs it).
  std::vector<float> measuredSigma;
  // The scales of the builders that take a model's sparse parts coarser (the octree's levels; VCCS's two runs): the
  // side of each level's cells or seeds (m) and the points its supervoxels took; empty otherwise.
  std::vector<std::pair<float, std::uint32_t>> levels;

  std::size_t size() const { return centroids.size(); }
  std::uint32_t pointCount(std::size_t i) const { return pointOffsets[i + 1] - pointOffsets[i]; }
  std::span<const std::uint32_t> points(std::size_t i) const {
    return {pointIndices.data() + pointOffsets[i], pointIndices.data() + pointOffsets[i + 1]};
  }
  std::span<const std::uint32_t> neighbours(std::size_t i) const {
    return {adjIndices.data() + adjOffsets[i], adjIndices.data() + adjOffsets[i + 1]};
  }
  std::size_t edgeCount() const { return adjIndices.size() / 2; }  // undirected edges
  // How many supervoxels supervoxel i counts for in size rules (refinement's noise removal): 1, or with a nominal
  // size, the share of a full one its points fill (at most 1), so that four quarter cells count as one cell.
  double supervoxelCount(std::size_t i) const {
    const double full = fullPoints.empty() ? nominalPoints : double(fullPoints[i]);
    return full > 0.0 ? std::min(1.0, double(pointCount(i)) / full) : 1.0;
  }
};

// Builds the graph from a per-point assignment (supervoxel index or -1, one entry per cloud point) and an edge
// list (any order, duplicates and both directions allowed). Supervoxels with fewer than `minPoints` points have no
// defined normal and are dropped (their points get -1); the rest are renumbered densely in order of first index.
// Normals are oriented toward the cloud's sensor origin when it has one.
SupervoxelGraph buildSupervoxelGraph(const core::Cloud& cloud, std::vector<std::int32_t> assignment,
                                     std::span<const std::pair<std::uint32_t, std::uint32_t>> edges,
                                     std::uint32_t minPoints = 3);

// The last step of every builder: given g's points and moments, fits each supervoxel's centroid and normal
// (oriented toward the cloud's sensor origin when it has one) and builds the adjacency from an edge list over g's
// supervoxel indices (any order, duplicates and both directions allowed; self loops dropped).
void finishSupervoxelGraph(const core::Cloud& cloud, SupervoxelGraph& g,
                           std::vector<std::pair<std::uint32_t, std::uint32_t>> edges);

}  // namespace arsurf::segment
