// glTF reading with tinygltf (Debian's libtinygltf-dev), made safe for models from anywhere: the files a model
// names are reached only inside its own folder, the JSON's nesting is bounded before tinygltf parses it, textures
// are sized from their headers before stb decodes them, and every accessor, sparse part, node and total is checked
// before a vertex is copied.
#define TINYGLTF_IMPLEMENTATION  // tinygltf's implementation is compiled here, once
#include "tinygltf.h"

#include <stb/stb_image.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <string_view>

#include "arsurf/core/limits.h"
#include "arsurf/core/parse.h"
#include "arsurf/io/gltf.h"
#include "file_access.h"
#include "json_shape.h"

namespace arsurf::io {
namespace {

namespace fs = std::filesystem;
using core::limits::kMaxPoints;

// The extensions a model may list in extensionsRequired and still be read: those arsurf implements. Any other
// changes what the model's data means (compressed geometry, other image formats), so reading on would draw
// something else than the model.
constexpr std::string_view kImplementedExtensions[] = {"KHR_materials_unlit", "KHR_mesh_quantization"};

// Node levels below a scene root. The walk is iterative, so this bounds no stack; it keeps the limit the reader
// always had (real skeletons are tens of levels deep).
constexpr int kMaxNodeDepth = 256;

// Allocations smaller than this are not asked about: reading /proc/meminfo would cost more than they do.
constexpr std::uint64_t kCheckedAllocation = std::uint64_t{16} << 20;

core::Status checkLarge(std::uint64_t bytes, const std::string& what) {
  return bytes < kCheckedAllocation ? core::Status{} : core::checkAllocation(bytes, what);
}

// ---- before tinygltf ------------------------------------------------------------------------------------------

// What tinygltf's parse of a JSON document costs in memory for each value in it: nlohmann::json's tree and
// tinygltf's own copy (measured: 120 bytes a value for 5 million empty objects, 180 for a million nodes).
constexpr std::uint64_t kParsedBytesPerJsonValue = 200;

// The JSON text's shape before tinygltf parses it. Refuses arrays and objects nested deeper than kMaxJsonDepth:
// tinygltf copies `extras` and `extensions` recursively, one call per level, and 30,000 levels overflow the stack.
// And bounds the values, by kMaxJsonValues and by the memory their parse takes against what the machine can give
// (a byte of JSON can cost 40 once parsed).
core::Status checkJson(std::string_view json, const std::string& name) {
  const detail::JsonShape shape = detail::jsonShape(json);
  if (shape.depth > core::limits::kMaxJsonDepth)
    return core::makeError(name + ": its JSON nests arrays and objects more than " +
                           std::to_string(core::limits::kMaxJsonDepth) +
                           " levels deep (a glTF model needs about 6); arsurf does not read it");
  const std::uint64_t values = shape.values;
  if (values > core::limits::kMaxJsonValues)
    return core::makeError(name + ": its JSON holds about " + std::to_string(values) + " values, more than the " +
                           std::to_string(core::limits::kMaxJsonValues) + " arsurf parses for a model");
  return checkLarge(values * kParsedBytesPerJsonValue,
                    name + ": parsing its JSON (" + std::to_string(values) + " values)");
}

// The JSON chunk of a .glb (12-byte header, then chunk 0: its length, "JSON", the text), as much of it as the file
// holds; tinygltf checks the header itself.
std::string_view glbJson(std::string_view glb) {
  if (glb.size() < 20) return {};
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  return glb.substr(20, std::min<std::size_t>(length, glb.size() - 20));
}

// ---- the files a model names ----------------------------------------------------------------------------------

// "http://…", "file:///…": a URL, which arsurf does not fetch. RFC 3986: a scheme is a letter, then letters,
// digits, '+', '-' or '.', then ':' (a relative name with ':' in its first segment must start with "./"); one
// letter and ':' is a Windows drive, which confinedPath refuses as an absolute path.
bool hasScheme(std::string_view uri) {
  if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
  for (std::size_t k = 1; k < uri.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(uri[k]);
    if (c == ':') return k > 1;
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return false;
  }
  return false;
}

// The files one model's buffers and images name, as tinygltf asks for them through its FsCallbacks: each name
// (tinygltf has URL-decoded it) is resolved inside the model's folder by confinedPath and read by readWholeFile, so
// that nothing outside the folder is read, a FIFO is refused instead of waited on, and all the files together stay
// within kMaxWholeFileBytes. tinygltf looks a name up as base_dir + "/" + name, then as "./" + name (the working
// directory): base_dir is the model's resolved folder, an absolute path, so only the first can match. tinygltf
// merely warns about an image it could not read, so the first refusal is kept here to refuse the whole model with.
class ModelFiles {
 public:
  ModelFiles(fs::path folder, const tinygltf::Model& model)
      : folder_(std::move(folder)), model_(model), prefix_(folder_.string()) {
    if (prefix_.empty() || prefix_.back() != '/') prefix_ += '/';
  }
  ModelFiles(const ModelFiles&) = delete;
  ModelFiles& operator=(const ModelFiles&) = delete;

  std::string baseDir() const { return folder_.string(); }

  tinygltf::FsCallbacks callbacks() {
    return tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readFile, &writeFile, this};
  }

  // The first file refused, as the message that refuses the model: which buffer or image named it, and why.
  // tinygltf stops at a buffer it cannot read, but keeps an image it could not read, so an image refused is one
  // that tinygltf went on to store.
  std::optional<std::string> refusal(const std::string& name) const {
    if (refusal_.empty()) return std::nullopt;
    const bool image = imagesBefore_ < model_.images.size();
    return name + ": " +
           (image ? "image " + std::to_string(imagesBefore_) : "buffer " + std::to_string(buffersBefore_)) + refusal_;
  }

 private:
  // The file that tinygltf's `joined` path names, if it is one of the model's folder; else nothing, and a refusal
  // kept when it was looked for there.
  std::optional<fs::path> resolve(const std::string& joined) {
    if (joined.rfind(prefix_, 0) != 0) return std::nullopt;  // "./" + name: the working directory, never searched
    std::string relative = joined.substr(prefix_.size());
    // A data URI tinygltf does not decode (say image/webp) is no file: an image that has it is only an error when
    // it is drawn, a buffer's is refused by tinygltf.
    if (relative.rfind("data:", 0) == 0) return std::nullopt;
    std::replace(relative.begin(), relative.end(), '\\', '/');  // a Windows-made URI, read as a browser reads it
    if (hasScheme(relative)) {
      refuse(": " + core::quoted(relative, 120) + " is a URL; arsurf reads only files in the model's own folder");
      return std::nullopt;
    }
    // confinedPath's message starts with `what`, here empty: the buffer or image is put before it in refusal().
    auto path = detail::confinedPath(folder_, relative, "");
    if (!path) {
      refuse(path.error().message);
      return std::nullopt;
    }
    return path.value();
  }

  void refuse(const std::string& message) {
    if (!refusal_.empty()) return;
    refusal_ = message;
    buffersBefore_ = model_.buffers.size();
    imagesBefore_ = model_.images.size();
  }

  static bool fileExists(const std::string& joined, void* self) {
    return static_cast<ModelFiles*>(self)->resolve(joined).has_value();
  }
  // Names are used as the model gives them: no "~" or "$HOME" expanded (tinygltf's own would call wordexp).
  static std::string expandFilePath(const std::string& path, void*) { return path; }

  static bool readFile(std::vector<unsigned char>* out, std::string* err, const std::string& joined, void* self) {
    auto& files = *static_cast<ModelFiles*>(self);
    const auto path = files.resolve(joined);
    if (!path) return false;
    const std::uint64_t limit = core::limits::kMaxWholeFileBytes;
    auto tooMuch = [&] {
      files.refuse(": " + detail::displayName(*path) + " would make the files the model names more than " +
                   core::formatBytes(limit) + " together, the most arsurf reads for one model");
      return false;
    };
    std::error_code ec;
    if (fs::is_regular_file(*path, ec)) {  // else readWholeFile says what it is
      const std::uint64_t size = fs::file_size(*path, ec);
      if (!ec && size > limit - std::min(limit, files.bytesRead_)) return tooMuch();
    }
    auto bytes = detail::readWholeFile(*path);
    if (!bytes) {
      files.refuse(": " + bytes.error().message);
      if (err) *err += bytes.error().message + "\n";
      return false;
    }
    files.bytesRead_ += bytes->size();
    if (files.bytesRead_ > limit) return tooMuch();  // it grew since
    out->assign(bytes->begin(), bytes->end());
    return true;
  }

  static bool writeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "arsurf writes no file through tinygltf\n";
    return false;
  }

  fs::path folder_;                  // the model's folder, resolved
  const tinygltf::Model& model_;     // as tinygltf fills it: which buffer or image it is at when a file is refused
  std::string prefix_;               // folder_ + "/": what tinygltf puts before a name it looks for there
  std::uint64_t bytesRead_ = 0;      // all the files so far
  std::string refusal_;              // the first refusal's message, after the buffer or image that named the file
  std::size_t buffersBefore_ = 0, imagesBefore_ = 0;
};

// tinygltf's image callback: keeps the encoded bytes of an image from a file or a data URI, decoding nothing. Only
// the images that materials draw are decoded, later, each sized from its header first (drawnTextures). An image
// in a buffer view is left where it is: its bytes are checked against their buffer before they are read (tinygltf
// hands over a pointer it has not checked).
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                    int size, void*) {
  if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

// ---- accessors --------------------------------------------------------------------------------------------------

// Ok when `count` elements of `elementSize` bytes, `stride` apart, starting at `offset`, lie within `length` bytes
// (sizes from the file: every step overflow-checked).
bool fits(std::uint64_t offset, std::uint64_t count, std::uint64_t stride, std::uint64_t elementSize,
          std::uint64_t length) {
  if (count == 0) return offset <= length;
  const auto span = core::checkedMul(count - 1, stride);
  const auto last = span ? core::checkedAdd(*span, elementSize) : std::nullopt;
  const auto end = last ? core::checkedAdd(*last, offset) : std::nullopt;
  return end && *end <= length;
}

struct Bytes {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
};

// The bytes of buffer view `viewIndex`, checked to lie inside its buffer.
core::Result<Bytes> viewBytes(const tinygltf::Model& m, int viewIndex, const std::string& what) {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= m.bufferViews.size())
    return core::makeError(what + ": buffer view " + std::to_string(viewIndex) + " does not exist");
  const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(viewIndex)];
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m.buffers.size())
    return core::makeError(what + ": buffer view " + std::to_string(viewIndex) + " names no buffer");
  const tinygltf::Buffer& buf = m.buffers[static_cast<std::size_t>(bv.buffer)];
  if (!fits(bv.byteOffset, 1, 0, bv.byteLength, buf.data.size()))
    return core::makeError(what + ": buffer view " + std::to_string(viewIndex) + " runs past the end of buffer " +
                           std::to_string(bv.buffer) + " (" + std::to_string(buf.data.size()) + " bytes)");
  return Bytes{buf.data.data() + bv.byteOffset, bv.byteLength};
}

// What an attribute's accessor must be: its components per element and the component types it may have.
struct Layout {
  int components;
  bool (*allows)(int componentType);
  const char* says;  // for the message
};

bool knownType(int t) {
  return t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         t == TINYGLTF_COMPONENT_TYPE_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || t == TINYGLTF_COMPONENT_TYPE_FLOAT;
}
// Float, or (KHR_mesh_quantization) byte or short, normalized or not: the node's transform dequantizes.
bool positionType(int t) { return knownType(t) && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT; }
bool indexType(int t) {
  return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

constexpr Layout kPosition{3, positionType, "float VEC3, or VEC3 of byte or short (KHR_mesh_quantization)"};
constexpr Layout kNormal{3, knownType, "VEC3"};
constexpr Layout kTexcoord{2, knownType, "VEC2"};
constexpr Layout kIndices{1, indexType, "SCALAR of unsigned byte, short or int"};

std::string describe(const tinygltf::Accessor& a) {
  std::string type;
  switch (a.type) {
    case TINYGLTF_TYPE_SCALAR: type = "SCALAR"; break;
    case TINYGLTF_TYPE_VEC2: type = "VEC2"; break;
    case TINYGLTF_TYPE_VEC3: type = "VEC3"; break;
    case TINYGLTF_TYPE_VEC4: type = "VEC4"; break;
    case TINYGLTF_TYPE_MAT2: type = "MAT2"; break;
    case TINYGLTF_TYPE_MAT3: type = "MAT3"; break;
    case TINYGLTF_TYPE_MAT4: type = "MAT4"; break;
    default: type = "of an unknown type";
  }
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return type + " of byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return type + " of unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return type + " of short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return type + " of unsigned short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return type + " of unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return type + " of float";
    default: return type + " of component type " + std::to_string(a.componentType);
  }
}

// A checked view of an accessor's elements: pointer to element k = base + k * stride. A sparse accessor is read
// into `dense` first, which `base` then points into (so a View is moved, never copied).
struct View {
  const unsigned char* base = nullptr;
  std::size_t stride = 0, count = 0;
  int componentType = 0, components = 0;
  bool normalized = false;
  std::vector<unsigned char> dense;

  View() = default;
  View(View&&) = default;
  View& operator=(View&&) = default;
  View(const View&) = delete;
  View& operator=(const View&) = delete;
};

// An accessor without a buffer view reads as zeros (glTF 2.0 §3.6.2.1): this element, again for every index.
constexpr unsigned char kZeros[64] = {};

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

// A sparse accessor (glTF 2.0 §3.6.2.3): the elements of its buffer view, or zeros without one, then `sparse.count`
// of them replaced, element indices[s] by values[s]; both lists tightly packed in their own views. Without a buffer
// view, nothing in the file bounds `count` (zeros take no bytes), so kMaxPoints does.
core::Status applySparse(const tinygltf::Model& m, const tinygltf::Accessor& a, std::size_t elementSize, View& v,
                         const std::string& what) {
  const auto& s = a.sparse;
  if (a.count > kMaxPoints)
    return core::makeError(what + ": a sparse accessor of " + std::to_string(a.count) + " elements, more than the " +
                           std::to_string(kMaxPoints) + " arsurf reads");
  if (s.count < 1 || static_cast<std::size_t>(s.count) > a.count)
    return core::makeError(what + ": sparse count " + std::to_string(s.count) + " is not between 1 and the " +
                           std::to_string(a.count) + " elements of the accessor");
  const std::size_t count = static_cast<std::size_t>(s.count);
  const int indexType = s.indices.componentType;
  const std::size_t indexSize = indexType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                                : indexType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                : indexType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                      : 0;
  if (indexSize == 0) return core::makeError(what + ": the sparse indices are not unsigned integers");
  auto indices = viewBytes(m, s.indices.bufferView, what + " sparse indices");
  if (!indices) return indices.error();
  auto values = viewBytes(m, s.values.bufferView, what + " sparse values");
  if (!values) return values.error();
  if (s.indices.byteOffset < 0 ||
      !fits(std::uint64_t(s.indices.byteOffset), count, indexSize, indexSize, indices->size))
    return core::makeError(what + ": its " + std::to_string(count) +
                           " sparse indices run past the end of buffer view " + std::to_string(s.indices.bufferView) +
                           " (" + std::to_string(indices->size) + " bytes)");
  if (s.values.byteOffset < 0 ||
      !fits(std::uint64_t(s.values.byteOffset), count, elementSize, elementSize, values->size))
    return core::makeError(what + ": its " + std::to_string(count) + " sparse values run past the end of buffer view " +
                           std::to_string(s.values.bufferView) + " (" + std::to_string(values->size) + " bytes)");
  if (auto st = checkLarge(a.count * elementSize, what + ": a sparse accessor"); !st) return st;
  std::vector<unsigned char> dense(a.count * elementSize, 0);
  if (v.base != nullptr)
    for (std::size_t k = 0; k < a.count; ++k)
      std::memcpy(dense.data() + k * elementSize, v.base + k * v.stride, elementSize);
  View iv;
  iv.base = indices->data + s.indices.byteOffset;
  iv.stride = indexSize;
  iv.componentType = indexType;
  const unsigned char* from = values->data + s.values.byteOffset;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t target = index(iv, k);
    if (target >= a.count)
      return core::makeError(what + ": sparse index " + std::to_string(target) + " (at " + std::to_string(k) +
                             ") is past the " + std::to_string(a.count) + " elements of the accessor");
    std::memcpy(dense.data() + std::size_t(target) * elementSize, from + k * elementSize, elementSize);
  }
  v.dense = std::move(dense);
  v.base = v.dense.data();
  v.stride = elementSize;
  return {};
}

core::Result<View> checkedView(const tinygltf::Model& m, int accessorIndex, const std::string& what,
                               const Layout& layout) {
  if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= m.accessors.size())
    return core::makeError(what + ": accessor " + std::to_string(accessorIndex) + " does not exist");
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessorIndex)];
  const std::string named = what + ": accessor " + std::to_string(accessorIndex);
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  // Checked before any byte is read or allocated: a sparse accessor's copy is sized by them.
  if (componentSize <= 0 || components != layout.components || !layout.allows(a.componentType))
    return core::makeError(named + " is " + describe(a) + ", not " + layout.says);
  const std::size_t elementSize = static_cast<std::size_t>(componentSize) * static_cast<std::size_t>(components);
  View v;
  v.count = a.count;
  v.componentType = a.componentType;
  v.components = components;
  v.normalized = a.normalized;
  if (a.bufferView != -1) {
    auto bytes = viewBytes(m, a.bufferView, named);
    if (!bytes) return bytes.error();
    const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::size_t stride = bv.byteStride ? bv.byteStride : elementSize;
    if (stride < elementSize) return core::makeError(named + ": byte stride smaller than an element");
    if (!fits(a.byteOffset, a.count, stride, elementSize, bytes->size))
      return core::makeError(named + " (" + std::to_string(a.count) +
                             " elements) runs past the end of its buffer view (" + std::to_string(bytes->size) +
                             " bytes)");
    v.base = bytes->data + a.byteOffset;
    v.stride = stride;
  } else if (!a.sparse.isSparse) {
    if (a.count > kMaxPoints)
      return core::makeError(named + ": " + std::to_string(a.count) +
                             " elements without a buffer view, more than the " + std::to_string(kMaxPoints) +
                             " arsurf reads");
    v.base = kZeros;
    v.stride = 0;
  }
  if (a.sparse.isSparse)
    if (auto s = applySparse(m, a, elementSize, v, named); !s) return s.error();
  return v;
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

// ---- primitives -------------------------------------------------------------------------------------------------

bool drawsTriangles(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// The indices of the triangle list that `count` indices of `mode` make.
std::uint64_t triangleIndexCount(int mode, std::uint64_t count) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return count;
  return count >= 3 ? 3 * (count - 2) : 0;
}

// A strip's or a fan's indices as a triangle list, in the winding glTF 2.0 gives them (§3.7.2.1 Topology types):
// strip triangle i is (v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]) — every other one flipped, so all face the same
// way — and fan triangle i is (v[i + 1], v[i + 2], v[0]).
std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& v, int mode) {
  std::vector<std::uint32_t> out;
  out.reserve(triangleIndexCount(mode, v.size()));
  for (std::size_t i = 0; i + 2 < v.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
      out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    else
      out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
  }
  return out;
}

// A primitive's triangles: positions (float, or quantized integers), normals and texture coordinates when given,
// indices checked against the vertices, strips and fans turned into lists.
core::Status readPrimitive(const tinygltf::Model& m, const tinygltf::Primitive& prim, const std::string& what,
                           core::MeshPart& part) {
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) return core::makeError(what + ": no POSITION attribute");
  auto pv = checkedView(m, pos->second, what + " POSITION", kPosition);
  if (!pv) return pv.error();
  const std::size_t n = pv->count;
  std::optional<View> iv;
  if (prim.indices >= 0) {
    auto v = checkedView(m, prim.indices, what + " indices", kIndices);
    if (!v) return v.error();
    iv = std::move(v.value());
  }
  const std::uint64_t indexCount = iv ? iv->count : n;
  // A primitive alone past the model's limits: refused before its vertices are copied (the model's totals, with
  // every node that draws it, are checked in flatten()).
  if (n > kMaxPoints || triangleIndexCount(prim.mode, indexCount) > kMaxPoints)
    return core::makeError(what + ": " + std::to_string(n) + " vertices and " + std::to_string(indexCount) +
                           " indices, more than the " + std::to_string(kMaxPoints) + " arsurf reads of either");
  if (auto s = checkLarge(n * 32 + triangleIndexCount(prim.mode, indexCount) * 8, what); !s) return s;
  part.positions.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    part.positions[k] = {component(*pv, k, 0), component(*pv, k, 1), component(*pv, k, 2)};
    if (!part.positions[k].allFinite())
      return core::makeError(what + ": POSITION " + std::to_string(k) + " is not finite");
  }
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    auto nv = checkedView(m, it->second, what + " NORMAL", kNormal);
    if (!nv) return nv.error();
    if (nv->count != n) return core::makeError(what + ": NORMAL is not VEC3 per vertex");
    part.normals.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      part.normals[k] = {component(*nv, k, 0), component(*nv, k, 1), component(*nv, k, 2)};
  }
  if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    auto tv = checkedView(m, it->second, what + " TEXCOORD_0", kTexcoord);
    if (!tv) return tv.error();
    if (tv->count != n) return core::makeError(what + ": TEXCOORD_0 is not VEC2 per vertex");
    part.uvs.resize(n);
    for (std::size_t k = 0; k < n; ++k) part.uvs[k] = {component(*tv, k, 0), component(*tv, k, 1)};
  }
  std::vector<std::uint32_t> indices(indexCount);
  for (std::size_t k = 0; k < indexCount; ++k) {
    indices[k] = iv ? index(*iv, k) : static_cast<std::uint32_t>(k);
    if (indices[k] >= n)
      return core::makeError(what + ": index " + std::to_string(indices[k]) + " (at " + std::to_string(k) +
                             ") is past the " + std::to_string(n) + " vertices");
  }
  if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
    if (indices.size() % 3 != 0) return core::makeError(what + ": the index count is not a multiple of 3");
    part.indices = std::move(indices);
  } else {
    part.indices = toTriangleList(indices, prim.mode);
  }
  part.material = prim.material;
  return {};
}

// ---- textures ---------------------------------------------------------------------------------------------------

// Image k of the model, encoded: its bytes and its size from its header. PNG or JPEG (glTF 2.0's image formats, and
// the only stb decoders arsurf lets a model reach); refused above kMaxTexturePixels before a pixel is decoded (a
// 1 MB PNG can say 16384 x 16384: 1 GB decoded).
struct EncodedImage {
  Bytes bytes;
  int width = 0, height = 0;
  std::string what;  // "model.gltf: image 2 'wood.png'", for messages
  std::uint64_t pixels() const { return std::uint64_t(width) * std::uint64_t(height); }
};

core::Result<EncodedImage> encodedTexture(const tinygltf::Model& m, std::size_t k, const std::string& name) {
  const tinygltf::Image& img = m.images[k];
  EncodedImage e;
  e.what = name + ": image " + std::to_string(k);
  if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0)
    e.what += " " + core::quoted(img.uri, 120);
  else if (!img.name.empty())
    e.what += " " + core::quoted(img.name);
  const std::string& what = e.what;
  e.bytes = Bytes{img.image.data(), img.image.size()};
  if (img.bufferView >= 0) {
    auto view = viewBytes(m, img.bufferView, what);
    if (!view) return view.error();
    e.bytes = view.value();
  }
  const Bytes& bytes = e.bytes;
  if (bytes.size == 0)
    return core::makeError(what + ": has no image data (an empty file, or a data URI of a type arsurf does not read)");
  const bool png = bytes.size >= 8 && std::memcmp(bytes.data, "\x89PNG\r\n\x1a\n", 8) == 0;
  const bool jpeg = bytes.size >= 3 && bytes.data[0] == 0xFF && bytes.data[1] == 0xD8 && bytes.data[2] == 0xFF;
  if (!png && !jpeg) return core::makeError(what + ": is neither PNG nor JPEG, the image formats of glTF 2.0");
  if (bytes.size > static_cast<std::size_t>(INT_MAX)) return core::makeError(what + ": is larger than 2 GB");
  int channels = 0;
  if (!stbi_info_from_memory(bytes.data, static_cast<int>(bytes.size), &e.width, &e.height, &channels) ||
      e.width <= 0 || e.height <= 0)
    return core::makeError(what + ": not a readable " + (png ? "PNG" : "JPEG") + " (" + stbi_failure_reason() + ")");
  const std::uint64_t limit = core::limits::kMaxTexturePixels;
  if (e.pixels() > limit) {
    const auto side = std::to_string(std::llround(std::sqrt(double(limit))));
    return core::makeError(what + ": is " + std::to_string(e.width) + "x" + std::to_string(e.height) +
                           " pixels, more than the " + std::to_string(limit) + " (" + side + "x" + side +
                           ") arsurf takes for a texture");
  }
  return e;
}

// The image as an RGBA8 texture: stb decodes it once, straight to RGBA8.
core::Result<core::Image> decodeTexture(const EncodedImage& e) {
  // stb's RGBA8 result, and the texture it is copied into.
  if (auto s = checkLarge(e.pixels() * 8, e.what + ": decoding it"); !s) return s.error();
  int dw = 0, dh = 0, channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> rgba(
      stbi_load_from_memory(e.bytes.data, static_cast<int>(e.bytes.size), &dw, &dh, &channels, 4), &stbi_image_free);
  if (!rgba) return core::makeError(e.what + ": cannot be decoded (" + std::string(stbi_failure_reason()) + ")");
  if (dw != e.width || dh != e.height) return core::makeError(e.what + ": decodes to another size than its header says");
  core::Image out(static_cast<std::uint32_t>(e.width), static_cast<std::uint32_t>(e.height));
  std::memcpy(out.rgba.data(), rgba.get(), e.pixels() * 4);
  return out;
}

// The textures the model's materials draw as base colour, each image once however many materials draw it:
// `textureOfImage[i]` is image i's index in the result, or -1. Every one is sized from its header first, and the
// model is refused when together they pass kMaxModelTexturePixels, before any is decoded.
core::Result<std::vector<core::Image>> drawnTextures(const tinygltf::Model& m, const std::string& name,
                                                     std::vector<int>& textureOfImage) {
  textureOfImage.assign(m.images.size(), -1);
  std::vector<EncodedImage> encoded;
  std::uint64_t pixels = 0;
  for (const tinygltf::Material& mat : m.materials) {
    const int tex = mat.pbrMetallicRoughness.baseColorTexture.index;
    if (tex < 0 || static_cast<std::size_t>(tex) >= m.textures.size()) continue;
    const int source = m.textures[static_cast<std::size_t>(tex)].source;
    if (source < 0 || static_cast<std::size_t>(source) >= m.images.size()) continue;
    int& t = textureOfImage[static_cast<std::size_t>(source)];
    if (t >= 0) continue;
    auto e = encodedTexture(m, static_cast<std::size_t>(source), name);
    if (!e) return e.error();
    pixels += e->pixels();
    if (pixels > core::limits::kMaxModelTexturePixels)
      return core::makeError(e->what + ": the textures the model draws add up to more than the " +
                             std::to_string(core::limits::kMaxModelTexturePixels) +
                             " pixels (four of 4096x4096) arsurf takes for one model");
    t = static_cast<int>(encoded.size());
    encoded.push_back(std::move(e.value()));
  }
  std::vector<core::Image> out;
  for (const EncodedImage& e : encoded) {
    auto img = decodeTexture(e);
    if (!img) return img.error();
    out.push_back(std::move(img.value()));
  }
  return out;
}

// ---- nodes ------------------------------------------------------------------------------------------------------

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

// Each node's parent (-1 for none), refusing what glTF 2.0 forbids (§3.5.3: "the node hierarchy MUST be a set of
// disjoint strict trees"): a child that does not exist, a child listed twice, a node that is the child of two
// nodes, a cycle. Children shared between parents make the paths from the roots exponential in the nodes (40
// levels of two nodes, each the parent of both below: 2^40 paths in 2 kB of JSON); with one parent each and no
// cycle, a walk from the roots meets every node once.
core::Result<std::vector<int>> nodeParents(const tinygltf::Model& m, const std::string& name) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t p = 0; p < m.nodes.size(); ++p) {
    for (const int c : m.nodes[p].children) {
      const std::string child = "node " + std::to_string(c);
      if (c < 0 || static_cast<std::size_t>(c) >= m.nodes.size())
        return core::makeError(name + ": node " + std::to_string(p) + " has child " + std::to_string(c) +
                               ", which does not exist");
      const int was = parent[static_cast<std::size_t>(c)];
      if (was == static_cast<int>(p))
        return core::makeError(name + ": " + child + " is listed twice among the children of node " +
                               std::to_string(p));
      if (was >= 0)
        return core::makeError(name + ": " + child + " is the child of both node " + std::to_string(was) +
                               " and node " + std::to_string(p) +
                               "; glTF nodes form trees, each node with at most one parent");
      parent[static_cast<std::size_t>(c)] = static_cast<int>(p);
    }
  }
  // A cycle: going up from some node comes back to a node on the way. Each node is gone through once.
  std::vector<char> state(m.nodes.size(), 0);  // 0 not yet, 1 on the way up from the current node, 2 done
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    std::size_t n = k;
    while (state[n] == 0) {
      state[n] = 1;
      if (parent[n] < 0) break;
      n = static_cast<std::size_t>(parent[n]);
    }
    if (state[n] == 1 && parent[n] >= 0)
      return core::makeError(name + ": node " + std::to_string(n) +
                             " is its own ancestor (the node hierarchy has a cycle)");
    for (n = k; state[n] == 1; n = static_cast<std::size_t>(parent[n])) {
      state[n] = 2;
      if (parent[n] < 0) break;
    }
  }
  return parent;
}

// The nodes the walk starts from: the default scene's (else the first scene's), each listed once; without scenes,
// every node that has no parent.
core::Result<std::vector<int>> sceneRoots(const tinygltf::Model& m, const std::vector<int>& parent,
                                          const std::string& name) {
  std::vector<int> roots;
  if (m.scenes.empty()) {
    for (std::size_t k = 0; k < m.nodes.size(); ++k)
      if (parent[k] < 0) roots.push_back(static_cast<int>(k));
    return roots;
  }
  const std::size_t s = m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size()
                            ? static_cast<std::size_t>(m.defaultScene)
                            : 0;
  const std::string scene = name + ": scene " + std::to_string(s);
  std::vector<char> listed(m.nodes.size(), 0);
  for (const int r : m.scenes[s].nodes) {
    if (r < 0 || static_cast<std::size_t>(r) >= m.nodes.size())
      return core::makeError(scene + " names node " + std::to_string(r) + ", which does not exist");
    if (listed[static_cast<std::size_t>(r)])
      return core::makeError(scene + " lists node " + std::to_string(r) + " twice");
    listed[static_cast<std::size_t>(r)] = 1;
    roots.push_back(r);
  }
  return roots;
}

// The model as arsurf draws it: materials, the textures they draw, and the scene's meshes flattened into parts, one
// per node and triangle primitive, each with its node's world matrix. Skinned nodes are posed by their skeleton,
// not by their own transform (glTF 2.0 §3.7.3).
core::Result<core::Model> flatten(const tinygltf::Model& m, const std::string& name, std::string modelName) {
  core::Model out;
  out.name = std::move(modelName);
  std::vector<int> textureOfImage;
  auto textures = drawnTextures(m, name, textureOfImage);
  if (!textures) return textures.error();
  out.textures = std::move(textures.value());
  for (const tinygltf::Material& mat : m.materials) {
    core::Material cm;
    const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) cm.baseColor = Eigen::Vector4d(f[0], f[1], f[2], f[3]).cast<float>();
    const int tex = mat.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0 && static_cast<std::size_t>(tex) < m.textures.size()) {
      const int source = m.textures[static_cast<std::size_t>(tex)].source;
      if (source >= 0 && static_cast<std::size_t>(source) < m.images.size())
        cm.texture = textureOfImage[static_cast<std::size_t>(source)];
    }
    cm.unlit = mat.extensions.count("KHR_materials_unlit") > 0;
    out.materials.push_back(cm);
  }

  auto parent = nodeParents(m, name);
  if (!parent) return parent.error();
  auto roots = sceneRoots(m, parent.value(), name);
  if (!roots) return roots.error();

  // First the walk: each node drawing a mesh is an instance of it, and each mesh is read once, however many nodes
  // draw it. Every instance counts towards the model's totals, which are checked before any copy is made.
  struct Instance {
    std::size_t mesh;
    Eigen::Matrix4f world;
  };
  std::vector<Instance> instances;
  std::vector<std::optional<std::vector<core::MeshPart>>> meshParts(m.meshes.size());
  std::vector<std::size_t> instancesLeft(m.meshes.size(), 0);
  std::uint64_t vertices = 0, indices = 0, bytes = 0;
  auto readMesh = [&](std::size_t k, std::vector<core::MeshPart>& parts) -> core::Status {
    const tinygltf::Mesh& mesh = m.meshes[k];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      if (!drawsTriangles(prim.mode)) continue;  // points and lines
      const std::string what = name + ": mesh " + std::to_string(k) + " primitive " + std::to_string(p);
      core::MeshPart part;
      if (auto s = readPrimitive(m, prim, what, part); !s) return s;
      if (part.material >= static_cast<int>(out.materials.size()))
        return core::makeError(what + ": material " + std::to_string(part.material) + " does not exist");
      if (!part.indices.empty()) parts.push_back(std::move(part));  // one without triangles draws nothing
    }
    return {};
  };
  auto addInstance = [&](int nodeIndex, const tinygltf::Node& node, const Eigen::Matrix4f& world) -> core::Status {
    if (static_cast<std::size_t>(node.mesh) >= m.meshes.size())
      return core::makeError(name + ": node " + std::to_string(nodeIndex) + " names mesh " + std::to_string(node.mesh) +
                             ", which does not exist");
    const std::size_t k = static_cast<std::size_t>(node.mesh);
    if (!meshParts[k])
      if (auto s = readMesh(k, meshParts[k].emplace()); !s) return s;
    for (const core::MeshPart& part : *meshParts[k]) {
      vertices += part.positions.size();
      indices += part.indices.size();
      bytes += (part.positions.size() + part.normals.size()) * 12 + part.uvs.size() * 8 + part.indices.size() * 4;
    }
    if (vertices > kMaxPoints || indices > kMaxPoints)
      return core::makeError(name + ": its nodes draw more than " + std::to_string(kMaxPoints) + " " +
                             (vertices > kMaxPoints ? "vertices" : "vertex indices") +
                             ", the most arsurf reads of one model (a mesh counts once for each node that draws it)");
    ++instancesLeft[k];
    // Skinned nodes are posed by their skeleton, not by their own transform: the rest pose is the mesh as stored.
    instances.push_back({k, node.skin >= 0 ? Eigen::Matrix4f::Identity() : world});
    return {};
  };

  // Depth first, children in order (as a recursive walk would go), on a stack of its own.
  struct Pending {
    int node;
    Eigen::Matrix4f parentWorld;
    int depth;
  };
  // A scene root that is also some node's child (which glTF forbids, but UniGLTF writes: Kenney's models) is
  // drawn as a root, with its own transform, and not again under its parent: as three.js draws it.
  std::vector<char> isRoot(m.nodes.size(), 0);
  for (const int r : *roots) isRoot[static_cast<std::size_t>(r)] = 1;
  std::vector<Pending> stack;
  for (auto r = roots->rbegin(); r != roots->rend(); ++r) stack.push_back({*r, Eigen::Matrix4f::Identity(), 0});
  while (!stack.empty()) {
    const Pending at = stack.back();
    stack.pop_back();
    if (at.depth > kMaxNodeDepth)
      return core::makeError(name + ": the node hierarchy is more than " + std::to_string(kMaxNodeDepth) +
                             " levels deep");
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(at.node)];
    const Eigen::Matrix4f world = at.parentWorld * localMatrix(node);
    if (node.mesh >= 0)
      if (auto s = addInstance(at.node, node, world); !s) return s.error();
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
      if (!isRoot[static_cast<std::size_t>(*c)]) stack.push_back({*c, world, at.depth + 1});
  }

  // Then the parts, one per instance and primitive: copies of the mesh read, its last instance taking the original.
  if (auto s = checkLarge(bytes, name + ": its meshes, as its nodes draw them"); !s) return s.error();
  for (const Instance& instance : instances) {
    std::vector<core::MeshPart>& parts = *meshParts[instance.mesh];
    const bool last = --instancesLeft[instance.mesh] == 0;
    for (core::MeshPart& part : parts) {
      out.parts.push_back(last ? std::move(part) : part);
      out.parts.back().transform = instance.world;
    }
  }
  if (out.parts.empty()) return core::makeError(name + ": the model has no triangles to draw");
  return out;
}

// tinygltf's error text, one line, quoted (it holds the file's own text: names, whole data URIs).
std::string tinygltfSays(std::string err) {
  while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
  std::string line;
  for (const char c : err) line += c == '\n' ? std::string("; ") : std::string(1, c);
  return line.empty() ? "tinygltf refused it" : core::quoted(line, 240);
}

core::Result<core::Model> readModel(const fs::path& path, const std::string& name) {
  if (auto s = detail::checkReadableFile(path); !s) return s.error();
  const std::string ext = detail::lowerExtension(path);
  if (ext != ".gltf" && ext != ".glb")
    return core::makeError(name + ": unknown model format '" + ext + "' (expected .gltf or .glb)");
  auto bytes = detail::readWholeFile(path);
  if (!bytes) return bytes.error();
  // A .glb by its extension, or by its magic whatever its name (as three.js tells them apart).
  const bool binary = ext == ".glb" || bytes->rfind("glTF", 0) == 0;
  if (auto s = checkJson(binary ? glbJson(*bytes) : std::string_view(*bytes), name); !s) return s.error();
  std::error_code ec;
  fs::path folder = fs::canonical(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec);
  if (ec) return core::makeError(name + ": its folder cannot be resolved: " + ec.message());

  tinygltf::Model m;
  ModelFiles files(std::move(folder), m);
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(files.callbacks());
  loader.SetImageLoader(&keepImageBytes, nullptr);
  std::string err, warn;
  const auto length = static_cast<unsigned int>(bytes->size());  // at most kMaxWholeFileBytes
  const bool ok = binary ? loader.LoadBinaryFromMemory(&m, &err, &warn,
                                                       reinterpret_cast<const unsigned char*>(bytes->data()), length,
                                                       files.baseDir())
                         : loader.LoadASCIIFromString(&m, &err, &warn, bytes->data(), length, files.baseDir());
  if (auto refusal = files.refusal(name)) return core::makeError(*refusal);
  if (!ok || !err.empty()) return core::makeError(name + ": not a readable glTF file (" + tinygltfSays(err) + ")");
  std::string().swap(bytes.value());  // tinygltf has copied what it needs

  for (const std::string& required : m.extensionsRequired)
    if (std::find(std::begin(kImplementedExtensions), std::end(kImplementedExtensions), required) ==
        std::end(kImplementedExtensions))
      return core::makeError(name + ": it requires the glTF extension " + core::quoted(required, 80) +
                             ", which arsurf does not implement (it implements KHR_materials_unlit and "
                             "KHR_mesh_quantization)");
  return flatten(m, name, path.stem().string());
}

}  // namespace

core::Result<core::Model> readGltf(const std::filesystem::path& path) {
  const std::string name = detail::displayName(path);
  // tinygltf and nlohmann::json throw (std::bad_alloc, json errors); none of it may leave the reader.
  try {
    return readModel(path, name);
  } catch (const std::bad_alloc&) {
    return core::makeError(name + ": not enough memory to read it");
  } catch (const std::exception& e) {
    return core::makeError(name + ": not a readable glTF file (" + core::quoted(e.what(), 240) + ")");
  } catch (...) {
    return core::makeError(name + ": not a readable glTF file (an unknown error while reading it)");
  }
}

}  // namespace arsurf::io
