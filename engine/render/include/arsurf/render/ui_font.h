// The TrueType font the renderer's legends use (DejaVu Sans, embedded at build time), for the viewer's panels too.
#pragma once

#include <span>

namespace arsurf::render {

// Static storage for the life of the program; never free it (ImGui: FontDataOwnedByAtlas = false).
std::span<const unsigned char> uiFontTtf();

}  // namespace arsurf::render
