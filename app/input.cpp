// loadInput: built-in scenes by name, everything else by file extension.
#include "input.h"

#include "arsurf/scene/builtin.h"

namespace arsurf::app {

core::Result<core::Cloud> loadInput(const std::string& input, const io::RgbdOptions& rgbd) {
  if (scene::isBuiltinSpec(input)) {
    auto s = scene::makeBuiltin(std::string_view(input).substr(8));
    if (!s) return s.error();
    return std::move(s->cloud);
  }
  return io::readCloud(input, rgbd);
}

}  // namespace arsurf::app
