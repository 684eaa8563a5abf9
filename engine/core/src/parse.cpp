// parseNumbers: strict, locale-free (std::from_chars) parsing of comma-separated numbers.
#include "arsurf/core/parse.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace arsurf::core {

std::optional<std::vector<double>> parseNumbers(std::string_view text, std::size_t count) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string_view item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (!item.empty() && item.front() == '+') item.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (out.size() != count) return std::nullopt;
  return out;
}

std::optional<Eigen::Vector3f> parseVector3(std::string_view text) {
  const auto v = parseNumbers(text, 3);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]).cast<float>();
}

std::string formatVector(const Eigen::Vector3f& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f, %.2f, %.2f", double(v.x()), double(v.y()), double(v.z()));
  return buf;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string quoted(std::string_view text, std::size_t max) {
  std::string out = "'";
  const std::size_t shown = std::min(text.size(), max);
  for (std::size_t i = 0; i < shown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (shown < text.size()) return out + "…' (" + std::to_string(text.size()) + " characters)";
  return out + "'";
}

}  // namespace arsurf::core
