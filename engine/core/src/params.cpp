// Range checks for the detector's parameters: each one's from the table (param_table.h), then the checks across them.
#include "arsurf/core/params.h"

#include "arsurf/core/param_table.h"

#include <cmath>
#include <sstream>

namespace arsurf::core {
namespace {

std::optional<std::string> range(const char* name, double v, double lo, double hi, const char* unit) {
  if (std::isfinite(v) && v >= lo && v <= hi) return std::nullopt;
  std::ostringstream s;
  s << name << " must be in [" << lo << ", " << hi << "]" << unit << ", got " << v;
  return s.str();
}

std::optional<std::string> positive(const char* name, double v, double hi, const char* unit) {
  if (std::isfinite(v) && v > 0.0 && v <= hi) return std::nullopt;
  std::ostringstream s;
  s << name << " must be in (0, " << hi << "]" << unit << ", got " << v;
  return s.str();
}

}  // namespace

std::optional<std::string> validate(const DetectParams& p) {
  // Each number against its row's range (param_table.cpp); a seed is any count.
  for (const ParamSpec& spec : detectParamTable()) {
    if (!spec.isNumber() || spec.count) continue;
    const std::string name(spec.name), unit(spec.unit);
    const double v = spec.number(p);
    if (auto bad = spec.openLow ? positive(name.c_str(), v, spec.hi, unit.c_str())
                                : range(name.c_str(), v, spec.lo, spec.hi, unit.c_str()))
      return bad;
  }
  const auto& sv = p.supervoxels;
  if (sv.seedResolution < sv.voxelResolution)
    return "seed resolution (" + std::to_string(sv.seedResolution) + " m) must not be below the voxel resolution (" +
           std::to_string(sv.voxelResolution) + " m)";
  if (sv.spatialWeight + sv.normalWeight + sv.colorWeight <= 0.0f)
    return "the colour, spatial and normal weights must not all be 0";
  if (p.describe.up && !(p.describe.up->allFinite() && p.describe.up->norm() > 1e-6f))
    return "up must be a finite, non-zero vector";
  return std::nullopt;
}

}  // namespace arsurf::core
