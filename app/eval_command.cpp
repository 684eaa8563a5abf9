// `arsurf eval`: align a prediction with its ground truth point by point and print the scores.
#include <cmath>
#include <cstdio>

#include "arsurf/eval/metrics.h"
#include "arsurf/eval/report_json.h"
#include "arsurf/io/outputs.h"
#include "cli/command_line.h"
#include "commands.h"
#include "input.h"

namespace arsurf::app {
namespace {

// Outputs keep the input's order: the same points (PCD), or the valid points only (PLY). Finds which one `pred` is
// and returns the ground-truth labels of the points `pred` holds, checking that the coordinates agree.
core::Result<std::vector<std::uint32_t>> alignedGroundTruth(const core::Cloud& gt, const core::Cloud& pred) {
  std::vector<std::size_t> index;  // pred point k is gt point index[k]
  index.reserve(gt.size());
  if (pred.size() == gt.size()) {
    for (std::size_t i = 0; i < gt.size(); ++i) index.push_back(i);
  } else if (pred.size() == gt.validCount()) {
    for (std::size_t i = 0; i < gt.size(); ++i)
      if (gt.isValid(i)) index.push_back(i);
  } else {
    return core::makeError("the prediction has " + std::to_string(pred.size()) + " points, the ground truth " +
                           std::to_string(gt.size()) + " (" + std::to_string(gt.validCount()) +
                           " valid): they are not the same points");
  }
  std::vector<std::uint32_t> labels(pred.size(), 0);
  for (std::size_t k = 0; k < pred.size(); ++k) {
    const std::size_t i = index[k];
    if (gt.isValid(i) != pred.isValid(k) ||
        (gt.isValid(i) && (gt.positions[i] - pred.positions[k]).norm() > 1e-3f))
      return core::makeError("point " + std::to_string(k) + " of the prediction is not at point " +
                             std::to_string(i) + " of the ground truth: they are not the same points");
    labels[k] = gt.isValid(i) ? gt.labels[i] : 0;
  }
  return labels;
}

}  // namespace

int runEval(const EvalOptions& o) {
  io::OutputSet outputs;
  if (auto st = outputs.claim(o.json); !st) return fail(st.error().message);
  auto gt = loadInput(o.groundTruth);
  if (!gt) return fail(gt.error().message);
  if (!gt->hasLabels()) return fail(o.groundTruth + ": no label field: not a ground truth");
  auto pred = loadInput(o.prediction);
  if (!pred) return fail(pred.error().message);
  if (!pred->hasLabels()) return fail(o.prediction + ": no label field: not a labelled prediction");

  auto gtLabels = alignedGroundTruth(gt.value(), pred.value());
  if (!gtLabels) return fail(o.prediction + " vs " + o.groundTruth + ": " + gtLabels.error().message);
  std::vector<std::uint32_t> truth = std::move(gtLabels).value();
  if (o.mergeParts) truth = eval::mergeMosdParts(truth);

  eval::EvalOptions opt;
  opt.tolerance = o.tolerance;
  opt.iouThreshold = o.iou;
  opt.minRegionPoints = o.minRegionPoints;
  const eval::EvalReport report = eval::evaluate(truth, pred->labels, opt);
  std::fputs(eval::toText(report).c_str(), stdout);
  if (!o.json.empty()) {
    io::Json j = io::jsonHeader("eval", o.prediction);
    j["ground_truth"] = o.groundTruth;
    j["ground_truth_parts_merged"] = o.mergeParts;
    j["min_region_points"] = o.minRegionPoints;
    const io::Json scores = eval::reportJson(report);
    for (auto it = scores.begin(); it != scores.end(); ++it) j[it.key()] = *it;
    if (auto st = outputs.write(o.json, io::textWriter(io::jsonText(j))); !st) return fail(st.error().message);
  }
  if (auto st = outputs.commit(); !st) return fail(st.error().message);
  printWrote(o.json);
  return kExitDone;
}


cli::Command cli::addEvalCommand(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "score a labelled prediction against a labelled ground truth");
  cmd->add_option("--gt", o->groundTruth, "ground truth: a cloud with a label field, or builtin:NAME")->required();
  cmd->add_option("PRED", o->prediction, "prediction: a cloud with a label field (e.g. arsurf detect -o)")->required();
  cmd->add_option("--json", o->json, "the scores as JSON (docs/json.md); - for standard output");
  cmd->add_flag("--gt-merge-parts", o->mergeParts, "mOSD: merge the parts of the table and of each object");
  cmd->add_option("--tolerance", o->tolerance, "Hoover tolerance T in (0.5, 1]")->capture_default_str();
  cmd->add_option("--iou", o->iou, "IoU threshold of a match, in (0.5, 1]")->capture_default_str();
  cmd->add_option("--min-region-points", o->minRegionPoints, "ignore smaller ground-truth regions")
      ->capture_default_str();
  return {cmd, [o] {
            if (!(o->tolerance > 0.5 && o->tolerance <= 1.0)) return usage("--tolerance must be in (0.5, 1]");
            if (!(o->iou > 0.5 && o->iou <= 1.0)) return usage("--iou must be in (0.5, 1]");
            return runEval(*o);
          }};
}

}  // namespace arsurf::app
