// Segmentation: the detector's answer for one cloud — a label and a curvature per point, and the surfaces.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "arsurf/core/surface.h"

namespace arsurf::core {

struct StageTiming {
  std::string stage;  // "supervoxels", "growing", "refinement", "description"
  double ms = 0.0;    // wall-clock milliseconds
};

// The noise the plane test and recombination measured against: the sensor's model (σ grows with the range), or
// measured from the data (at least RefineParams::noiseSigma); σ's 10th, 50th and 90th percentiles over the
// supervoxels' points, at each one's centroid.
struct NoiseStats {
  std::string source;  // "sensor" or "measured"
  float p10 = 0.0f, median = 0.0f, p90 = 0.0f;  // m
};

struct SegmentationStats {
  std::uint32_t supervoxels = 0;
  std::uint32_t adjacencyEdges = 0;   // undirected
  std::uint32_t seeds = 0;            // seeds drawn by the growing stage (= surface candidates)
  std::uint32_t noiseCandidates = 0;  // candidates removed as noise
  std::uint32_t recombined = 0;       // planes merged into another by planar recombination
  std::uint64_t criterionTests = 0;   // evaluations of equation (1)/(2): bounded by 2·edges, whatever μ is
  NoiseStats noise;
  double typingMs = 0.0;              // of the description: the primitives' fits and the kinds (docs/method.md §5)
  // The scales a cloud that is not a frame was taken at: each level's side (m) and the points its supervoxels took
  // — the fast builder's octree cells (the first level's are seedResolution, the next four times as wide where the
  // first's are too sparse), or VCCS's seed resolution in its runs (the second at four times the resolutions, on
  // the same sparse parts); empty for frames, and for VCCS on a cloud with no sparse part.
  std::vector<std::pair<float, std::uint32_t>> cells;
};

struct Segmentation {
  std::vector<std::uint32_t> labels;  // one per cloud point; 0 = no surface (noise or missing), else Surface::id
  std::vector<float> curvature;       // one per cloud point, 1/m, its supervoxel's curvature; NaN where missing
  std::vector<Surface> surfaces;      // surfaces[i].id == i + 1
  SegmentationStats stats;
  std::vector<StageTiming> timings;
  std::uint64_t seed = 0;             // the random seed used
  // What the description judged by (docs/json.md): the unit up of the orientations and where it came from
  // ("parameter", "cloud", "sensor", "default"), and what every normal, so every plane's sign, faces ("sensor", or
  // the "centre" of a cloud without one).
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  std::string upSource;
  // Over a stream (segment::SurfaceTracker), the tracks this frame's surfaces absorbed, as ARCore's subsumption
  // says it: (the absorbed track's key, the key of the track that absorbed it). Empty outside a stream.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subsumed;
  std::string normalsFace;

  double totalMs() const {
    double t = 0.0;
    for (const auto& s : timings) t += s.ms;
    return t;
  }
};

}  // namespace arsurf::core
