// glTF reading on small models written by the test: one triangle with an embedded (base64) buffer, then the same
// model broken in each way a user's file can be broken, and hostile in each way a file from anywhere can be:
// naming files outside its folder, nesting its JSON, sharing nodes, oversizing textures and sparse accessors. Then
// legitimate models that were refused once: sparse accessors, quantized attributes, strips and fans. Expected
// values are those of the written model, or the glTF 2.0 spec's, as each test says.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include "arsurf/core/limits.h"
#include "arsurf/io/gltf.h"
#include "arsurf_test/data.h"

namespace arsurf::io {
namespace {

namespace fs = std::filesystem;

template <class T>
void put(std::string& out, std::initializer_list<T> values) {
  for (const T v : values) out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// 3 float VEC3 positions (0,0,0) (s,0,0) (0,s,0), then 3 uint16 indices 0 1 2 and 2 bytes of padding: 44 bytes.
std::string triangleBytes(float s = 1) {
  std::string bytes;
  put<float>(bytes, {0, 0, 0, s, 0, 0, 0, s, 0});
  put<std::uint16_t>(bytes, {0, 1, 2, 0});
  return bytes;
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint8_t(bytes[i]) << 16) |
                            (i + 1 < bytes.size() ? std::uint8_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint8_t(bytes[i + 2]) : 0);
    out += t[(n >> 18) & 63];
    out += t[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? t[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? t[n & 63] : '=';
  }
  return out;
}

std::string dataUri(const std::string& bytes) { return "data:application/octet-stream;base64," + base64(bytes); }

// `text` with its first `from` replaced by `to` (a test's edit of a model; a `from` not there fails the test).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the model: " << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The triangle's accessors, as triangleGltf() writes them (to be replaced).
const std::string kPositions =
    R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";
const std::string kIndices = R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"})";

// The triangle model, with counts and the buffer's URI and length as given (to break it).
std::string triangleGltf(int indexCount = 3, int positionCount = 3, const std::string& bufferUri = "",
                         int bufferLength = 44) {
  const std::string uri = bufferUri.empty() ? dataUri(triangleBytes()) : bufferUri;
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
  "nodes":[{"mesh":0,"translation":[0,2,0]}],
  "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
  "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1]},"extensions":{"KHR_materials_unlit":{}}}],
  "extensionsUsed":["KHR_materials_unlit"],
  "accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(positionCount) +
         R"(,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
               {"bufferView":1,"componentType":5123,"count":)" + std::to_string(indexCount) + R"(,"type":"SCALAR"}],
  "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":8}],
  "buffers":[{"byteLength":)" + std::to_string(bufferLength) + R"(,"uri":")" + uri + R"("}]})";
}

// The triangle with its buffer in a file, named by `bufferUri` as the JSON writes it (escapes and %-codes stay), and,
// when `imageUri` is given, a material drawing the image that it names as its base colour.
std::string externalGltf(const std::string& bufferUri, const std::string& imageUri = "") {
  std::string t = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
  "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],
  "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":8}],
  "buffers":[{"byteLength":44,"uri":")" + bufferUri + R"("}],)";
  if (imageUri.empty()) return t + R"("materials":[{}]})";
  return t + R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
  "textures":[{"source":0}],"images":[{"uri":")" + imageUri + R"("}]})";
}

// A .glb: the JSON chunk (padded with spaces) and, when given, the BIN chunk (padded with zeros).
std::string glb(std::string json, std::string bin = "") {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string body;
  put<std::uint32_t>(body, {std::uint32_t(json.size())});
  body += "JSON" + json;
  if (!bin.empty()) {
    put<std::uint32_t>(body, {std::uint32_t(bin.size())});
    body += std::string("BIN\0", 4) + bin;
  }
  std::string out = "glTF";
  put<std::uint32_t>(out, {2, std::uint32_t(12 + body.size())});
  return out + body;
}

void writeFile(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// An 8-bit RGBA PNG (libpng), pixel (x, y) = (x mod 256, y mod 256, 7, 255).
void writePng(const fs::path& p, std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      std::uint8_t* px = rgba.data() + (std::size_t(y) * w + x) * 4;
      px[0] = std::uint8_t(x);
      px[1] = std::uint8_t(y);
      px[2] = 7;
      px[3] = 255;
    }
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = h;
  img.format = PNG_FORMAT_RGBA;
  ASSERT_TRUE(png_image_write_to_file(&img, p.c_str(), 0, rgba.data(), 0, nullptr)) << img.message;
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char b : bytes) {
    c ^= std::uint8_t(b);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

// A PNG whose header says w x h RGBA but whose data is a few bytes of nothing: only its header can be read, so a
// reader that decodes it before checking its size fails in another way than by naming the limit.
std::string pngHeaderOnly(std::uint32_t w, std::uint32_t h) {
  auto chunk = [](const std::string& type, const std::string& data) {
    std::string out;
    const std::uint32_t n = __builtin_bswap32(std::uint32_t(data.size()));
    out.append(reinterpret_cast<const char*>(&n), 4);
    const std::uint32_t crc = __builtin_bswap32(crc32(type + data));
    return out + type + data + std::string(reinterpret_cast<const char*>(&crc), 4);
  };
  std::string ihdr;
  put<std::uint32_t>(ihdr, {__builtin_bswap32(w), __builtin_bswap32(h)});
  ihdr += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA, deflate, no interlace
  return "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + chunk("IDAT", std::string("\x78\x9c\x03\x00", 4)) +
         chunk("IEND", "");
}

double secondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The working directory changed for one scope.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& to) : was_(fs::current_path()) { fs::current_path(to); }
  ~WorkingDirectory() { fs::current_path(was_); }

 private:
  fs::path was_;
};

class GltfReader : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    writeFile(p, text);
    return p;
  }
  // Refused, with a message that names the file and says each of `says` (case-insensitive).
  void expectRefused(const fs::path& model, std::initializer_list<std::string> says) {
    auto m = readGltf(model);
    ASSERT_FALSE(m.ok()) << model << " was accepted";
    const std::string& msg = m.error().message;
    EXPECT_EQ(msg.rfind(model.string(), 0), 0u) << "the message starts with the file: " << msg;
    for (const std::string& s : says) EXPECT_NE(lower(msg).find(lower(s)), std::string::npos) << s << ": " << msg;
  }
  // One folder per test: ctest runs tests in parallel, and a shared folder would be emptied under another test.
  fs::path dir_ =
      test::scratchDir(std::string("gltf-reader-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(GltfReader, ReadsATriangleWithItsTransformAndMaterial) {
  auto m = readGltf(write("tri.gltf", triangleGltf()));
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->parts.size(), 1u);
  const core::MeshPart& p = m->parts[0];
  EXPECT_EQ(p.positions.size(), 3u);
  EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(p.positions[1], Eigen::Vector3f(1, 0, 0));
  EXPECT_FLOAT_EQ(p.transform(1, 3), 2.0f) << "the node's translation";
  ASSERT_EQ(m->materials.size(), 1u);
  EXPECT_FLOAT_EQ(m->materials[0].baseColor.y(), 0.25f);
  EXPECT_TRUE(m->materials[0].unlit);
  const auto [lo, hi] = core::modelBounds(m.value());
  EXPECT_EQ(lo, Eigen::Vector3f(0, 2, 0));
  EXPECT_EQ(hi, Eigen::Vector3f(1, 3, 0));
}

TEST_F(GltfReader, BrokenModelsAreErrorsThatSayWhat) {
  struct Case {
    const char* name;
    std::string text;
    const char* says;
  };
  const Case cases[] = {
      {"json.gltf", triangleGltf().substr(0, 120), "not a readable gltf"},
      {"missing-buffer.gltf", triangleGltf(3, 3, "nowhere.bin"), "no such file"},
      {"short-buffer.gltf", triangleGltf(3, 3, "", 20), ""},
      {"accessor-past-view.gltf", triangleGltf(3, 9), "runs past the end"},
      {"index-past-vertices.gltf", triangleGltf(4), ""},
      {"no-such-mesh.gltf", replaced(triangleGltf(), R"({"mesh":0,)", R"({"mesh":7,)"), "mesh 7"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    expectRefused(write(c.name, c.text), {c.says});
  }
}

TEST_F(GltfReader, AnIndexPastTheVerticesIsNamed) {
  // The index view moved onto the positions: bytes 12..15 hold 1.0f = 0x3F800000, so the second uint16 index
  // reads 0x3F80 = 16256, far past the 3 vertices.
  const std::string t = replaced(triangleGltf(), R"({"buffer":0,"byteOffset":36,"byteLength":8})",
                                 R"({"buffer":0,"byteOffset":12,"byteLength":8})");
  expectRefused(write("bad-index.gltf", t), {"past the 3 vertices"});
}

TEST_F(GltfReader, MissingFileAndWrongExtension) {
  auto missing = readGltf(dir_ / "nothing.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("nothing.glb"), std::string::npos);
  auto ext = readGltf(write("model.obj", "v 0 0 0\n"));
  ASSERT_FALSE(ext.ok());
  EXPECT_NE(ext.error().message.find(".obj"), std::string::npos);
}

// ---- 1. files outside the model's folder ---------------------------------------------------------------------

// dir/outside/secret.bin and secret.png beside dir/outside/model/, which holds the model, inside.bin and tex.png.
// The secret triangle's vertices are 4242.5 times the inside one's, so a model read from it would show.
class GltfConfinement : public GltfReader {
 protected:
  void SetUp() override {
    fs::create_directories(model_ / "sub");
    writeFile(outside_ / "secret.bin", triangleBytes(4242.5f));
    writePng(outside_ / "secret.png", 2, 2);
    writeFile(model_ / "inside.bin", triangleBytes());
    writeFile(model_ / "sub" / "inside.bin", triangleBytes());
    writePng(model_ / "tex.png", 2, 2);
  }
  fs::path model(const std::string& json, const std::string& name = "m.gltf") {
    writeFile(model_ / name, json);
    return model_ / name;
  }
  fs::path outside_ = dir_ / "outside";
  fs::path model_ = outside_ / "model";
};

TEST_F(GltfConfinement, BufferUrisThatLeaveTheFolderRefuseTheModel) {
  fs::create_symlink("../secret.bin", model_ / "link.bin");
  fs::create_symlink(outside_ / "secret.bin", model_ / "abs-link.bin");
  const std::string secret = (outside_ / "secret.bin").string();
  struct Case {
    std::string uri;   // as the JSON writes it
    std::string says;  // besides the file and "buffer 0"
  };
  const Case cases[] = {
      {"../secret.bin", "'../secret.bin' climbs out of its folder"},
      {"%2e%2e/secret.bin", "'../secret.bin' climbs out"},  // tinygltf URL-decodes before it looks the name up
      {"%2E%2E%2Fsecret.bin", "'../secret.bin' climbs out"},
      {R"(..\\secret.bin)", "climbs out"},  // JSON "..\\": a Windows separator
      {"..%5csecret.bin", "climbs out"},
      {"sub/../../secret.bin", "climbs out"},
      {secret, "is an absolute path"},
      {"/etc/passwd", "'/etc/passwd' is an absolute path"},
      {"%2fetc%2fpasswd", "is an absolute path"},
      {"file:///etc/passwd", "is a url"},
      {"link.bin", "leads out of its folder through a symbolic link"},
      {"abs-link.bin", "symbolic link"},
      {"", "an empty file name"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.uri);
    expectRefused(model(externalGltf(c.uri)), {"buffer 0", c.says});
  }
  // The same from a .glb, whose external buffers go through the same callbacks.
  writeFile(model_ / "m.glb", glb(externalGltf("../secret.bin")));
  expectRefused(model_ / "m.glb", {"buffer 0", "climbs out"});
}

TEST_F(GltfConfinement, ImageUrisThatLeaveTheFolderRefuseTheModelInsteadOfDroppingTheImage) {
  fs::create_symlink("../secret.png", model_ / "link.png");
  // tinygltf only warns about an image it cannot read and loads the model without it: each must refuse it.
  const std::pair<std::string, std::string> cases[] = {
      {"../secret.png", "'../secret.png' climbs out of its folder"},
      {"%2e%2e%2fsecret.png", "'../secret.png' climbs out"},
      {(outside_ / "secret.png").string(), "is an absolute path"},
      {"link.png", "leads out of its folder through a symbolic link"},
      {"nowhere.png", "'nowhere.png' is not in"},
      {"https://example.com/tex.png", "is a URL"},
  };
  for (const auto& [uri, says] : cases) {
    SCOPED_TRACE(uri);
    expectRefused(model(externalGltf("inside.bin", uri)), {"image 0", says});
  }
}

TEST_F(GltfConfinement, FilesInsideTheFolderAreRead) {
  // A symbolic link inside the folder to a file inside it, a subfolder, and "./": all in the folder.
  fs::create_symlink("sub/inside.bin", model_ / "inner-link.bin");
  fs::create_symlink("tex.png", model_ / "inner-link.png");
  for (const char* uri : {"inside.bin", "./inside.bin", "sub/inside.bin", "sub%2finside.bin", "inner-link.bin"}) {
    SCOPED_TRACE(uri);
    auto m = readGltf(model(externalGltf(uri, "inner-link.png")));
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->parts.size(), 1u);
    EXPECT_EQ(m->parts[0].positions[1], Eigen::Vector3f(1, 0, 0)) << "the inside buffer, not the secret one";
    ASSERT_EQ(m->textures.size(), 1u);
    EXPECT_EQ(m->textures[0].width, 2u);
  }
  // The model named relative to the working directory, which is its folder: found there, as the first place.
  WorkingDirectory cd(model_);
  model(externalGltf("inside.bin"), "here.gltf");
  auto m = readGltf("here.gltf");
  ASSERT_TRUE(m.ok()) << m.error().message;
}

TEST_F(GltfConfinement, AFileOnlyInTheWorkingDirectoryIsNotTakenFromThere) {
  // tinygltf's own lookup tries the model's folder, then "."; secret.bin and secret.png are in the working
  // directory, not beside the model.
  const fs::path buffer = model(externalGltf("secret.bin"), "buffer.gltf");
  const fs::path image = model(externalGltf("inside.bin", "secret.png"), "image.gltf");
  WorkingDirectory cd(outside_);
  expectRefused(buffer, {"buffer 0", "'secret.bin' is not in", "no such file"});
  expectRefused(image, {"image 0", "'secret.png' is not in", "no such file"});
}

TEST_F(GltfConfinement, AFifoAsBufferOrImageIsRefusedAtOnce) {
  // Opened without O_NONBLOCK, a FIFO waits for a writer forever. If the reader ever does that, the test opens
  // the FIFO for writing after 5 s, which lets it go on, and fails.
  ASSERT_EQ(::mkfifo((model_ / "fifo.bin").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((model_ / "fifo.png").c_str(), 0600), 0);
  for (const auto& [json, says] : {std::pair{externalGltf("fifo.bin"), "buffer 0"},
                                   std::pair{externalGltf("inside.bin", "fifo.png"), "image 0"}}) {
    SCOPED_TRACE(says);
    const fs::path p = model(json);
    auto result = std::async(std::launch::async, [&] { return readGltf(p); });
    if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
      ADD_FAILURE() << "the reader waited on a FIFO";
      for (const char* f : {"fifo.bin", "fifo.png"}) ::close(::open((model_ / f).c_str(), O_WRONLY | O_NONBLOCK));
    }
    auto m = result.get();
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message.find(says), std::string::npos) << m.error().message;
    EXPECT_NE(m.error().message.find("FIFO"), std::string::npos) << m.error().message;
  }
}

// ---- 2. aborts ----------------------------------------------------------------------------------------------

TEST_F(GltfReader, JsonNestedTooDeepIsRefusedBeforeItIsParsed) {
  // 30,000 levels in `extras` overflowed the stack in tinygltf's recursive copy of it. The root object is level 1,
  // so extras of 63 levels make 64, kMaxJsonDepth, and are read; 64 levels are one too many.
  auto nested = [](int levels) { return std::string(levels, '[') + std::string(levels, ']'); };
  auto withExtras = [&](const std::string& extras) { return triangleGltf().insert(1, R"("extras":)" + extras + ","); };
  double seconds =
      secondsOf([&] { expectRefused(write("deep.gltf", withExtras(nested(30000))), {"more than 64 levels"}); });
  EXPECT_LT(seconds, 2.0);
  expectRefused(write("just-too-deep.gltf", withExtras(nested(64))), {"more than 64 levels"});
  // The same JSON chunk in a .glb.
  expectRefused(write("deep.glb", glb(withExtras(nested(30000)))), {"more than 64 levels"});
  // Brackets in strings are text, escaped quotes included; a stray closing bracket is not a level.
  for (const std::string& extras : {nested(63), R"({"s":")" + std::string(1000, '[') + R"("})",
                                    std::string(R"({"s":"\"[[[[\\","t":"{{{{"})")}) {
    auto m = readGltf(write("ok.gltf", withExtras(extras)));
    EXPECT_TRUE(m.ok()) << extras.substr(0, 40) << ": " << m.error().message;
  }
  // Closing brackets before any opening one do not lower the count below the top: 100 levels after 50 of them
  // are still 100.
  expectRefused(write("unbalanced.gltf", std::string(50, ']') + nested(100)), {"more than 64 levels"});
}

// A model's JSON is bounded in values too (kMaxJsonValues = 2^20): parsed, each costs about 200 bytes and 2 µs, so
// 13 MB of nodes took 4.5 s and 870 MB. Extras of 2^20 + 1000 numbers (7 MB of JSON) are refused before they are
// parsed; the same with 100,000 numbers is an ordinary model and loads.
TEST_F(GltfReader, JsonWithTooManyValuesIsRefusedBeforeItIsParsed) {
  auto withNumbers = [](std::size_t n) {
    std::string list = "[0";
    for (std::size_t k = 1; k < n; ++k) list += ",0";
    return triangleGltf().insert(1, R"("extras":)" + list + "],");
  };
  const double seconds = secondsOf([&] {
    expectRefused(write("many.gltf", withNumbers((std::size_t{1} << 20) + 1000)), {"values, more than the 1048576"});
  });
  EXPECT_LT(seconds, 1.0);
  auto m = readGltf(write("some.gltf", withNumbers(100000)));
  EXPECT_TRUE(m.ok()) << m.error().message;
}

TEST_F(GltfReader, AnAccessorCountThatOverflowsTheRangeCheckIsRefused) {
  // (count - 1) * 12 + 12 + byteOffset wraps past 2^64 to 4 when count - 1 = (2^64 - 16) / 12 and byteOffset = 8:
  // the old check then let 1.5e18 elements through to a resize that threw out of the reader.
  const std::string t = replaced(triangleGltf(), R"("count":3,"type":"VEC3")",
                                 R"("byteOffset":8,"count":1537228672809129301,"type":"VEC3")");
  expectRefused(write("wrap.gltf", t), {"runs past the end"});
}

// readGltf(path) in a child process whose address space is limited to what it maps plus `headroomMb`: 0 when it
// refused the model with a message that starts with the file and holds `says`, 2 when it read it, 3 when the
// message was another; a signal (a crash) fails the test. A child, so that the limit binds nothing else.
int exitOfReadWithin(const fs::path& p, std::uint64_t headroomMb, const std::string& says) {
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    std::ifstream status("/proc/self/status");
    std::uint64_t vmKb = 0;
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmSize:", 0) == 0) vmKb = std::stoull(line.substr(7));
    const rlimit lim{(vmKb << 10) + (headroomMb << 20), RLIM_INFINITY};
    ::setrlimit(RLIMIT_AS, &lim);
    auto m = readGltf(p);
    const bool named = !m.ok() && m.error().message.rfind(p.string(), 0) == 0 &&
                       m.error().message.find(says) != std::string::npos;
    ::_exit(m.ok() ? 2 : named ? 0 : 3);
  }
  int status = 0;
  if (::waitpid(child, &status, 0) != child) return -1;
  EXPECT_TRUE(WIFEXITED(status)) << "the reader died of signal " << WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(GltfReader, RunningOutOfMemoryIsAnErrorNotAnAbort) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "an address-space limit does not go with AddressSanitizer's shadow memory";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "an address-space limit does not go with AddressSanitizer's shadow memory";
#endif
#endif
  // A 96 MB data URI with 160 MB to spare: the file is read (checked against the limit), but tinygltf's copies of
  // the URI and of its decoded 72 MB cannot all be had, and std::bad_alloc is thrown inside it.
  const fs::path big = write("big.gltf", triangleGltf(3, 3, dataUri(std::string(72 << 20, 'x')), 72 << 20));
  EXPECT_EQ(exitOfReadWithin(big, 160, ""), 0) << "2: read anyway (the limit was not reached), 3: another message";
  // Half a million values in `extras` (1 MB of "0,"; under kMaxJsonValues): about 100 MB once tinygltf has parsed
  // them (200 bytes a value), more than the 64 MB to spare, so refused by the scan before tinygltf parses them.
  std::string values(1'000'000, '0');
  for (std::size_t k = 1; k < values.size(); k += 2) values[k] = ',';
  const fs::path wide = write("wide.gltf", triangleGltf().insert(1, R"("extras":[)" + values + "0],"));
  EXPECT_EQ(exitOfReadWithin(wide, 64, "parsing its JSON (500"), 0)
      << "2: read anyway, 3: another message";
}

// ---- 3. hangs: the node graph -------------------------------------------------------------------------------

// The model `base` (the triangle's JSON) with the nodes given (a JSON array) and scene 0's roots as given.
std::string nodesGltf(const std::string& nodes, const std::string& roots = "[0]",
                      const std::string& base = triangleGltf()) {
  return replaced(replaced(base, R"("scenes":[{"nodes":[0]}])", R"("scenes":[{"nodes":)" + roots + "}]"),
                  R"("nodes":[{"mesh":0,"translation":[0,2,0]}])", R"("nodes":)" + nodes);
}

TEST_F(GltfReader, ANodeGraphThatIsNotATreeIsRefusedFast) {
  // 41 levels of two nodes, each the parent of both nodes below, the last drawing the triangle: 2^40 paths from
  // the two roots, in about 2 kB. A walk of every path would never end.
  std::string nodes = "[";
  for (int level = 0; level < 41; ++level)
    for (int k = 0; k < 2; ++k) {
      if (level < 40)
        nodes += R"({"children":[)" + std::to_string(2 * level + 2) + "," + std::to_string(2 * level + 3) + "]},";
      else
        nodes += std::string(R"({"mesh":0})") + (k == 0 ? "," : "]");
    }
  double seconds = secondsOf([&] {
    expectRefused(write("dag.gltf", nodesGltf(nodes, "[0,1]")), {"node 2 is the child of both node 0 and node 1"});
  });
  EXPECT_LT(seconds, 2.0);
  struct Case {
    const char* name;
    std::string nodes, roots;
    const char* says;
  };
  const Case cases[] = {
      {"twice.gltf", R"([{"children":[1,1]},{"mesh":0}])", "[0]",
       "node 1 is listed twice among the children of node 0"},
      {"shared.gltf", R"([{"children":[2]},{"children":[2]},{"mesh":0}])", "[0,1]", "child of both node 0 and node 1"},
      {"cycle.gltf", R"([{"children":[1],"mesh":0},{"children":[0]}])", "[0]",
       "is its own ancestor (the node hierarchy has a cycle)"},
      {"unreached-cycle.gltf", R"([{"mesh":0},{"children":[2]},{"children":[3]},{"children":[1]}])", "[0]",
       "is its own ancestor"},
      {"self.gltf", R"([{"children":[0],"mesh":0}])", "[0]", "node 0 is its own ancestor"},
      {"root-twice.gltf", R"([{"mesh":0}])", "[0,0]", "lists node 0 twice"},
      {"no-child.gltf", R"([{"children":[5],"mesh":0}])", "[0]", "child 5, which does not exist"},
      {"no-root.gltf", R"([{"mesh":0}])", "[3]", "names node 3, which does not exist"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    expectRefused(write(c.name, nodesGltf(c.nodes, c.roots)), {c.says});
  }
  // 300 levels, one node each: a tree, but deeper than the 256 levels the reader takes.
  std::string chain = "[";
  for (int k = 0; k < 300; ++k) chain += R"({"children":[)" + std::to_string(k + 1) + "]},";
  chain += R"({"mesh":0}])";
  expectRefused(write("chain.gltf", nodesGltf(chain)), {"more than 256 levels"});
}

TEST_F(GltfReader, ASceneRootThatIsAlsoAChildIsDrawnOnceAsARoot) {
  // glTF forbids it, but UniGLTF writes it (Kenney's cakeBirthday.glb: scene [1], node 0 "tmpParent" with child
  // 1); three.js draws node 1 at the scene's root, with its own transform only. Node 0 (y 5) is a root here too,
  // so its translation would show if node 1 were drawn under it as well.
  auto m = readGltf(
      write("root-child.gltf",
            nodesGltf(R"([{"children":[1],"translation":[0,5,0]},{"mesh":0,"translation":[1,0,0]}])", "[0,1]")));
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->parts.size(), 1u);
  EXPECT_EQ(Eigen::Vector3f(m->parts[0].transform.col(3).head<3>()), Eigen::Vector3f(1, 0, 0));
}

TEST_F(GltfReader, TreesAndInstancesAreDrawnOncePerNode) {
  // Node 0 (translation y 2) has children 1 (x 1) and 2 (x 5), both drawing the triangle: two parts, their world
  // translations composed. Without scenes, the roots are the nodes without a parent: node 0 only, so two parts
  // still (each node once, not also as a root of its own).
  const std::string nodes = R"([{"translation":[0,2,0],"children":[1,2]},{"mesh":0,"translation":[1,0,0]},
                                 {"mesh":0,"translation":[5,0,0]}])";
  for (const bool scenes : {true, false}) {
    SCOPED_TRACE(scenes);
    const std::string t =
        scenes ? nodesGltf(nodes) : replaced(nodesGltf(nodes), R"("scene":0,"scenes":[{"nodes":[0]}],)", "");
    auto m = readGltf(write("tree.gltf", t));
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->parts.size(), 2u);
    EXPECT_EQ(Eigen::Vector3f(m->parts[0].transform.col(3).head<3>()), Eigen::Vector3f(1, 2, 0));
    EXPECT_EQ(Eigen::Vector3f(m->parts[1].transform.col(3).head<3>()), Eigen::Vector3f(5, 2, 0));
    EXPECT_EQ(m->parts[1].positions, m->parts[0].positions);
  }
}

// ---- 4. memory out of proportion ----------------------------------------------------------------------------

// `base` (the triangle's JSON) with `images` (a JSON array), and materials 0..materials-1 drawing textures of the
// same numbers, texture k of image k, as base colour.
std::string texturedGltf(const std::string& images, int materials = 1, const std::string& base = triangleGltf()) {
  std::string mats, textures;
  for (int k = 0; k < materials; ++k) {
    mats += std::string(k ? "," : "") + R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":)" + std::to_string(k) +
            "}}}";
    textures += std::string(k ? "," : "") + R"({"source":)" + std::to_string(k) + "}";
  }
  return replaced(
      base,
      R"("materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1]},)"
      R"("extensions":{"KHR_materials_unlit":{}}}])",
      R"("materials":[)" + mats + R"(],"textures":[)" + textures + R"(],"images":)" + images);
}

TEST_F(GltfReader, ATextureOverTheLimitIsRefusedFromItsHeader) {
  // 16384 x 16384 = 2^28 pixels, 16 times kMaxTexturePixels (2^24 = 4096 x 4096). Its data is not a picture at
  // all, so only a reader that stops at the header gives this message; and it does so at once.
  write("huge.png", pngHeaderOnly(16384, 16384));
  write("wide.png", pngHeaderOnly(65536, 257));  // 16,842,752 pixels: just over, in another shape
  for (const char* image : {"huge.png", "wide.png"}) {
    SCOPED_TRACE(image);
    const double seconds = secondsOf([&] {
      expectRefused(write("huge.gltf", texturedGltf(std::string(R"([{"uri":")") + image + R"("}])")),
                    {std::string("image 0 '") + image + "'", "pixels, more than the 16777216 (4096x4096)"});
    });
    EXPECT_LT(seconds, 1.0);
  }
  // In a data URI and in a buffer view of a .glb, the same.
  expectRefused(write("huge-data.gltf", texturedGltf(R"([{"uri":"data:image/png;base64,)" +
                                                     base64(pngHeaderOnly(16384, 16384)) + R"("}])")),
                {"16384x16384 pixels"});
  const std::string png = pngHeaderOnly(16384, 16384);
  std::string json = replaced(
      texturedGltf(R"([{"bufferView":2,"mimeType":"image/png"}])"), R"({"buffer":0,"byteOffset":36,"byteLength":8}])",
      R"({"buffer":0,"byteOffset":36,"byteLength":8},{"buffer":0,"byteOffset":44,"byteLength":)" +
          std::to_string(png.size()) + "}]");
  json = replaced(json, R"("uri":")" + dataUri(triangleBytes()) + "\"", "");
  json = replaced(json, R"("byteLength":44,)", R"("byteLength":)" + std::to_string(44 + png.size()));
  expectRefused(write("huge.glb", glb(json, triangleBytes() + png)), {"16384x16384 pixels"});
}

// Textures each within the limit but many of them: a model's textures together are bounded too (kMaxModelTexturePixels
// = 2^26, four of 4096 x 4096), from their headers, before any is decoded. Five header-only 4096 x 4096 PNGs (their
// data is no picture, so a reader that decoded the first four would fail otherwise) are refused at the fifth.
TEST_F(GltfReader, TexturesThatTogetherPassTheModelsLimitAreRefusedFromTheirHeaders) {
  std::string images = "[";
  for (int k = 0; k < 5; ++k) {
    write("t" + std::to_string(k) + ".png", pngHeaderOnly(4096, 4096));
    images += std::string(k ? "," : "") + R"({"uri":"t)" + std::to_string(k) + R"(.png"})";
  }
  images += "]";
  const double seconds = secondsOf([&] {
    expectRefused(write("many.gltf", texturedGltf(images, 5)), {"image 4 't4.png'", "add up to more than the 67108864"});
  });
  EXPECT_LT(seconds, 1.0);
}

TEST_F(GltfReader, ATextureAtTheLimitLoadsWithItsPixels) {
  // 4096 x 4096 = kMaxTexturePixels exactly; pixel (x, y) was written as (x mod 256, y mod 256, 7, 255).
  writePng(dir_ / "big.png", 4096, 4096);
  core::Result<core::Model> m = core::makeError("not read");
  const double seconds = secondsOf([&] { m = readGltf(write("big.gltf", texturedGltf(R"([{"uri":"big.png"}])"))); });
  ASSERT_TRUE(m.ok()) << m.error().message;
  std::printf("a 4096 x 4096 PNG texture: %.2f s\n", seconds);
  ASSERT_EQ(m->textures.size(), 1u);
  const core::Image& t = m->textures[0];
  ASSERT_EQ(t.width, 4096u);
  ASSERT_EQ(t.height, 4096u);
  for (const auto& [x, y] : {std::pair{0u, 0u}, std::pair{300u, 7u}, std::pair{4095u, 4095u}}) {
    const std::uint8_t* px = t.pixel(x, y);
    EXPECT_EQ((std::vector<int>{px[0], px[1], px[2], px[3]}), (std::vector<int>{int(x % 256), int(y % 256), 7, 255}));
  }
  EXPECT_EQ(m->materials[0].texture, 0);
  EXPECT_LT(seconds, 10.0);  // about 1 s here; a copy per channel or a 16-bit detour would show
}

TEST_F(GltfReader, OnlyTheImagesMaterialsDrawAreDecodedEachOnce) {
  // Image 0 drawn by both materials: one texture. Image 1 is over the limit, image 2 is not an image format glTF
  // has, but no material draws them (a normal map, a WebP fallback): not decoded, not refused.
  writePng(dir_ / "tex.png", 8, 4);
  write("huge.png", pngHeaderOnly(16384, 16384));
  write("pic.gif", "GIF89a....");
  const std::string t =
      replaced(texturedGltf(R"([{"uri":"tex.png"},{"uri":"huge.png"},{"uri":"pic.gif"}])", 2),
               R"("textures":[{"source":0},{"source":1}])", R"("textures":[{"source":0},{"source":0}])");
  auto m = readGltf(write("shared.gltf", t));
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->textures.size(), 1u);
  EXPECT_EQ(m->textures[0].width, 8u);
  ASSERT_EQ(m->materials.size(), 2u);
  EXPECT_EQ(m->materials[0].texture, 0);
  EXPECT_EQ(m->materials[1].texture, 0);
  // Drawn, the GIF is refused.
  expectRefused(write("gif.gltf", texturedGltf(R"([{"uri":"pic.gif"}])")),
                {"image 0 'pic.gif'", "neither PNG nor JPEG"});
}

TEST_F(GltfReader, AccessorsWhoseValuesTakeNoBytesAreBoundedByTheVertexLimit) {
  // A sparse accessor without a buffer view, or an accessor without either, is `count` zeros from no bytes: 2^26
  // (twice kMaxPoints = 2^25) would be 800 MB of positions from a few bytes of JSON.
  const std::string sparse = replaced(triangleGltf(), kPositions,
                                      R"({"componentType":5126,"count":67108864,"type":"VEC3","sparse":{"count":1,
                                      "indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":0}}})");
  const std::string zeros =
      replaced(triangleGltf(), kPositions, R"({"componentType":5126,"count":67108864,"type":"VEC3"})");
  for (const auto& [name, text] : {std::pair{"sparse.gltf", sparse}, std::pair{"zeros.gltf", zeros}}) {
    SCOPED_TRACE(name);
    const double seconds = secondsOf([&] {
      expectRefused(write(name, text), {"67108864 elements", "more than the 33554432"});
    });
    EXPECT_LT(seconds, 1.0);
  }
}


TEST_F(GltfReader, InstancesCountTowardsTheModelsTotals) {
  // The triangle's positions replaced by 2^24 + 2 zeros (an accessor without a buffer view; 16,777,218 is a
  // multiple of 3), without indices, drawn by one node, then by two: 33,554,436 vertices, 4 more than kMaxPoints
  // (2^25). (tinygltf itself refuses an index accessor without a buffer view, so the indices cannot be the zeros.)
  const std::string t =
      replaced(replaced(triangleGltf(), kPositions, R"({"componentType":5126,"count":16777218,"type":"VEC3"})"),
               R"("indices":1,)", "");
  auto one = readGltf(write("one.gltf", t));
  ASSERT_TRUE(one.ok()) << one.error().message;
  ASSERT_EQ(one->parts.size(), 1u);
  EXPECT_EQ(one->parts[0].positions.size(), 16777218u);
  EXPECT_EQ(one->parts[0].indices.size(), 16777218u);
  one = core::makeError("freed");
  expectRefused(write("two.gltf", nodesGltf(R"([{"children":[1,2]},{"mesh":0},{"mesh":0}])", "[0]", t)),
                {"its nodes draw more than 33554432 vertices"});
}

// ---- 5. legitimate models once refused --------------------------------------------------------------------

// A model of one mesh of one primitive over `bytes` (embedded), with `views` and `accessors` (JSON arrays), drawn
// by `node`; `top` adds members to the root object.
std::string meshGltf(const std::string& bytes, const std::string& views, const std::string& accessors,
                     const std::string& primitive, const std::string& node = R"({"mesh":0})",
                     const std::string& top = "") {
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[)" + node + R"(],"meshes":[{"primitives":[)" +
         primitive + R"(]}],"accessors":)" + accessors + R"(,"bufferViews":)" + views +
         R"(,"buffers":[{"byteLength":)" + std::to_string(bytes.size()) + R"(,"uri":")" + dataUri(bytes) + R"("}])" +
         top + "}";
}

// A quad (0,0,0) (1,0,0) (1,1,0) (0,1,0) as two triangles, and a sparse accessor's lists: indices `sparse` (uint16)
// and values (5,0,0) (0,7,0). Views: 0 positions, 1 indices, 2 sparse indices, 3 sparse values.
std::string sparseQuadBytes(std::uint16_t first = 1, std::uint16_t second = 3) {
  std::string b;
  put<float>(b, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  put<std::uint16_t>(b, {0, 1, 2, 0, 2, 3, first, second});
  put<float>(b, {5, 0, 0, 0, 7, 0});
  return b;
}
const std::string kSparseQuadViews = R"([{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12},
  {"buffer":0,"byteOffset":60,"byteLength":4},{"buffer":0,"byteOffset":64,"byteLength":24}])";

std::string sparseQuad(const std::string& positions, std::uint16_t first = 1, std::uint16_t second = 3) {
  return meshGltf(sparseQuadBytes(first, second), kSparseQuadViews,
                  "[" + positions + R"(,{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}])",
                  R"({"attributes":{"POSITION":0},"indices":1})");
}

std::string sparsePositions(const std::string& base, const std::string& sparse) {
  return R"({)" + base + R"("componentType":5126,"count":4,"type":"VEC3","sparse":)" + sparse + "}";
}

TEST_F(GltfReader, SparseAccessorsAreReadAsTheSpecSays) {
  // glTF 2.0 §3.6.2.3: the elements come from the buffer view, or are zeros without one; then element indices[s]
  // becomes values[s]. Here indices (1, 3) and values (5,0,0), (0,7,0), so the quad's vertices 1 and 3 move.
  const std::string sparse = R"({"count":2,"indices":{"bufferView":2,"componentType":5123},"values":{"bufferView":3}})";
  struct Case {
    const char* name;
    std::string positions;
    std::vector<Eigen::Vector3f> expected;
  };
  const Case cases[] = {
      {"from a view", sparsePositions(R"("bufferView":0,)", sparse), {{0, 0, 0}, {5, 0, 0}, {1, 1, 0}, {0, 7, 0}}},
      {"from zeros", sparsePositions("", sparse), {{0, 0, 0}, {5, 0, 0}, {0, 0, 0}, {0, 7, 0}}},
      // One replacement, each list from its byte offset: index 3 (the second uint16), value (0,7,0) (at byte 12).
      {"with offsets",
       sparsePositions(R"("bufferView":0,)",
                       R"({"count":1,"indices":{"bufferView":2,"byteOffset":2,"componentType":5123},
                                               "values":{"bufferView":3,"byteOffset":12}})"),
       {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 7, 0}}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto m = readGltf(write("sparse.gltf", sparseQuad(c.positions)));
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->parts.size(), 1u);
    EXPECT_EQ(m->parts[0].positions, c.expected);
    EXPECT_EQ(m->parts[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  }
}

TEST_F(GltfReader, SparseAccessorsAreCheckedAgainstTheirViewsAndCount) {
  const std::string indices = R"("indices":{"bufferView":2,"componentType":5123})";
  const std::string values = R"("values":{"bufferView":3})";
  struct Case {
    const char* name;
    std::string sparse;
    std::uint16_t second;
    const char* says;
  };
  const Case cases[] = {
      {"index-past-count.gltf", R"({"count":2,)" + indices + "," + values + "}", 9,
       "sparse index 9 (at 1) is past the 4 elements"},
      {"indices-past-view.gltf", R"({"count":3,)" + indices + "," + values + "}", 3,
       "3 sparse indices run past the end"},
      {"values-past-view.gltf",
       R"({"count":2,"indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":3,"byteOffset":4}})", 3,
       "2 sparse values run past the end"},
      {"count-over.gltf", R"({"count":5,)" + indices + "," + values + "}", 3,
       "sparse count 5 is not between 1 and the 4"},
      {"float-indices.gltf", R"({"count":2,"indices":{"bufferView":2,"componentType":5126},)" + values + "}", 3,
       "sparse indices are not unsigned integers"},
      {"no-values-view.gltf", R"({"count":2,)" + indices + R"(,"values":{"bufferView":9}})", 3,
       "buffer view 9 does not exist"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    expectRefused(write(c.name, sparseQuad(sparsePositions(R"("bufferView":0,)", c.sparse), 1, c.second)),
                  {"POSITION: accessor 0", c.says});
  }
}

TEST_F(GltfReader, QuantizedAttributesAreReadAsKhrMeshQuantizationSays) {
  // KHR_mesh_quantization: POSITION as (normalized) byte or short, the node's transform dequantizing; NORMAL as
  // normalized byte; TEXCOORD_0 as normalized unsigned short. Normalized values map as glTF 2.0 §3.11 says:
  // unsigned c / (2^n - 1), signed max(c / (2^(n-1) - 1), -1). Views (byteStride 8 and 4: vertex attributes are
  // 4-byte aligned): positions (0,0,0) (1000,0,0) (0,1000,0) as short; normals (0,0,127) as byte; uvs (0,0)
  // (65535,0) (0,65535) as unsigned short.
  std::string b;
  put<std::int16_t>(b, {0, 0, 0, 0, 1000, 0, 0, 0, 0, 1000, 0, 0});
  put<std::int8_t>(b, {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0});
  put<std::uint16_t>(b, {0, 0, 65535, 0, 0, 65535});
  const std::string views =
      R"([{"buffer":0,"byteLength":24,"byteStride":8},{"buffer":0,"byteOffset":24,"byteLength":12,"byteStride":4},
    {"buffer":0,"byteOffset":36,"byteLength":12}])";
  auto accessors = [](const std::string& position) {
    return "[" + position + R"(,{"bufferView":1,"componentType":5120,"normalized":true,"count":3,"type":"VEC3"},
             {"bufferView":2,"componentType":5123,"normalized":true,"count":3,"type":"VEC2"}])";
  };
  const std::string prim = R"({"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}})";
  const std::string node = R"({"mesh":0,"scale":[0.001,0.001,0.001]})";
  const std::string top =
      R"(,"extensionsUsed":["KHR_mesh_quantization"],"extensionsRequired":["KHR_mesh_quantization"])";
  auto m = readGltf(write(
      "short.gltf", meshGltf(b, views, accessors(R"({"bufferView":0,"componentType":5122,"count":3,"type":"VEC3"})"),
                             prim, node, top)));
  ASSERT_TRUE(m.ok()) << m.error().message;
  const core::MeshPart& p = m->parts[0];
  EXPECT_EQ(p.positions, (std::vector<Eigen::Vector3f>{{0, 0, 0}, {1000, 0, 0}, {0, 1000, 0}}));
  EXPECT_EQ(p.normals, (std::vector<Eigen::Vector3f>(3, Eigen::Vector3f(0, 0, 1))));
  EXPECT_EQ(p.uvs, (std::vector<Eigen::Vector2f>{{0, 0}, {1, 0}, {0, 1}}));
  const auto [lo, hi] = core::modelBounds(m.value());
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(1, 1, 0), 1e-6f)) << "dequantized by the node's scale: " << hi.transpose();
  // The same bytes read as other quantized POSITION types: the first three shorts' bytes, 0 0 0 0 0 0, then
  // 1000 = 0x03E8 gives bytes E8 03 (as unsigned byte 232 and 3; as signed byte -24 and 3).
  struct Case {
    const char* type;
    Eigen::Vector3f second;
  };
  const Case cases[] = {
      {R"("componentType":5123)", {1000, 0, 0}},                          // unsigned short
      {R"("componentType":5122,"normalized":true)", {1000 / 32767.0f, 0, 0}},  // normalized short
      {R"("componentType":5121)", {232, 3, 0}},                           // unsigned byte
      {R"("componentType":5121,"normalized":true)", {232 / 255.0f, 3 / 255.0f, 0}},
      {R"("componentType":5120)", {-24, 3, 0}},                           // byte
      {R"("componentType":5120,"normalized":true)", {-24 / 127.0f, 3 / 127.0f, 0}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.type);
    auto q = readGltf(write("q.gltf", meshGltf(b, views, accessors(R"({"bufferView":0,)" + std::string(c.type) +
                                                                   R"(,"count":3,"type":"VEC3"})"),
                                               prim, node, top)));
    ASSERT_TRUE(q.ok()) << q.error().message;
    EXPECT_TRUE(q->parts[0].positions[1].isApprox(c.second, 1e-6f)) << q->parts[0].positions[1].transpose();
  }
  // Unsigned int is no POSITION type, quantized or not.
  expectRefused(write("uint.gltf",
                      meshGltf(b, views, accessors(R"({"bufferView":0,"componentType":5125,"count":2,"type":"VEC3"})"),
                               prim, node, top)),
                {"POSITION: accessor 0 is VEC3 of unsigned int, not float VEC3, or VEC3 of byte or short"});
}

// glTF-Sample-Assets' MeshPrimitiveModes (its README): a hexagon of 7 vertices, 0 in the middle, 3 at the top, 4
// and 2 upper left and right, 5 and 1 lower left and right, 6 at the bottom; TRIANGLES [0,1,2, 0,2,3, 0,3,4,
// 0,4,5, 0,5,6, 0,6,1], TRIANGLE_STRIP [2,3,1,4,6,5], TRIANGLE_FAN [0,1,2,3,4,5,6,1].
std::string hexagonBytes() {
  const float c = std::sqrt(3.0f) / 2;
  std::string b;
  put<float>(b, {0, 0, 0, c, -0.5f, 0, c, 0.5f, 0, 0, 1, 0, -c, 0.5f, 0, -c, -0.5f, 0, 0, -1, 0});
  put<std::uint16_t>(b, {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1});
  put<std::uint16_t>(b, {2, 3, 1, 4, 6, 5});
  put<std::uint16_t>(b, {0, 1, 2, 3, 4, 5, 6, 1});
  return b;
}

std::string hexagon(int mode) {
  const int view = mode == 4 ? 1 : mode == 5 ? 2 : 3, count = mode == 4 ? 18 : mode == 5 ? 6 : 8;
  return meshGltf(hexagonBytes(), R"([{"buffer":0,"byteLength":84},{"buffer":0,"byteOffset":84,"byteLength":36},
                  {"buffer":0,"byteOffset":120,"byteLength":12},{"buffer":0,"byteOffset":132,"byteLength":16}])",
                  R"([{"bufferView":0,"componentType":5126,"count":7,"type":"VEC3"},{"bufferView":)" +
                      std::to_string(view) + R"(,"componentType":5123,"count":)" + std::to_string(count) +
                      R"(,"type":"SCALAR"}])",
                  R"({"attributes":{"POSITION":0},"indices":1,"mode":)" + std::to_string(mode) + "}");
}

TEST_F(GltfReader, StripsAndFansBecomeTriangleListsInTheSpecsWinding) {
  // glTF 2.0 §3.7.2.1: strip triangle i = (v[i], v[i+1+i%2], v[i+2-i%2]), fan triangle i = (v[i+1], v[i+2], v[0]);
  // for the sample's lists that is the strip's (2,3,1) (3,4,1) (1,4,6) (4,5,6) and the fan's (1,2,0) (2,3,0) ...
  // (6,1,0). All three meshes cover the hexagon, area 3 sqrt(3) / 2, every triangle counter-clockwise (facing +z)
  // as the TRIANGLES one's are.
  const std::vector<std::uint32_t> expected[] = {
      {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1},
      {2, 3, 1, 3, 4, 1, 1, 4, 6, 4, 5, 6},
      {1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1, 0},
  };
  for (const int mode : {4, 5, 6}) {
    SCOPED_TRACE(mode);
    auto m = readGltf(write("hexagon.gltf", hexagon(mode)));
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->parts.size(), 1u);
    const core::MeshPart& p = m->parts[0];
    EXPECT_EQ(p.indices, expected[mode - 4]);
    float area = 0;
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      const Eigen::Vector3f a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]],
                            c = p.positions[p.indices[t + 2]];
      const float z = (b - a).cross(c - a).z() / 2;
      EXPECT_GT(z, 0.0f) << "triangle " << t / 3 << " faces away";
      area += z;
    }
    EXPECT_NEAR(area, 3 * std::sqrt(3.0f) / 2, 1e-5f);
  }
  // Without indices, a strip of 5 vertices is 3 triangles; a strip of 2 is none, and draws nothing.
  std::string b;
  put<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0});
  auto strip = [&](int count) {
    return meshGltf(b, R"([{"buffer":0,"byteLength":60}])",
                    R"([{"bufferView":0,"componentType":5126,"count":)" + std::to_string(count) + R"(,"type":"VEC3"}])",
                    R"({"attributes":{"POSITION":0},"mode":5})");
  };
  auto m = readGltf(write("strip.gltf", strip(5)));
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->parts[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  expectRefused(write("short-strip.gltf", strip(2)), {"no triangles to draw"});
}

TEST_F(GltfReader, PointsAndLinesAreSkipped) {
  // The hexagon's TRIANGLES primitive beside a LINES (1) and a POINTS (0) one over the same accessors: one part.
  std::string t = hexagon(4);
  t = replaced(
      t, R"("mode":4})",
      R"("mode":4},{"attributes":{"POSITION":0},"mode":0},{"attributes":{"POSITION":0},"indices":1,"mode":1})");
  auto m = readGltf(write("mixed.gltf", t));
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->parts.size(), 1u);
  expectRefused(write("lines.gltf", replaced(hexagon(4), R"("mode":4)", R"("mode":1)")), {"no triangles to draw"});
}

// ---- 6. required extensions ---------------------------------------------------------------------------------

TEST_F(GltfReader, AnExtensionRequiredButNotImplementedRefusesTheModel) {
  // glTF 2.0 §3.12: a required extension changes what the data means; one only used may be ignored.
  auto withExtensions = [](const std::string& members) {
    return replaced(triangleGltf(), R"("extensionsUsed":["KHR_materials_unlit"])", members);
  };
  for (const char* ext : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_texture_basisu"}) {
    SCOPED_TRACE(ext);
    const std::string list = std::string(R"(["KHR_materials_unlit",")") + ext + R"("])";
    expectRefused(
        write("required.gltf", withExtensions(R"("extensionsUsed":)" + list + R"(,"extensionsRequired":)" + list)),
        {std::string("requires the glTF extension '") + ext + "', which arsurf does not implement"});
  }
  for (const char* members :
       {R"("extensionsUsed":["KHR_materials_unlit"],"extensionsRequired":["KHR_materials_unlit"])",
        R"("extensionsRequired":["KHR_mesh_quantization"])",
        R"("extensionsUsed":["KHR_draco_mesh_compression","EXT_arsurf_unknown"])"}) {
    SCOPED_TRACE(members);
    auto m = readGltf(write("used.gltf", withExtensions(members)));
    EXPECT_TRUE(m.ok()) << m.error().message;
  }
}

}  // namespace
}  // namespace arsurf::io
