// The .glb writer: arsurf builds the glTF document with tinygltf's types and lets tinygltf serialise it (the
// implementation is compiled in gltf_reader.cpp); textures are PNG-encoded by stb into the binary buffer.
#include "tinygltf.h"

#include <stb_image_write.h>

#include <cstring>
#include <limits>
#include <sstream>

#include "arsurf/io/cloud_io.h"
#include "arsurf/io/gltf_writer.h"
#include "file_access.h"

namespace arsurf::io {
namespace {

class Document {
 public:
  Document() {
    m_.asset.version = "2.0";
    m_.asset.generator = std::string("arsurf ") + ARSURF_VERSION;
    m_.buffers.emplace_back();
    m_.scenes.emplace_back();
    m_.defaultScene = 0;
  }

  // A scene with a cloud: every node goes under one root, "sensor", whose matrix takes the cloud's frame to glTF's
  // world. (A model alone, an asset, is in glTF's frame already: its nodes stay at the top.)
  void addSensor(const Eigen::Matrix4f& worldFromCloud) {
    tinygltf::Node sensor;
    sensor.name = "sensor";
    if (!worldFromCloud.isIdentity()) sensor.matrix = matrix(worldFromCloud);
    m_.nodes.push_back(sensor);
    root_ = static_cast<int>(m_.nodes.size()) - 1;
    m_.scenes[0].nodes.push_back(root_);
  }

  // Appends bytes (4-byte aligned) as a buffer view; returns its index.
  int view(const void* data, std::size_t bytes, int target) {
    auto& buf = m_.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    m_.bufferViews.push_back(v);
    return static_cast<int>(m_.bufferViews.size()) - 1;
  }

  int accessor(const void* data, std::size_t count, int componentType, int type, std::size_t elementBytes,
               int target, bool normalized = false) {
    tinygltf::Accessor a;
    a.bufferView = view(data, count * elementBytes, target);
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    a.normalized = normalized;
    m_.accessors.push_back(a);
    return static_cast<int>(m_.accessors.size()) - 1;
  }

  // Positions need their bounds (glTF 2.0 requires min and max on POSITION).
  int positions(const std::vector<Eigen::Vector3f>& p) {
    const int k = accessor(p.data(), p.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 12,
                           TINYGLTF_TARGET_ARRAY_BUFFER);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
    for (const auto& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    if (p.empty()) lo = hi = Eigen::Vector3f::Zero();
    m_.accessors[static_cast<std::size_t>(k)].minValues = {lo.x(), lo.y(), lo.z()};
    m_.accessors[static_cast<std::size_t>(k)].maxValues = {hi.x(), hi.y(), hi.z()};
    return k;
  }

  // A node under `parent`, or with parent -1 under the sensor (at the top without one).
  int node(tinygltf::Node n, int parent) {
    m_.nodes.push_back(std::move(n));
    const int k = static_cast<int>(m_.nodes.size()) - 1;
    if (parent < 0) parent = root_;
    if (parent < 0)
      m_.scenes[0].nodes.push_back(k);
    else
      m_.nodes[static_cast<std::size_t>(parent)].children.push_back(k);
    return k;
  }

  static std::vector<double> matrix(const Eigen::Matrix4f& m) {
    std::vector<double> out(16);
    for (int k = 0; k < 16; ++k) out[static_cast<std::size_t>(k)] = m(k % 4, k / 4);  // column-major
    return out;
  }

  core::Status addCloud(const core::Cloud& c, const core::Segmentation* seg) {
    std::vector<Eigen::Vector3f> pos;
    std::vector<core::Rgb> rgb;
    std::vector<float> label;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!c.isValid(i)) continue;
      pos.push_back(c.positions[i]);
      if (c.hasColors()) rgb.push_back(c.colors[i]);
      if (seg) label.push_back(static_cast<float>(seg->labels[i]));
    }
    if (pos.empty()) return core::makeError("the cloud has no valid point to export");
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_POINTS;
    prim.attributes["POSITION"] = positions(pos);
    if (!rgb.empty()) {
      // COLOR_0 as normalized bytes must be 4-byte aligned per element: RGBA.
      std::vector<std::uint8_t> rgba;
      rgba.reserve(rgb.size() * 4);
      for (const auto& q : rgb) rgba.insert(rgba.end(), {q.r, q.g, q.b, 255});
      prim.attributes["COLOR_0"] = accessor(rgba.data(), rgb.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                            TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    }
    if (!label.empty())
      prim.attributes["_LABEL"] = accessor(label.data(), label.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                           TINYGLTF_TYPE_SCALAR, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    tinygltf::Mesh mesh;
    mesh.name = "cloud";
    mesh.primitives.push_back(prim);
    m_.meshes.push_back(mesh);
    tinygltf::Node n;
    n.name = "cloud";
    n.mesh = static_cast<int>(m_.meshes.size()) - 1;
    node(n, -1);
    return {};
  }

  core::Status addModel(const core::Model& model, const Eigen::Matrix4f& pose) {
    const int materialBase = static_cast<int>(m_.materials.size());
    const int textureBase = static_cast<int>(m_.textures.size());
    for (const core::Image& img : model.textures) {
      std::vector<unsigned char> png;
      auto sink = [](void* ctx, void* data, int size) {
        auto* v = static_cast<std::vector<unsigned char>*>(ctx);
        v->insert(v->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
      };
      if (!stbi_write_png_to_func(sink, &png, static_cast<int>(img.width), static_cast<int>(img.height), 4,
                                  img.rgba.data(), static_cast<int>(img.width) * 4))
        return core::makeError("a texture of model '" + model.name + "' could not be encoded as PNG");
      tinygltf::Image gi;
      gi.bufferView = view(png.data(), png.size(), 0);
      gi.mimeType = "image/png";
      m_.images.push_back(gi);
      tinygltf::Texture t;
      t.source = static_cast<int>(m_.images.size()) - 1;
      m_.textures.push_back(t);
    }
    for (const core::Material& mat : model.materials) {
      tinygltf::Material gm;
      gm.pbrMetallicRoughness.baseColorFactor = {mat.baseColor.x(), mat.baseColor.y(), mat.baseColor.z(),
                                                 mat.baseColor.w()};
      gm.pbrMetallicRoughness.metallicFactor = 0.0;
      if (mat.texture >= 0) gm.pbrMetallicRoughness.baseColorTexture.index = textureBase + mat.texture;
      if (mat.unlit) {
        gm.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object{});
        if (std::find(m_.extensionsUsed.begin(), m_.extensionsUsed.end(), "KHR_materials_unlit") ==
            m_.extensionsUsed.end())
          m_.extensionsUsed.push_back("KHR_materials_unlit");
      }
      m_.materials.push_back(gm);
    }
    tinygltf::Node root;
    root.name = model.name.empty() ? "model" : model.name;
    root.matrix = matrix(pose);
    const int rootIndex = node(root, -1);
    for (const core::MeshPart& part : model.parts) {
      tinygltf::Primitive prim;
      prim.mode = TINYGLTF_MODE_TRIANGLES;
      prim.attributes["POSITION"] = positions(part.positions);
      if (part.normals.size() == part.positions.size() && !part.normals.empty())
        prim.attributes["NORMAL"] = accessor(part.normals.data(), part.normals.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                             TINYGLTF_TYPE_VEC3, 12, TINYGLTF_TARGET_ARRAY_BUFFER);
      if (part.uvs.size() == part.positions.size() && !part.uvs.empty())
        prim.attributes["TEXCOORD_0"] = accessor(part.uvs.data(), part.uvs.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                 TINYGLTF_TYPE_VEC2, 8, TINYGLTF_TARGET_ARRAY_BUFFER);
      for (std::uint32_t i : part.indices)
        if (i >= part.positions.size()) return core::makeError("model '" + model.name + "' has an index past its vertices");
      prim.indices = accessor(part.indices.data(), part.indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                              TINYGLTF_TYPE_SCALAR, 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      if (part.material >= 0) prim.material = materialBase + part.material;
      tinygltf::Mesh mesh;
      mesh.primitives.push_back(prim);
      m_.meshes.push_back(mesh);
      tinygltf::Node n;
      n.mesh = static_cast<int>(m_.meshes.size()) - 1;
      if (!part.transform.isIdentity()) n.matrix = matrix(part.transform);
      node(n, rootIndex);
    }
    return {};
  }

  tinygltf::Model& model() { return m_; }

  // Each surface's outline (core::outlineEnds: a traced plane boundary, a cylinder's or a cone's rims and sides)
  // as line segments, a node "outline-ID" under the sensor, so that the outline sits in the cloud's frame like the
  // points.
  void addOutlines(const core::Segmentation& seg) {
    for (const core::Surface& s : seg.surfaces) {
      const std::vector<Eigen::Vector3f> ends = core::outlineEnds(s);
      if (ends.empty()) continue;
      tinygltf::Primitive prim;
      prim.mode = TINYGLTF_MODE_LINE;
      prim.attributes["POSITION"] = positions(ends);
      tinygltf::Mesh mesh;
      mesh.name = "outline-" + std::to_string(s.id);
      mesh.primitives.push_back(prim);
      m_.meshes.push_back(mesh);
      tinygltf::Node n;
      n.name = mesh.name;
      n.mesh = static_cast<int>(m_.meshes.size()) - 1;
      node(n, -1);
    }
  }

 private:
  tinygltf::Model m_;
  int root_ = -1;  // the sensor node
};

}  // namespace

Writer glbWriter(const GlbScene& scene) {
  return [&scene](std::ostream& os, const std::string& name) -> core::Status {
    if (!scene.cloud && scene.models.empty()) return core::makeError(name + ": nothing to export");
    if (scene.segmentation && scene.cloud && scene.segmentation->labels.size() != scene.cloud->size())
      return core::makeError(name + ": the segmentation is not of this cloud");
    Document doc;
    if (scene.cloud) {
      doc.addSensor(scene.worldFromCloud);
      if (auto s = doc.addCloud(*scene.cloud, scene.segmentation); !s)
        return core::makeError(name + ": " + s.error().message);
      if (scene.segmentation) doc.addOutlines(*scene.segmentation);
    }
    for (const PlacedModel& pm : scene.models)
      if (pm.model)
        if (auto s = doc.addModel(*pm.model, pm.pose); !s) return core::makeError(name + ": " + s.error().message);
    doc.model().buffers[0].data.resize((doc.model().buffers[0].data.size() + 3) / 4 * 4, 0);
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&doc.model(), os, false, true))
      return core::makeError(name + ": tinygltf could not write the scene");
    return {};
  };
}

Eigen::Matrix4f gltfWorldFromCloud(const Eigen::Vector3f& up, const std::optional<Eigen::Vector4f>& floor) {
  Eigen::Vector3f y = up.normalized();
  float height = 0.0f;  // of the cloud's origin above the floor
  if (floor && floor->head<3>().norm() > 0.0f) {
    Eigen::Vector4f plane = *floor / floor->head<3>().norm();
    if (plane.head<3>().dot(y) < 0.0f) plane = -plane;
    y = plane.head<3>();
    height = plane.w();
  }
  if (!(y.squaredNorm() > 0.5f)) y = Eigen::Vector3f::UnitY();  // no up at all: the cloud's own axes
  Eigen::Vector3f x = Eigen::Vector3f::UnitX() - y.x() * y;
  if (x.norm() < 1e-3f) x = Eigen::Vector3f::UnitZ() - y.z() * y;
  x.normalize();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = x.transpose();
  m.block<1, 3>(1, 0) = y.transpose();
  m.block<1, 3>(2, 0) = x.cross(y).transpose();
  m(1, 3) = height;
  return m;
}

core::Status writeGlb(const std::filesystem::path& path, const GlbScene& scene) {
  if (detail::lowerExtension(path) != ".glb")
    return core::makeError(detail::displayName(path) + ": the scene is written as .glb");
  return writeAtomically(path, glbWriter(scene));
}

}  // namespace arsurf::io
