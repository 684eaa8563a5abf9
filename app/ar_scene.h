// The AR scene as the front ends export it (`arsurf place --out`, the viewer's Export panel): the cloud with its
// surface labels and the placed models, as one .glb in glTF's own frame — +Y up (the floor's normal, or the cloud's
// up as the detector knows it), metres, right-handed — under a "sensor" node whose matrix keeps the cloud's original
// coordinates recoverable (docs/formats.md, "glTF").
#pragma once

#include <Eigen/Core>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/io/gltf_writer.h"

namespace arsurf::app {

// The cloud's frame → glTF's world for this detection: +Y along its floor (the largest plane facing up), else along
// the description's up (Segmentation::up); the floor at y = 0.
Eigen::Matrix4f gltfFrame(const core::Segmentation& seg);

// The scene to write; `cloud`, `seg` and the models must outlive the write.
io::GlbScene arScene(const core::Cloud& cloud, const core::Segmentation& seg, std::vector<io::PlacedModel> models);

}  // namespace arsurf::app
