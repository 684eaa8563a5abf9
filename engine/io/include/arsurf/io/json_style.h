// The one JSON style of arsurf's outputs (docs/json.md; checked against docs/arsurf.schema.json): every command's
// document opens with the same header, names its units in its keys (`_m`, `_m2`, `_per_m`, `_deg`, `_ms`, `_fps`),
// writes numbers without float noise, and says which frame its positions are in and which "up" it judged by.
//
// The one public header that includes nlohmann::json: it is what the commands build their documents with.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace arsurf::io {

// Keys in the order written, so a document reads top-down (header, parameters, results).
using Json = nlohmann::ordered_json;

// The version of the document layout; docs/json.md says what changes it.
inline constexpr int kJsonSchema = 1;

// A float as the shortest decimal that reads back to the same float (0.88f is 0.88, not 0.8799999952316284);
// NaN and infinities as null ("unknown").
Json jsonNumber(float v);
// A double as it is (nlohmann writes the shortest decimal that reads back to it: 0.5, 1/3 in full); NaN and
// infinities as null. A float widened to a double first would carry its noise: call the float overload.
Json jsonNumber(double v);
// A position or direction as [x, y, z], each as jsonNumber(float).
Json jsonVector(const Eigen::Vector3f& v);

// A 4×4 transform as four rows of four numbers (row-major: the first row is x' = m00·x + m01·y + m02·z + m03).
Json jsonMatrix(const Eigen::Matrix4f& m);

// The header every document starts with: {"schema": 1, "command": …, "arsurf": version, "input": …}.
Json jsonHeader(std::string_view command, std::string_view input);

// What the positions of a document mean: "frame": "input" (the input's own coordinates, metres, right-handed),
// "up": {"direction", "source"} (the up the detector judged orientations by, and where it came from), and
// "normals_face" (what every surface normal, and so every plane's sign, faces: "sensor" or "centre").
void addJsonFrame(Json& doc, const Eigen::Vector3f& up, std::string_view upSource, std::string_view normalsFace);

// The document as text: two-space indents, a final newline.
std::string jsonText(const Json& doc);

}  // namespace arsurf::io
