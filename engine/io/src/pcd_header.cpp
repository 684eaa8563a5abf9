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

#include "arsurf/core/limits.h"
#include "arsurf/core/parse.h"
#include "file_access.h"
#include "header_text.h"

// Why: PCL's reader allocates as many bytes as POINTS says before it looks at the body (and for binary_compressed
// as many again as the block says), maps a binary file for as many bytes as POINTS says, zero-fills an ascii line
// it cannot read and goes on, throws out of its API on "DATA" without a value, and returns an empty cloud for a
// header with a blank line in it. Each check below names the file, the line and what is wrong instead.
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

// More values of one field in one point than any real file has (PCL reads COUNT as an int).
constexpr std::uint64_t kMaxCount = 1u << 20;

// PCL's header reader splits the lines it reads on after DATA into words, a std::string each (64 bytes with the
// vector's growth): a binary body that reads as millions of words before its first '\n' byte costs it gigabytes (a
// 100 MB body of "a a a ..." 2.4 GB and 20 s). Real point data has a '\n' byte within some hundred bytes, and a
// separator
// (' ', '\t', '\r') about once in 85: 2^20 words would be some 90 MB without a single '\n'.
constexpr std::uint64_t kMaxBinaryBodyLineWords = 1u << 20;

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

// Checked: FIELDS, POINTS and DATA present, and each keyword at most once; SIZE and TYPE both or neither (neither:
// 4-byte floats, as PCL reads them); SIZE/TYPE/COUNT as many entries as FIELDS; sizes 1/2/4/8, types I/U/F (F
// only 4 or 8 bytes), counts 1..2^20; x, y, z present, float, count 1; POINTS == WIDTH * HEIGHT; VIEWPOINT 7
// numbers; DATA ascii/binary/binary_compressed. VERSION, COUNT, VIEWPOINT, WIDTH and HEIGHT may be absent, as PCL
// 1.13's pcd_io.cpp takes them: counts 1, the identity pose, and without WIDTH and HEIGHT (PCD v0.5) a WIDTH of
// POINTS and a HEIGHT of 1; without HEIGHT alone a HEIGHT of 1; HEIGHT without WIDTH is an error there too.
core::Result<PcdHeader> readPcdHeader(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  if (size.value() == 0) return core::makeError(name + ": the file is empty (no PCD header)");
  auto reader = LineReader::open(path);
  if (!reader) return reader.error();
  LineReader& in = reader.value();

  PcdHeader h;
  std::vector<std::string> fieldNames, sizes, types, counts;
  bool seenVersion = false, seenFields = false, seenSize = false, seenType = false, seenCount = false;
  bool seenWidth = false, seenHeight = false, seenViewpoint = false, seenPoints = false, seenData = false;
  std::uint64_t fieldsLine = 0, countLine = 0, sizeLine = 0, typeLine = 0, pointsLine = 0;
  std::uint64_t headerBytes = 0, commentBytes = 0;

  while (!seenData) {
    auto more = in.next(kMaxHeaderBytes);
    if (!more) return more.error();
    if (!more.value()) break;
    const std::string_view line = in.line();
    const std::uint64_t lineNo = in.number();
    const std::string where = lineWhere(name, in);

    const auto tokens = splitTokens(line);
    if (!tokens.empty() && tokens.front().front() == '#') {
      // A comment, skipped whole as PCL skips it, and counted apart from the header's own lines.
      if (!in.cut() && tokens.front() == "#" && tokens.size() == 6 && tokens[1] == "arsurf" && tokens[2] == "up")
        h.up = parseUp(tokens);
      if (auto s = skipComment(in, commentBytes, where); !s) return s.error();
      continue;
    }
    if (auto s = countHeaderLine(in, headerBytes, where); !s) return s.error();
    if (line.empty()) continue;
    // PCL's reader skips empty lines but stops at a line of blanks (leaving an empty cloud): refuse it.
    if (tokens.empty()) return core::makeError(where + "a line of only blanks inside the header");
    if (lineNo == 1 && line.find('\0') != std::string_view::npos)
      return core::makeError(name + ": not a PCD file (binary data where the header should be)");

    // Keywords are case-sensitive, as in PCL's reader.
    const std::string key(tokens.front());
    const std::vector<std::string> args(tokens.begin() + 1, tokens.end());
    auto once = [&](bool& seen) -> core::Status {
      if (seen) return core::makeError(where + core::quoted(key) + " appears twice in the header");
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
        if (!v) return core::makeError(where + key + " " + core::quoted(args[0]) + " is not a whole number >= 0");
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
          return core::makeError(where + "VIEWPOINT value " + core::quoted(args[i]) + " is not a finite number");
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
          return core::makeError(where + "DATA " + core::quoted(args[0]) +
                                 " is not one of ascii, binary, binary_compressed");
        h.dataOffset = in.end();
        h.headerLines = lineNo;
      }
    } else {
      return core::makeError(where + "unknown header keyword " + core::quoted(tokens.front()) +
                             " (is this a PCD file?)");
    }
    if (!st) return st.error();
  }

  // Which required keywords are missing, all at once, so a user fixes the file in one go.
  std::string missing;
  const std::pair<bool, const char*> required[] = {{seenFields, "FIELDS"}, {seenPoints, "POINTS"}, {seenData, "DATA"}};
  for (const auto& [seen, key] : required)
    if (!seen) missing += (missing.empty() ? "" : ", ") + std::string(key);
  if (!missing.empty()) return core::makeError(name + ": the PCD header has no " + missing);
  // PCL's reader fails on TYPE without SIZE, and takes SIZE without TYPE as floats of those sizes.
  if (seenSize != seenType)
    return core::makeError(name + ": the PCD header has " + (seenSize ? "SIZE but no TYPE" : "TYPE but no SIZE") +
                           " (both or neither: without them the fields are 4-byte floats)");
  if (seenCount && !seenSize)
    return core::makeError(name + ": line " + std::to_string(countLine) + ": COUNT without SIZE and TYPE");
  if (seenHeight && !seenWidth) return core::makeError(name + ": the PCD header has HEIGHT but no WIDTH");
  if (!seenHeight) {  // PCL 1.13: no HEIGHT is an unorganized cloud, and no WIDTH either (v0.5) one of POINTS
    h.height = 1;
    if (!seenWidth || h.width == 0) h.width = h.points;
  }
  if (!seenSize) {
    sizes.assign(fieldNames.size(), "4");
    types.assign(fieldNames.size(), "F");
  }

  // PCL's reader sizes its fields as it meets these lines and fails (or, for a late COUNT, allocates too little)
  // when they come in another order.
  const std::pair<std::uint64_t, const char*> order[] = {
      {fieldsLine, "FIELDS"}, {sizeLine, "SIZE"}, {typeLine, "TYPE"}, {countLine, "COUNT"}, {pointsLine, "POINTS"}};
  for (std::size_t i = 1, prev = 0; i < std::size(order); ++i) {
    if (order[i].first == 0) continue;  // an absent SIZE, TYPE or COUNT
    if (order[i].first < order[prev].first)
      return core::makeError(name + ": line " + std::to_string(order[i].first) + ": " + order[i].second +
                             " comes before " + order[prev].second +
                             " (PCD needs FIELDS, SIZE, TYPE, COUNT and POINTS in this order)");
    prev = i;
  }

  // PCL's reader keeps reading header lines after DATA, up to the first that is not empty, a comment or a
  // keyword: a body whose first line looks like one would change the header PCL sees. Only a made-up file does
  // this, but it costs one look; what PCL holds of those lines is kept for the allocation check.
  for (;;) {
    auto more = in.next(kMaxHeaderBytes);
    if (!more) return more.error();
    if (!more.value()) break;
    const auto t = splitTokens(in.line());
    bool looksLikeHeader = false;
    for (const char* kw :
         {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
      looksLikeHeader = looksLikeHeader || (!t.empty() && t.front().substr(0, std::strlen(kw)) == kw);
    if (looksLikeHeader)
      return core::makeError(name + ": the data after the DATA line starts with " + core::quoted(t.front()) +
                             ", a header keyword (a second header?)");
    auto length = in.finish();
    if (!length) return length.error();
    if (h.encoding != PcdEncoding::Ascii && in.words() > kMaxBinaryBodyLineWords)
      return core::makeError(name + ": the binary data after the DATA line reads as " + std::to_string(in.words()) +
                             " words of text before its first line break (PCL's header reader would split them all; "
                             "point data has a line-break byte every few hundred bytes)");
    h.bodyLineBytes = std::max(h.bodyLineBytes, 3 * length.value() + 64 * in.words());
    if (!in.line().empty() && (t.empty() || t.front().front() != '#')) break;
  }

  const std::size_t nf = fieldNames.size();
  if (nf == 0) return core::makeError(name + ": FIELDS lists no fields");
  auto sameCount = [&](const std::vector<std::string>& v, const char* key, std::uint64_t line) -> core::Status {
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
    f.name = fieldNames[i];
    const std::string fieldDesc = "field " + core::quoted(f.name);
    const auto sz = parseUnsigned(sizes[i]);
    if (!sz || (*sz != 1 && *sz != 2 && *sz != 4 && *sz != 8))
      return core::makeError(name + ": line " + std::to_string(sizeLine) + ": SIZE " + core::quoted(sizes[i]) + " of " +
                             fieldDesc + " is not 1, 2, 4 or 8");
    f.size = static_cast<std::uint32_t>(*sz);
    const std::string t = upper(types[i]);
    if (t != "I" && t != "U" && t != "F")
      return core::makeError(name + ": line " + std::to_string(typeLine) + ": TYPE " + core::quoted(types[i]) + " of " +
                             fieldDesc + " is not I, U or F");
    f.type = t[0];
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      return core::makeError(name + ": " + fieldDesc + " is TYPE F with SIZE " + std::to_string(f.size) +
                             " (floats are 4 or 8 bytes)");
    if (seenCount) {
      const auto c = parseUnsigned(counts[i]);
      if (!c || *c == 0 || *c > kMaxCount)
        return core::makeError(name + ": line " + std::to_string(countLine) + ": COUNT " + core::quoted(counts[i]) +
                               " of " + fieldDesc + " is not a whole number from 1 to " + std::to_string(kMaxCount));
      f.count = static_cast<std::uint32_t>(*c);
    }
  }

  for (const char* axis : {"x", "y", "z"}) {
    const int idx = h.fieldIndex(axis);
    if (idx < 0) return core::makeError(name + ": FIELDS has no '" + std::string(axis) + "' (x, y and z are needed)");
    const PcdField& f = h.fields[static_cast<std::size_t>(idx)];
    if (f.type != 'F' || f.count != 1)
      return core::makeError(name + ": field " + core::quoted(f.name) + " must be a single float (TYPE F, COUNT 1)");
  }

  // WIDTH and HEIGHT are below 2^32 each: their product fits.
  if (h.points != h.width * h.height)
    return core::makeError(name + ": line " + std::to_string(pointsLine) + ": POINTS " + std::to_string(h.points) +
                           " but WIDTH*HEIGHT is " + std::to_string(h.width * h.height) + " (WIDTH " +
                           std::to_string(h.width) + ", HEIGHT " + std::to_string(h.height) + ")");
  if (h.points == 0) return core::makeError(name + ": no points (the header says POINTS 0)");
  return h;
}

namespace {

// Lines from the body's start until POINTS of them held numbers, each checked as PCL will read it.
core::Status checkAsciiBody(const std::filesystem::path& path, const PcdHeader& h) {
  const std::string name = displayName(path);
  const std::uint64_t expectValues = h.valuesPerPoint();
  const std::size_t xf = static_cast<std::size_t>(h.fieldIndex("x"));
  const std::size_t yf = static_cast<std::size_t>(h.fieldIndex("y"));
  const std::size_t zf = static_cast<std::size_t>(h.fieldIndex("z"));
  auto reader = LineReader::open(path, h.dataOffset);
  if (!reader) return reader.error();
  LineReader& in = reader.value();

  std::uint64_t point = 0;
  while (point < h.points) {
    auto more = in.next(maxDataLineBytes(expectValues));
    if (!more) return more.error();
    if (!more.value()) break;
    const std::string_view line = in.line();
    if (line.empty()) continue;  // PCL skips empty lines too
    const std::string where =
        name + ": line " + std::to_string(h.headerLines + in.number()) + " (point " + std::to_string(point) + "): ";
    if (auto s = checkDataLine(in, expectValues, where); !s) return s;

    std::size_t i = 0;
    std::uint64_t col = 0;
    std::size_t f = 0;      // the field of column `col`
    std::uint32_t nth = 0;  // and which of its values
    while (i < line.size()) {
      while (i < line.size() && isHeaderSpace(line[i])) ++i;
      const std::size_t start = i;
      while (i < line.size() && !isHeaderSpace(line[i])) ++i;
      if (i == start) break;
      const std::string_view tok = line.substr(start, i - start);
      if (col < expectValues && h.fields[f].name != "_") {  // PCL skips padding ("_") columns unread
        const auto v = parseDouble(tok);
        const bool isCoord = f == xf || f == yf || f == zf;
        // NaN in any spelling ("nan", C's "-nan", "+NaN") is a missing value: PCL reads "nan" so and the others
        // through atof, which gives NaN too.
        if (v && std::isinf(*v) && isCoord)
          return core::makeError(where + "coordinate " + h.fields[f].name + " = " + core::quoted(tok) +
                                 " is not finite");
        if (!v || std::isinf(*v))
          return core::makeError(where + "value " + core::quoted(tok) + " of field " + core::quoted(h.fields[f].name) +
                                 " is not a number");
      }
      if (col < expectValues && ++nth == h.fields[f].count) {
        ++f;
        nth = 0;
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

std::string pointsOf(const PcdHeader& h) {
  return "POINTS " + std::to_string(h.points) + " of " + std::to_string(h.pointBytes()) + " bytes";
}

// The body of a binary_compressed file: its two sizes, each against the header and the file.
core::Status checkCompressedBlock(const std::filesystem::path& path, const PcdHeader& h, std::uint64_t available,
                                  std::optional<std::uint64_t> needed) {
  const std::string name = displayName(path);
  if (available < 8)
    return core::makeError(name + ": binary_compressed data is truncated: " + std::to_string(available) +
                           " bytes after the header, but the two block sizes alone need 8");
  auto sizes = readBytes(path, h.dataOffset, 8);
  if (!sizes) return sizes.error();
  std::uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, sizes.value().data(), 4);  // PCD stores them little-endian, as PCL reads them
  std::memcpy(&uncompressed, sizes.value().data() + 4, 4);
  if (!needed || uncompressed != *needed)
    return core::makeError(name + ": header says " + pointsOf(h) + " (" +
                           (needed ? std::to_string(*needed) : std::string("more than 2^64")) +
                           " bytes uncompressed) but the compressed block says " + std::to_string(uncompressed) +
                           " bytes");
  if (std::uint64_t{compressed} + 8 > available)
    return core::makeError(name + ": binary_compressed data is truncated: the block says " +
                           std::to_string(compressed) + " compressed bytes but the file holds only " +
                           std::to_string(available - 8));
  if (compressed == 0) return core::makeError(name + ": binary_compressed block is empty (0 compressed bytes)");
  if (uncompressed > kLzfMaxExpansion * compressed)
    return core::makeError(
        name + ": the binary_compressed block of " + std::to_string(compressed) + " bytes cannot hold the " +
        std::to_string(uncompressed) + " bytes it says (LZF expands " + std::to_string(kLzfMaxExpansion) +
        "-fold at most: " + std::to_string(kLzfMaxExpansion * compressed) + "); the compressed sizes lie");
  return {};
}

}  // namespace

core::Status checkPcdBody(const std::filesystem::path& path, const PcdHeader& h) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  const std::uint64_t available = size.value() >= h.dataOffset ? size.value() - h.dataOffset : 0;
  // pointBytes and valuesPerPoint cannot overflow (fields fit in a 1 MiB line, a field is at most 8 * 2^20
  // bytes); their products with POINTS can.
  const auto needed = core::checkedMul(h.points, h.pointBytes());

  // First what the file can hold, then the limits, so that a lying header is called a lie.
  switch (h.encoding) {
    case PcdEncoding::Binary:
      if (!needed || available < *needed)
        return core::makeError(name + ": header says " + pointsOf(h) + " but the file holds only " +
                               std::to_string(available) + " bytes of data (needs " +
                               (needed ? std::to_string(*needed) : std::string("more than 2^64")) + ")");
      break;
    case PcdEncoding::BinaryCompressed:
      if (auto s = checkCompressedBlock(path, h, available, needed); !s) return s;
      break;
    case PcdEncoding::Ascii: {
      // A value takes at least 2 bytes, a digit and a separator (the file's last value may end it without one).
      const auto values = core::checkedMul(h.points, h.valuesPerPoint());
      if (!values || *values > available / 2 + 1)
        return core::makeError(name + ": header says POINTS " + std::to_string(h.points) + " of " +
                               std::to_string(h.valuesPerPoint()) + " values (FIELDS/COUNT), " +
                               (values ? std::to_string(*values) : std::string("more than 2^64")) + " values, but " +
                               std::to_string(available) + " bytes of ascii data hold at most " +
                               std::to_string(available / 2 + 1) + " (a value takes 2 bytes at least)");
      break;
    }
  }
  if (h.points > core::limits::kMaxPoints)
    return core::makeError(name + ": POINTS " + std::to_string(h.points) + " is more than the " +
                           std::to_string(core::limits::kMaxPoints) + " points arsurf reads from one cloud");
  if (h.encoding != PcdEncoding::Ascii) return {};
  // PCL's ascii reader finds a value's place in the data as point index * point bytes in 32-bit unsigned
  // arithmetic (copyStringValue, pcl/io/file_io.h): beyond 4 GiB of data it would write values in the wrong place.
  if (!needed || *needed > std::numeric_limits<std::uint32_t>::max())
    return core::makeError(name + ": " + pointsOf(h) + " are " + core::formatBytes(needed.value_or(~0ull)) +
                           " of data, more than the 4 GB PCL's ascii reader can place (save the cloud as binary)");
  return checkAsciiBody(path, h);
}

std::uint64_t pclPcdBytes(const PcdHeader& h) {
  const std::uint64_t data = h.points * h.pointBytes();  // checked by checkPcdBody
  if (h.encoding == PcdEncoding::Ascii) return data + h.bodyLineBytes;
  // A binary body is mapped, up to the end of the data (the block, at most about the data's size): no memory, but
  // address space, which a limit on it (ulimit -v) counts.
  const std::uint64_t mapped = h.dataOffset + data;
  return data * (h.encoding == PcdEncoding::BinaryCompressed ? 2 : 1) + mapped + h.bodyLineBytes;
}

}  // namespace arsurf::io::detail
