// PLY header parsing and body checks, run before PCL's reader, which trusts the header's counts.
#include "ply_header.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include "arsurf/core/limits.h"
#include "arsurf/core/parse.h"
#include "file_access.h"
#include "header_text.h"

namespace arsurf::io::detail {

namespace {

// Bytes of a PLY scalar type (both the 1.0 names and the sized aliases), 0 when unknown.
std::uint32_t typeBytes(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

bool isSignedType(std::string_view t) {
  return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
}

bool isFloatType(std::string_view t) {
  return t == "float" || t == "float32" || t == "double" || t == "float64";
}

// "comment arsurf camera WIDTH HEIGHT fx fy cx cy": the grid when the sides are whole numbers below 2^32 and the
// intrinsics finite numbers, else nothing.
std::optional<CameraGrid> parseCamera(const std::vector<std::string_view>& tok) {
  const auto width = parseUnsigned(tok[3]), height = parseUnsigned(tok[4]);
  if (!width || !height || *width > std::numeric_limits<std::uint32_t>::max() ||
      *height > std::numeric_limits<std::uint32_t>::max())
    return std::nullopt;
  double k[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const auto v = parseDouble(tok[5 + i]);
    if (!v || !std::isfinite(*v)) return std::nullopt;
    k[i] = *v;
  }
  return CameraGrid{static_cast<std::uint32_t>(*width), static_cast<std::uint32_t>(*height),
                    core::Intrinsics{k[0], k[1], k[2], k[3]}};
}

}  // namespace

std::uint64_t PlyElement::minItemBytes() const {
  std::uint64_t n = 0;
  for (const auto& p : properties) n += p.isList ? p.countBytes : p.bytes;
  return n;
}

bool PlyElement::hasList() const {
  for (const auto& p : properties)
    if (p.isList) return true;
  return false;
}

core::Result<PlyHeader> readPlyHeader(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  if (size.value() == 0) return core::makeError(name + ": the file is empty (no PLY header)");
  auto reader = LineReader::open(path);
  if (!reader) return reader.error();
  LineReader& in = reader.value();

  PlyHeader h;
  bool seenFormat = false, seenEnd = false, seenObjInfoSize = false;
  std::uint64_t headerBytes = 0, commentBytes = 0;
  while (!seenEnd) {
    auto more = in.next(kMaxHeaderBytes);
    if (!more) return more.error();
    if (!more.value()) break;
    const std::string where = lineWhere(name, in);
    auto tok = splitTokens(in.line());

    if (in.number() == 1) {
      if (tok.size() != 1 || tok[0] != "ply") return core::makeError(name + ": not a PLY file (no 'ply' first line)");
      continue;
    }
    if (!tok.empty() && (tok[0] == "comment" || tok[0] == "obj_info")) {
      // Skipped whole, as PCL's parser reads them, and counted apart from the header's own lines. Of a cut line
      // only the words before the cut are whole.
      if (in.cut() && tok.size() > 1) tok.pop_back();
      // PCL splits an obj_info line at blanks and asserts (aborts) unless its first word is obj_info: one indented
      // by a blank starts with an empty word (found by fuzzing).
      if (tok[0] == "obj_info" && in.line().rfind("obj_info", 0) != 0)
        return core::makeError(where +
                               "an obj_info line that does not start at the line's first byte (PCL's reader "
                               "aborts on it)");
      if (!in.cut() && tok.size() == 9 && tok[0] == "comment" && tok[1] == "arsurf" && tok[2] == "camera")
        h.camera = parseCamera(tok);
      if (tok[0] == "obj_info" && tok.size() >= 3 && (tok[1] == "num_cols" || tok[1] == "num_rows")) {
        // PCL sets the cloud's side to atoi of it, an int.
        const auto n = parseUnsigned(tok[2]);
        if (!n || *n > std::uint64_t{std::numeric_limits<int>::max()})
          return core::makeError(where + "obj_info " + std::string(tok[1]) + " " + core::quoted(tok[2]) +
                                 " is not a whole number from 0 to 2^31 - 1");
        (tok[1] == "num_cols" ? h.width : h.height) = *n;
        seenObjInfoSize = true;
      }
      if (auto s = skipComment(in, commentBytes, where); !s) return s.error();
      continue;
    }
    if (auto s = countHeaderLine(in, headerBytes, where); !s) return s.error();
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "format") {
      if (seenFormat) return core::makeError(where + "a second 'format' line");
      seenFormat = true;
      if (tok.size() != 3 || tok[2] != "1.0")
        return core::makeError(where + "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (tok[1] == "ascii")
        h.format = PlyFormat::Ascii;
      else if (tok[1] == "binary_little_endian")
        h.format = PlyFormat::BinaryLittleEndian;
      else if (tok[1] == "binary_big_endian")
        h.format = PlyFormat::BinaryBigEndian;
      else
        return core::makeError(where + "unknown format " + core::quoted(tok[1]));
    } else if (key == "element") {
      if (tok.size() != 3) return core::makeError(where + "expected 'element <name> <count>'");
      PlyElement e;
      e.name = std::string(tok[1]);
      const auto count = parseUnsigned(tok[2]);
      if (!count)
        return core::makeError(where + "element count " + core::quoted(tok[2]) + " is not a whole number >= 0");
      e.count = *count;
      // PCL's reader starts its cloud anew at each vertex element and appends each range_grid's cells to one grid:
      // a second of either is refused rather than guessed at.
      for (const auto& seen : h.elements)
        if (seen.name == e.name && (e.name == "vertex" || e.name == "range_grid"))
          return core::makeError(where + "a second element " + core::quoted(e.name));
      if (e.name == "vertex" && (h.width == 0 || h.height == 0)) {  // as PCL's elementDefinitionCallback does
        h.width = e.count;
        h.height = 1;
      }
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) return core::makeError(where + "a property before any element");
      PlyProperty prop;
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() != 5) return core::makeError(where + "expected 'property list <count type> <item type> <name>'");
        prop.isList = true;
        prop.countBytes = typeBytes(tok[2]);
        prop.countType = std::string(tok[2]);
        prop.type = std::string(tok[3]);
        prop.bytes = typeBytes(tok[3]);
        prop.name = std::string(tok[4]);
        if (prop.countBytes == 0 || isFloatType(tok[2]))
          return core::makeError(where + "list count type " + core::quoted(tok[2]) + " is not an integer type");
      } else {
        if (tok.size() != 3) return core::makeError(where + "expected 'property <type> <name>'");
        prop.type = std::string(tok[1]);
        prop.bytes = typeBytes(tok[1]);
        prop.name = std::string(tok[2]);
      }
      if (prop.bytes == 0) return core::makeError(where + "unknown property type " + core::quoted(prop.type));
      h.elements.back().properties.push_back(std::move(prop));
    } else if (key == "end_header") {
      seenEnd = true;
      h.dataOffset = in.end();
    } else {
      return core::makeError(where + "unknown header keyword " + core::quoted(key));
    }
  }
  if (!seenFormat) return core::makeError(name + ": the PLY header has no 'format' line");
  if (!seenEnd) return core::makeError(name + ": the PLY header has no 'end_header' line");

  // An element without properties takes no bytes, so no file size can bound its count, and PCL's parser loops
  // over every item of it (found by fuzzing: 'element v 0000020000000000000' with no property line hung it).
  for (const auto& e : h.elements)
    if (e.count > 0 && e.properties.empty())
      return core::makeError(name + ": element " + core::quoted(e.name) + " has " + std::to_string(e.count) +
                             " items but no properties");

  bool found = false;
  for (std::size_t i = 0; i < h.elements.size(); ++i) {
    if (h.elements[i].name == "vertex" && !found) {
      h.vertexElement = i;
      found = true;
    }
    if (h.elements[i].name == "range_grid") h.rangeGrid = i;
  }
  if (!found) return core::makeError(name + ": the PLY header has no 'element vertex'");
  const PlyElement& v = h.elements[h.vertexElement];
  for (const char* axis : {"x", "y", "z"}) {
    const PlyProperty* p = nullptr;
    for (const auto& q : v.properties)
      if (q.name == axis) p = &q;
    if (!p) return core::makeError(name + ": element vertex has no property '" + axis + "' (x, y, z are needed)");
    if (p->isList || !isFloatType(p->type))
      return core::makeError(name + ": vertex property '" + p->name + "' is " + core::quoted(p->type) +
                             ", expected float or double");
  }
  // PCL sizes a vertex list property by the first vertex's list and asserts (aborts) when a later one is longer
  // (found by fuzzing); a list per point is nothing arsurf reads, so such a file is refused rather than trusted.
  for (const auto& q : v.properties)
    if (q.isList)
      return core::makeError(name + ": element vertex has a list property " + core::quoted(q.name) +
                             " (a list per point is not read: PCL's reader needs every list as long as the first)");
  if (v.count == 0) return core::makeError(name + ": no points (element vertex 0)");
  // PCL keeps the cloud's sides in 32 bits.
  if (v.count > std::numeric_limits<std::uint32_t>::max())
    return core::makeError(name + ": element vertex " + std::to_string(v.count) + " is too large (at most 2^32 - 1)");

  // PCL makes a width x height cloud of the vertices (or of the range_grid cells, when there is one), filling any
  // shortfall with zero points and dropping any excess: the two must agree.
  const bool grid = h.rangeGrid && h.elements[*h.rangeGrid].count > 0;
  const std::uint64_t cells = grid ? h.elements[*h.rangeGrid].count : v.count;
  const char* what = grid ? "element range_grid" : "element vertex";
  if (h.points() != cells) {
    if (seenObjInfoSize)
      return core::makeError(name + ": obj_info num_cols " + std::to_string(h.width) + " x num_rows " +
                             std::to_string(h.height) + " is " + std::to_string(h.points()) + " but " + what + " is " +
                             std::to_string(cells));
    return core::makeError(name + ": element range_grid has " + std::to_string(cells) + " cells but element vertex " +
                           std::to_string(v.count) + " (a range grid needs obj_info num_cols and num_rows)");
  }
  // Each vertex is a cell's: more vertices than cells would be written past PCL's data (an assert there).
  if (grid && v.count > cells)
    return core::makeError(name + ": element vertex " + std::to_string(v.count) + " is more than the " +
                           std::to_string(cells) + " cells of element range_grid");
  return h;
}

namespace {

// What the elements of `h` need of the body at least: bytes (binary, every list empty) or values (ascii, every
// list empty: its count alone), or nothing when that overflows 64 bits.
std::optional<std::uint64_t> leastBody(const PlyHeader& h) {
  std::optional<std::uint64_t> total = 0;
  for (const auto& e : h.elements) {
    const std::uint64_t unit = h.format == PlyFormat::Ascii ? e.properties.size() : e.minItemBytes();
    const auto bytes = core::checkedMul(e.count, unit);
    total = bytes ? core::checkedAdd(*total, *bytes) : std::nullopt;
    if (!total) return std::nullopt;
  }
  return total;
}

// The list properties PCL's reader takes as a range-grid cell's vertex indices.
bool isCellIndices(const PlyElement& e, const PlyProperty& p) {
  return e.name == "range_grid" && p.isList && (p.name == "vertex_indices" || p.name == "vertex_index");
}

// A binary body read forward in blocks: values of 1 to 8 bytes in the file's byte order, and runs skipped.
class BinaryBody {
 public:
  BinaryBody(UniqueFd fd, std::string name, std::uint64_t offset, bool bigEndian)
      : fd_(std::move(fd)), name_(std::move(name)), offset_(offset), bigEndian_(bigEndian) {}

  // The next value of `bytes` bytes as a number (`isFloat`: float or double; else an integer, `isSigned` or
  // not); an error at the end of the file.
  core::Result<double> value(std::uint32_t bytes, bool isFloat, bool isSigned) {
    unsigned char b[8] = {};
    for (std::uint32_t i = 0; i < bytes; ++i) {
      if (at_ == size_) {
        if (auto s = fill(); !s) return s.error();
      }
      b[bigEndian_ ? bytes - 1 - i : i] = static_cast<unsigned char>(block_[at_++]);
      ++offset_;
    }
    if (isFloat && bytes == 4) {
      float f;
      std::memcpy(&f, b, 4);
      return double(f);
    }
    if (isFloat) {
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    std::uint64_t u = 0;
    for (std::uint32_t i = 0; i < bytes; ++i) u |= std::uint64_t{b[i]} << (8 * i);
    if (isSigned && bytes < 8 && (u >> (8 * bytes - 1)) != 0)
      return double(std::int64_t(u) - (std::int64_t{1} << (8 * bytes)));
    return isSigned ? double(std::int64_t(u)) : double(u);
  }

  void skip(std::uint64_t bytes) {
    offset_ += bytes;
    if (offset_ < blockStart_ + size_)
      at_ = static_cast<std::size_t>(offset_ - blockStart_);
    else
      at_ = size_ = 0;  // past the block: the next value reads a block from there
  }

 private:
  static constexpr std::size_t kBlock = 1u << 16;

  core::Status fill() {
    if (block_.empty()) block_.resize(kBlock);
    auto n = readSome(fd_.get(), name_, offset_, block_.data(), kBlock);
    if (!n) return n.error();
    if (n.value() == 0)
      return core::makeError(name_ + ": the file ends inside its data (at byte " + std::to_string(offset_) + ")");
    blockStart_ = offset_;
    size_ = n.value();
    at_ = 0;
    return {};
  }

  UniqueFd fd_;
  std::string name_;
  std::uint64_t offset_ = 0, blockStart_ = 0;
  bool bigEndian_ = false;
  std::string block_;
  std::size_t size_ = 0, at_ = 0;
};

// PCL's reader copies each range-grid cell's point from the vertex its first index names, multiplying the index by
// the point's size in 32 bits with no check below 0: an index of -1 wraps the bound and reads 4 GiB before the data
// (found by fuzzing). So every index of a cell must name a vertex: a whole number from 0 to the vertex count - 1.
// The body is walked up to and through the range grid (lists of other elements skipped by their counts).
core::Status checkRangeGridIndices(const std::filesystem::path& path, const PlyHeader& h) {
  const std::string name = displayName(path);
  const std::uint64_t vertices = h.elements[h.vertexElement].count;
  const std::size_t grid = *h.rangeGrid;
  auto badIndex = [&](std::uint64_t cell, double index) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, index).ptr;  // shortest exact: -1, 4294967295, 0.5
    return core::makeError(name + ": range_grid cell " + std::to_string(cell) + " names vertex " +
                           std::string(text, end) + ", but the vertices are 0 to " + std::to_string(vertices - 1) +
                           " (PCL's reader would read outside its data)");
  };
  auto isVertex = [&](double index) {
    return index >= 0 && index < double(vertices) && index == std::floor(index);
  };

  if (h.format == PlyFormat::Ascii) {
    auto reader = LineReader::open(path, h.dataOffset);
    if (!reader) return reader.error();
    LineReader& in = reader.value();
    std::uint64_t skip = 0;
    for (std::size_t i = 0; i < grid; ++i) skip += h.elements[i].count;  // bounded by the body (checkPlyBody)
    const PlyElement& e = h.elements[grid];
    std::uint64_t item = 0, cell = 0;
    while (cell < e.count) {
      auto more = in.next(item < skip ? kMaxHeaderBytes : maxDataLineBytes(e.properties.size() + 256));
      if (!more) return more.error();
      if (!more.value()) break;
      const auto tok = splitTokens(in.line());
      if (tok.empty()) continue;
      if (item++ < skip) continue;
      const std::string where = name + ": range_grid cell " + std::to_string(cell) + ": ";
      if (auto s = checkDataLine(in, e.properties.size() + 256, where); !s) return s;
      std::size_t t = 0;
      for (const auto& p : e.properties) {
        if (t >= tok.size()) return core::makeError(where + "the line ends before property " + core::quoted(p.name));
        if (!p.isList) {
          ++t;
          continue;
        }
        const auto n = parseUnsigned(tok[t++]);
        if (!n || *n > tok.size() - t)
          return core::makeError(where + "list " + core::quoted(p.name) + " has a count " + core::quoted(tok[t - 1]) +
                                 " that is not the number of values after it");
        for (std::uint64_t k = 0; k < *n; ++k, ++t) {
          if (!isCellIndices(e, p)) continue;
          const auto v = parseDouble(tok[t]);
          if (!v || !isVertex(*v)) return badIndex(cell, v.value_or(-1.0));
        }
      }
      ++cell;
    }
    if (cell < e.count)
      return core::makeError(name + ": header says element range_grid " + std::to_string(e.count) +
                             " but the file holds only " + std::to_string(cell) + " range_grid lines");
    return {};
  }

  auto fd = openRegularFile(path);
  if (!fd) return fd.error();
  BinaryBody body(std::move(fd.value()), name, h.dataOffset, h.format == PlyFormat::BinaryBigEndian);
  for (std::size_t i = 0; i <= grid; ++i) {
    const PlyElement& e = h.elements[i];
    if (!e.hasList()) {
      body.skip(e.count * e.minItemBytes());  // bounded by the body (checkPlyBody)
      continue;
    }
    for (std::uint64_t item = 0; item < e.count; ++item)
      for (const auto& p : e.properties) {
        if (!p.isList) {
          body.skip(p.bytes);
          continue;
        }
        const auto n = body.value(p.countBytes, false, isSignedType(p.countType));
        if (!n) return n.error();
        if (n.value() < 0)
          return core::makeError(name + ": element " + core::quoted(e.name) + " item " + std::to_string(item) +
                                 ": list " + core::quoted(p.name) + " has a negative count");
        const auto count = static_cast<std::uint64_t>(n.value());
        if (!isCellIndices(e, p)) {
          body.skip(count * p.bytes);  // a count below 2^32 times at most 8 bytes
          continue;
        }
        for (std::uint64_t k = 0; k < count; ++k) {
          const auto v = body.value(p.bytes, isFloatType(p.type), isSignedType(p.type));
          if (!v) return v.error();
          if (!isVertex(v.value())) return badIndex(item, v.value());
        }
      }
  }
  return {};
}

std::string elementsOf(const PlyHeader& h) {
  std::string out;
  for (const auto& e : h.elements)
    out +=
        (out.empty() ? "" : ", ") + std::string("element ") + core::quoted(e.name, 32) + " " + std::to_string(e.count);
  return out;
}

}  // namespace

core::Status checkPlyBody(const std::filesystem::path& path, const PlyHeader& h) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  const std::uint64_t available = size.value() >= h.dataOffset ? size.value() - h.dataOffset : 0;
  const PlyElement& vertex = h.elements[h.vertexElement];

  // Every element, the ones after the vertices too (PCL's reader sizes a range grid by its count): the least the
  // body must hold, before any count is trusted.
  const auto least = leastBody(h);
  if (h.format != PlyFormat::Ascii) {
    bool exact = true;
    for (const auto& e : h.elements) exact = exact && !e.hasList();
    if (!least || available < *least)
      return core::makeError(name + ": header says " + elementsOf(h) + " but the file holds only " +
                             std::to_string(available) + " bytes of data (needs " + (exact ? "" : "at least ") +
                             (least ? std::to_string(*least) : std::string("more than 2^64")) + ")");
    // The same few bytes more for every vertex than the header names: a writer that wrote a field the header does
    // not declare, so every vertex after the first would be read from the wrong bytes (PCL's reader would read it
    // so, and its camera element from the vertices' data). PCL's pcl_pcd2ply writes so for a PCD whose rgb field is
    // an unsigned integer (the PLY's red, green, blue and a fourth byte).
    const std::uint64_t surplus = available - *least;
    if (exact && vertex.count > 0 && surplus > 0 && surplus % vertex.count == 0 && surplus / vertex.count <= 8)
      return core::makeError(name + ": the file holds " + std::to_string(surplus / vertex.count) +
                             " byte(s) per vertex more than its header declares (" + std::to_string(*least) +
                             " bytes of data, found " + std::to_string(available) +
                             "): its writer wrote a field the header does not name, so its points cannot be read "
                             "(pcl_pcd2ply does this for a PCD whose rgb is an unsigned integer; open the PCD)");
  } else if (!least || *least > available / 2 + 1) {
    // A value takes at least 2 bytes, a digit and a separator (the file's last value may end it without one).
    return core::makeError(name + ": header says " + elementsOf(h) + ", " +
                           (least ? std::to_string(*least) : std::string("more than 2^64")) + " values, but " +
                           std::to_string(available) + " bytes of ascii data hold at most " +
                           std::to_string(available / 2 + 1) + " (a value takes 2 bytes at least)");
  }
  if (h.points() > core::limits::kMaxPoints)
    return core::makeError(name + ": " + (h.rangeGrid ? "element range_grid " : "element vertex ") +
                           std::to_string(h.points()) + " is more than the " +
                           std::to_string(core::limits::kMaxPoints) + " points arsurf reads from one cloud");
  if (h.rangeGrid && h.elements[*h.rangeGrid].count > 0)
    if (auto s = checkRangeGridIndices(path, h); !s) return s;
  if (h.format != PlyFormat::Ascii) return {};

  // ASCII: one line per element item. Lines of elements before the vertices are skipped.
  auto reader = LineReader::open(path, h.dataOffset);
  if (!reader) return reader.error();
  LineReader& in = reader.value();
  std::uint64_t skip = 0;
  for (std::size_t i = 0; i < h.vertexElement; ++i) skip += h.elements[i].count;  // bounded by the body above
  std::size_t xi = 0, yi = 0, zi = 0;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    if (vertex.properties[i].name == "x") xi = i;
    if (vertex.properties[i].name == "y") yi = i;
    if (vertex.properties[i].name == "z") zi = i;
  }

  std::uint64_t item = 0, done = 0;
  while (done < vertex.count) {
    // The items before the vertices are only counted: their first 1 MiB tell whether a line is blank.
    auto more = in.next(item < skip ? kMaxHeaderBytes : maxDataLineBytes(vertex.properties.size()));
    if (!more) return more.error();
    if (!more.value()) break;
    const auto tok = splitTokens(in.line());
    if (tok.empty()) continue;
    if (item++ < skip) continue;
    const std::string where = name + ": vertex " + std::to_string(done);
    if (auto s = checkDataLine(in, vertex.properties.size(), where + ": "); !s) return s;
    if (tok.size() != vertex.properties.size())
      return core::makeError(where + " has " + std::to_string(tok.size()) + " values but the header lists " +
                             std::to_string(vertex.properties.size()) + " properties");
    for (std::size_t c : {xi, yi, zi}) {
      const auto value = parseDouble(tok[c]);
      if (!value)
        return core::makeError(where + ": " + vertex.properties[c].name + " " + core::quoted(tok[c]) +
                               " is not a number");
      if (std::isinf(*value))
        return core::makeError(where + ": coordinate " + vertex.properties[c].name + " = " + core::quoted(tok[c]) +
                               " is not finite");
    }
    ++done;
  }
  if (done < vertex.count)
    return core::makeError(name + ": header says element vertex " + std::to_string(vertex.count) +
                           " but the file holds only " + std::to_string(done) + " vertex lines");
  return {};
}

std::uint64_t pclPlyBytes(const PlyHeader& h) {
  std::uint64_t step = 0;
  for (const auto& p : h.elements[h.vertexElement].properties) step += std::max<std::uint64_t>(p.bytes, 4);
  // All below 2^64: the cloud is at most kMaxPoints and every count was bounded by the body (checkPlyBody).
  std::uint64_t bytes = step * h.points();
  // A cell of PCL's range grid is a std::vector (24 bytes) and a heap block for its index (32 bytes with malloc's
  // overhead; PCL's writer gives a cell one index or none); the data is then copied cell by cell.
  if (h.rangeGrid) bytes += (24 + 32 + step) * h.elements[*h.rangeGrid].count;
  return bytes;
}

}  // namespace arsurf::io::detail
