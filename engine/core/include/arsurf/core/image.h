// Image: an 8-bit RGBA picture in memory, top row first — what the renderer draws and the PNG writer stores.
#pragma once

#include <cstdint>
#include <vector>

namespace arsurf::core {

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row-major, top row first, straight (not premultiplied)

  Image() = default;
  Image(std::uint32_t w, std::uint32_t h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0) {}

  bool empty() const { return width == 0 || height == 0; }
  std::uint8_t* pixel(std::uint32_t x, std::uint32_t y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  const std::uint8_t* pixel(std::uint32_t x, std::uint32_t y) const {
    return rgba.data() + (std::size_t(y) * width + x) * 4;
  }
  bool operator==(const Image&) const = default;
};

}  // namespace arsurf::core
