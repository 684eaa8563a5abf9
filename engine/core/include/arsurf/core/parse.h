// Parsing the small texts users type: comma-separated numbers ("0,-1,0", "525,525,319.5,239.5").
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace arsurf::core {

// Exactly `count` comma-separated finite numbers, or std::nullopt (extra characters, too few or too many, NaN/Inf).
std::optional<std::vector<double>> parseNumbers(std::string_view text, std::size_t count);

}  // namespace arsurf::core
