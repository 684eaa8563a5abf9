// Unit tests of evaluate(), checkOptions() and mergeMosdParts() on hand-built label arrays.
#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "arsurf/eval/metrics.h"

namespace arsurf::eval {
namespace {

using Labels = std::vector<std::uint32_t>;

// A label array written as runs: {{label, count}, ...}. Point order does not matter to any metric, so runs are
// as general as any arrangement.
Labels runs(std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> list) {
  Labels out;
  for (const auto& [label, count] : list) out.insert(out.end(), count, label);
  return out;
}

EvalOptions atTolerance(double t) {
  EvalOptions o;
  o.tolerance = t;
  return o;
}

// Ground truth relabelled one to one (with arbitrary, sparse uint32 labels): every O_mn = |m| = |n|, so by the
// definitions every region is a correct detection at any T, every IoU is 1, P = R = F1 = 1 and the covering is 1.
TEST(Evaluate, PerfectMatchIsAllCorrect) {
  const Labels gt = runs({{1, 10}, {2, 20}, {4000000000u, 30}});
  const Labels machine = runs({{7, 10}, {0xFFFFFFFFu, 20}, {123456, 30}});
  const EvalReport r = evaluate(gt, machine);

  EXPECT_EQ(r.evaluatedPoints, 60u);
  EXPECT_EQ(r.hoover.groundTruthRegions, 3);
  EXPECT_EQ(r.hoover.machineRegions, 3);
  EXPECT_EQ(r.hoover.correct, 3);
  EXPECT_EQ(r.hoover.overSegmented, 0);
  EXPECT_EQ(r.hoover.underSegmented, 0);
  EXPECT_EQ(r.hoover.missed, 0);
  EXPECT_EQ(r.hoover.noise, 0);
  EXPECT_EQ(r.match.matched, 3);
  EXPECT_DOUBLE_EQ(r.match.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.match.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.match.f1, 1.0);
  EXPECT_DOUBLE_EQ(r.weightedOverlap, 1.0);

  // Sorted by ground-truth label, each with its relabelled partner.
  ASSERT_EQ(r.regions.size(), 3u);
  const std::uint32_t labels[] = {1, 2, 4000000000u};
  const std::uint32_t partners[] = {7, 0xFFFFFFFFu, 123456};
  const std::uint32_t sizes[] = {10, 20, 30};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.regions[i].label, labels[i]);
    EXPECT_EQ(r.regions[i].points, sizes[i]);
    EXPECT_EQ(r.regions[i].bestMachine, partners[i]);
    EXPECT_DOUBLE_EQ(r.regions[i].bestIou, 1.0);
    EXPECT_TRUE(r.regions[i].correct);
  }
}

// |m| = 20 split 10 / 10: O = 10 < 0.8·20, so no correct detection; each O = 10 >= 0.8·|n_i| = 8 and the sum
// 20 >= 0.8·20 = 16, so one over-segmentation consuming both machine regions. Each IoU = 10 / (20 + 10 - 10) =
// 1/2 < 0.75: no match, P = R = F1 = 0, covering = 1/2.
TEST(Evaluate, FiftyFiftySplitIsOverSegmentation) {
  const Labels gt = runs({{1, 20}});
  const Labels machine = runs({{5, 10}, {6, 10}});
  const EvalReport r = evaluate(gt, machine, atTolerance(0.8));

  EXPECT_EQ(r.hoover.correct, 0);
  EXPECT_EQ(r.hoover.overSegmented, 1);
  EXPECT_EQ(r.hoover.machineInOver, 2);
  EXPECT_EQ(r.hoover.underSegmented, 0);
  EXPECT_EQ(r.hoover.missed, 0);
  EXPECT_EQ(r.hoover.noise, 0);
  EXPECT_EQ(r.match.matched, 0);
  EXPECT_DOUBLE_EQ(r.match.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.match.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.match.f1, 0.0);
  EXPECT_DOUBLE_EQ(r.weightedOverlap, 0.5);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_FALSE(r.regions[0].correct);
  EXPECT_DOUBLE_EQ(r.regions[0].bestIou, 0.5);
  EXPECT_EQ(r.regions[0].bestMachine, 5u);  // a tie between 5 and 6 goes to the smaller label
}

// |m| = 20 split 17 / 3. At T = 0.8: 17 >= 0.8·20 = 16 and 17 >= 0.8·17, a correct detection; the 3-point part
// is then left over (its ground-truth region is already classified), so it is noise. At T = 0.9: 17 < 18, no
// correct detection; each part lies wholly in m (O = |n_i|) and the sum 20 >= 18, so an over-segmentation.
TEST(Evaluate, ToleranceDecidesBetweenCorrectAndOverSegmented) {
  const Labels gt = runs({{1, 20}});
  const Labels machine = runs({{5, 17}, {6, 3}});

  const EvalReport loose = evaluate(gt, machine, atTolerance(0.8));
  EXPECT_EQ(loose.hoover.correct, 1);
  EXPECT_EQ(loose.hoover.noise, 1);
  EXPECT_EQ(loose.hoover.overSegmented, 0);
  EXPECT_EQ(loose.hoover.machineInOver, 0);
  EXPECT_TRUE(loose.regions[0].correct);

  const EvalReport strict = evaluate(gt, machine, atTolerance(0.9));
  EXPECT_EQ(strict.hoover.correct, 0);
  EXPECT_EQ(strict.hoover.noise, 0);
  EXPECT_EQ(strict.hoover.overSegmented, 1);
  EXPECT_EQ(strict.hoover.machineInOver, 2);
  EXPECT_FALSE(strict.regions[0].correct);
}

// |m| = 20: parts of 10 and 8, 2 points unlabelled (machine 0, still in |m|). The parts sum to 18 = 0.9·20: an
// over-segmentation at T = 0.8 and 0.9, but not at T = 0.95 (18 < 19), where m is missed and both parts are noise.
TEST(Evaluate, OverSegmentationNeedsTheSumAboveTolerance) {
  const Labels gt = runs({{1, 20}});
  const Labels machine = runs({{5, 10}, {6, 8}, {0, 2}});

  for (double t : {0.8, 0.9}) {
    const EvalReport r = evaluate(gt, machine, atTolerance(t));
    EXPECT_EQ(r.hoover.overSegmented, 1) << "T = " << t;
    EXPECT_EQ(r.hoover.machineInOver, 2) << "T = " << t;
  }
  const EvalReport r = evaluate(gt, machine, atTolerance(0.95));
  EXPECT_EQ(r.hoover.overSegmented, 0);
  EXPECT_EQ(r.hoover.missed, 1);
  EXPECT_EQ(r.hoover.noise, 2);
}

// Two regions of 10 merged into one machine region of 20: each O = 10 = |m_i| >= T|m_i| and the sum 20 >= T·20,
// while 10 < 0.8·20 rules out a correct detection: one under-segmentation consuming both ground-truth regions.
// IoU = 10 / 20 for both: no match; covering = 1/2.
TEST(Evaluate, MergedRegionsAreUnderSegmentation) {
  const Labels gt = runs({{1, 10}, {2, 10}});
  const Labels machine = runs({{5, 20}});
  const EvalReport r = evaluate(gt, machine, atTolerance(0.8));

  EXPECT_EQ(r.hoover.correct, 0);
  EXPECT_EQ(r.hoover.underSegmented, 1);
  EXPECT_EQ(r.hoover.truthInUnder, 2);
  EXPECT_EQ(r.hoover.overSegmented, 0);
  EXPECT_EQ(r.hoover.missed, 0);
  EXPECT_EQ(r.hoover.noise, 0);
  EXPECT_EQ(r.match.matched, 0);
  EXPECT_DOUBLE_EQ(r.weightedOverlap, 0.5);
}

// Region 2 has only machine label 0 on it: no overlap with any machine region, so it is missed, with best IoU 0
// and no best machine label. Region 1 is found exactly. P = 1/1, R = 1/2, F1 = 2·1·(1/2) / (3/2) = 2/3;
// covering = (10·1 + 10·0) / 20 = 1/2.
TEST(Evaluate, RegionWithoutMachineRegionIsMissed) {
  const Labels gt = runs({{1, 10}, {2, 10}});
  const Labels machine = runs({{5, 10}, {0, 10}});
  const EvalReport r = evaluate(gt, machine);

  EXPECT_EQ(r.hoover.machineRegions, 1);
  EXPECT_EQ(r.hoover.correct, 1);
  EXPECT_EQ(r.hoover.missed, 1);
  EXPECT_EQ(r.hoover.noise, 0);
  EXPECT_DOUBLE_EQ(r.match.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.match.recall, 0.5);
  EXPECT_DOUBLE_EQ(r.match.f1, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.weightedOverlap, 0.5);
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_EQ(r.regions[1].bestMachine, 0u);
  EXPECT_DOUBLE_EQ(r.regions[1].bestIou, 0.0);
  EXPECT_FALSE(r.regions[1].correct);
}

// Machine region 9 lies only on ground-truth label 0: by the definition it is not a machine region at all, so it
// is neither noise nor counted in the precision's denominator (P = 1/1, not 1/2).
TEST(Evaluate, MachineRegionOnIgnoredPointsIsNotARegion) {
  const Labels gt = runs({{0, 10}, {1, 10}});
  const Labels machine = runs({{9, 10}, {5, 10}});
  const EvalReport r = evaluate(gt, machine);

  EXPECT_EQ(r.evaluatedPoints, 10u);
  EXPECT_EQ(r.hoover.machineRegions, 1);
  EXPECT_EQ(r.hoover.noise, 0);
  EXPECT_EQ(r.hoover.correct, 1);
  EXPECT_DOUBLE_EQ(r.match.precision, 1.0);
}

// Machine region 5 covers region 1 (10 points) and 10 ignored points. Ignored points count in no size, so |n| = 10,
// O = 10: a correct detection with IoU 1. (Counting them would give |n| = 20 and IoU 1/2.)
TEST(Evaluate, GroundTruthZeroPointsAreIgnored) {
  const Labels gt = runs({{1, 10}, {0, 10}});
  const Labels machine = runs({{5, 20}});
  const EvalReport r = evaluate(gt, machine);

  EXPECT_EQ(r.evaluatedPoints, 10u);
  EXPECT_EQ(r.hoover.correct, 1);
  EXPECT_EQ(r.hoover.noise, 0);
  EXPECT_EQ(r.match.matched, 1);
  EXPECT_DOUBLE_EQ(r.regions[0].bestIou, 1.0);
  EXPECT_DOUBLE_EQ(r.weightedOverlap, 1.0);
}

// Machine label 0 points do count in their ground-truth region: |m| = 10, |n| = 8, O = 8, so O / |m| = 0.8 (a
// correct detection at T = 0.8, the bound being inclusive) and IoU = 8 / (10 + 8 - 8) = 0.8 >= 0.75.
TEST(Evaluate, MachineZeroPointsCountInTheGroundTruthSize) {
  const Labels gt = runs({{1, 10}});
  const Labels machine = runs({{5, 8}, {0, 2}});
  const EvalReport r = evaluate(gt, machine, atTolerance(0.8));

  EXPECT_EQ(r.evaluatedPoints, 10u);
  EXPECT_EQ(r.regions[0].points, 10u);
  EXPECT_EQ(r.hoover.correct, 1);
  EXPECT_DOUBLE_EQ(r.regions[0].bestIou, 0.8);
  EXPECT_EQ(r.match.matched, 1);
}

// O >= T|m| is inclusive also for a T with no exact binary value: 14 of 25 is exactly 0.56, so at T = 0.56 it is a
// correct detection (0.56·25 evaluates to 14.000000000000002 in doubles, which a naive product test would reject);
// at T = 0.57 it is not.
TEST(Evaluate, ToleranceBoundIsInclusiveForDecimalTolerances) {
  const Labels gt = runs({{1, 25}});
  const Labels machine = runs({{5, 14}, {0, 11}});
  EXPECT_EQ(evaluate(gt, machine, atTolerance(0.56)).hoover.correct, 1);
  EXPECT_EQ(evaluate(gt, machine, atTolerance(0.57)).hoover.correct, 0);
}

// Covering by hand. Region 1 (6 points): 4 in machine 5, 2 in machine 6. Region 2 (4 points): 3 in machine 6,
// 1 unlabelled. |5| = 4, |6| = 5. IoU(1,5) = 4/(6+4-4) = 2/3, IoU(1,6) = 2/(6+5-2) = 2/9, IoU(2,6) = 3/(4+5-3) = 1/2.
// Covering = (6·2/3 + 4·1/2) / 10 = 0.6.
TEST(Evaluate, WeightedOverlapByHand) {
  const Labels gt = runs({{1, 6}, {2, 4}});
  const Labels machine = runs({{5, 4}, {6, 2}, {6, 3}, {0, 1}});
  const EvalReport r = evaluate(gt, machine);

  EXPECT_DOUBLE_EQ(r.weightedOverlap, 0.6);
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_EQ(r.regions[0].bestMachine, 5u);
  EXPECT_DOUBLE_EQ(r.regions[0].bestIou, 2.0 / 3.0);
  EXPECT_EQ(r.regions[1].bestMachine, 6u);
  EXPECT_DOUBLE_EQ(r.regions[1].bestIou, 0.5);
}

// Region 2 has 3 points, below minRegionPoints = 5: it is dropped and its points become ignored, so machine
// region 6 (only on those points) is no machine region either. What is left is a one-to-one correct detection.
TEST(Evaluate, MinRegionPointsDropsSmallRegionsFirst) {
  const Labels gt = runs({{1, 10}, {2, 3}});
  const Labels machine = runs({{5, 10}, {6, 3}});
  EvalOptions options;
  options.minRegionPoints = 5;
  const EvalReport r = evaluate(gt, machine, options);

  EXPECT_EQ(r.evaluatedPoints, 10u);
  EXPECT_EQ(r.hoover.groundTruthRegions, 1);
  EXPECT_EQ(r.hoover.machineRegions, 1);
  EXPECT_EQ(r.hoover.correct, 1);
  EXPECT_EQ(r.hoover.noise, 0);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].label, 1u);

  // Without the option the same input has two of each (a region of exactly minRegionPoints is kept).
  options.minRegionPoints = 3;
  EXPECT_EQ(evaluate(gt, machine, options).hoover.groundTruthRegions, 2);
}

// A 2-point region with each point in its own machine region: both IoUs are 1 / (2 + 1 - 1) = 1/2. At threshold
// 0.5 both pairs pass, which would match one region twice, so the one-to-one greedy rule keeps one pair: P = 1/2,
// R = 1. Above 0.5 a region can pass with one partner at most (see metrics.cpp); here none passes at 0.51.
TEST(Evaluate, IouMatchesAreOneToOne) {
  const Labels gt = runs({{1, 2}});
  const Labels machine = runs({{5, 1}, {6, 1}});
  EvalOptions options;
  options.iouThreshold = 0.5;
  const EvalReport half = evaluate(gt, machine, options);
  EXPECT_EQ(half.match.matched, 1);
  EXPECT_DOUBLE_EQ(half.match.precision, 0.5);
  EXPECT_DOUBLE_EQ(half.match.recall, 1.0);

  options.iouThreshold = 0.51;
  EXPECT_EQ(evaluate(gt, machine, options).match.matched, 0);
}

// At or below 0.5 the pairs are taken greedily by decreasing IoU (metrics.h). Region A (10 points): 4 in n1, 6 in
// n2; region B (2 points): both in n2. |n1| = 4, |n2| = 8. IoU(A,n2) = 6/(10+8-6) = 1/2, IoU(A,n1) = 4/10,
// IoU(B,n2) = 2/(2+8-2) = 1/4. At threshold 1/4 all three pass; (A,n2) goes first and uses up both A and n2, so
// one match — not the two that (A,n1) + (B,n2) would give.
TEST(Evaluate, LowIouThresholdMatchesGreedilyByIou) {
  const Labels gt = runs({{1, 4}, {1, 6}, {2, 2}});
  const Labels machine = runs({{10, 4}, {20, 6}, {20, 2}});
  EvalOptions options;
  options.iouThreshold = 0.25;
  const EvalReport r = evaluate(gt, machine, options);
  EXPECT_EQ(r.match.matched, 1);
  EXPECT_DOUBLE_EQ(r.regions[0].bestIou, 0.5);
  EXPECT_EQ(r.regions[0].bestMachine, 20u);
  EXPECT_DOUBLE_EQ(r.regions[1].bestIou, 0.25);
}

// Nothing to evaluate: every score is 0 rather than a division by zero.
TEST(Evaluate, EmptyInputGivesZeros) {
  const EvalReport r = evaluate(Labels{}, Labels{});
  EXPECT_EQ(r.evaluatedPoints, 0u);
  EXPECT_EQ(r.hoover.groundTruthRegions, 0);
  EXPECT_DOUBLE_EQ(r.match.f1, 0.0);
  EXPECT_DOUBLE_EQ(r.weightedOverlap, 0.0);
  EXPECT_TRUE(r.regions.empty());

  const EvalReport allIgnored = evaluate(runs({{0, 5}}), runs({{3, 5}}));
  EXPECT_EQ(allIgnored.hoover.machineRegions, 0);
  EXPECT_DOUBLE_EQ(allIgnored.match.precision, 0.0);
}

// Spans of different length are a programmer error (metrics.h: the caller checks): debug builds assert with a
// hint; release builds return the documented empty report.
TEST(EvaluateDeathTest, DifferentLengthsAreAPreconditionViolation) {
  const Labels gt = runs({{1, 10}});
  const Labels machine = runs({{1, 9}});
  EvalReport r;
  r.evaluatedPoints = 99;  // so that the release check below sees evaluate() overwrite it
  EXPECT_DEBUG_DEATH(r = evaluate(gt, machine), "same points");
#ifdef NDEBUG
  EXPECT_EQ(r.evaluatedPoints, 0u);
  EXPECT_EQ(r.hoover.groundTruthRegions, 0);
  EXPECT_TRUE(r.regions.empty());
#endif
}

// The ranges documented on EvalOptions: T in (0.5, 1], IoU threshold in (0, 1]; NaN is out of range.
TEST(CheckOptions, NamesTheOptionOutOfRange) {
  EXPECT_TRUE(checkOptions(EvalOptions{}).ok());
  EXPECT_TRUE(checkOptions(atTolerance(1.0)).ok());

  const core::Status half = checkOptions(atTolerance(0.5));
  ASSERT_FALSE(half.ok());
  EXPECT_NE(half.error().message.find("tolerance"), std::string::npos) << half.error().message;
  EXPECT_FALSE(checkOptions(atTolerance(1.01)).ok());
  EXPECT_FALSE(checkOptions(atTolerance(std::numeric_limits<double>::quiet_NaN())).ok());

  EvalOptions o;
  o.iouThreshold = 0.0;
  const core::Status zero = checkOptions(o);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().message.find("IoU threshold"), std::string::npos) << zero.error().message;
  o.iouThreshold = 1.0;
  EXPECT_TRUE(checkOptions(o).ok());
}

// The mapping stated in metrics.h: 0 -> 0, 1..9 -> 1 (table), L >= 10 -> 10·(L/10) (one label per object).
TEST(MergeMosdParts, MapsPartsToTheirWhole) {
  const Labels in = {0, 1, 5, 9, 10, 19, 20, 25, 29, 30, 39, 123};
  const Labels expected = {0, 1, 1, 1, 10, 10, 20, 20, 20, 30, 30, 120};
  EXPECT_EQ(mergeMosdParts(in), expected);
  EXPECT_TRUE(mergeMosdParts(Labels{}).empty());
}

}  // namespace
}  // namespace arsurf::eval
