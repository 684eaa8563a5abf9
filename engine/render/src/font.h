// Font: DejaVu Sans (Debian's fonts-dejavu-core, embedded at build time) baked into an alpha atlas with stb_truetype,
// and text laid out as textured quads in pixels. GL-free; the renderer uploads the atlas once.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace arsurf::render::detail {

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels, y down
  float u0, v0, u1, v1;  // atlas coordinates in [0, 1]
};

class Font {
 public:
  // Bakes Latin-1 (U+0020..U+00FF) at `pixelHeight`. Asserts that the embedded font parses (a build defect).
  explicit Font(float pixelHeight);

  int atlasWidth() const { return kAtlasW; }
  int atlasHeight() const { return kAtlasH; }
  const std::vector<std::uint8_t>& atlas() const { return atlas_; }  // one byte of coverage per texel
  float lineHeight() const { return lineHeight_; }
  float ascent() const { return ascent_; }

  // Quads for UTF-8 `text` with its first line's top at y (pixels); characters outside Latin-1 show as '?'.
  // Returns the advance width in pixels.
  float layout(float x, float y, std::string_view text, std::vector<GlyphQuad>* out) const;
  float width(std::string_view text) const { return layout(0, 0, text, nullptr); }

 private:
  static constexpr int kAtlasW = 512, kAtlasH = 256, kFirst = 32, kCount = 224;
  struct Baked {
    std::uint16_t x0, y0, x1, y1;
    float xoff, yoff, xadvance;
  };
  std::vector<std::uint8_t> atlas_;
  std::vector<Baked> chars_;
  float lineHeight_ = 0, ascent_ = 0;
};

}  // namespace arsurf::render::detail
