// PlyHeader: a PLY file's header, parsed and checked by us before PCL's reader sees the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arsurf/core/result.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::io::detail {

struct PlyProperty {
  std::string name;
  std::string type;         // scalar type, or the item type of a list ("float", "uchar", "float32", ...)
  std::uint32_t bytes = 0;  // bytes of the scalar, or of one list item
  bool isList = false;
  std::uint32_t countBytes = 0;  // lists: bytes of the item count
  std::string countType;         // lists: the count's type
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
  std::size_t vertexElement = 0;         // index into elements
  std::optional<std::size_t> rangeGrid;  // index of the range_grid element, when there is one
  std::uint64_t dataOffset = 0;          // byte offset of the body (just after "end_header\n")
  // The cloud PCL's reader makes, as it takes the header line by line: `element vertex N` makes it N x 1 unless
  // obj_info num_cols and num_rows came first, each of which sets its side whenever it comes.
  std::uint64_t width = 0, height = 0;
  std::uint64_t points() const { return width * height; }  // each side below 2^32
  // The image grid the points were measured on, from a comment "comment arsurf camera WIDTH HEIGHT fx fy cx cy"
  // (arsurf's PLY writer records an organized cloud's so; other readers skip comments). Unset when absent or when
  // its numbers do not parse (whole sides below 2^32, finite intrinsics); whether the points fit it is for
  // onImageGrid to check.
  std::optional<CameraGrid> camera;
};

// Parses and checks the header: "ply", a known format 1.0, known property types, an `element vertex N` with scalar
// float x, y, z properties, and "end_header"; the cloud PCL makes of it (width x height) as many points as the
// vertices or, with a range grid, its cells. A vertex count of 0 is an error ("no points"). Comments and obj_info
// lines may be of any length (kMaxCommentBytes in all); the other lines take at most kMaxHeaderBytes.
core::Result<PlyHeader> readPlyHeader(const std::filesystem::path& path);

// Checks that the body can hold every element the header declares before anything is sized by it: binary bodies
// need at least the bytes of all elements (exact when none has list properties), ascii bodies 2 bytes a value (a
// digit and a separator), then a line for each item up to the vertices, with numbers for x, y, z (±Inf coordinates
// are reported here, naming the vertex). Sizes are overflow-checked; the cloud is at most core::limits::kMaxPoints.
core::Status checkPlyBody(const std::filesystem::path& path, const PlyHeader& header);

// The bytes PCL's reader allocates for a file checkPlyBody accepted: its point data (a property takes its size or
// 4 bytes, the larger, as PCL stores it: colour and intensity become floats), and with a range grid the grid (a
// vector and its index a cell) and a second copy of the data.
std::uint64_t pclPlyBytes(const PlyHeader& header);

}  // namespace arsurf::io::detail
