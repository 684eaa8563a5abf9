// The JSON style of every output (json_style.h).
#include "arsurf/io/json_style.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace arsurf::io {

Json jsonNumber(float v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  for (int digits = 1; digits <= 9; ++digits) {  // 9 significant digits always read back to the same float
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::strtod(buf, nullptr);
}

Json jsonNumber(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

Json jsonVector(const Eigen::Vector3f& v) {
  return Json::array({jsonNumber(v.x()), jsonNumber(v.y()), jsonNumber(v.z())});
}

Json jsonMatrix(const Eigen::Matrix4f& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(jsonNumber(m(r, c)));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json jsonHeader(std::string_view command, std::string_view input) {
  return Json{{"schema", kJsonSchema}, {"command", command}, {"arsurf", ARSURF_VERSION}, {"input", input}};
}

void addJsonFrame(Json& doc, const Eigen::Vector3f& up, std::string_view upSource, std::string_view normalsFace) {
  doc["frame"] = "input";
  doc["up"] = {{"direction", jsonVector(up)}, {"source", upSource}};
  doc["normals_face"] = normalsFace;
}

std::string jsonText(const Json& doc) { return doc.dump(2) + "\n"; }

}  // namespace arsurf::io
