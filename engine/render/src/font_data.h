// The TrueType font the renderer's text uses, embedded in the binary at build time (font_data.cpp).
#pragma once

#include <cstddef>

namespace arsurf::render::detail {

const unsigned char* embeddedFontData();
std::size_t embeddedFontSize();

}  // namespace arsurf::render::detail
