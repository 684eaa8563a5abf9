// libFuzzer target: readGltf on a fixed model whose buffer and image URIs are the input — no byte from outside the
// model's folder may reach the model read. Each process lays out a tree once: root/outside/secret.bin (a valid
// buffer of one triangle whose positions hold 4242.5) and secret.png (every pixel 0x42424242), and in
// root/outside/model/, beside the model, inside.bin and inside.png (ordinary values), links link.bin ->
// ../secret.bin and link.png -> ../secret.png, and a FIFO fifo.bin (which must be refused at once, not waited on:
// -timeout catches a wait). Each input is read with root/outside as the working directory, so that a name tinygltf
// once took from "." finds the secret too. A model that loads holding the secret's value traps.
//
// The input: the buffer URI, then (after the first NUL or newline) the image URI, each as the JSON string's
// bytes; "@" stands for the absolute path of root/outside (absolute URIs without knowing the tree), and a buffer
// URI that starts with "glb:" makes the model a .glb.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "arsurf/io/gltf.h"
#include "arsurf/io/png.h"

namespace {

namespace fs = std::filesystem;

constexpr float kSecret = 4242.5f;
constexpr std::uint8_t kSecretPixel = 0x42;

void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

// One triangle, (0,0,0) (s,0,0) (0,s,0), then uint16 indices 0 1 2 and 2 bytes of padding: 44 bytes.
std::string triangle(float s) {
  const float pos[9] = {0, 0, 0, s, 0, 0, 0, s, 0};
  const std::uint16_t idx[4] = {0, 1, 2, 0};
  return std::string(reinterpret_cast<const char*>(pos), sizeof pos) +
         std::string(reinterpret_cast<const char*>(idx), sizeof idx);
}

void writePicture(const fs::path& p, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  arsurf::core::Image img(2, 2);
  for (std::size_t k = 0; k < img.rgba.size(); k += 4) {
    img.rgba[k] = r, img.rgba[k + 1] = g, img.rgba[k + 2] = b, img.rgba[k + 3] = a;
  }
  if (!arsurf::io::writePng(p, img)) __builtin_trap();
}

struct Tree {
  fs::path outside, model;
};

const Tree& tree() {
  static const Tree t = [] {
    Tree t;
    const fs::path root = fs::temp_directory_path() / ("arsurf-gltf-uri-" + std::to_string(::getpid()));
    t.outside = root / "outside";
    t.model = t.outside / "model";
    fs::remove_all(root);
    fs::create_directories(t.model);
    writeFile(t.outside / "secret.bin", triangle(kSecret));
    writePicture(t.outside / "secret.png", kSecretPixel, kSecretPixel, kSecretPixel, kSecretPixel);
    writeFile(t.model / "inside.bin", triangle(1));
    writePicture(t.model / "inside.png", 1, 2, 3, 255);
    fs::create_symlink("../secret.bin", t.model / "link.bin");
    fs::create_symlink("../secret.png", t.model / "link.png");
    ::mkfifo((t.model / "fifo.bin").c_str(), 0600);
    static const fs::path tmp = root;
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(tmp, ec);
    });
    return t;
  }();
  return t;
}

// The URI as the model's JSON writes it: quotes and backslashes escaped, control bytes as \u00XX, "@" expanded;
// other bytes as they are (invalid UTF-8 is the parser's to refuse).
std::string jsonString(const std::string& uri) {
  std::string out;
  for (const char c : uri) {
    if (c == '@') {
      out += tree().outside.string();
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

std::string modelJson(const std::string& buffer, const std::string& image) {
  std::string json = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":8}],
    "buffers":[{"byteLength":44,"uri":")" + jsonString(buffer) + R"("}],)";
  if (image.empty()) return json + R"("materials":[{}]})";
  return json + R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],"textures":[{"source":0}],
    "images":[{"uri":")" + jsonString(image) + R"("}]})";
}

std::string glb(std::string json) {
  while (json.size() % 4) json += ' ';
  const std::uint32_t header[5] = {0x46546C67, 2, std::uint32_t(20 + json.size()), std::uint32_t(json.size()),
                                   0x4E4F534A};
  return std::string(reinterpret_cast<const char*>(header), sizeof header) + json;
}

bool holdsTheSecret(const arsurf::core::Model& m) {
  for (const auto& part : m.parts)
    for (const auto& p : part.positions)
      if (p.x() == kSecret || p.y() == kSecret || p.z() == kSecret) return true;
  for (const auto& t : m.textures)
    for (std::size_t k = 0; k + 3 < t.rgba.size(); k += 4)
      if (t.rgba[k] == kSecretPixel && t.rgba[k + 1] == kSecretPixel && t.rgba[k + 2] == kSecretPixel &&
          t.rgba[k + 3] == kSecretPixel)
        return true;
  return false;
}

// libFuzzer writes a crash's input where -artifact_prefix says, relative to the working directory, which is
// root/outside while an input is read: a relative prefix (or none, "./") is made absolute first.
std::vector<std::string> gArgs;
std::vector<char*> gArgv;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  const std::string here = fs::current_path().string() + "/";
  bool prefixed = false;
  for (int k = 0; k < *argc; ++k) {
    std::string a = (*argv)[k];
    for (const std::string flag : {"-artifact_prefix=", "-exact_artifact_path="})
      if (a.rfind(flag, 0) == 0) {
        prefixed = prefixed || flag == "-artifact_prefix=";
        if (a.size() == flag.size() || a[flag.size()] != '/') a = flag + here + a.substr(flag.size());
      }
    gArgs.push_back(a);
  }
  if (!prefixed) gArgs.insert(gArgs.begin() + 1, "-artifact_prefix=" + here);
  for (std::string& a : gArgs) gArgv.push_back(a.data());
  gArgv.push_back(nullptr);
  *argc = int(gArgs.size());
  *argv = gArgv.data();
  (void)tree();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find_first_of(std::string("\n\0", 2));
  std::string buffer = input.substr(0, cut);
  const std::string rest = cut == std::string::npos ? "" : input.substr(cut + 1);
  const std::string image = rest.substr(0, rest.find_first_of(std::string("\n\0", 2)));
  const bool binary = buffer.rfind("glb:", 0) == 0;
  if (binary) buffer = buffer.substr(4);
  const Tree& t = tree();
  const fs::path path = t.model / (binary ? "model.glb" : "model.gltf");
  const std::string json = modelJson(buffer, image);
  writeFile(path, binary ? glb(json) : json);
  const fs::path was = fs::current_path();
  fs::current_path(t.outside);
  const auto model = arsurf::io::readGltf(path);
  fs::current_path(was);
  if (model && holdsTheSecret(model.value())) __builtin_trap();
  return 0;
}
