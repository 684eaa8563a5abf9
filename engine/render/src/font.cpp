// Font baking and text layout with stb_truetype over the embedded DejaVu Sans.
#include "font.h"

#include <stb/stb_truetype.h>

#include <cassert>
#include <cmath>

#include "font_data.h"

namespace arsurf::render::detail {

Font::Font(float pixelHeight) : atlas_(std::size_t(kAtlasW) * kAtlasH, 0), chars_(kCount) {
  const unsigned char* ttf = embeddedFontData();
  std::vector<stbtt_bakedchar> baked(kCount);
  const int rows = stbtt_BakeFontBitmap(ttf, 0, pixelHeight, atlas_.data(), kAtlasW, kAtlasH, kFirst, kCount,
                                        baked.data());
  assert(rows > 0 && "the embedded font did not fit the atlas or did not parse: enlarge kAtlasW/kAtlasH");
  (void)rows;
  for (int i = 0; i < kCount; ++i)
    chars_[i] = {baked[i].x0, baked[i].y0, baked[i].x1, baked[i].y1, baked[i].xoff, baked[i].yoff, baked[i].xadvance};
  stbtt_fontinfo info;
  const int okInit = stbtt_InitFont(&info, ttf, stbtt_GetFontOffsetForIndex(ttf, 0));
  assert(okInit && "the embedded font did not parse");
  (void)okInit;
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  const float scale = stbtt_ScaleForPixelHeight(&info, pixelHeight);
  ascent_ = std::round(static_cast<float>(ascent) * scale);
  lineHeight_ = std::round(static_cast<float>(ascent - descent + gap) * scale);
}

namespace {
// Next code point of UTF-8 `s` from `i` (advancing it); malformed bytes give U+FFFD.
std::uint32_t nextCodePoint(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i++]);
  if (b < 0x80) return b;
  int extra = (b & 0xE0) == 0xC0 ? 1 : (b & 0xF0) == 0xE0 ? 2 : (b & 0xF8) == 0xF0 ? 3 : -1;
  if (extra < 0) return 0xFFFD;
  std::uint32_t cp = b & (0x3F >> extra);
  for (; extra > 0; --extra) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}
}  // namespace

float Font::layout(float x, float y, std::string_view text, std::vector<GlyphQuad>* out) const {
  const float x0 = x;
  const float baseline = std::round(y + ascent_);
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t cp = nextCodePoint(text, i);
    if (cp < kFirst || cp >= kFirst + kCount) cp = '?';
    const Baked& c = chars_[cp - kFirst];
    if (out && c.x1 > c.x0) {
      const float qx = std::round(x + c.xoff), qy = std::round(baseline + c.yoff);
      out->push_back({qx, qy, qx + float(c.x1 - c.x0), qy + float(c.y1 - c.y0), float(c.x0) / kAtlasW,
                      float(c.y0) / kAtlasH, float(c.x1) / kAtlasW, float(c.y1) / kAtlasH});
    }
    x += c.xadvance;
  }
  return x - x0;
}

}  // namespace arsurf::render::detail
