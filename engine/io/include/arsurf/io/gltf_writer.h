// glTF 2.0 binary (.glb) export: AR scenes (the cloud as a point primitive with colours and surface labels, the
// placed models at their poses) and single models (the product's own assets).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/io/outputs.h"

namespace arsurf::io {

struct PlacedModel {
  const core::Model* model = nullptr;
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();  // model → scene (the cloud's frame), metres
};

struct GlbScene {
  const core::Cloud* cloud = nullptr;             // optional: its valid points, as a POINTS primitive
  const core::Segmentation* segmentation = nullptr;  // optional: the points' labels, as the attribute _LABEL
  std::vector<PlacedModel> models;
};

// The scene as one .glb (buffers and textures embedded, textures as PNG), for an OutputSet (the scene and what it
// points to must outlive the write). The cloud's points carry COLOR_0 (when it has colours) and _LABEL (a float per point, the
// surface id, 0 = none: exact for ids below 2^24). Each model is a node with the pose as its matrix and its parts
// as children with their own transforms, so a viewer (or readGltf) sees the models where they were placed.
Writer glbWriter(const GlbScene& scene);
// The same written on its own, atomically; `path` must end in .glb.
core::Status writeGlb(const std::filesystem::path& path, const GlbScene& scene);

}  // namespace arsurf::io
