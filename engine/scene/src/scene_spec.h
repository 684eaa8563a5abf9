// SceneSpec: a parsed "NAME?key=value&..." built-in scene spec and typed, checked access to its values.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arsurf/core/result.h"

namespace arsurf::scene {

class SceneSpec {
 public:
  // Splits "NAME?k=v&k=v". Errors (empty name, an item without '=', an empty key, a key given twice) name the
  // spec as "builtin:NAME".
  static core::Result<SceneSpec> parse(std::string_view spec);

  const std::string& name() const { return name_; }
  std::string where() const { return "builtin:" + name_; }  // the prefix of every message about this spec

  // An error naming the first key not in `allowed`, with the allowed keys listed; success when all are known.
  core::Status checkKeys(std::initializer_list<std::string_view> allowed) const;

  // Typed values; `fallback` when the key is absent. A value that does not parse or is out of range is an error
  // that names the key, the value and what was expected.
  core::Result<std::uint64_t> getUint64(std::string_view key, std::uint64_t fallback) const;
  core::Result<int> getInt(std::string_view key, int fallback, int lo, int hi) const;
  core::Result<bool> getFlag(std::string_view key, bool fallback) const;  // "0" or "1"
  core::Result<double> getDouble(std::string_view key, double fallback, double lo, double hi) const;

 private:
  const std::string* find(std::string_view key) const;

  std::string name_;
  std::vector<std::pair<std::string, std::string>> values_;
};

}  // namespace arsurf::scene
