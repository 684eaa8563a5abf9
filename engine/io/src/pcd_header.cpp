// PCD header parsing and body checks, run before PCL's reader, which trusts whatever the header says.
#include "pcd_header.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>

#include "file_access.h"
#include "header_text.h"

// Why: PCL's reader maps a binary file for as many bytes as POINTS says, zero-fills an ascii line it cannot read
// and goes on, throws out of its API on "DATA" without a value, and returns an empty cloud for a header with a
// blank line in it. Each check below names the file, the line and what is wrong instead.
namespace arsurf::io::detail {

namespace {

// "# arsurf up X Y Z": the three numbers when they parse and make a unit vector (to 1e-3), else nothing.
std::optional<std::array<float, 3>> parseUp(const std::vector<std::string_view>& tokens) {
  std::array<float, 3> v{};
  for (int a = 0; a < 3; ++a) {
    const std::string_view t = tokens[std::size_t(3 + a)];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v[std::size_t(a)]);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v[std::size_t(a)])) return std::nullopt;
  }
  const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (std::abs(n - 1.0f) > 1e-3f) return std::nullopt;
  return v;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string upper(std::string_view s) {  // TYPE letters: PCL upper-cases them too
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::uint64_t PcdHeader::pointBytes() const {
  std::uint64_t n = 0;
  for (const auto& f : fields) n += std::uint64_t{f.size} * f.count;
  return n;
}

std::uint64_t PcdHeader::valuesPerPoint() const {
  std::uint64_t n = 0;
  for (const auto& f : fields) n += f.count;
  return n;
}

int PcdHeader::fieldIndex(const std::string& name) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == name) return static_cast<int>(i);
  return -1;
}

// Checked: VERSION, FIELDS, SIZE, TYPE, WIDTH, HEIGHT, POINTS and DATA present, each once; SIZE/TYPE/COUNT as many
// entries as FIELDS; sizes 1/2/4/8, types I/U/F (F only 4 or 8 bytes), counts >= 1; x, y, z present, float, count
// 1; POINTS == WIDTH * HEIGHT; VIEWPOINT 7 numbers; DATA ascii/binary/binary_compressed. COUNT and VIEWPOINT may be
// absent (PCD v0.6 files have neither; PCL then takes counts 1 and the identity pose), the rest may not.
core::Result<PcdHeader> readPcdHeader(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  if (size.value() == 0) return core::makeError(name + ": the file is empty (no PCD header)");
  auto bytes = readBytes(path, 0, std::min(size.value(), kMaxHeaderBytes));
  if (!bytes) return bytes.error();
  const std::string& text = bytes.value();

  PcdHeader h;
  std::vector<std::string_view> fieldNames, sizes, types, counts;
  bool seenVersion = false, seenFields = false, seenSize = false, seenType = false, seenCount = false;
  bool seenWidth = false, seenHeight = false, seenViewpoint = false, seenPoints = false, seenData = false;
  int fieldsLine = 0, countLine = 0, sizeLine = 0, typeLine = 0, pointsLine = 0;

  std::size_t pos = 0;
  int lineNo = 0;
  while (pos < text.size() && !seenData) {
    std::size_t end = text.find('\n', pos);
    const bool lastLine = end == std::string::npos;
    if (lastLine) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = lastLine ? end : end + 1;
    ++lineNo;
    const std::string where = name + ": line " + std::to_string(lineNo) + ": ";

    const auto tokens = splitTokens(line);
    if (!tokens.empty() && tokens.front() == "#" && tokens.size() == 6 && tokens[1] == "arsurf" && tokens[2] == "up")
      h.up = parseUp(tokens);
    if (line.empty() || (!tokens.empty() && tokens.front().front() == '#')) continue;
    // PCL's reader skips empty lines but stops at a line of blanks (leaving an empty cloud): refuse it.
    if (tokens.empty()) return core::makeError(where + "a line of only blanks inside the header");
    if (lineNo == 1 && line.find('\0') != std::string_view::npos)
      return core::makeError(name + ": not a PCD file (binary data where the header should be)");

    // Keywords are case-sensitive, as in PCL's reader.
    const std::string key(tokens.front());
    const std::vector<std::string_view> args(tokens.begin() + 1, tokens.end());
    auto once = [&](bool& seen) -> core::Status {
      if (seen) return core::makeError(where + key + " appears twice in the header");
      seen = true;
      return {};
    };
    auto single = [&]() -> core::Status {
      if (args.size() != 1) return core::makeError(where + key + " needs exactly one value");
      return {};
    };

    core::Status st;
    if (key == "VERSION") {
      st = once(seenVersion);
    } else if (key == "FIELDS" || key == "COLUMNS") {
      st = once(seenFields);
      fieldNames = args;
      fieldsLine = lineNo;
    } else if (key == "SIZE") {
      st = once(seenSize);
      sizes = args;
      sizeLine = lineNo;
    } else if (key == "TYPE") {
      st = once(seenType);
      types = args;
      typeLine = lineNo;
    } else if (key == "COUNT") {
      st = once(seenCount);
      counts = args;
      countLine = lineNo;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      st = once(key == "WIDTH" ? seenWidth : key == "HEIGHT" ? seenHeight : seenPoints);
      if (st) st = single();
      if (st) {
        const auto v = parseUnsigned(args[0]);
        if (!v) return core::makeError(where + key + " '" + std::string(args[0]) + "' is not a whole number >= 0");
        if (*v > std::numeric_limits<std::uint32_t>::max())
          return core::makeError(where + key + " " + std::to_string(*v) + " is too large (at most 2^32 - 1)");
        (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = *v;
        if (key == "POINTS") pointsLine = lineNo;
      }
    } else if (key == "VIEWPOINT") {
      st = once(seenViewpoint);
      if (st && args.size() != 7)
        return core::makeError(where + "VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz), got " +
                               std::to_string(args.size()));
      for (std::size_t i = 0; st && i < 7; ++i) {
        const auto v = parseDouble(args[i]);
        if (!v || !std::isfinite(*v))
          return core::makeError(where + "VIEWPOINT value '" + std::string(args[i]) + "' is not a finite number");
        h.viewpoint[i] = *v;
      }
    } else if (key == "DATA") {
      st = once(seenData);
      if (st) st = single();
      if (st) {
        // Lower case only: PCL's reader takes any other spelling ("BINARY") for ascii.
        if (args[0] == "ascii")
          h.encoding = PcdEncoding::Ascii;
        else if (args[0] == "binary")
          h.encoding = PcdEncoding::Binary;
        else if (args[0] == "binary_compressed")
          h.encoding = PcdEncoding::BinaryCompressed;
        else
          return core::makeError(where + "DATA '" + std::string(args[0]) +
                                 "' is not one of ascii, binary, binary_compressed");
        h.dataOffset = pos;
      }
    } else {
      return core::makeError(where + "unknown header keyword '" + std::string(tokens.front()) +
                             "' (is this a PCD file?)");
    }
    if (!st) return st.error();
  }

  // Which required keywords are missing, all at once, so a user fixes the file in one go.
  std::string missing;
  const std::pair<bool, const char*> required[] = {
      {seenVersion, "VERSION"}, {seenFields, "FIELDS"}, {seenSize, "SIZE"},     {seenType, "TYPE"},
      {seenWidth, "WIDTH"},     {seenHeight, "HEIGHT"}, {seenPoints, "POINTS"}, {seenData, "DATA"}};
  for (const auto& [seen, key] : required)
    if (!seen) missing += (missing.empty() ? "" : ", ") + std::string(key);
  if (!missing.empty()) {
    std::string msg = name + ": the PCD header has no " + missing;
    if (!seenData && text.size() == kMaxHeaderBytes) msg += " within its first 1 MiB";
    return core::makeError(msg);
  }

  // PCL's reader sizes its fields as it meets these lines and fails (or, for a late COUNT, allocates too little)
  // when they come in another order.
  const std::pair<int, const char*> order[] = {
      {fieldsLine, "FIELDS"}, {sizeLine, "SIZE"}, {typeLine, "TYPE"}, {countLine, "COUNT"}, {pointsLine, "POINTS"}};
  for (std::size_t i = 1, prev = 0; i < std::size(order); ++i) {
    if (order[i].first == 0) continue;  // an absent COUNT
    if (order[i].first < order[prev].first)
      return core::makeError(name + ": line " + std::to_string(order[i].first) + ": " + order[i].second +
                             " comes before " + order[prev].second +
                             " (PCD needs FIELDS, SIZE, TYPE, COUNT and POINTS in this order)");
    prev = i;
  }

  // PCL's reader keeps reading header lines after DATA: a body whose first line looks like one would change the
  // header PCL sees. Only a made-up file does this, but it costs one look.
  for (std::size_t p = h.dataOffset; p < text.size();) {
    std::size_t e = text.find('\n', p);
    if (e == std::string::npos) e = text.size();
    const std::string_view next(text.data() + p, e - p);
    p = e + 1;
    if (next.empty()) continue;
    const auto t = splitTokens(next);
    if (t.empty()) break;
    if (t.front().front() == '#') continue;
    bool looksLikeHeader = false;
    for (const char* kw :
         {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
      looksLikeHeader = looksLikeHeader || t.front().substr(0, std::strlen(kw)) == kw;
    if (looksLikeHeader)
      return core::makeError(name + ": the data after the DATA line starts with '" + std::string(t.front()) +
                             "', a header keyword (a second header?)");
    break;
  }

  const std::size_t nf = fieldNames.size();
  if (nf == 0) return core::makeError(name + ": FIELDS lists no fields");
  auto sameCount = [&](const std::vector<std::string_view>& v, const char* key, int line) -> core::Status {
    if (v.size() != nf)
      return core::makeError(name + ": line " + std::to_string(line) + ": " + key + " has " + std::to_string(v.size()) +
                             " entries but FIELDS has " + std::to_string(nf));
    return {};
  };
  if (auto s = sameCount(sizes, "SIZE", sizeLine); !s) return s.error();
  if (auto s = sameCount(types, "TYPE", typeLine); !s) return s.error();
  if (seenCount) {
    if (auto s = sameCount(counts, "COUNT", countLine); !s) return s.error();
  }

  h.fields.resize(nf);
  for (std::size_t i = 0; i < nf; ++i) {
    PcdField& f = h.fields[i];
    f.name = std::string(fieldNames[i]);
    const std::string fieldDesc = "field '" + f.name + "'";
    const auto sz = parseUnsigned(sizes[i]);
    if (!sz || (*sz != 1 && *sz != 2 && *sz != 4 && *sz != 8))
      return core::makeError(name + ": line " + std::to_string(sizeLine) + ": SIZE '" + std::string(sizes[i]) +
                             "' of " + fieldDesc + " is not 1, 2, 4 or 8");
    f.size = static_cast<std::uint32_t>(*sz);
    const std::string t = upper(types[i]);
    if (t != "I" && t != "U" && t != "F")
      return core::makeError(name + ": line " + std::to_string(typeLine) + ": TYPE '" + std::string(types[i]) +
                             "' of " + fieldDesc + " is not I, U or F");
    f.type = t[0];
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      return core::makeError(name + ": " + fieldDesc + " is TYPE F with SIZE " + std::to_string(f.size) +
                             " (floats are 4 or 8 bytes)");
    if (seenCount) {
      const auto c = parseUnsigned(counts[i]);
      if (!c || *c == 0 || *c > (1u << 20))
        return core::makeError(name + ": line " + std::to_string(countLine) + ": COUNT '" + std::string(counts[i]) +
                               "' of " + fieldDesc + " is not a whole number >= 1");
      f.count = static_cast<std::uint32_t>(*c);
    }
  }

  for (const char* axis : {"x", "y", "z"}) {
    const int idx = h.fieldIndex(axis);
    if (idx < 0) return core::makeError(name + ": FIELDS has no '" + std::string(axis) + "' (x, y and z are needed)");
    const PcdField& f = h.fields[static_cast<std::size_t>(idx)];
    if (f.type != 'F' || f.count != 1)
      return core::makeError(name + ": field '" + f.name + "' must be a single float (TYPE F, COUNT 1)");
  }

  if (h.points != h.width * h.height)
    return core::makeError(name + ": line " + std::to_string(pointsLine) + ": POINTS " + std::to_string(h.points) +
                           " but WIDTH*HEIGHT is " + std::to_string(h.width * h.height) + " (WIDTH " +
                           std::to_string(h.width) + ", HEIGHT " + std::to_string(h.height) + ")");
  if (h.points == 0) return core::makeError(name + ": no points (the header says POINTS 0)");
  return h;
}

namespace {

core::Status checkAsciiBody(const std::filesystem::path& path, const PcdHeader& h, const std::string& body,
                            int headerLines) {
  const std::string name = displayName(path);
  const std::uint64_t expectValues = h.valuesPerPoint();
  // Column of each value (which field it belongs to), to name the field and to spot ±Inf coordinates.
  std::vector<std::size_t> columnField;
  for (std::size_t f = 0; f < h.fields.size(); ++f) columnField.insert(columnField.end(), h.fields[f].count, f);
  const std::size_t xf = static_cast<std::size_t>(h.fieldIndex("x"));
  const std::size_t yf = static_cast<std::size_t>(h.fieldIndex("y"));
  const std::size_t zf = static_cast<std::size_t>(h.fieldIndex("z"));

  std::uint64_t point = 0;
  std::size_t pos = 0;
  int lineNo = headerLines;
  while (point < h.points && pos < body.size()) {
    std::size_t end = body.find('\n', pos);
    if (end == std::string::npos) end = body.size();
    const std::string_view line(body.data() + pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (line.empty()) continue;  // PCL skips empty lines too
    const std::string where = name + ": line " + std::to_string(lineNo) + " (point " + std::to_string(point) + "): ";

    std::size_t i = 0, col = 0;
    while (i < line.size()) {
      while (i < line.size() && isHeaderSpace(line[i])) ++i;
      const std::size_t start = i;
      while (i < line.size() && !isHeaderSpace(line[i])) ++i;
      if (i == start) break;
      const std::string_view tok = line.substr(start, i - start);
      if (col < columnField.size() && !equalsIgnoreCase(tok, "nan")) {
        const std::size_t f = columnField[col];
        const auto v = parseDouble(tok);
        const bool isCoord = f == xf || f == yf || f == zf;
        if (v && std::isinf(*v) && isCoord)
          return core::makeError(where + "coordinate " + h.fields[f].name + " = " + std::string(tok) +
                                 " is not finite");
        // PCL reads values through an istream, which turns 'inf', '-nan' or garbage into 0: refuse them.
        if (!v || !std::isfinite(*v))
          return core::makeError(where + "value '" + std::string(tok) + "' of field '" + h.fields[f].name +
                                 "' is not a number");
      }
      ++col;
    }
    if (col != expectValues)
      return core::makeError(where + "has " + std::to_string(col) + " values but FIELDS/COUNT need " +
                             std::to_string(expectValues));
    ++point;
  }
  if (point < h.points)
    return core::makeError(name + ": header says POINTS " + std::to_string(h.points) + " but the file holds only " +
                           std::to_string(point) + " point lines");
  return {};
}

}  // namespace

core::Status checkPcdBody(const std::filesystem::path& path, const PcdHeader& h) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  const std::uint64_t available = size.value() >= h.dataOffset ? size.value() - h.dataOffset : 0;
  const std::uint64_t needed = h.points * h.pointBytes();

  switch (h.encoding) {
    case PcdEncoding::Binary:
      if (available < needed)
        return core::makeError(name + ": header says POINTS " + std::to_string(h.points) + " but the file holds only " +
                               std::to_string(available) + " bytes of data (needs " + std::to_string(needed) + ")");
      return {};
    case PcdEncoding::BinaryCompressed: {
      if (available < 8)
        return core::makeError(name + ": binary_compressed data is truncated: " + std::to_string(available) +
                               " bytes after the header, but the two block sizes alone need 8");
      auto sizes = readBytes(path, h.dataOffset, 8);
      if (!sizes) return sizes.error();
      std::uint32_t compressed = 0, uncompressed = 0;
      std::memcpy(&compressed, sizes.value().data(), 4);  // PCD stores them little-endian, as PCL reads them
      std::memcpy(&uncompressed, sizes.value().data() + 4, 4);
      if (uncompressed != needed)
        return core::makeError(name + ": header says POINTS " + std::to_string(h.points) + " (" +
                               std::to_string(needed) + " bytes uncompressed) but the compressed block says " +
                               std::to_string(uncompressed) + " bytes");
      if (std::uint64_t{compressed} + 8 > available)
        return core::makeError(name + ": binary_compressed data is truncated: the block says " +
                               std::to_string(compressed) + " compressed bytes but the file holds only " +
                               std::to_string(available - 8));
      if (compressed == 0) return core::makeError(name + ": binary_compressed block is empty (0 compressed bytes)");
      return {};
    }
    case PcdEncoding::Ascii: {
      auto body = readBytes(path, h.dataOffset, available);
      if (!body) return body.error();
      // Line numbers in messages count from the top of the file.
      auto head = readBytes(path, 0, h.dataOffset);
      if (!head) return head.error();
      const int headerLines = static_cast<int>(std::count(head.value().begin(), head.value().end(), '\n'));
      return checkAsciiBody(path, h, body.value(), headerLines);
    }
  }
  return {};
}

}  // namespace arsurf::io::detail
