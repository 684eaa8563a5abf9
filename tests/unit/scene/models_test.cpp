// The product's own models: their sizes are the ones models.h states, they stand on y = 0, and the committed
// assets/*.glb are exactly what tools/make_assets writes from them (so the files and the code cannot drift apart).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "arsurf/io/gltf.h"
#include "arsurf/io/gltf_writer.h"
#include "arsurf/scene/models.h"
#include "arsurf_test/data.h"

namespace arsurf::scene {
namespace {

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Models, SizesAsStatedAndStandingOnTheGround) {
  struct Expect {
    const char* name;
    float height, width;  // m, models.h
  };
  for (const Expect& e : {Expect{"tower", 0.40f, 0.17f}, Expect{"walker", 0.30f, 0.14f}}) {
    auto m = builtinModel(e.name);
    ASSERT_TRUE(m.ok());
    const auto [lo, hi] = core::modelBounds(m.value());
    EXPECT_NEAR(lo.y(), 0.0f, 1e-6f) << e.name << " stands on y = 0";
    EXPECT_NEAR(hi.y(), e.height, 1e-3f) << e.name;
    EXPECT_NEAR(hi.x() - lo.x(), e.width, 0.01f) << e.name;
    for (const auto& part : m->parts) {
      EXPECT_EQ(part.normals.size(), part.positions.size());
      EXPECT_EQ(part.indices.size() % 3, 0u);
    }
  }
  EXPECT_FALSE(builtinModel("dragon").ok());
}

TEST(Models, CommittedAssetsAreWhatTheToolWrites) {
  const auto dir = test::scratchDir("models-assets");
  for (const std::string& name : builtinModelNames()) {
    auto m = builtinModel(name);
    ASSERT_TRUE(m.ok());
    io::GlbScene scene;
    scene.models.push_back({&m.value(), Eigen::Matrix4f::Identity()});
    ASSERT_TRUE(io::writeGlb(dir / (name + ".glb"), scene).ok());
    const auto committed = std::filesystem::path(ARSURF_SOURCE_DIR) / "assets" / (name + ".glb");
    EXPECT_EQ(bytes(dir / (name + ".glb")), bytes(committed))
        << committed << " is stale: run build/tools/make_assets assets and commit the result";
    auto back = io::readGltf(committed);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->parts.size(), m->parts.size());
  }
}

}  // namespace
}  // namespace arsurf::scene
