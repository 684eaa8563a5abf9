// arsurf: the command line — `arsurf detect`, `arsurf eval` — parsed with CLI11.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <vector>

#include "arsurf/core/parse.h"
#include "arsurf/scene/builtin.h"
#include "commands.h"

namespace {

using arsurf::app::DetectOptions;
using arsurf::app::EvalOptions;

std::string builtinList() {
  std::string s = "Built-in scenes (INPUT = builtin:NAME[?seed=N&noise=0|1]):\n";
  for (const auto& b : arsurf::scene::builtinScenes()) s += "  builtin:" + b.name + "  " + b.description + "\n";
  return s;
}

void addDetectOptions(CLI::App& cmd, DetectOptions& o, std::string& up, std::string& intrinsics,
                      std::string& cameraTransform) {
  auto& sv = o.params.supervoxels;
  auto& g = o.params.growing;
  auto& r = o.params.refine;
  cmd.add_option("INPUT", o.input, "cloud (.pcd .ply), depth image (.png .tif .tiff .pgm) or builtin:NAME")
      ->capture_default_str();
  cmd.add_option("--mu", g.mu, "curved weighting μ in [0, 1]: 0 planar, higher lets surfaces bend")->capture_default_str();
  cmd.add_option("--angle", g.angleDeg, "growing threshold angle, degrees (t = cos angle)")->capture_default_str();
  cmd.add_option("--seed", g.seed, "random seed of the seed picking")->capture_default_str();
  cmd.add_option("--voxel", sv.voxelResolution, "VCCS voxel resolution, m")->capture_default_str();
  cmd.add_option("--seed-resolution", sv.seedResolution, "VCCS seed resolution, m")->capture_default_str();
  cmd.add_option("--color-weight", sv.colorWeight, "VCCS colour weight")->capture_default_str();
  cmd.add_option("--spatial-weight", sv.spatialWeight, "VCCS spatial weight")->capture_default_str();
  cmd.add_option("--normal-weight", sv.normalWeight, "VCCS normal weight")->capture_default_str();
  cmd.add_option("--camera-transform", cameraTransform,
                 "VCCS single-camera transform: auto (on for organized clouds), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd.add_option("--min-supervoxels", r.minSupervoxels, "candidates with fewer supervoxels are noise")
      ->capture_default_str();
  cmd.add_option("--merge-angle", r.mergeAngleDeg, "planar recombination: max angle between normals, degrees")
      ->capture_default_str();
  cmd.add_option("--merge-distance", r.mergeDistance, "planar recombination: max plane distance, m")
      ->capture_default_str();
  cmd.add_option("--plane-rms", r.planeRmsSigmas, "plane test: max RMS distance to the plane, in sensor σ")
      ->capture_default_str();
  cmd.add_option("--plane-spread", r.planeNormalSpreadDeg, "plane test: max spread of supervoxel normals, degrees")
      ->capture_default_str();
  cmd.add_option("--noise-sigma", r.noiseSigma, "σ (m) for clouds without a sensor (prebuilt models)")
      ->capture_default_str();
  cmd.add_option("--up", up, "\"up\" as x,y,z (default: the cloud's own, else the sensor's -y, else +z)");
  cmd.add_option("--color", o.rgbd.color, "RGB-D: colour image for a depth-image INPUT");
  cmd.add_option("--intrinsics", intrinsics, "RGB-D: fx,fy,cx,cy in pixels, or an intrinsics file (.xml, .json)");
  cmd.add_option("--depth-scale", o.rgbd.depthScale, "RGB-D: metres per depth unit (default 0.001)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"arsurf — finds the planar and curved surfaces of the real world in 3-D point clouds.", "arsurf"};
  app.set_version_flag("--version", std::string(ARSURF_VERSION));
  app.require_subcommand(1);
  app.footer(builtinList());

  DetectOptions detect;
  std::string up, intrinsics, cameraTransform = "auto";
  CLI::App* detectCmd = app.add_subcommand("detect", "detect the surfaces of a cloud and export them");
  addDetectOptions(*detectCmd, detect, up, intrinsics, cameraTransform);
  detectCmd->add_option("-o,--out", detect.out, "labelled cloud: .ply (x y z rgb label curvature) or .pcd");
  detectCmd->add_option("--json", detect.json, "per-surface records, parameters and timings as JSON");
  detectCmd->add_flag("--timings", detect.timings, "print a per-stage timing table");
  detectCmd->footer(builtinList());

  EvalOptions eval;
  CLI::App* evalCmd = app.add_subcommand("eval", "score a labelled prediction against a labelled ground truth");
  evalCmd->add_option("--gt", eval.groundTruth, "ground truth: a cloud with a label field, or builtin:NAME")->required();
  evalCmd->add_option("PRED", eval.prediction, "prediction: a cloud with a label field (e.g. arsurf detect -o)")
      ->required();
  evalCmd->add_flag("--json", eval.json, "print the scores as JSON");
  evalCmd->add_flag("--gt-merge-parts", eval.mergeParts, "mOSD: merge the parts of the table and of each object");
  evalCmd->add_option("--tolerance", eval.tolerance, "Hoover tolerance T in (0.5, 1]")->capture_default_str();
  evalCmd->add_option("--iou", eval.iou, "IoU threshold of a match, in (0.5, 1]")->capture_default_str();
  evalCmd->add_option("--min-region-points", eval.minRegionPoints, "ignore smaller ground-truth regions")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "arsurf: error: %s\nRun 'arsurf --help' (or 'arsurf COMMAND --help') for usage.\n", e.what());
    return 2;
  }

  auto usage = [](const std::string& m) {
    std::fprintf(stderr, "arsurf: error: %s\n", m.c_str());
    return 2;
  };
  if (detectCmd->parsed()) {
    if (!up.empty()) {
      const auto v = arsurf::core::parseNumbers(up, 3);
      if (!v) return usage("--up takes x,y,z (three numbers), got '" + up + "'");
      detect.params.describe.up = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]).cast<float>();
    }
    if (!intrinsics.empty()) {
      if (const auto v = arsurf::core::parseNumbers(intrinsics, 4))
        detect.rgbd.intrinsics = arsurf::core::Intrinsics{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
      else if (intrinsics.find(',') == std::string::npos)
        detect.rgbd.intrinsicsFile = intrinsics;
      else
        return usage("--intrinsics takes fx,fy,cx,cy or a file, got '" + intrinsics + "'");
    }
    using CT = arsurf::core::SupervoxelParams::CameraTransform;
    detect.params.supervoxels.cameraTransform =
        cameraTransform == "on" ? CT::On : cameraTransform == "off" ? CT::Off : CT::Auto;
    if (auto bad = arsurf::core::validate(detect.params)) return usage(*bad);
    return arsurf::app::runDetect(detect);
  }
  if (evalCmd->parsed()) {
    if (!(eval.tolerance > 0.5 && eval.tolerance <= 1.0)) return usage("--tolerance must be in (0.5, 1]");
    if (!(eval.iou > 0.5 && eval.iou <= 1.0)) return usage("--iou must be in (0.5, 1]");
    return arsurf::app::runEval(eval);
  }
  return 2;
}
