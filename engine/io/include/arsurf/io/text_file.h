// Reading a small text file whole (settings, lists of recent files) the way every reader here reads: a FIFO, a
// device or a folder in its place is refused at once, never waited on, and its size is bounded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "arsurf/core/result.h"

namespace arsurf::io {

// The whole of the regular file at `path`, at most `maxBytes` (a larger one is an error naming it).
core::Result<std::string> readTextFile(const std::filesystem::path& path, std::uint64_t maxBytes);

}  // namespace arsurf::io
