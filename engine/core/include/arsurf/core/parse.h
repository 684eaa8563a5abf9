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

}  // namespace arsurf::core
