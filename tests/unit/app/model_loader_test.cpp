// The viewer's model loader: files load off the calling thread, failures are kept with their message and tried
// again only when asked, built-in models are there at once.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "arsurf/scene/models.h"
#include "arsurf_test/data.h"
#include "viewer/model_loader.h"

namespace arsurf::app {
namespace {

namespace fs = std::filesystem;

// One triangle, its buffer in a data URI (positions (0,0,0) (1,0,0) (0,1,0)).
const char* kTriangle =
    R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
    R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,)"
    R"("uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";

TEST(ModelLoader, BuiltInModelsAreThereAtOnce) {
  ModelLoader loader;
  EXPECT_FALSE(loader.get("builtin:tower").has_value()) << "nothing before it is asked for";
  loader.request("builtin:tower");
  const auto e = loader.get("builtin:tower");
  ASSERT_TRUE(e && e->done && e->model);
  EXPECT_EQ(e->model->parts.size(), scene::builtinModel("tower")->parts.size());
}

TEST(ModelLoader, AFileLoadsOffTheCallingThreadAndAFailureKeepsItsMessage) {
  const fs::path dir = test::scratchDir("model-loader");
  std::ofstream(dir / "tri.gltf") << kTriangle;
  std::ofstream(dir / "broken.gltf") << "{ not json";
  ModelLoader loader;
  const std::string good = (dir / "tri.gltf").string(), bad = (dir / "broken.gltf").string();
  loader.request(good);
  loader.request(bad);
  ASSERT_TRUE(loader.wait(good, 60.0));
  ASSERT_TRUE(loader.wait(bad, 60.0));
  const auto g = loader.get(good);
  ASSERT_TRUE(g->model) << g->error;
  EXPECT_EQ(g->model->parts.at(0).positions.size(), 3u);
  const auto b = loader.get(bad);
  EXPECT_FALSE(b->model);
  EXPECT_NE(b->error.find(bad), std::string::npos) << "names the file: " << b->error;
  // A failure stays a failure until it is asked for again with a retry (the user picked the model again).
  loader.request(bad, false);
  EXPECT_TRUE(loader.get(bad)->done);
  std::ofstream(dir / "broken.gltf", std::ios::trunc) << kTriangle;  // fixed
  loader.request(bad, true);
  ASSERT_TRUE(loader.wait(bad, 60.0));
  EXPECT_TRUE(loader.get(bad)->model) << loader.get(bad)->error;
}

}  // namespace
}  // namespace arsurf::app
