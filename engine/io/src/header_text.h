// Reading the PCD and PLY headers and ascii bodies: lines read in blocks (a line of any length costs no more than
// the part of it that is kept), tokenizing and number parsing (locale-free, exact: from_chars).
#pragma once


#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arsurf/core/limits.h"
#include "arsurf/core/result.h"
#include "file_access.h"

namespace arsurf::io::detail {

// The lines of a header that are not comments take at most this many bytes (real headers are a few hundred).
inline constexpr std::uint64_t kMaxHeaderBytes = 1u << 20;
// Comments do not count toward kMaxHeaderBytes: PCL's readers skip them whatever their length, and a long one is
// real (a scanner's metadata). They are bounded on their own, all of a header's together, because PCL's PCD reader
// splits each into words before it sees it is a comment: 8 MiB of one-letter words costs it about 0.2 GB and 1.5 s.
inline constexpr std::uint64_t kMaxCommentBytes = 8u << 20;

inline bool isHeaderSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A file's lines from an offset, read in blocks. `next(keep)` keeps a line's first `keep` bytes; the rest of a
// longer line is read past when `finish` or the next line is asked for, and never held, so a 10 MB comment costs
// one block. Each line's words (runs of bytes other than ' ', '\t', '\r') are counted as it is read, for what
// PCL's PCD reader spends on it (it splits every header line into words).
class LineReader {
 public:
  static constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

  static core::Result<LineReader> open(const std::filesystem::path& path, std::uint64_t offset = 0) {
    auto fd = openRegularFile(path);
    if (!fd) return fd.error();
    return LineReader(std::move(fd.value()), displayName(path), offset);
  }

  // The next line (without its '\n'): true, or false at the end of the file; an error naming the file when the
  // file cannot be read.
  core::Result<bool> next(std::uint64_t keep = kAll) {
    if (cut_) {
      auto rest = finish();
      if (!rest) return rest.error();
    }
    line_.clear();
    length_ = words_ = 0;
    inWord_ = cut_ = false;
    auto more = fill();
    if (!more) return more.error();
    if (!more.value()) return false;
    ++number_;
    for (;;) {
      if (consume(keep - line_.size(), &line_)) return true;
      more = fill();
      if (!more) return more.error();
      if (!more.value()) return true;  // the last line, with no '\n'
      if (line_.size() == keep) {      // kept all it may: cut, unless the '\n' comes next
        cut_ = block_[at_] != '\n';
        if (!cut_) skipNewline();
        return true;
      }
    }
  }

  // Reads past the rest of a cut line, at most until it is `limit` bytes long: its length, or more than `limit`
  // when it is longer (the rest is then read past with the next line).
  core::Result<std::uint64_t> finish(std::uint64_t limit = kAll) {
    while (cut_ && length_ <= limit) {
      auto more = fill();
      if (!more) return more.error();
      if (!more.value()) {
        cut_ = false;
        break;
      }
      if (consume(limit == kAll ? kAll : limit - length_ + 1, nullptr)) cut_ = false;
    }
    return length_;
  }

  std::string_view line() const { return line_; }   // the part kept
  bool cut() const { return cut_; }                 // more of the line follows what was kept
  std::uint64_t length() const { return length_; }  // of the line, as far as it was read
  std::uint64_t words() const { return words_; }    // in the line, as far as it was read
  std::uint64_t number() const { return number_; }  // lines read, this one included (counted from the offset)
  std::uint64_t end() const { return offset_; }     // the file offset just past the line's '\n' (when not cut)

 private:
  static constexpr std::size_t kBlock = 1u << 16;

  LineReader(UniqueFd fd, std::string name, std::uint64_t offset)
      : fd_(std::move(fd)), name_(std::move(name)), offset_(offset), blockEnd_(offset) {}

  // Unread bytes in block_: true, or false at the end of the file.
  core::Result<bool> fill() {
    if (at_ < blockSize_) return true;
    if (block_.empty()) block_.resize(kBlock);
    auto n = readSome(fd_.get(), name_, blockEnd_, block_.data(), kBlock);
    if (!n) return n.error();
    blockSize_ = n.value();
    blockEnd_ += blockSize_;
    at_ = 0;
    return blockSize_ > 0;
  }

  // Takes up to `max` bytes of the line from block_ (appended to `into` when given), and its '\n' when it comes
  // within them: true when it did.
  bool consume(std::uint64_t max, std::string* into) {
    const char* start = block_.data() + at_;
    const std::size_t avail = static_cast<std::size_t>(std::min<std::uint64_t>(blockSize_ - at_, max));
    const void* nl = std::memchr(start, '\n', avail);
    const std::size_t take = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : avail;
    for (std::size_t i = 0; i < take; ++i) {
      const bool space = isHeaderSpace(start[i]);
      words_ += !space && !inWord_ ? 1 : 0;
      inWord_ = !space;
    }
    if (into) into->append(start, take);
    length_ += take;
    at_ += take;
    offset_ += take;
    if (nl) skipNewline();
    return nl != nullptr;
  }

  void skipNewline() {
    ++at_;
    ++offset_;
  }

  UniqueFd fd_;
  std::string name_;
  std::uint64_t offset_ = 0;    // of the next byte to take
  std::uint64_t blockEnd_ = 0;  // the file offset just past block_
  std::string block_;           // kBlock bytes once anything was read
  std::size_t blockSize_ = 0;   // of them read from the file
  std::size_t at_ = 0;          // the next byte to take in block_
  std::string line_;
  std::uint64_t length_ = 0, words_ = 0, number_ = 0;
  bool inWord_ = false, cut_ = false;
};

// "NAME: line N: ", the start of a message about the line `in` is at.
inline std::string lineWhere(const std::string& name, const LineReader& in) {
  return name + ": line " + std::to_string(in.number()) + ": ";
}

// Reads past the rest of the comment line `in` is at, and counts it toward kMaxCommentBytes with the header's
// comments before it (`used`): an error starting with `where` when they pass it.
inline core::Status skipComment(LineReader& in, std::uint64_t& used, const std::string& where) {
  auto length = in.finish(kMaxCommentBytes - used);
  if (!length) return length.error();
  used += length.value() + 1;  // and its '\n'
  if (used > kMaxCommentBytes)
    return core::makeError(where + "the header's comments pass " + std::to_string(kMaxCommentBytes >> 20) +
                           " MiB in all (comments that long are not real ones)");
  return {};
}

// Counts the line `in` is at toward kMaxHeaderBytes with the header's lines before it (`used`), comments aside: an
// error starting with `where` when they pass it.
inline core::Status countHeaderLine(const LineReader& in, std::uint64_t& used, const std::string& where) {
  used += in.line().size() + 1;
  if (in.cut() || used > kMaxHeaderBytes)
    return core::makeError(where + "the header passes " + std::to_string(kMaxHeaderBytes >> 20) +
                           " MiB (comments aside) before its end: not a real header");
  return {};
}

// The most of a line of an ascii body of `values` numbers per line that is held: 64 bytes a value and 1 MiB to
// spare, far more than any writer's numbers take. A longer line is refused (checkDataLine), so that a hostile
// line of gigabytes is never held whole.
inline std::uint64_t maxDataLineBytes(std::uint64_t values) {
  const auto bytes = core::checkedMul(values, 64);
  return bytes ? core::checkedAdd(*bytes, kMaxHeaderBytes).value_or(LineReader::kAll) : LineReader::kAll;
}

// An error starting with `where` when the data line `in` is at was cut at maxDataLineBytes(values).
inline core::Status checkDataLine(const LineReader& in, std::uint64_t values, const std::string& where) {
  if (!in.cut()) return {};
  return core::makeError(where + "the line is longer than " + std::to_string(maxDataLineBytes(values)) +
                         " bytes, more than " + std::to_string(values) + " numbers take");
}

// The whitespace-separated words of one header line.
inline std::vector<std::string_view> splitTokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isHeaderSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isHeaderSpace(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// The whole of `s` as a number, or nothing (no trailing characters, no overflow).
inline std::optional<std::uint64_t> parseUnsigned(std::string_view s) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// The whole of `s` as a number, with one optional sign ("+1", "-nan"; not "+-1", which PCL reads as 0), or
// nothing. NaN in every spelling C's strtod knows ("nan", "-NaN", "nan(ind)"), ±Inf, and nothing out of range.
inline std::optional<double> parseDouble(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace arsurf::io::detail
