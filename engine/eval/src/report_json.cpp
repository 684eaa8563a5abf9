// toJsonString() and toText(): EvalReport for files and for the terminal. nlohmann stays in this file.
#include "arsurf/eval/report_json.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace arsurf::eval {

std::string toJsonString(const EvalReport& report, int indent) {
  nlohmann::ordered_json j;  // ordered: the file reads in the struct's order, not alphabetically
  j["evaluatedPoints"] = report.evaluatedPoints;
  const HooverScores& h = report.hoover;
  j["hoover"] = {{"tolerance", h.tolerance},           {"groundTruthRegions", h.groundTruthRegions},
                 {"machineRegions", h.machineRegions}, {"correct", h.correct},
                 {"overSegmented", h.overSegmented},   {"underSegmented", h.underSegmented},
                 {"machineInOver", h.machineInOver},   {"truthInUnder", h.truthInUnder},
                 {"missed", h.missed},                 {"noise", h.noise}};
  const MatchScores& m = report.match;
  j["match"] = {{"iouThreshold", m.iouThreshold},
                {"matched", m.matched},
                {"precision", m.precision},
                {"recall", m.recall},
                {"f1", m.f1}};
  j["weightedOverlap"] = report.weightedOverlap;
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (const RegionScore& r : report.regions) {
    regions.push_back({{"label", r.label},
                       {"points", r.points},
                       {"bestMachine", r.bestMachine},
                       {"bestIou", r.bestIou},
                       {"correct", r.correct}});
  }
  j["regions"] = std::move(regions);
  return j.dump(indent);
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
