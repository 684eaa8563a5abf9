// glTF reading with tinygltf (Debian's libtinygltf-dev; images decoded by Debian's libstb), then arsurf's own checks
// of every accessor against its buffer before any vertex is copied.
#define TINYGLTF_IMPLEMENTATION  // tinygltf's implementation is compiled here, once
#include "tinygltf.h"

#include <Eigen/Geometry>
#include <functional>
#include <limits>

#include "arsurf/io/gltf.h"
#include "file_access.h"

namespace arsurf::io {
namespace {

// A checked view of an accessor's elements: pointer to element k = base + k * stride.
struct View {
  const unsigned char* base = nullptr;
  std::size_t stride = 0, count = 0;
  int componentType = 0, components = 0;
  bool normalized = false;
};

core::Result<View> checkedView(const tinygltf::Model& m, int accessorIndex, const std::string& what) {
  if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= m.accessors.size())
    return core::makeError(what + ": accessor " + std::to_string(accessorIndex) + " does not exist");
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessorIndex)];
  if (a.sparse.isSparse) return core::makeError(what + ": sparse accessors are not supported");
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size())
    return core::makeError(what + ": accessor " + std::to_string(accessorIndex) + " has no buffer view");
  const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m.buffers.size())
    return core::makeError(what + ": buffer view " + std::to_string(a.bufferView) + " names no buffer");
  const tinygltf::Buffer& buf = m.buffers[static_cast<std::size_t>(bv.buffer)];
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (componentSize <= 0 || components <= 0)
    return core::makeError(what + ": accessor " + std::to_string(accessorIndex) + " has an unknown type");
  const std::size_t elementSize = static_cast<std::size_t>(componentSize) * static_cast<std::size_t>(components);
  const std::size_t stride = bv.byteStride ? bv.byteStride : elementSize;
  if (stride < elementSize) return core::makeError(what + ": byte stride smaller than an element");
  // The accessor's bytes must lie inside its view, and the view inside its buffer.
  if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
    return core::makeError(what + ": buffer view " + std::to_string(a.bufferView) + " runs past the end of buffer " +
                           std::to_string(bv.buffer) + " (" + std::to_string(buf.data.size()) + " bytes)");
  if (a.count > 0) {
    const std::size_t last = a.byteOffset + (a.count - 1) * stride + elementSize;
    if (a.byteOffset > bv.byteLength || (a.count - 1) > (std::numeric_limits<std::size_t>::max() - elementSize) / stride ||
        last > bv.byteLength)
      return core::makeError(what + ": accessor " + std::to_string(accessorIndex) + " (" + std::to_string(a.count) +
                             " elements) runs past the end of its buffer view (" + std::to_string(bv.byteLength) +
                             " bytes)");
  }
  return View{buf.data.data() + bv.byteOffset + a.byteOffset, stride, a.count, a.componentType, components,
              a.normalized};
}

// Component c of element k as a float (normalized integers mapped to [0, 1] or [-1, 1]).
float component(const View& v, std::size_t k, int c) {
  const unsigned char* p = v.base + k * v.stride;
  auto read = [&](auto tag) {
    using T = decltype(tag);
    T x;
    std::memcpy(&x, p + sizeof(T) * static_cast<std::size_t>(c), sizeof(T));
    return x;
  };
  switch (v.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return read(float{});
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float x = read(std::uint8_t{});
      return v.normalized ? x / 255.0f : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float x = read(std::uint16_t{});
      return v.normalized ? x / 65535.0f : x;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float x = read(std::int8_t{});
      return v.normalized ? std::max(x / 127.0f, -1.0f) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float x = read(std::int16_t{});
      return v.normalized ? std::max(x / 32767.0f, -1.0f) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return static_cast<float>(read(std::uint32_t{}));
    default: return 0.0f;
  }
}

std::uint32_t index(const View& v, std::size_t k) {
  const unsigned char* p = v.base + k * v.stride;
  switch (v.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    default: {
      std::uint32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
  }
}

Eigen::Matrix4f localMatrix(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = n.matrix[static_cast<std::size_t>(k)];  // column-major
    return m.cast<float>();
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3) t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    t.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized());
  if (n.scale.size() == 3) t.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return t.matrix().cast<float>();
}

core::Status readPrimitive(const tinygltf::Model& m, const tinygltf::Primitive& prim, const std::string& what,
                           core::MeshPart& part) {
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) return core::makeError(what + ": no POSITION attribute");
  auto pv = checkedView(m, pos->second, what + " POSITION");
  if (!pv) return pv.error();
  if (pv->components != 3 || pv->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    return core::makeError(what + ": POSITION is not float VEC3");
  const std::size_t n = pv->count;
  part.positions.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    part.positions[k] = {component(*pv, k, 0), component(*pv, k, 1), component(*pv, k, 2)};
    if (!part.positions[k].allFinite()) return core::makeError(what + ": POSITION " + std::to_string(k) + " is not finite");
  }
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    auto nv = checkedView(m, it->second, what + " NORMAL");
    if (!nv) return nv.error();
    if (nv->components != 3 || nv->count != n) return core::makeError(what + ": NORMAL is not VEC3 per vertex");
    part.normals.resize(n);
    for (std::size_t k = 0; k < n; ++k) part.normals[k] = {component(*nv, k, 0), component(*nv, k, 1), component(*nv, k, 2)};
  }
  if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    auto tv = checkedView(m, it->second, what + " TEXCOORD_0");
    if (!tv) return tv.error();
    if (tv->components != 2 || tv->count != n) return core::makeError(what + ": TEXCOORD_0 is not VEC2 per vertex");
    part.uvs.resize(n);
    for (std::size_t k = 0; k < n; ++k) part.uvs[k] = {component(*tv, k, 0), component(*tv, k, 1)};
  }
  if (prim.indices >= 0) {
    auto iv = checkedView(m, prim.indices, what + " indices");
    if (!iv) return iv.error();
    if (iv->components != 1 || (iv->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                iv->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                iv->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      return core::makeError(what + ": indices are not unsigned integer scalars");
    part.indices.resize(iv->count);
    for (std::size_t k = 0; k < iv->count; ++k) {
      part.indices[k] = index(*iv, k);
      if (part.indices[k] >= n)
        return core::makeError(what + ": index " + std::to_string(part.indices[k]) + " (at " + std::to_string(k) +
                               ") is past the " + std::to_string(n) + " vertices");
    }
  } else {
    part.indices.resize(n);
    for (std::size_t k = 0; k < n; ++k) part.indices[k] = static_cast<std::uint32_t>(k);
  }
  if (part.indices.size() % 3 != 0) return core::makeError(what + ": the index count is not a multiple of 3");
  part.material = prim.material;
  return {};
}

core::Result<core::Image> toRgba(const tinygltf::Image& img, const std::string& what) {
  if (img.width <= 0 || img.height <= 0 || img.image.empty())
    return core::makeError(what + ": image '" + img.uri + "' has no pixels (not found or not decodable)");
  const int c = img.component, bytes = img.bits == 16 ? 2 : 1;
  const std::size_t px = std::size_t(img.width) * std::size_t(img.height);
  if (c < 1 || c > 4 || img.image.size() < px * std::size_t(c) * std::size_t(bytes))
    return core::makeError(what + ": image '" + img.uri + "' holds fewer bytes than its size says");
  core::Image out(static_cast<std::uint32_t>(img.width), static_cast<std::uint32_t>(img.height));
  for (std::size_t p = 0; p < px; ++p) {
    std::uint8_t v[4] = {0, 0, 0, 255};
    for (int k = 0; k < c; ++k)
      v[k] = img.image[(p * std::size_t(c) + std::size_t(k)) * std::size_t(bytes) + std::size_t(bytes - 1)];  // high byte
    if (c <= 2) {  // grey (+ alpha)
      const std::uint8_t a = c == 2 ? v[1] : 255;
      v[1] = v[2] = v[0];
      v[3] = a;
    }
    std::copy(v, v + 4, out.rgba.data() + 4 * p);
  }
  return out;
}

}  // namespace

core::Result<core::Model> readGltf(const std::filesystem::path& path) {
  const std::string name = detail::displayName(path);
  if (auto s = detail::checkReadableFile(path); !s) return s.error();
  const std::string ext = detail::lowerExtension(path);
  if (ext != ".gltf" && ext != ".glb")
    return core::makeError(name + ": unknown model format '" + ext + "' (expected .gltf or .glb)");

  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  bool ok = false;
  try {
    ok = ext == ".glb" ? loader.LoadBinaryFromFile(&m, &err, &warn, path.string())
                       : loader.LoadASCIIFromFile(&m, &err, &warn, path.string());
  } catch (const std::exception& e) {
    return core::makeError(name + ": not a readable glTF file (" + e.what() + ")");
  }
  if (!ok || !err.empty()) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    if (err.size() > 240) err = err.substr(0, 240) + "...";  // tinygltf quotes whole data URIs
    return core::makeError(name + ": not a readable glTF file (" + (err.empty() ? "tinygltf refused it" : err) + ")");
  }

  core::Model out;
  out.name = path.stem().string();
  for (std::size_t k = 0; k < m.images.size(); ++k) {
    auto img = toRgba(m.images[k], name + ": image " + std::to_string(k));
    if (!img) return img.error();
    out.textures.push_back(std::move(img.value()));
  }
  for (const tinygltf::Material& mat : m.materials) {
    core::Material cm;
    const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) cm.baseColor = Eigen::Vector4d(f[0], f[1], f[2], f[3]).cast<float>();
    const int tex = mat.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0 && static_cast<std::size_t>(tex) < m.textures.size()) {
      const int source = m.textures[static_cast<std::size_t>(tex)].source;
      if (source >= 0 && static_cast<std::size_t>(source) < out.textures.size()) cm.texture = source;
    }
    cm.unlit = mat.extensions.count("KHR_materials_unlit") > 0;
    out.materials.push_back(cm);
  }

  // Skinned nodes are posed by their skeleton, not by their own transform (glTF 2.0 §3.7.3): rest pose = as stored.
  std::function<core::Status(int, const Eigen::Matrix4f&, int)> visit = [&](int nodeIndex, const Eigen::Matrix4f& parent,
                                                                             int depth) -> core::Status {
    if (nodeIndex < 0 || static_cast<std::size_t>(nodeIndex) >= m.nodes.size())
      return core::makeError(name + ": node " + std::to_string(nodeIndex) + " does not exist");
    if (depth > 256) return core::makeError(name + ": the node hierarchy is deeper than 256 (a cycle?)");
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(nodeIndex)];
    const Eigen::Matrix4f world = parent * localMatrix(node);
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= m.meshes.size())
        return core::makeError(name + ": node " + std::to_string(nodeIndex) + " names mesh " +
                               std::to_string(node.mesh) + ", which does not exist");
      const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& prim = mesh.primitives[p];
        if (prim.mode != TINYGLTF_MODE_TRIANGLES) continue;
        core::MeshPart part;
        const std::string what = name + ": mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(p);
        if (auto s = readPrimitive(m, prim, what, part); !s) return s;
        if (part.material >= static_cast<int>(out.materials.size()))
          return core::makeError(what + ": material " + std::to_string(part.material) + " does not exist");
        part.transform = node.skin >= 0 ? Eigen::Matrix4f::Identity() : world;
        out.parts.push_back(std::move(part));
      }
    }
    for (int child : node.children)
      if (auto s = visit(child, world, depth + 1); !s) return s;
    return {};
  };
  std::vector<int> roots;
  if (!m.scenes.empty()) {
    const std::size_t s = m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size()
                              ? static_cast<std::size_t>(m.defaultScene) : 0;
    roots = m.scenes[s].nodes;
  } else {
    for (std::size_t k = 0; k < m.nodes.size(); ++k) roots.push_back(static_cast<int>(k));
  }
  for (int r : roots)
    if (auto s = visit(r, Eigen::Matrix4f::Identity(), 0); !s) return s.error();
  if (out.parts.empty()) return core::makeError(name + ": the model has no triangles to draw");
  return out;
}

}  // namespace arsurf::io
