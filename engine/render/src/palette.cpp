// Label, supervoxel and curvature colours (see palette.h for why these schemes).
#include "arsurf/render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace arsurf::render {
namespace {

float linearToSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

std::uint8_t toByte(float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

// OKLCH → sRGB (Björn Ottosson's OKLab matrices), chroma reduced until the colour is inside the sRGB gamut.
core::Rgb oklch(float L, float C, float hueDeg) {
  for (int attempt = 0; attempt < 16; ++attempt, C *= 0.85f) {
    const float h = hueDeg * std::numbers::pi_v<float> / 180.0f;
    const float a = C * std::cos(h), b = C * std::sin(h);
    const float l_ = L + 0.3963377774f * a + 0.2158037573f * b;
    const float m_ = L - 0.1055613458f * a - 0.0638541728f * b;
    const float s_ = L - 0.0894841775f * a - 1.2914855480f * b;
    const float l = l_ * l_ * l_, m = m_ * m_ * m_, s = s_ * s_ * s_;
    const float r = 4.0767416621f * l - 3.3077115913f * m + 0.2309699292f * s;
    const float g = -1.2684380046f * l + 2.6097574011f * m - 0.3413193965f * s;
    const float bl = -0.0041960863f * l - 0.7034186147f * m + 1.7076147010f * s;
    const float eps = 1e-4f;
    if ((r >= -eps && r <= 1 + eps && g >= -eps && g <= 1 + eps && bl >= -eps && bl <= 1 + eps) || attempt == 15)
      return {toByte(linearToSrgb(r)), toByte(linearToSrgb(g)), toByte(linearToSrgb(bl))};
  }
  return kUnlabelledColor;  // not reached: the last attempt returns
}

core::Rgb cyclic(std::uint32_t index, float phaseDeg, float chroma) {
  constexpr float kGoldenAngle = 137.50776f;
  constexpr std::array<float, 3> kLightness{0.74f, 0.62f, 0.84f};
  const float hue = std::fmod(phaseDeg + kGoldenAngle * static_cast<float>(index % 100000u), 360.0f);
  return oklch(kLightness[index % 3], chroma, hue);
}

}  // namespace

core::Rgb labelColor(std::uint32_t id) { return id == 0 ? kUnlabelledColor : cyclic(id - 1, 25.0f, 0.15f); }

core::Rgb supervoxelColor(std::uint32_t index) { return cyclic(index, 200.0f, 0.11f); }

core::Rgb curvatureColor(float t) {
  // viridis at t = 0, 1/8, ..., 1 (matplotlib's 9-step viridis), read backwards.
  static constexpr std::array<std::array<std::uint8_t, 3>, 9> kViridis{{{0x44, 0x01, 0x54},
                                                                         {0x47, 0x2d, 0x7b},
                                                                         {0x3b, 0x52, 0x8b},
                                                                         {0x2c, 0x72, 0x8e},
                                                                         {0x21, 0x91, 0x8c},
                                                                         {0x28, 0xae, 0x80},
                                                                         {0x5e, 0xc9, 0x62},
                                                                         {0xad, 0xdc, 0x30},
                                                                         {0xfd, 0xe7, 0x25}}};
  if (!std::isfinite(t)) return kUnlabelledColor;
  const float x = (1.0f - std::clamp(t, 0.0f, 1.0f)) * 8.0f;
  const int i = std::min(static_cast<int>(x), 7);
  const float f = x - static_cast<float>(i);
  core::Rgb out;
  std::uint8_t* o[3] = {&out.r, &out.g, &out.b};
  for (int c = 0; c < 3; ++c) {
    // interpolate in linear light so the ramp has no dark seams
    const float a = srgbToLinear(kViridis[i][c] / 255.0f), b = srgbToLinear(kViridis[i + 1][c] / 255.0f);
    *o[c] = toByte(linearToSrgb(a + (b - a) * f));
  }
  return out;
}

float luminance(core::Rgb c) {
  return 0.2126f * srgbToLinear(c.r / 255.0f) + 0.7152f * srgbToLinear(c.g / 255.0f) +
         0.0722f * srgbToLinear(c.b / 255.0f);
}

}  // namespace arsurf::render
