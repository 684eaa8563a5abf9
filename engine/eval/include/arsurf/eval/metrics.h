// Segmentation metrics against ground truth: Hoover et al. 1996, IoU-matched precision/recall/F1, and the
// weighted overlap (segmentation covering).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace arsurf::eval {

// Hoover, Jean-Baptiste, Jiang et al., "An experimental comparison of range image segmentation algorithms"
// (PAMI 1996): with overlap O_mn between ground-truth region m and machine region n and tolerance T,
//   correct detection   O_mn >= T|m| and O_mn >= T|n| (one to one);
//   over-segmentation   one m to several n, each O >= T|n|, their sum >= T|m|;
//   under-segmentation  one n to several m, each O >= T|m|, their sum >= T|n|;
//   missed / noise      ground-truth / machine regions in none of the above.
struct HooverScores {
  double tolerance = 0.8;
  int groundTruthRegions = 0;
  int machineRegions = 0;
  int correct = 0;
  int overSegmented = 0;   // ground-truth regions over-segmented
  int underSegmented = 0;  // machine regions that under-segment
  int missed = 0;
  int noise = 0;
};

struct MatchScores {
  double iouThreshold = 0.75;
  int matched = 0;  // ground-truth / machine pairs with IoU >= threshold (one to one for thresholds > 0.5)
  double precision = 0.0, recall = 0.0, f1 = 0.0;
};

// Per ground-truth region: how well it was found.
struct RegionScore {
  std::uint32_t label = 0;          // ground-truth label
  std::uint32_t points = 0;
  std::uint32_t bestMachine = 0;    // machine label of the best IoU (0 = none)
  double bestIou = 0.0;
  bool correct = false;             // a Hoover correct detection at the report's tolerance
};

struct EvalReport {
  std::uint32_t evaluatedPoints = 0;  // points with a ground-truth label other than 0
  HooverScores hoover;                // at the requested tolerance
  MatchScores match;
  double weightedOverlap = 0.0;       // Σ_m |m| · max_n IoU(m, n) / Σ_m |m|
  std::vector<RegionScore> regions;   // sorted by label
};

struct EvalOptions {
  double tolerance = 0.8;
  double iouThreshold = 0.75;
  std::uint32_t minRegionPoints = 0;  // ground-truth regions smaller than this are left out of every score
};

// Scores a machine labelling against a ground truth over the same points (equal spans). Points whose ground-truth
// label is 0 are ignored; machine label 0 is "no surface" (not a region).
EvalReport evaluate(std::span<const std::uint32_t> groundTruth, std::span<const std::uint32_t> machine,
                    const EvalOptions& options = {});

// mOSD labels: 1–9 are parts of the table, L >= 10 are parts of object L/10 − 1. Maps every part to its whole:
// the table to 1, object k to 10·(k + 1). 0 stays 0.
std::vector<std::uint32_t> mergeMosdParts(std::span<const std::uint32_t> labels);

}  // namespace arsurf::eval
