// Parsing the small texts users type: comma-separated numbers ("0,-1,0", "525,525,319.5,239.5"), and writing
// numbers back in the same form for messages.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace arsurf::core {

// Exactly `count` comma-separated finite numbers, or std::nullopt (extra characters, too few or too many, NaN/Inf).
std::optional<std::vector<double>> parseNumbers(std::string_view text, std::size_t count);

// "x,y,z": exactly three finite numbers as a vector, or std::nullopt.
std::optional<Eigen::Vector3f> parseVector3(std::string_view text);

// "x, y, z" with two decimals (metres to the centimetre), e.g. "0.15, -0.20, 0.75".
std::string formatVector(const Eigen::Vector3f& v);
// The shortest form of a number (%g): "0.5", "0.05", "1e+03".
std::string formatNumber(double v);

// Text from an input, quoted for a message: in single quotes, bytes that are not printable ASCII shown as '?'
// (a file's escape sequences must not reach the terminal), and cut to its first `max` characters with the total
// given when longer: 'abc…' (10485760 characters). A line of a hostile file is never quoted whole.
std::string quoted(std::string_view text, std::size_t max = 64);

}  // namespace arsurf::core
