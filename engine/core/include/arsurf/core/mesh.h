// Model: a triangle mesh with materials and textures — what an AR model (glTF) becomes once loaded, ready to draw.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "arsurf/core/image.h"

namespace arsurf::core {

struct Material {
  Eigen::Vector4f baseColor{1, 1, 1, 1};  // linear RGBA factor, multiplied with the texture
  int texture = -1;                       // index into Model::textures, or -1
  bool unlit = false;                     // KHR_materials_unlit: the base colour as is, no shading
  bool operator==(const Material&) const = default;
};

// One primitive: triangles (three indices each) over per-vertex attributes. Positions in metres, in the model's
// frame after `transform` (the node's world matrix in the model).
struct MeshPart {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // empty (flat shading from the triangles) or one per position
  std::vector<Eigen::Vector2f> uvs;      // empty or one per position; (0, 0) = the image's top-left
  std::vector<std::uint32_t> indices;    // triangles
  int material = -1;                     // index into Model::materials, or -1 for the default (white, lit)
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
};

struct Model {
  std::string name;
  std::vector<MeshPart> parts;
  std::vector<Material> materials;
  std::vector<Image> textures;  // RGBA8
};

// The axis-aligned bounds of a model's vertices after their parts' transforms, metres: {min, max}. Both zero for a
// model without vertices.
std::pair<Eigen::Vector3f, Eigen::Vector3f> modelBounds(const Model& model);

}  // namespace arsurf::core
