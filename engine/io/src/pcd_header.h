// PcdHeader: a PCD file's header, parsed and checked by us before PCL's reader sees the file.
#pragma once

#include <array>
#include <optional>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "arsurf/core/result.h"

namespace arsurf::io::detail {

struct PcdField {
  std::string name;
  std::uint32_t size = 4;   // bytes per element: 1, 2, 4 or 8
  char type = 'F';          // 'I' signed, 'U' unsigned, 'F' floating point
  std::uint32_t count = 1;  // elements per point
};

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 0, points = 0;
  std::array<double, 7> viewpoint{0, 0, 0, 1, 0, 0, 0};  // tx ty tz qw qx qy qz
  // Gravity's "up" in the cloud's frame, from a comment line "# arsurf up X Y Z" (arsurf's recordings keep a
  // source's known up so; PCL and other readers skip comments). Unset when absent or not a unit vector.
  std::optional<std::array<float, 3>> up;
  PcdEncoding encoding = PcdEncoding::Ascii;
  std::uint64_t dataOffset = 0;  // byte offset of the body (just after the DATA line)

  std::uint64_t pointBytes() const;               // bytes per point in the binary layouts
  std::uint64_t valuesPerPoint() const;           // numbers per line in the ascii layout
  int fieldIndex(const std::string& name) const;  // -1 when absent
};

// Parses the header of the PCD file at `path` and checks it for consistency (see pcd_header.cpp for the list).
// A header with POINTS 0 is an error ("no points"). Errors name the file and the header line.
core::Result<PcdHeader> readPcdHeader(const std::filesystem::path& path);

// Checks that the body behind `header` is really there: binary needs POINTS * point bytes, binary_compressed needs
// its two sizes, the compressed block and an uncompressed size that matches the header, ascii needs POINTS lines
// of numbers PCL can read (PCL silently zero-fills or skips what it cannot). Finds ±Inf coordinates in ascii bodies.
core::Status checkPcdBody(const std::filesystem::path& path, const PcdHeader& header);

}  // namespace arsurf::io::detail
