// PlyHeader: a PLY file's header, parsed and checked by us before PCL's reader sees the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "arsurf/core/result.h"

namespace arsurf::io::detail {

struct PlyProperty {
  std::string name;
  std::string type;         // scalar type, or the item type of a list ("float", "uchar", "float32", ...)
  std::uint32_t bytes = 0;  // bytes of the scalar, or of one list item
  bool isList = false;
  std::uint32_t countBytes = 0;  // lists: bytes of the item count
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  // Bytes of one item in a binary body when it has no list, else the least it can take (each list empty).
  std::uint64_t minItemBytes() const;
  bool hasList() const;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t vertexElement = 0;  // index into elements
  std::uint64_t dataOffset = 0;   // byte offset of the body (just after "end_header\n")
};

// Parses and checks the header: "ply", a known format 1.0, known property types, an `element vertex N` with scalar
// float x, y, z properties, and "end_header". A vertex count of 0 is an error ("no points").
core::Result<PlyHeader> readPlyHeader(const std::filesystem::path& path);

// Checks that the body can hold the vertices: binary bodies need at least the bytes of every element up to and
// including the vertices (exact when none has list properties), ascii bodies that many lines, with numbers for
// x, y, z (±Inf coordinates are reported here, naming the vertex).
core::Status checkPlyBody(const std::filesystem::path& path, const PlyHeader& header);

}  // namespace arsurf::io::detail
