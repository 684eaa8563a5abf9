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
  std::uint64_t dataOffset = 0;   // byte offset of the body (just after the DATA line)
  std::uint64_t headerLines = 0;  // lines up to and including the DATA line (for line numbers in the body)
  // What PCL's header reader holds for the lines it reads on after DATA (it stops at the first that is not a
  // comment, an empty line or a keyword): the largest, about 3 bytes a byte of the line and 64 a word.
  std::uint64_t bodyLineBytes = 0;

  std::uint64_t pointBytes() const;               // bytes per point in the binary layouts
  std::uint64_t valuesPerPoint() const;           // numbers per line in the ascii layout
  int fieldIndex(const std::string& name) const;  // -1 when absent
};

// Parses the header of the PCD file at `path` and checks it for consistency (see pcd_header.cpp for the list).
// A header with POINTS 0 is an error ("no points"). Errors name the file and the header line. Comments may be of
// any length (kMaxCommentBytes in all); the other lines take at most kMaxHeaderBytes.
core::Result<PcdHeader> readPcdHeader(const std::filesystem::path& path);

// Checks that the body behind `header` is really there before anything is sized by the header: binary needs
// POINTS * point bytes, binary_compressed its two sizes, the compressed block, an uncompressed size that matches
// the header and that the block can expand to (kLzfMaxExpansion), ascii at least 2 bytes a value, then POINTS
// lines of numbers PCL can read (PCL silently zero-fills or skips what it cannot). Every size is overflow-checked;
// POINTS is at most core::limits::kMaxPoints. Finds ±Inf coordinates in ascii bodies.
core::Status checkPcdBody(const std::filesystem::path& path, const PcdHeader& header);

// The bytes PCL's reader allocates for a file whose header checkPcdBody accepted: the data, a second buffer of its
// size to decompress binary_compressed data into, the lines its header reader holds (bodyLineBytes), and the
// address space of the binary body it maps.
std::uint64_t pclPcdBytes(const PcdHeader& header);

// An LZF block expands at most 88-fold: of PCL's LZF format's two operations, a literal run takes 1 + n bytes
// for n (n <= 32), a back-reference 2 bytes for 3..8 or 3 bytes for 9..264 (length 7 + an extra byte up to 255,
// plus 2): 264 / 3 = 88 bytes out for a byte in, the most of any. A header saying more is a lie.
inline constexpr std::uint64_t kLzfMaxExpansion = 88;

}  // namespace arsurf::io::detail
