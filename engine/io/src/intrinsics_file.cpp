// Intrinsics files: PCL grabber XML (a fixed, flat layout, so a few tag look-ups do, no XML library) and Open3D JSON.
#include "intrinsics_file.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "arsurf/core/limits.h"
#include "arsurf/core/parse.h"
#include "arsurf/io/cloud_io.h"
#include "file_access.h"
#include "json_shape.h"

namespace arsurf::io::detail {

namespace {

// An intrinsics file is a few hundred bytes; one of more than 1 MiB is something else.
constexpr std::uint64_t kMaxIntrinsicsBytes = 1u << 20;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// The text between <tag> and </tag> inside `section`, or nullopt.
std::optional<std::string_view> tagText(std::string_view section, const std::string& tag) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const auto a = section.find(open);
  if (a == std::string_view::npos) return std::nullopt;
  const auto b = section.find(close, a + open.size());
  if (b == std::string_view::npos) return std::nullopt;
  return trim(section.substr(a + open.size(), b - a - open.size()));
}

// What the file gives, in the ranges the command line's values must lie in too (io::validate).
core::Status validate(const std::string& name, const IntrinsicsFile& file) {
  RgbdOptions given;
  given.intrinsics = file.intrinsics;
  given.depthScale = file.depthScale;
  if (auto e = io::validate(given)) return core::makeError(name + ": " + *e);
  return {};
}

core::Result<IntrinsicsFile> readXml(const std::filesystem::path& path, const std::string& text) {
  const std::string name = displayName(path);
  const std::string_view all(text);
  const auto a = all.find("<depth>");
  const auto b = all.find("</depth>");
  if (a == std::string_view::npos || b == std::string_view::npos || b < a)
    return core::makeError(name + ": no <depth> section (expected a PCL grabber intrinsics file)");
  const std::string_view depth = all.substr(a, b - a);

  auto number = [&](const std::string& tag, bool required) -> core::Result<std::optional<double>> {
    const auto t = tagText(depth, tag);
    if (!t) {
      if (required) return core::makeError(name + ": <depth> has no <" + tag + ">");
      return std::optional<double>{};
    }
    double v = 0;
    const auto [p, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
    if (ec != std::errc() || p != t->data() + t->size() || !std::isfinite(v))
      return core::makeError(name + ": <" + tag + "> " + core::quoted(*t) + " is not a number");
    return std::optional<double>{v};
  };

  IntrinsicsFile out;
  double* targets[] = {&out.intrinsics.fx, &out.intrinsics.fy, &out.intrinsics.cx, &out.intrinsics.cy};
  const char* tags[] = {"focal_length_x", "focal_length_y", "principal_point_x", "principal_point_y"};
  for (int i = 0; i < 4; ++i) {
    auto v = number(tags[i], true);
    if (!v) return v.error();
    *targets[i] = *v.value();
  }
  auto z = number("z_multiplication_factor", false);  // the depth scale
  if (!z) return z.error();
  out.depthScale = z.value();
  if (auto s = validate(name, out); !s) return s.error();
  return out;
}

core::Result<IntrinsicsFile> readJson(const std::filesystem::path& path, const std::string& text) {
  const std::string name = displayName(path);
  // Open3D's file is 2 levels deep; the parser would follow any depth (core::limits::kMaxJsonDepth).
  if (const int depth = jsonShape(text).depth; depth > core::limits::kMaxJsonDepth)
    return core::makeError(name + ": JSON nested " + std::to_string(depth) + " levels deep, more than the " +
                           std::to_string(core::limits::kMaxJsonDepth) + " arsurf reads");
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return core::makeError(name + ": not valid JSON");
  const auto m = j.find("intrinsic_matrix");
  if (m == j.end() || !m->is_array() || m->size() != 9)
    return core::makeError(name + ": expected \"intrinsic_matrix\" with 9 numbers (Open3D, column-major)");
  double k[9];
  for (std::size_t i = 0; i < 9; ++i) {
    if (!(*m)[i].is_number())
      return core::makeError(name + ": intrinsic_matrix[" + std::to_string(i) + "] is not a number");
    k[i] = (*m)[i].get<double>();
  }
  // Column-major [fx 0 0, s fy 0, cx cy 1]: the last row of the matrix is k[2], k[5], k[8].
  if (k[2] != 0 || k[5] != 0 || k[8] != 1)
    return core::makeError(name +
                           ": intrinsic_matrix's last row is not 0 0 1 (a row-major matrix? Open3D writes "
                           "column-major)");
  if (k[3] != 0) return core::makeError(name + ": intrinsic_matrix has a skew term, which is not supported");
  IntrinsicsFile out;
  out.intrinsics = {k[0], k[4], k[6], k[7]};
  if (auto s = validate(name, out); !s) return s.error();
  for (const char* key : {"width", "height"}) {
    const auto it = j.find(key);
    if (it == j.end()) continue;
    if (!it->is_number_unsigned() || it->get<std::uint64_t>() == 0 ||
        it->get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
      return core::makeError(name + ": \"" + key + "\" is not a whole number from 1 to 2^32 - 1");
    (std::string(key) == "width" ? out.width : out.height) = static_cast<std::uint32_t>(it->get<std::uint64_t>());
  }
  return out;
}

}  // namespace

core::Result<IntrinsicsFile> readIntrinsicsFile(const std::filesystem::path& path) {
  if (auto s = checkReadableFile(path); !s) return s.error();
  auto text = readWholeFile(path, kMaxIntrinsicsBytes);
  if (!text) return text.error();
  const std::string ext = lowerExtension(path);
  if (ext == ".xml") return readXml(path, text.value());
  if (ext == ".json") return readJson(path, text.value());
  return core::makeError(displayName(path) + ": unknown intrinsics file extension '" + ext +
                         "' (expected .xml from PCL's grabber or .json from Open3D)");
}

}  // namespace arsurf::io::detail
