// Embeds ARSURF_FONT_FILE (DejaVu Sans from Debian's fonts-dejavu-core) with the assembler's .incbin: the binary
// needs no font file at run time, and no multi-megabyte generated source slows the build.
#include "font_data.h"

#ifndef ARSURF_FONT_FILE
#error "ARSURF_FONT_FILE must name the .ttf to embed (set by engine/render/CMakeLists.txt)"
#endif

__asm__(".pushsection .rodata\n"
        ".balign 16\n"
        ".global arsurf_embedded_font_begin\n"
        ".type arsurf_embedded_font_begin, @object\n"
        "arsurf_embedded_font_begin:\n"
        ".incbin \"" ARSURF_FONT_FILE "\"\n"
        ".global arsurf_embedded_font_end\n"
        ".type arsurf_embedded_font_end, @object\n"
        "arsurf_embedded_font_end:\n"
        ".byte 0\n"
        ".popsection\n");

extern "C" const unsigned char arsurf_embedded_font_begin[];
extern "C" const unsigned char arsurf_embedded_font_end[];

namespace arsurf::render::detail {

const unsigned char* embeddedFontData() { return arsurf_embedded_font_begin; }
std::size_t embeddedFontSize() { return static_cast<std::size_t>(arsurf_embedded_font_end - arsurf_embedded_font_begin); }

}  // namespace arsurf::render::detail

#include "arsurf/render/ui_font.h"

namespace arsurf::render {
std::span<const unsigned char> uiFontTtf() { return {detail::embeddedFontData(), detail::embeddedFontSize()}; }
}  // namespace arsurf::render
