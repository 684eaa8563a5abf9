// Augmenting the real cloud with a placed model (docs/method.md §6): (A) combine — the model's surface sampled into
// coloured points added to the cloud; (B) reprojection — each real point near the model takes the colour of the
// nearest model sample (a k-d tree, with a distance limit), so the cloud keeps its layout and the model "paints" it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"

namespace arsurf::ar {

struct ModelSamples {
  std::vector<Eigen::Vector3f> positions;  // m, cloud frame
  std::vector<core::Rgb> colors;           // base colour × texture at the sample, lit as the renderer does not
  float spacingM = 0.0f;                   // the spacing used: the one asked for, or coarser (see sampleModel)
};

// At most this many samples: a model placed 100 m tall would otherwise ask for 10^9 points at 4 mm.
inline constexpr std::size_t kMaxModelSamples = std::size_t{1} << 22;

// Points on the model's triangles (after `pose` and each part's transform), about one per `spacingM`² of surface:
// each triangle gets floor(area / spacing²) points plus one more with probability the remainder (seeded), at
// uniform barycentric positions; colour from the material's base colour and texture (nearest texel). When that
// would give more than kMaxModelSamples points, the spacing grows until it does not (ModelSamples::spacingM).
ModelSamples sampleModel(const core::Model& model, const Eigen::Matrix4f& pose, float spacingM = 0.004f,
                         std::uint64_t seed = 1);

// (A) The valid points of `cloud` followed by the samples: an unorganized cloud (colours grey where the cloud had
// none). The first cloud.validCount() points are the real ones, in order.
core::Cloud combine(const core::Cloud& cloud, const ModelSamples& samples);

// (B) `cloud` with the colour of every valid point within `maxDistanceM` of a sample replaced by the nearest
// sample's colour; the layout, NaNs and everything else kept. Returns how many points changed colour in `changed`.
core::Cloud reproject(const core::Cloud& cloud, const ModelSamples& samples, float maxDistanceM = 0.01f,
                      std::size_t* changed = nullptr);

}  // namespace arsurf::ar
