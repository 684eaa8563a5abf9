// SceneSpec: parsing of built-in scene specs and their typed values.
#include "scene_spec.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace arsurf::scene {

namespace {

// Appends rather than concatenating temporaries (GCC 12 warns falsely, -Wrestrict, on "'" + std::string(s)).
std::string quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

// std::from_chars over the whole string: a trailing "x" or a leading "+" or space is malformed, not ignored.
template <class T>
bool parseWhole(const std::string& text, T& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

core::Result<SceneSpec> SceneSpec::parse(std::string_view spec) {
  SceneSpec s;
  const std::size_t q = spec.find('?');
  s.name_ = std::string(spec.substr(0, q));
  if (s.name_.empty()) return core::makeError("builtin:" + std::string(spec) + ": no scene name before '?'");
  if (q == std::string_view::npos) return s;

  std::string_view rest = spec.substr(q + 1);
  while (true) {
    const std::size_t amp = rest.find('&');
    const std::string_view item = rest.substr(0, amp);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      return core::makeError(s.where() + ": malformed parameter " + quoted(item) + " (expected key=value)");
    }
    std::string key(item.substr(0, eq));
    if (s.find(key)) return core::makeError(s.where() + ": key " + quoted(key) + " given twice");
    s.values_.emplace_back(std::move(key), std::string(item.substr(eq + 1)));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return s;
}

const std::string* SceneSpec::find(std::string_view key) const {
  for (const auto& [k, v] : values_) {
    if (k == key) return &v;
  }
  return nullptr;
}

core::Status SceneSpec::checkKeys(std::initializer_list<std::string_view> allowed) const {
  for (const auto& kv : values_) {
    bool known = false;
    for (std::string_view a : allowed) known = known || kv.first == a;
    if (known) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    return core::makeError(where() + ": unknown key " + quoted(kv.first) + " (keys: " + list + ")");
  }
  return {};
}

core::Result<std::uint64_t> SceneSpec::getUint64(std::string_view key, std::uint64_t fallback) const {
  const std::string* v = find(key);
  if (!v) return fallback;
  std::uint64_t out = 0;
  if (!parseWhole(*v, out)) {
    return core::makeError(where() + ": bad value " + quoted(*v) + " for " + quoted(key) +
                           " (expected an unsigned integer)");
  }
  return out;
}

core::Result<int> SceneSpec::getInt(std::string_view key, int fallback, int lo, int hi) const {
  const std::string* v = find(key);
  if (!v) return fallback;
  int out = 0;
  if (!parseWhole(*v, out) || out < lo || out > hi) {
    return core::makeError(where() + ": bad value " + quoted(*v) + " for " + quoted(key) + " (expected an integer in " +
                           std::to_string(lo) + ".." + std::to_string(hi) + ")");
  }
  return out;
}

core::Result<bool> SceneSpec::getFlag(std::string_view key, bool fallback) const {
  const std::string* v = find(key);
  if (!v) return fallback;
  if (*v == "0") return false;
  if (*v == "1") return true;
  return core::makeError(where() + ": bad value " + quoted(*v) + " for " + quoted(key) + " (expected 0 or 1)");
}

core::Result<double> SceneSpec::getDouble(std::string_view key, double fallback, double lo, double hi) const {
  const std::string* v = find(key);
  if (!v) return fallback;
  double out = 0.0;
  if (!parseWhole(*v, out) || !std::isfinite(out) || out < lo || out > hi) {
    std::ostringstream range;
    range << lo << ".." << hi;
    return core::makeError(where() + ": bad value " + quoted(*v) + " for " + quoted(key) + " (expected a number in " +
                           range.str() + ")");
  }
  return out;
}

}  // namespace arsurf::scene
