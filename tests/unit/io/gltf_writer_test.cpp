// .glb export: a scene written and read back gives the same model poses, geometry and textures; the cloud is a
// POINTS primitive with colours and labels (checked in the file's own JSON chunk). A second, independent glTF reader
// (Assimp's command line, Debian's assimp-utils) opens the same scene and finds the model where it was placed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <nlohmann/json.hpp>

#include "arsurf/io/gltf.h"
#include "arsurf/io/gltf_writer.h"
#include "arsurf_test/data.h"

namespace arsurf::io {
namespace {

core::Model texturedQuad() {
  core::Model m;
  m.name = "quad";
  core::Image tex(2, 2);
  for (std::uint32_t k = 0; k < 4; ++k) {
    std::uint8_t* p = tex.rgba.data() + 4 * k;
    p[0] = static_cast<std::uint8_t>(60 * k), p[1] = 200, p[2] = static_cast<std::uint8_t>(255 - 60 * k), p[3] = 255;
  }
  m.textures.push_back(tex);
  m.materials.push_back({Eigen::Vector4f(1, 0.5f, 1, 1), 0, true});
  core::MeshPart part;
  part.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  part.normals.assign(4, Eigen::Vector3f(0, 0, 1));
  part.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  part.indices = {0, 1, 2, 0, 2, 3};
  part.material = 0;
  part.transform.block<3, 1>(0, 3) = Eigen::Vector3f(0, 0.5f, 0);
  m.parts.push_back(part);
  return m;
}

nlohmann::json glbJson(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);  // the first chunk (JSON): length at 12, data at 20
  return nlohmann::json::parse(bytes.substr(20, length));
}

TEST(GltfWriter, AModelComesBackWhereItWasPlaced) {
  const auto dir = test::scratchDir("gltf-writer");
  const core::Model quad = texturedQuad();
  Eigen::Affine3f pose = Eigen::Affine3f::Identity();
  pose.translate(Eigen::Vector3f(0.2f, 1.0f, 2.5f));
  pose.rotate(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitY()));
  GlbScene scene;
  scene.models.push_back({&quad, pose.matrix()});
  ASSERT_TRUE(writeGlb(dir / "scene.glb", scene).ok());

  auto back = readGltf(dir / "scene.glb");
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->parts.size(), 1u);
  const core::MeshPart& p = back->parts[0];
  EXPECT_TRUE(p.transform.isApprox(pose.matrix() * quad.parts[0].transform, 1e-6f)) << "pose × the part's transform";
  EXPECT_EQ(p.positions, quad.parts[0].positions);
  EXPECT_EQ(p.indices, quad.parts[0].indices);
  EXPECT_EQ(p.uvs, quad.parts[0].uvs);
  ASSERT_EQ(back->textures.size(), 1u);
  EXPECT_EQ(back->textures[0], quad.textures[0]) << "PNG is lossless";
  ASSERT_EQ(back->materials.size(), 1u);
  EXPECT_TRUE(back->materials[0].unlit);
  EXPECT_TRUE(back->materials[0].baseColor.isApprox(quad.materials[0].baseColor));
}

TEST(GltfWriter, TheCloudIsAPointPrimitiveWithColoursAndLabels) {
  const auto dir = test::scratchDir("gltf-writer-cloud");
  core::Cloud c;
  c.width = 3;
  c.positions = {{0, 0, 1}, core::missingPoint(), {1, 0, 1}};
  c.colors = {{255, 0, 0}, {0, 0, 0}, {0, 0, 255}};
  core::Segmentation seg;
  seg.labels = {2, 0, 7};
  seg.curvature.assign(3, 0.0f);
  GlbScene scene{&c, &seg, {}};
  ASSERT_TRUE(writeGlb(dir / "cloud.glb", scene).ok());
  const auto j = glbJson(dir / "cloud.glb");
  const auto& prim = j["meshes"][0]["primitives"][0];
  EXPECT_EQ(prim["mode"], 0) << "POINTS";
  const auto& attrs = prim["attributes"];
  ASSERT_TRUE(attrs.contains("COLOR_0") && attrs.contains("_LABEL"));
  EXPECT_EQ(j["accessors"][attrs["POSITION"].get<int>()]["count"], 2) << "the valid points only";
  EXPECT_EQ(j["accessors"][attrs["_LABEL"].get<int>()]["count"], 2);
  EXPECT_FALSE(readGltf(dir / "cloud.glb").ok()) << "a cloud alone has no triangles to load as a model";
}

// Runs a shell command and returns what it printed (stdout and stderr) and its exit status.
std::pair<std::string, int> capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {out, -1};
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  return {out, pclose(pipe)};
}

// The numbers inside the first "LABEL:[a b c]" after `from` in Assimp's verbose node listing.
Eigen::Vector3f assimpVector(const std::string& info, std::size_t from, const std::string& label) {
  const std::size_t at = info.find(label + ":[", from);
  Eigen::Vector3f v = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  if (at != std::string::npos) std::sscanf(info.c_str() + at + label.size() + 2, "%f %f %f", &v.x(), &v.y(), &v.z());
  return v;
}

TEST(GltfWriter, AssimpOpensTheSceneWithTheModelWhereItWasPlaced) {
  if (capture("command -v assimp").second != 0)
    GTEST_SKIP() << "assimp (Debian's assimp-utils, installed by scripts/install-deps) is not on PATH";
  const auto dir = test::scratchDir("gltf-writer-assimp");
  core::Cloud c;
  c.positions = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  c.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
  core::Segmentation seg;
  seg.labels = {1, 1, 2};
  seg.curvature.assign(3, 0.0f);
  const core::Model quad = texturedQuad();
  Eigen::Affine3f pose = Eigen::Affine3f::Identity();
  pose.translate(Eigen::Vector3f(0.2f, -1.0f, 2.5f));
  pose.rotate(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitY()));
  pose.scale(0.5f);
  GlbScene scene{&c, &seg, {}};
  scene.models.push_back({&quad, pose.matrix()});
  ASSERT_TRUE(writeGlb(dir / "scene.glb", scene).ok());

  const auto [info, status] = capture("assimp info \"" + (dir / "scene.glb").string() + "\" -v");
  ASSERT_EQ(status, 0) << info;
  EXPECT_NE(info.find("Meshes:             2"), std::string::npos) << "the cloud and the quad\n" << info;
  EXPECT_NE(info.find("[3 / 0 / 3 | point]"), std::string::npos) << "the cloud: 3 points\n" << info;
  EXPECT_NE(info.find("[4 / 0 / 2 | triangle]"), std::string::npos) << "the quad: 4 vertices, 2 triangles\n" << info;
  EXPECT_NE(info.find("Textures (embed.):  1"), std::string::npos) << info;
  // The model's node carries the pose: Assimp decomposes it into scale, rotation and translation.
  const std::size_t node = info.find("\xe2\x94\x94\xe2\x95\xb4quad");  // "└╴quad" in the node tree
  ASSERT_NE(node, std::string::npos) << info;
  EXPECT_TRUE(assimpVector(info, node, "T").isApprox(Eigen::Vector3f(0.2f, -1.0f, 2.5f), 1e-5f)) << info;
  EXPECT_TRUE(assimpVector(info, node, "R").isApprox(Eigen::Vector3f(0, 0.7f, 0), 1e-5f)) << "Euler angles, rad\n"
                                                                                      << info;
  EXPECT_TRUE(assimpVector(info, node, "S").isApprox(Eigen::Vector3f::Constant(0.5f), 1e-5f)) << info;
}

// glTF's frame (the specification, §3.4: +Y up, metres, right-handed) from the cloud's: a depth camera's (+y down,
// +z ahead) turns into +Y up with the view along −Z, as glTF's own cameras look; a floor puts the ground at y = 0.
TEST(GltfWriter, TheCloudsFrameBecomesGltfsYUpFrame) {
  const auto world = [](const Eigen::Matrix4f& m, const Eigen::Vector3f& p) {
    return Eigen::Vector3f((m * p.homogeneous()).head<3>());
  };
  const Eigen::Matrix4f camera = gltfWorldFromCloud({0.0f, -1.0f, 0.0f});
  EXPECT_TRUE(world(camera, {0, -1, 0}).isApprox(Eigen::Vector3f::UnitY())) << "up is +Y";
  EXPECT_TRUE(world(camera, {0, 0, 1}).isApprox(-Eigen::Vector3f::UnitZ())) << "ahead is -Z";
  EXPECT_TRUE(world(camera, {1, 0, 0}).isApprox(Eigen::Vector3f::UnitX()));
  EXPECT_NEAR((camera.topLeftCorner<3, 3>().determinant()), 1.0f, 1e-6f) << "right-handed, no scale";

  // The floor 1.2 m below a camera tilted 20° down: -y·p + 1.2 = 0 turned by the tilt. It becomes level at y = 0,
  // the camera 1.2 m above it.
  const Eigen::Matrix3f tilt = Eigen::AngleAxisf(0.349f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  const Eigen::Vector3f n = tilt * Eigen::Vector3f(0, -1, 0);
  const Eigen::Matrix4f level = gltfWorldFromCloud({0.0f, -1.0f, 0.0f}, Eigen::Vector4f(n.x(), n.y(), n.z(), 1.2f));
  for (const Eigen::Vector3f& onFloor : {Eigen::Vector3f(tilt * Eigen::Vector3f(0, 1.2f, 2)),
                                         Eigen::Vector3f(tilt * Eigen::Vector3f(-1, 1.2f, 4))})
    EXPECT_NEAR(world(level, onFloor).y(), 0.0f, 1e-5f);
  EXPECT_TRUE(world(level, Eigen::Vector3f::Zero()).isApprox(Eigen::Vector3f(0, 1.2f, 0))) << "the sensor's height";
  const Eigen::Vector4f flipped(-n.x(), -n.y(), -n.z(), -1.2f);  // the same plane, its normal facing down
  EXPECT_TRUE(gltfWorldFromCloud({0.0f, -1.0f, 0.0f}, flipped).isApprox(level, 1e-6f));

  // A model with +z up; and an up along x, where the x axis cannot give X.
  EXPECT_TRUE(world(gltfWorldFromCloud({0, 0, 1}), {0, 0, 1}).isApprox(Eigen::Vector3f::UnitY()));
  const Eigen::Matrix4f sideways = gltfWorldFromCloud({1, 0, 0});
  EXPECT_TRUE(world(sideways, {1, 0, 0}).isApprox(Eigen::Vector3f::UnitY()));
  EXPECT_NEAR((sideways.topLeftCorner<3, 3>().determinant()), 1.0f, 1e-6f);
}

TEST(GltfWriter, ACloudsSceneHangsFromOneSensorNodeHoldingTheFrame) {
  const auto dir = test::scratchDir("gltf-writer-sensor");
  core::Cloud c;
  c.positions = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  const core::Model quad = texturedQuad();
  GlbScene scene{&c, nullptr, {{&quad, Eigen::Matrix4f::Identity()}}, gltfWorldFromCloud({0, -1, 0})};
  ASSERT_TRUE(writeGlb(dir / "scene.glb", scene).ok());
  const auto j = glbJson(dir / "scene.glb");
  ASSERT_EQ(j["scenes"][0]["nodes"].size(), 1u);
  const auto& sensor = j["nodes"][j["scenes"][0]["nodes"][0].get<int>()];
  EXPECT_EQ(sensor["name"], "sensor");
  EXPECT_EQ(sensor["children"].size(), 2u) << "the cloud and the model";
  ASSERT_EQ(sensor["matrix"].size(), 16u);
  for (int k = 0; k < 16; ++k)
    EXPECT_NEAR(sensor["matrix"][k].get<double>(), scene.worldFromCloud(k % 4, k / 4), 1e-7) << k;
  // A model's transforms compose under it: arsurf's reader sees the quad in glTF's frame.
  auto back = readGltf(dir / "scene.glb");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->parts[0].transform.isApprox(scene.worldFromCloud * quad.parts[0].transform, 1e-6f));
}

TEST(GltfWriter, RefusesAnEmptySceneOtherExtensionsAndMissingFolders) {
  const auto dir = test::scratchDir("gltf-writer-bad");
  EXPECT_FALSE(writeGlb(dir / "empty.glb", GlbScene{}).ok());
  const core::Model quad = texturedQuad();
  GlbScene scene;
  scene.models.push_back({&quad, Eigen::Matrix4f::Identity()});
  EXPECT_FALSE(writeGlb(dir / "scene.gltf", scene).ok());
  EXPECT_FALSE(writeGlb(dir / "no-such-folder" / "scene.glb", scene).ok());
}

}  // namespace
}  // namespace arsurf::io
