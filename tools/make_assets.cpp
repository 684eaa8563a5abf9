// make_assets: writes the product's own models (scene/models.h, built in code) as glTF binaries into a folder, for
// other glTF viewers and for users who want the files: `build/tools/make_assets assets` rewrites assets/*.glb.
// The app itself needs no files: it builds the same models in memory (MODEL = builtin:tower, builtin:walker).
#include <cstdio>
#include <filesystem>

#include "arsurf/io/gltf_writer.h"
#include "arsurf/scene/models.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_assets FOLDER\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  for (const std::string& name : arsurf::scene::builtinModelNames()) {
    auto model = arsurf::scene::builtinModel(name);
    if (!model) {
      std::fprintf(stderr, "make_assets: %s\n", model.error().message.c_str());
      return 1;
    }
    arsurf::io::GlbScene scene;
    scene.models.push_back({&model.value(), Eigen::Matrix4f::Identity()});
    const auto path = dir / (name + ".glb");
    if (auto s = arsurf::io::writeGlb(path, scene); !s) {
      std::fprintf(stderr, "make_assets: %s\n", s.error().message.c_str());
      return 1;
    }
    std::printf("wrote %s\n", path.string().c_str());
  }
  return 0;
}
