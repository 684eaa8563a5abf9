// Fuzz-target helper: the readers take paths, so each input is written to a file of this process first.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace arsurf::fuzz {

// Writes `data` to a file with extension `ext` in the temporary folder, one per process and extension, and
// returns its path. The file is rewritten for every input.
inline std::filesystem::path inputFile(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("arsurf-fuzz-" + std::to_string(getpid()) + ext);
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace arsurf::fuzz
