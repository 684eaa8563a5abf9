// Range checks for the detector's parameters.
#include "arsurf/core/params.h"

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
  const auto& sv = p.supervoxels;
  const auto& g = p.growing;
  const auto& r = p.refine;
  for (auto check : {
           range("voxel resolution", sv.voxelResolution, 1e-4, 10.0, " m"),
           range("seed resolution", sv.seedResolution, 1e-4, 100.0, " m"),
           range("colour weight", sv.colorWeight, 0.0, 1e6, ""),
           range("spatial weight", sv.spatialWeight, 0.0, 1e6, ""),
           range("normal weight", sv.normalWeight, 0.0, 1e6, ""),
           range("mu", g.mu, 0.0, 1.0, ""),
           range("angle", g.angleDeg, 0.0, 90.0, " degrees"),
           range("min supervoxels", r.minSupervoxels, 1.0, 1e6, ""),
           range("merge angle", r.mergeAngleDeg, 0.0, 90.0, " degrees"),
           range("merge distance", r.mergeDistance, 0.0, 100.0, " m"),
           positive("plane RMS sigmas", r.planeRmsSigmas, 1e3, ""),
           range("plane normal spread", r.planeNormalSpreadDeg, 0.0, 90.0, " degrees"),
           range("noise sigma", r.noiseSigma, 0.0, 10.0, " m"),
           range("orientation tolerance", p.describe.orientationToleranceDeg, 0.0, 45.0, " degrees"),
           range("threads", double(p.describe.threads), 1.0, 8.0, ""),
       }) {
    if (check) return check;
  }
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
