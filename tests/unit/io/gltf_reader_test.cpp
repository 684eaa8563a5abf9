// glTF reading on small models written by the test: one triangle with an embedded (base64) buffer, then the same
// model broken in each way a user's file can be broken. Expected values are those of the written model.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "arsurf/io/gltf.h"
#include "arsurf_test/data.h"

namespace arsurf::io {
namespace {

// Base64 of 3 float VEC3 positions (0,0,0) (1,0,0) (0,1,0) then 3 uint16 indices 0 1 2 and 2 bytes of padding:
// 36 + 8 = 44 bytes.
std::string triangleBuffer() {
  std::string bytes;
  auto put = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  put(pos, sizeof pos);
  const std::uint16_t idx[4] = {0, 1, 2, 0};
  put(idx, sizeof idx);
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint8_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? std::uint8_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint8_t(bytes[i + 2]) : 0);
    out += t[(n >> 18) & 63];
    out += t[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? t[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? t[n & 63] : '=';
  }
  return out;
}

// The triangle model, with counts and the buffer's URI and length as given (to break it).
std::string triangleGltf(int indexCount = 3, int positionCount = 3, const std::string& bufferUri = "",
                         int bufferLength = 44) {
  const std::string uri = bufferUri.empty() ? "data:application/octet-stream;base64," + triangleBuffer() : bufferUri;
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

// The triangle's node pointing at a mesh that does not exist.
std::string noSuchMesh() {
  std::string t = triangleGltf();
  t.replace(t.find(R"({"mesh":0,)"), 10, R"({"mesh":7,)");
  return t;
}

class GltfReader : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // One folder per test: ctest runs tests in parallel, and a shared folder would be emptied under another test.
  std::filesystem::path dir_ =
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
      {"missing-buffer.gltf", triangleGltf(3, 3, "nowhere.bin"), "not a readable gltf"},
      {"short-buffer.gltf", triangleGltf(3, 3, "", 20), ""},
      {"accessor-past-view.gltf", triangleGltf(3, 9), "runs past the end"},
      {"index-past-vertices.gltf", triangleGltf(4), ""},
      {"no-such-mesh.gltf", noSuchMesh(), ""},
  };
  for (const Case& c : cases) {
    auto m = readGltf(write(c.name, c.text));
    ASSERT_FALSE(m.ok()) << c.name << " was accepted";
    std::string msg = m.error().message;
    std::printf("%s\n", msg.c_str());
    EXPECT_NE(msg.find(c.name), std::string::npos) << "the message names the file: " << msg;
    for (char& ch : msg) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    EXPECT_NE(msg.find(c.says), std::string::npos) << c.name << ": " << msg;
  }
}

TEST_F(GltfReader, AnIndexPastTheVerticesIsNamed) {
  // The index view moved onto the positions: bytes 12..15 hold 1.0f = 0x3F800000, so the second uint16 index
  // reads 0x3F80 = 16256, far past the 3 vertices.
  std::string t = triangleGltf();
  const std::string from = R"({"buffer":0,"byteOffset":36,"byteLength":8})";
  t.replace(t.find(from), from.size(), R"({"buffer":0,"byteOffset":12,"byteLength":8})");
  auto m = readGltf(write("bad-index.gltf", t));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("past the 3 vertices"), std::string::npos) << m.error().message;
}

TEST_F(GltfReader, MissingFileAndWrongExtension) {
  auto missing = readGltf(dir_ / "nothing.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("nothing.glb"), std::string::npos);
  auto ext = readGltf(write("model.obj", "v 0 0 0\n"));
  ASSERT_FALSE(ext.ok());
  EXPECT_NE(ext.error().message.find(".obj"), std::string::npos);
}

}  // namespace
}  // namespace arsurf::io
