// Small file helpers shared by the readers: "is this a readable regular file", whole-file reads, extensions.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "arsurf/core/result.h"

namespace arsurf::io::detail {

// The path as messages show it (the caller's spelling, so the user recognises it).
std::string displayName(const std::filesystem::path& path);

// Ok when `path` is an existing regular file that can be opened for reading; else an error naming it and saying
// which of those it is not ("no such file", "is a directory", "cannot be opened: Permission denied").
core::Status checkReadableFile(const std::filesystem::path& path);

// The file's size in bytes, or an error naming the file.
core::Result<std::uint64_t> fileSize(const std::filesystem::path& path);

// Reads `count` bytes from `offset` (fewer when the file ends first), or an error naming the file.
core::Result<std::string> readBytes(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t count);

// The extension in lower case with its dot (".pcd"), "" when there is none.
std::string lowerExtension(const std::filesystem::path& path);

}  // namespace arsurf::io::detail
