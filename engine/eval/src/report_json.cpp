// reportJson() and toText(): EvalReport for files and for the terminal.
#include "arsurf/eval/report_json.h"

#include <cstdio>

namespace arsurf::eval {

io::Json reportJson(const EvalReport& report) {
  io::Json j;
  j["evaluated_points"] = report.evaluatedPoints;
  const HooverScores& h = report.hoover;
  j["hoover"] = {{"tolerance", h.tolerance},
                 {"ground_truth_regions", h.groundTruthRegions},
                 {"machine_regions", h.machineRegions},
                 {"correct", h.correct},
                 {"over_segmented", h.overSegmented},
                 {"under_segmented", h.underSegmented},
                 {"machine_in_over", h.machineInOver},
                 {"truth_in_under", h.truthInUnder},
                 {"missed", h.missed},
                 {"noise", h.noise}};
  const MatchScores& m = report.match;
  j["match"] = {{"iou_threshold", m.iouThreshold},
                {"matched", m.matched},
                {"precision", io::jsonNumber(m.precision)},
                {"recall", io::jsonNumber(m.recall)},
                {"f1", io::jsonNumber(m.f1)}};
  j["weighted_overlap"] = io::jsonNumber(report.weightedOverlap);
  io::Json regions = io::Json::array();
  for (const RegionScore& r : report.regions) {
    regions.push_back({{"label", r.label},
                       {"points", r.points},
                       {"best_machine", r.bestMachine},
                       {"best_iou", io::jsonNumber(r.bestIou)},
                       {"correct", r.correct}});
  }
  j["regions"] = std::move(regions);
  return j;
}

std::string toText(const EvalReport& report) {
  const HooverScores& h = report.hoover;
  const MatchScores& m = report.match;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "evaluated points: %u; ground-truth regions: %d; machine regions: %d\n"
                "Hoover at T = %.2f: correct %d, over-segmented %d (into %d), under-segmented %d (of %d), "
                "missed %d, noise %d\n"
                "IoU >= %.2f: matched %d, precision %.3f, recall %.3f, F1 %.3f\n"
                "weighted overlap (covering): %.3f\n",
                report.evaluatedPoints, h.groundTruthRegions, h.machineRegions, h.tolerance, h.correct,
                h.overSegmented, h.machineInOver, h.underSegmented, h.truthInUnder, h.missed, h.noise,
                m.iouThreshold, m.matched, m.precision, m.recall, m.f1, report.weightedOverlap);
  return buf;
}

}  // namespace arsurf::eval
