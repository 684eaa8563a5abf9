// PNG reading and writing with stb, through the same checked file access and atomic writes as the clouds.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <ostream>

#include "arsurf/io/outputs.h"
#include "arsurf/io/png.h"
#include "file_access.h"

namespace arsurf::io {

Writer pngWriter(const core::Image& image) {
  return [&image](std::ostream& os, const std::string& name) -> core::Status {
    if (image.empty())
      return core::makeError(name + ": cannot write an empty image (" + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + ")");
    if (image.rgba.size() != std::size_t(image.width) * image.height * 4)
      return core::makeError(name + ": image buffer holds " + std::to_string(image.rgba.size()) +
                             " bytes, not width*height*4");
    if (image.width > std::numeric_limits<int>::max() / 4 || image.height > std::numeric_limits<int>::max())
      return core::makeError(name + ": image too large for PNG writing");
    auto sink = [](void* context, void* data, int size) {
      static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
    };
    const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
    if (!stbi_write_png_to_func(sink, &os, w, h, 4, image.rgba.data(), w * 4))
      return core::makeError(name + ": PNG encoding failed");
    return {};
  };
}

core::Status writePng(const std::filesystem::path& path, const core::Image& image) {
  return writeAtomically(path, pngWriter(image));
}

core::Result<core::Image> readPng(const std::filesystem::path& path) {
  const std::string name = detail::displayName(path);
  if (auto s = detail::checkReadableFile(path); !s) return s.error();
  int w = 0, h = 0, channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &channels, 4), &stbi_image_free);
  if (!data) return core::makeError(name + ": not a readable PNG (" + stbi_failure_reason() + ")");
  core::Image image(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
  std::copy(data.get(), data.get() + image.rgba.size(), image.rgba.begin());
  return image;
}

}  // namespace arsurf::io
