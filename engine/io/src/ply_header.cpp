// PLY header parsing and body checks, run before PCL's reader, which trusts the header's counts.
#include "ply_header.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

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

bool isFloatType(std::string_view t) {
  return t == "float" || t == "float32" || t == "double" || t == "float64";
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
  auto bytes = readBytes(path, 0, std::min(size.value(), kMaxHeaderBytes));
  if (!bytes) return bytes.error();
  const std::string& text = bytes.value();

  PlyHeader h;
  bool seenFormat = false, seenEnd = false;
  std::optional<std::uint64_t> numCols, numRows;  // PCL's organized-cloud size, from obj_info lines
  std::size_t pos = 0;
  int lineNo = 0;
  while (pos < text.size() && !seenEnd) {
    std::size_t end = text.find('\n', pos);
    const bool lastLine = end == std::string::npos;
    if (lastLine) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    pos = lastLine ? end : end + 1;
    ++lineNo;
    const std::string where = name + ": line " + std::to_string(lineNo) + ": ";
    const auto tok = splitTokens(line);

    if (lineNo == 1) {
      if (tok.size() != 1 || tok[0] != "ply") return core::makeError(name + ": not a PLY file (no 'ply' first line)");
      continue;
    }
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "comment") continue;
    if (key == "obj_info") {
      if (tok.size() >= 3 && (tok[1] == "num_cols" || tok[1] == "num_rows")) {
        std::uint64_t n = 0;
        const auto [p, ec] = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), n);
        if (ec != std::errc() || p != tok[2].data() + tok[2].size())
          return core::makeError(where + "obj_info " + std::string(tok[1]) + " '" + std::string(tok[2]) +
                                 "' is not a whole number");
        (tok[1] == "num_cols" ? numCols : numRows) = n;
      }
      continue;
    }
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
        return core::makeError(where + "unknown format '" + std::string(tok[1]) + "'");
    } else if (key == "element") {
      if (tok.size() != 3) return core::makeError(where + "expected 'element <name> <count>'");
      PlyElement e;
      e.name = std::string(tok[1]);
      const auto [p, ec] = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), e.count);
      if (ec != std::errc() || p != tok[2].data() + tok[2].size())
        return core::makeError(where + "element count '" + std::string(tok[2]) + "' is not a whole number >= 0");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) return core::makeError(where + "a property before any element");
      PlyProperty prop;
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() != 5) return core::makeError(where + "expected 'property list <count type> <item type> <name>'");
        prop.isList = true;
        prop.countBytes = typeBytes(tok[2]);
        prop.type = std::string(tok[3]);
        prop.bytes = typeBytes(tok[3]);
        prop.name = std::string(tok[4]);
        if (prop.countBytes == 0 || isFloatType(tok[2]))
          return core::makeError(where + "list count type '" + std::string(tok[2]) + "' is not an integer type");
      } else {
        if (tok.size() != 3) return core::makeError(where + "expected 'property <type> <name>'");
        prop.type = std::string(tok[1]);
        prop.bytes = typeBytes(tok[1]);
        prop.name = std::string(tok[2]);
      }
      if (prop.bytes == 0) return core::makeError(where + "unknown property type '" + prop.type + "'");
      h.elements.back().properties.push_back(std::move(prop));
    } else if (key == "end_header") {
      seenEnd = true;
      h.dataOffset = pos;
    } else {
      return core::makeError(where + "unknown header keyword '" + std::string(key) + "'");
    }
  }
  if (!seenFormat) return core::makeError(name + ": the PLY header has no 'format' line");
  if (!seenEnd) return core::makeError(name + ": the PLY header has no 'end_header' line");

  // An element without properties takes no bytes, so no file size can bound its count, and PCL's parser loops
  // over every item of it (found by fuzzing: 'element v 0000020000000000000' with no property line hung it).
  for (const auto& e : h.elements)
    if (e.count > 0 && e.properties.empty())
      return core::makeError(name + ": element '" + e.name + "' has " + std::to_string(e.count) +
                             " items but no properties");

  bool found = false;
  for (std::size_t i = 0; i < h.elements.size(); ++i)
    if (h.elements[i].name == "vertex") {
      h.vertexElement = i;
      found = true;
      break;
    }
  if (!found) return core::makeError(name + ": the PLY header has no 'element vertex'");
  const PlyElement& v = h.elements[h.vertexElement];
  for (const char* axis : {"x", "y", "z"}) {
    const PlyProperty* p = nullptr;
    for (const auto& q : v.properties)
      if (q.name == axis) p = &q;
    if (!p) return core::makeError(name + ": element vertex has no property '" + axis + "' (x, y, z are needed)");
    if (p->isList || !isFloatType(p->type))
      return core::makeError(name + ": vertex property '" + p->name + "' is '" + p->type +
                             "', expected float or double");
  }
  // PCL sizes a vertex list property by the first vertex's list and asserts (aborts) when a later one is longer
  // (found by fuzzing); a list per point is nothing arsurf reads, so such a file is refused rather than trusted.
  for (const auto& q : v.properties)
    if (q.isList)
      return core::makeError(name + ": element vertex has a list property '" + q.name +
                             "' (a list per point is not read: PCL's reader needs every list as long as the first)");
  if (v.count == 0) return core::makeError(name + ": no points (element vertex 0)");
  // PCL makes a num_cols x num_rows cloud of the vertices (or of the range_grid cells, when there is one), filling
  // any shortfall with zero points: the two must agree.
  if (numCols && numRows && *numCols != 0 && *numRows != 0) {
    std::uint64_t cells = v.count;
    const char* what = "element vertex";
    for (const auto& e : h.elements)
      if (e.name == "range_grid") {
        cells = e.count;
        what = "element range_grid";
      }
    if (*numCols * *numRows != cells)
      return core::makeError(name + ": obj_info num_cols " + std::to_string(*numCols) + " x num_rows " +
                             std::to_string(*numRows) + " is " + std::to_string(*numCols * *numRows) + " but " + what +
                             " is " + std::to_string(cells));
  }
  if (v.count > 0xFFFFFFFFull)
    return core::makeError(name + ": element vertex " + std::to_string(v.count) + " is too large (at most 2^32 - 1)");
  return h;
}

core::Status checkPlyBody(const std::filesystem::path& path, const PlyHeader& h) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  const std::uint64_t available = size.value() >= h.dataOffset ? size.value() - h.dataOffset : 0;
  const PlyElement& vertex = h.elements[h.vertexElement];

  if (h.format != PlyFormat::Ascii) {
    std::uint64_t needed = 0;
    bool exact = true;
    for (std::size_t i = 0; i <= h.vertexElement; ++i) {
      needed += h.elements[i].count * h.elements[i].minItemBytes();
      exact = exact && !h.elements[i].hasList();
    }
    if (available < needed)
      return core::makeError(name + ": header says element vertex " + std::to_string(vertex.count) +
                             " but the file holds only " + std::to_string(available) + " bytes of data (needs " +
                             (exact ? "" : "at least ") + std::to_string(needed) + ")");
    return {};
  }

  // ASCII: one line per element item. Lines of elements before the vertices are skipped.
  auto body = readBytes(path, h.dataOffset, available);
  if (!body) return body.error();
  const std::string& text = body.value();
  std::uint64_t skip = 0;
  for (std::size_t i = 0; i < h.vertexElement; ++i) skip += h.elements[i].count;
  std::size_t xi = 0, yi = 0, zi = 0;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    if (vertex.properties[i].name == "x") xi = i;
    if (vertex.properties[i].name == "y") yi = i;
    if (vertex.properties[i].name == "z") zi = i;
  }
  // Token columns are only known when no list precedes x, y, z on the line; the lists' lengths vary.
  bool columnsKnown = true;
  for (std::size_t i = 0; i <= std::max({xi, yi, zi}); ++i) columnsKnown = columnsKnown && !vertex.properties[i].isList;

  std::uint64_t item = 0, done = 0;
  std::size_t pos = 0;
  while (done < vertex.count && pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    const auto tok = splitTokens(line);
    if (tok.empty()) continue;
    if (item++ < skip) continue;
    if (!vertex.hasList() && tok.size() != vertex.properties.size())
      return core::makeError(name + ": vertex " + std::to_string(done) + " has " + std::to_string(tok.size()) +
                             " values but the header lists " + std::to_string(vertex.properties.size()) +
                             " properties");
    if (columnsKnown) {
      if (tok.size() <= std::max({xi, yi, zi}))
        return core::makeError(name + ": vertex " + std::to_string(done) + " has too few values for x, y, z");
      for (std::size_t c : {xi, yi, zi}) {
        const auto value = parseDouble(tok[c]);
        if (!value)
          return core::makeError(name + ": vertex " + std::to_string(done) + ": " + vertex.properties[c].name + " '" +
                                 std::string(tok[c]) + "' is not a number");
        if (std::isinf(*value))
          return core::makeError(name + ": vertex " + std::to_string(done) + ": coordinate " +
                                 vertex.properties[c].name + " = " + std::string(tok[c]) + " is not finite");
      }
    }
    ++done;
  }
  if (done < vertex.count)
    return core::makeError(name + ": header says element vertex " + std::to_string(vertex.count) +
                           " but the file holds only " + std::to_string(done) + " vertex lines");
  return {};
}

}  // namespace arsurf::io::detail
