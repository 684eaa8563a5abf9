// glTF 2.0 binary (.glb) export: AR scenes (the cloud as a point primitive with colours and surface labels, the
// placed models at their poses) and single models (the product's own assets).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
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
  // The cloud's frame → glTF's world (+Y up, metres, right-handed): gltfWorldFromCloud(). It is written as the
  // matrix of the one root node, "sensor", whose children (the cloud, the models) keep the cloud's own coordinates:
  // a Y-up viewer shows the room standing, and the node's inverse gives the original coordinates back.
  Eigen::Matrix4f worldFromCloud = Eigen::Matrix4f::Identity();
};

// The cloud's frame → glTF's world, a rigid motion: +Y along the floor's normal when a floor is known (`floor`, the
// plane n·p + d = 0 of the largest surface facing up; so the floor is level in every Y-up viewer), else along `up`
// (the cloud's up as the detector knows it); X the cloud's x axis made perpendicular to +Y (its z when x lies along
// +Y), Z = X × Y. With a floor the world's origin is the foot of the cloud's origin on it, so the ground is y = 0
// and a sensor stands at its height. docs/formats.md, "glTF".
Eigen::Matrix4f gltfWorldFromCloud(const Eigen::Vector3f& up, const std::optional<Eigen::Vector4f>& floor = {});

// The scene as one .glb (buffers and textures embedded, textures as PNG), for an OutputSet (the scene and what it
// points to must outlive the write). A scene with a cloud hangs from one root node, "sensor" (worldFromCloud): the
// cloud's points, whose primitive carries COLOR_0 (when it has colours) and _LABEL (a float per point, the surface
// id, 0 = none: exact for ids below 2^24); each model a node with its pose as its matrix and its parts as children
// with their own transforms, so a viewer (or readGltf) sees the models where they were placed.
Writer glbWriter(const GlbScene& scene);
// The same written on its own, atomically; `path` must end in .glb.
core::Status writeGlb(const std::filesystem::path& path, const GlbScene& scene);

}  // namespace arsurf::io
