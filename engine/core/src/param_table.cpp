// The detector's parameter table (param_table.h).
#include "arsurf/core/param_table.h"

#include <array>
#include <cmath>
#include <limits>

#include "arsurf/core/parse.h"

namespace arsurf::core {
namespace {

using M = SupervoxelParams::Method;
using CT = SupervoxelParams::CameraTransform;

constexpr std::string_view kBuilders[] = {"fast", "vccs"};
constexpr std::string_view kBuilderLabels[] = {"fast", "VCCS"};
constexpr std::string_view kCameraTransforms[] = {"auto", "on", "off"};
constexpr double kAnySeed = double(std::numeric_limits<std::uint64_t>::max());

// Each row names what it has; the rest keep ParamSpec's defaults. GCC 12 warns of every member a designated
// initializer leaves out (GCC 14 no longer does), which here is the point.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
const std::array kTable = {
    ParamSpec{.name = "mu",
              .option = "--mu",
              .jsonKey = "mu",
              .unit = "",
              .help = "curved weighting μ in [0, 1]: 0 planar, higher lets surfaces bend",
              .stage = Stage::Growing,
              .lo = 0.0,
              .hi = 1.0,
              .control = {.label = "mu",
                          .lo = 0.0f,
                          .hi = 1.0f,
                          .format = "%.2f",
                          .tooltip = "curved weighting: 0 planar, higher lets surfaces bend"},
              .real = [](DetectParams& p) { return &p.growing.mu; }},
    ParamSpec{.name = "angle",
              .option = "--angle",
              .jsonKey = "angle_deg",
              .unit = " degrees",
              .help = "growing threshold angle, degrees (t = cos angle)",
              .stage = Stage::Growing,
              .lo = 0.0,
              .hi = 90.0,
              .control = {.label = "angle (deg)", .lo = 1.0f, .hi = 89.0f, .format = "%.1f"},
              .real = [](DetectParams& p) { return &p.growing.angleDeg; }},
    ParamSpec{.name = "seed",
              .option = "--seed",
              .jsonKey = "seed",
              .unit = "",
              .help = "random seed of the seed picking",
              .stage = Stage::Growing,
              .lo = 0.0,
              .hi = kAnySeed,
              .control = {.label = "seed"},
              .count = [](DetectParams& p) { return &p.growing.seed; }},
    ParamSpec{
        .name = "supervoxel builder",
        .option = "--supervoxels",
        .jsonKey = "",  // written once, at the top of the JSON ("supervoxel_builder")
        .unit = "",
        .help = "supervoxel builder: fast (image cells for depth frames, an octree for other clouds; the "
                "default) or vccs (PCL's VCCS, the paper's reference)",
        .stage = Stage::Supervoxels,
        .words = kBuilders,
        .control = {.label = "builder",
                    .wordLabels = kBuilderLabels,
                    .tooltip = "the paper's supervoxels (PCL's VCCS): the reference, 10-30x slower than fast"},
        .word = [](const DetectParams& p) { return p.supervoxels.method == M::Vccs ? kBuilders[1] : kBuilders[0]; },
        .setWord = [](DetectParams& p,
                      std::string_view w) { p.supervoxels.method = w == kBuilders[1] ? M::Vccs : M::Fast; }},
    ParamSpec{.name = "voxel resolution",
              .option = "--voxel",
              .jsonKey = "voxel_resolution_m",
              .unit = " m",
              .help = "VCCS voxel resolution, m",
              .stage = Stage::Supervoxels,
              .lo = 1e-4,
              .hi = 10.0,
              .control = {.label = "voxel (m)", .lo = 0.004f, .hi = 0.1f, .format = "%.3f", .logarithmic = true},
              .real = [](DetectParams& p) { return &p.supervoxels.voxelResolution; }},
    ParamSpec{
        .name = "seed resolution",
        .option = "--seed-resolution",
        .jsonKey = "seed_resolution_m",
        .unit = " m",
        .help = "VCCS seed resolution, m",
        .stage = Stage::Supervoxels,
        .lo = 1e-4,
        .hi = 100.0,
        .control = {.label = "seed resolution (m)", .lo = 0.02f, .hi = 0.6f, .format = "%.3f", .logarithmic = true},
        .real = [](DetectParams& p) { return &p.supervoxels.seedResolution; }},
    ParamSpec{.name = "spatial weight",
              .option = "--spatial-weight",
              .jsonKey = "spatial_weight",
              .unit = "",
              .help = "VCCS spatial weight",
              .stage = Stage::Supervoxels,
              .lo = 0.0,
              .hi = 1e6,
              .control = {.label = "spatial weight", .lo = 0.0f, .hi = 4.0f, .format = "%.2f"},
              .real = [](DetectParams& p) { return &p.supervoxels.spatialWeight; }},
    ParamSpec{.name = "normal weight",
              .option = "--normal-weight",
              .jsonKey = "normal_weight",
              .unit = "",
              .help = "VCCS normal weight",
              .stage = Stage::Supervoxels,
              .lo = 0.0,
              .hi = 1e6,
              .control = {.label = "normal weight", .lo = 0.0f, .hi = 8.0f, .format = "%.2f"},
              .real = [](DetectParams& p) { return &p.supervoxels.normalWeight; }},
    ParamSpec{.name = "colour weight",
              .option = "--color-weight",
              .jsonKey = "color_weight",
              .unit = "",
              .help = "VCCS colour weight",
              .stage = Stage::Supervoxels,
              .lo = 0.0,
              .hi = 1e6,
              .control = {.label = "colour weight", .lo = 0.0f, .hi = 4.0f, .format = "%.2f"},
              .real = [](DetectParams& p) { return &p.supervoxels.colorWeight; }},
    ParamSpec{.name = "camera transform",
              .option = "--camera-transform",
              .jsonKey = "camera_transform",
              .unit = "",
              .help = "VCCS single-camera transform: auto (on for organized clouds), on, off",
              .stage = Stage::Supervoxels,
              .words = kCameraTransforms,
              .word =
                  [](const DetectParams& p) {
                    const CT t = p.supervoxels.cameraTransform;
                    return t == CT::On    ? kCameraTransforms[1]
                           : t == CT::Off ? kCameraTransforms[2]
                                          : kCameraTransforms[0];
                  },
              .setWord =
                  [](DetectParams& p, std::string_view w) {
                    p.supervoxels.cameraTransform = w == kCameraTransforms[1]   ? CT::On
                                                    : w == kCameraTransforms[2] ? CT::Off
                                                                                : CT::Auto;
                  }},
    ParamSpec{.name = "min supervoxels",
              .option = "--min-supervoxels",
              .jsonKey = "min_supervoxels",
              .unit = "",
              .help = "candidates with fewer supervoxels are noise",
              .stage = Stage::Refinement,
              .lo = 1.0,
              .hi = 1e6,
              .control = {.label = "min supervoxels", .lo = 1.0f, .hi = 50.0f},
              .integer = [](DetectParams& p) { return &p.refine.minSupervoxels; }},
    ParamSpec{.name = "merge angle",
              .option = "--merge-angle",
              .jsonKey = "merge_angle_deg",
              .unit = " degrees",
              .help = "planar recombination: max angle between normals, degrees",
              .stage = Stage::Refinement,
              .lo = 0.0,
              .hi = 90.0,
              .control = {.label = "merge angle (deg)", .lo = 0.0f, .hi = 45.0f, .format = "%.1f"},
              .real = [](DetectParams& p) { return &p.refine.mergeAngleDeg; }},
    ParamSpec{.name = "merge distance",
              .option = "--merge-distance",
              .jsonKey = "merge_distance_m",
              .unit = " m",
              .help = "planar recombination: max plane distance, m",
              .stage = Stage::Refinement,
              .lo = 0.0,
              .hi = 100.0,
              .control = {.label = "merge distance (m)", .lo = 0.0f, .hi = 0.3f, .format = "%.3f"},
              .real = [](DetectParams& p) { return &p.refine.mergeDistance; }},
    ParamSpec{.name = "plane RMS sigmas",
              .option = "--plane-rms",
              .jsonKey = "plane_rms_sigmas",
              .unit = "",
              .help = "plane test: max RMS distance to the plane, in sensor σ",
              .stage = Stage::Refinement,
              .lo = 0.0,
              .hi = 1e3,
              .openLow = true,
              .real = [](DetectParams& p) { return &p.refine.planeRmsSigmas; }},
    ParamSpec{.name = "plane normal spread",
              .option = "--plane-spread",
              .jsonKey = "plane_normal_spread_deg",
              .unit = " degrees",
              .help = "plane test: max spread of supervoxel normals, degrees",
              .stage = Stage::Refinement,
              .lo = 0.0,
              .hi = 90.0,
              .real = [](DetectParams& p) { return &p.refine.planeNormalSpreadDeg; }},
    ParamSpec{.name = "noise sigma",
              .option = "--noise-sigma",
              .jsonKey = "noise_sigma_m",
              .unit = " m",
              .help = "least σ (m) for clouds without a sensor (prebuilt models), whose σ is measured from the "
                      "data; 0: as measured",
              .stage = Stage::Refinement,
              .lo = 0.0,
              .hi = 10.0,
              .real = [](DetectParams& p) { return &p.refine.noiseSigma; }},
    ParamSpec{.name = "up",
              .option = "--up",
              .jsonKey = "up",
              .unit = "",
              .help = "\"up\" as x,y,z (default: the cloud's own, else the sensor's -y, else +z)",
              .stage = Stage::Description,
              .vector = [](DetectParams& p) { return &p.describe.up; }},
    ParamSpec{.name = "orientation tolerance",
              .option = "",  // not on the command line: horizontal / vertical within 15° is what the JSON says
              .jsonKey = "orientation_tolerance_deg",
              .unit = " degrees",
              .help = "a surface is horizontal or vertical within this angle, degrees",
              .stage = Stage::Description,
              .lo = 0.0,
              .hi = 45.0,
              .real = [](DetectParams& p) { return &p.describe.orientationToleranceDeg; }},
    ParamSpec{.name = "threads",
              .option = "--threads",
              .jsonKey = "",  // not written: the result is the same with any
              .unit = "",
              .help = "threads for the description's per-point pass, 1..8 (the result is the same with any)",
              .stage = Stage::Description,
              .lo = 1.0,
              .hi = 8.0,
              .integer = [](DetectParams& p) { return &p.describe.threads; }},
};
#pragma GCC diagnostic pop

}  // namespace

std::string_view toString(Stage s) {
  switch (s) {
    case Stage::Supervoxels:
      return "supervoxels";
    case Stage::Growing:
      return "growing";
    case Stage::Refinement:
      return "refinement";
    case Stage::Description:
      return "description";
  }
  return "description";
}

double ParamSpec::number(const DetectParams& p) const {
  auto& q = const_cast<DetectParams&>(p);  // the accessors only read here
  if (real) return double(*real(q));
  if (integer) return double(*integer(q));
  if (count) return double(*count(q));
  return std::numeric_limits<double>::quiet_NaN();
}

std::span<const ParamSpec> detectParamTable() {
  return kTable;
}

const ParamSpec* findParam(std::string_view key) {
  for (const ParamSpec& s : kTable)
    if (s.name == key || (!s.option.empty() && s.option == key) || (!s.jsonKey.empty() && s.jsonKey == key)) return &s;
  return nullptr;
}

std::optional<std::string> setFromText(const ParamSpec& spec, DetectParams& p, std::string_view text) {
  if (spec.vector) {
    const auto v = parseVector3(std::string(text));
    if (!v) return std::string(spec.option) + " takes x,y,z (three numbers), got '" + std::string(text) + "'";
    *spec.vector(p) = *v;
    return std::nullopt;
  }
  if (spec.setWord) {
    for (std::string_view w : spec.words)
      if (w == text) {
        spec.setWord(p, w);
        return std::nullopt;
      }
    std::string list;
    for (std::string_view w : spec.words) list += (list.empty() ? "" : ", ") + std::string(w);
    return std::string(spec.name) + " must be one of " + list + ", got '" + std::string(text) + "'";
  }
  return std::string(spec.name) + " is a number, not a word";
}

}  // namespace arsurf::core
