// Tokenizing and number parsing for the PCD and PLY header checks (locale-free, exact: from_chars).
#pragma once

#include <charconv>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace arsurf::io::detail {

// A header longer than this is not a PCD or PLY header (real ones are a few hundred bytes).
inline constexpr std::uint64_t kMaxHeaderBytes = 1u << 20;

inline bool isHeaderSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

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

inline std::optional<double> parseDouble(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace arsurf::io::detail
