// The shape of a JSON text before anything parses it: how deep it nests and about how many values it holds, so
// that a reader can refuse what a parser would spend its stack or its memory on (glTF models, intrinsics files).
#pragma once

#include <algorithm>
#include <cstdint>
#include <string_view>

namespace arsurf::io::detail {

struct JsonShape {
  int depth = 0;            // the deepest nesting of arrays and objects
  std::uint64_t values = 1;  // arrays, objects, and one more a comma: the values, within one
};

// One pass over `json`. Brackets and commas inside strings are text (a string's escapes, '\"' too, are skipped with
// it); a closing bracket with no opening one does not lower the depth below the top (the parser refuses it).
inline JsonShape jsonShape(std::string_view json) {
  JsonShape s;
  int depth = 0;
  for (std::size_t k = 0; k < json.size(); ++k) {
    switch (json[k]) {
      case '"':
        for (++k; k < json.size() && json[k] != '"'; ++k)
          if (json[k] == '\\') ++k;
        break;
      case '[':
      case '{':
        ++s.values;
        s.depth = std::max(s.depth, ++depth);
        break;
      case ']':
      case '}':
        if (depth > 0) --depth;
        break;
      case ',':
        ++s.values;
        break;
      default:
        break;
    }
  }
  return s;
}

}  // namespace arsurf::io::detail
