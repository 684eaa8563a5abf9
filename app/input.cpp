// loadInput: built-in scenes by name, everything else by file extension.
#include "input.h"

#include "arsurf/io/gltf.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/scene/models.h"

namespace arsurf::app {

core::Result<core::Cloud> loadInput(const std::string& input, const io::RgbdOptions& rgbd) {
  if (scene::isBuiltinSpec(input)) {
    auto s = scene::makeBuiltin(std::string_view(input).substr(8));
    if (!s) return s.error();
    return std::move(s->cloud);
  }
  return io::readCloud(input, rgbd);
}

core::Result<core::Model> loadModel(const std::string& spec) {
  if (scene::isBuiltinSpec(spec)) return scene::builtinModel(std::string_view(spec).substr(8));
  return io::readGltf(spec);
}

}  // namespace arsurf::app
