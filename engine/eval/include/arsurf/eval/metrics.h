// Segmentation metrics against ground truth: Hoover et al. 1996, IoU-matched precision/recall/F1, and the
// weighted overlap (segmentation covering).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "arsurf/core/result.h"

namespace arsurf::eval {

// Hoover, Jean-Baptiste, Jiang et al., "An experimental comparison of range image segmentation algorithms"
// (PAMI 1996): with overlap O_mn between ground-truth region m and machine region n and tolerance T,
//   correct detection   O_mn >= T|m| and O_mn >= T|n| (one to one);
//   over-segmentation   one m to several n, each O >= T|n|, their sum >= T|m|;
//   under-segmentation  one n to several m, each O >= T|m|, their sum >= T|n|;
//   missed / noise      ground-truth / machine regions in none of the above.
// Each region takes part in at most one classification: correct detections are assigned first, then
// over-segmentations, then under-segmentations, each among regions not yet classified. So
//   correct + overSegmented + truthInUnder + missed  == groundTruthRegions and
//   correct + machineInOver + underSegmented + noise == machineRegions.
struct HooverScores {
  double tolerance = 0.8;
  int groundTruthRegions = 0;
  int machineRegions = 0;
  int correct = 0;
  int overSegmented = 0;   // ground-truth regions over-segmented
  int underSegmented = 0;  // machine regions that under-segment
  int machineInOver = 0;   // machine regions that are parts of an over-segmentation
  int truthInUnder = 0;    // ground-truth regions merged by an under-segmentation
  int missed = 0;
  int noise = 0;
};

struct MatchScores {
  double iouThreshold = 0.75;
  // Ground-truth / machine pairs with IoU >= threshold. Above 0.5 such pairs are one to one by themselves; at or
  // below 0.5 a region can pass with several partners, and pairs are then taken greedily by decreasing IoU so that
  // each region is matched at most once (precision and recall stay <= 1).
  int matched = 0;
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
  std::uint32_t evaluatedPoints = 0;  // points with a ground-truth label other than 0 (in a kept region)
  HooverScores hoover;                // at the requested tolerance
  MatchScores match;
  double weightedOverlap = 0.0;       // Σ_m |m| · max_n IoU(m, n) / Σ_m |m|
  std::vector<RegionScore> regions;   // sorted by label
};

struct EvalOptions {
  double tolerance = 0.8;             // Hoover's T, in (0.5, 1]
  double iouThreshold = 0.75;         // in (0, 1]; above 0.5 every region is in at most one matching pair
  std::uint32_t minRegionPoints = 0;  // ground-truth regions smaller than this are left out of every score
};

// An error naming the option when `options` is outside the ranges above (for callers that take them from a user).
core::Status checkOptions(const EvalOptions& options);

// Scores a machine labelling against a ground truth over the same points. Labels are arbitrary (not dense). Points
// whose ground-truth label is 0 are ignored: they count in no region's size, and a machine region is only a region
// if it has a point elsewhere. Machine label 0 is "no surface" (not a region; its points still count in their
// ground-truth region's size). Ground-truth regions with fewer than options.minRegionPoints points are dropped
// first and their points ignored too. Runs in O(points + non-zero overlaps) (an IoU threshold <= 0.5 adds a sort
// of the passing pairs). Returns a value; keeps no reference to the spans.
// Preconditions (programmer errors, the caller checks): groundTruth.size() == machine.size() and
// checkOptions(options).ok(). Debug builds assert; release builds return an empty report (all counts 0) for
// spans of different length, and clamp the options into range.
EvalReport evaluate(std::span<const std::uint32_t> groundTruth, std::span<const std::uint32_t> machine,
                    const EvalOptions& options = {});

// mOSD labels: 1–9 are parts of the table, L >= 10 are parts of object L/10 − 1. Maps every part to its whole:
// the table to 1, object k to 10·(k + 1). 0 stays 0.
std::vector<std::uint32_t> mergeMosdParts(std::span<const std::uint32_t> labels);

}  // namespace arsurf::eval
