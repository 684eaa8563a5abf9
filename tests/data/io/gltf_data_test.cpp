// Real glTF models from ../shared/data/gltf (MANIFEST.md): what each holds is read from its own JSON (accessor
// counts) or stated in the MANIFEST (meshes, images, skins, KHR_materials_unlit).
#include <gtest/gtest.h>

#include "arsurf/io/gltf.h"
#include "arsurf_test/data.h"

namespace arsurf::io {
namespace {

std::size_t vertices(const core::Model& m) {
  std::size_t n = 0;
  for (const auto& p : m.parts) n += p.positions.size();
  return n;
}

// BoxTextured.gltf's accessors: 36 indices, 24 positions/normals/uvs; its texture CesiumLogoFlat.png is 211×211;
// the box spans ±0.5 in every axis (its node only rotates it).
TEST(GltfData, BoxTexturedGlbAndGltfGiveTheSameModel) {
  ARSURF_REQUIRE_DATA(glb, "gltf/BoxTextured/BoxTextured.glb");
  ARSURF_REQUIRE_DATA(gltf, "gltf/BoxTextured_separate/BoxTextured.gltf");
  for (const auto& path : {glb, gltf}) {
    auto m = readGltf(path);
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->parts.size(), 1u) << path;
    EXPECT_EQ(m->parts[0].positions.size(), 24u);
    EXPECT_EQ(m->parts[0].indices.size(), 36u);
    EXPECT_EQ(m->parts[0].normals.size(), 24u);
    EXPECT_EQ(m->parts[0].uvs.size(), 24u);
    ASSERT_EQ(m->textures.size(), 1u);
    EXPECT_EQ(m->textures[0].width, 211u);
    EXPECT_EQ(m->textures[0].height, 211u);
    ASSERT_EQ(m->materials.size(), 1u);
    EXPECT_EQ(m->materials[0].texture, 0);
    const auto [lo, hi] = core::modelBounds(m.value());
    EXPECT_TRUE(lo.isApprox(Eigen::Vector3f::Constant(-0.5f), 1e-5f)) << lo.transpose();
    EXPECT_TRUE(hi.isApprox(Eigen::Vector3f::Constant(0.5f), 1e-5f)) << hi.transpose();
  }
}

// Duck.gltf's accessors: 12636 indices over 2399 vertices; DuckCM.png is 512×512.
TEST(GltfData, DuckHasItsVerticesAndTexture) {
  ARSURF_REQUIRE_DATA(duck, "gltf/Duck/Duck.glb");
  auto m = readGltf(duck);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(vertices(m.value()), 2399u);
  ASSERT_EQ(m->textures.size(), 1u);
  EXPECT_EQ(m->textures[0].width, 512u);
}

// MANIFEST: the Fox and greenman are skinned (they load in their rest pose) with one texture; the robot has 14
// meshes. Kenney's cake lists KHR_materials_unlit in extensionsUsed, but its JSON gives none of its 7 materials
// the extension, so all must read as lit (the unlit path is tested on a hand-made model in io_tests).
TEST(GltfData, SkinnedAndUnlitModelsLoad) {
  ARSURF_REQUIRE_DATA(fox, "gltf/Fox/Fox.glb");
  ARSURF_REQUIRE_DATA(greenman, "gltf/raylib/greenman.glb");
  ARSURF_REQUIRE_DATA(robot, "gltf/raylib/robot.glb");
  ARSURF_REQUIRE_DATA(cake, "gltf/kenney/cakeBirthday.glb");
  for (const auto& p : {fox, greenman}) {
    auto m = readGltf(p);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_GE(m->parts.size(), 1u);
    EXPECT_EQ(m->textures.size(), 1u) << p;
    const auto [lo, hi] = core::modelBounds(m.value());
    EXPECT_GT((hi - lo).maxCoeff(), 0.0f);
  }
  auto r = readGltf(robot);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GE(r->parts.size(), 14u);
  auto c = readGltf(cake);
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->materials.size(), 7u);
  for (const auto& mat : c->materials) EXPECT_FALSE(mat.unlit);
}

}  // namespace
}  // namespace arsurf::io
