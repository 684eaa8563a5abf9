// Property test of evaluate(): random seeded labellings against a brute-force reference written from the definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include "arsurf/core/rng.h"
#include "arsurf/eval/metrics.h"

namespace arsurf::eval {
namespace {

using Labels = std::vector<std::uint32_t>;

struct Labelling {
  Labels truth, machine;
};

// Ground truth as runs of sparse labels with ignored (0) runs between some of them; the machine labelling copies,
// splits, merges with the previous region, drops, or sprinkles noise on each run, plus 2 % random flips, so that
// every Hoover category turns up (the test checks that it does).
Labelling randomLabelling(core::Rng& rng) {
  Labelling out;
  std::uint32_t nextMachine = 1 + rng.below(1000);
  auto fresh = [&] { return nextMachine += 1 + rng.below(50); };
  std::uint32_t previous = fresh();
  const std::uint32_t regions = 5 + rng.below(30);
  for (std::uint32_t r = 0; r < regions; ++r) {
    if (rng.below(5) == 0) {  // an ignored run, under a machine region or not
      const std::uint32_t len = 1 + rng.below(10);
      const std::uint32_t label = rng.below(2) ? fresh() : 0;
      out.truth.insert(out.truth.end(), len, 0);
      out.machine.insert(out.machine.end(), len, label);
    }
    const std::uint32_t truthLabel = 1 + r * 1000003u + rng.below(1000);  // distinct, sparse
    const std::uint32_t len = 1 + rng.below(40);
    out.truth.insert(out.truth.end(), len, truthLabel);
    const std::size_t begin = out.machine.size();
    switch (rng.below(6)) {
      case 0:  // copied
        out.machine.insert(out.machine.end(), len, previous = fresh());
        break;
      case 1: {  // split in two or three
        const std::uint32_t parts = 2 + rng.below(2);
        out.machine.resize(begin + len);
        std::vector<std::uint32_t> labels;
        for (std::uint32_t p = 0; p < parts; ++p) labels.push_back(fresh());
        for (std::uint32_t i = 0; i < len; ++i) out.machine[begin + i] = labels[(i * parts) / len];
        previous = labels.back();
        break;
      }
      case 2:  // merged with the previous region
        out.machine.insert(out.machine.end(), len, previous);
        break;
      case 3:  // not found
        out.machine.insert(out.machine.end(), len, 0);
        break;
      case 4: {  // found, with a shared small noise label on part of it
        previous = fresh();
        const std::uint32_t cut = rng.below(len + 1);
        for (std::uint32_t i = 0; i < len; ++i) out.machine.push_back(i < cut ? previous : 0x80000000u + rng.below(3));
        break;
      }
      default: {  // the head continues the previous region, the rest is new
        const std::uint32_t cut = rng.below(len + 1);
        const std::uint32_t tail = fresh();
        for (std::uint32_t i = 0; i < len; ++i) out.machine.push_back(i < cut ? previous : tail);
        previous = tail;
        break;
      }
    }
  }
  for (std::uint32_t& m : out.machine) {
    if (rng.below(50) == 0) m = rng.below(2) ? fresh() : 0;
  }
  return out;
}

// A tolerance or threshold as the exact fraction num/den, so that the reference compares in integers.
struct Fraction {
  std::uint64_t num, den;
  double value() const { return static_cast<double>(num) / static_cast<double>(den); }
  bool reachedBy(std::uint64_t part, std::uint64_t whole) const { return part * den >= num * whole; }  // part/whole >= f
};

struct Reference {
  HooverScores hoover;
  int matched = 0;
  bool matchesOneToOne = true;
  double covering = 0.0;
};

// The definitions of Hoover et al. 1996 §3, IoU matching and covering (as in the brief and metrics.h), on a dense
// overlap matrix, looping over every pair: slow and obvious.
Reference reference(const Labelling& l, Fraction t, Fraction iouThreshold, std::uint32_t minRegionPoints) {
  std::map<std::uint32_t, std::uint64_t> rawTruth;
  for (std::uint32_t g : l.truth) {
    if (g != 0) ++rawTruth[g];
  }
  std::map<std::uint32_t, int> truthIndex;  // kept regions only
  std::vector<std::uint64_t> truthSize;
  for (const auto& [label, size] : rawTruth) {
    if (size >= minRegionPoints) {
      truthIndex[label] = static_cast<int>(truthSize.size());
      truthSize.push_back(size);
    }
  }
  std::map<std::uint32_t, int> machineIndex;
  std::vector<std::uint64_t> machineSize;
  std::vector<std::vector<std::uint64_t>> o(truthSize.size());
  std::uint64_t evaluated = 0;
  for (std::size_t i = 0; i < l.truth.size(); ++i) {
    auto it = truthIndex.find(l.truth[i]);
    if (it == truthIndex.end()) continue;  // label 0 or a dropped region
    ++evaluated;
    if (l.machine[i] == 0) continue;
    auto [mit, added] = machineIndex.emplace(l.machine[i], static_cast<int>(machineSize.size()));
    if (added) {
      machineSize.push_back(0);
      for (auto& row : o) row.push_back(0);
    }
    ++machineSize[mit->second];
    ++o[it->second][mit->second];
  }
  const std::size_t nt = truthSize.size(), nm = machineSize.size();

  Reference ref;
  HooverScores& h = ref.hoover;
  h.groundTruthRegions = static_cast<int>(nt);
  h.machineRegions = static_cast<int>(nm);
  std::vector<bool> truthDone(nt, false), machineDone(nm, false);
  for (std::size_t a = 0; a < nt; ++a) {
    for (std::size_t b = 0; b < nm; ++b) {
      if (!truthDone[a] && !machineDone[b] && o[a][b] > 0 && t.reachedBy(o[a][b], truthSize[a]) &&
          t.reachedBy(o[a][b], machineSize[b])) {
        truthDone[a] = machineDone[b] = true;
        ++h.correct;
      }
    }
  }
  for (std::size_t a = 0; a < nt; ++a) {
    if (truthDone[a]) continue;
    std::vector<std::size_t> parts;
    std::uint64_t sum = 0;
    for (std::size_t b = 0; b < nm; ++b) {
      if (!machineDone[b] && o[a][b] > 0 && t.reachedBy(o[a][b], machineSize[b])) {
        parts.push_back(b);
        sum += o[a][b];
      }
    }
    if (parts.size() >= 2 && t.reachedBy(sum, truthSize[a])) {
      truthDone[a] = true;
      ++h.overSegmented;
      for (std::size_t b : parts) machineDone[b] = true;
      h.machineInOver += static_cast<int>(parts.size());
    }
  }
  for (std::size_t b = 0; b < nm; ++b) {
    if (machineDone[b]) continue;
    std::vector<std::size_t> parts;
    std::uint64_t sum = 0;
    for (std::size_t a = 0; a < nt; ++a) {
      if (!truthDone[a] && o[a][b] > 0 && t.reachedBy(o[a][b], truthSize[a])) {
        parts.push_back(a);
        sum += o[a][b];
      }
    }
    if (parts.size() >= 2 && t.reachedBy(sum, machineSize[b])) {
      machineDone[b] = true;
      ++h.underSegmented;
      for (std::size_t a : parts) truthDone[a] = true;
      h.truthInUnder += static_cast<int>(parts.size());
    }
  }
  h.missed = static_cast<int>(std::count(truthDone.begin(), truthDone.end(), false));
  h.noise = static_cast<int>(std::count(machineDone.begin(), machineDone.end(), false));

  std::vector<int> truthPairs(nt, 0), machinePairs(nm, 0);
  double covered = 0.0;
  for (std::size_t a = 0; a < nt; ++a) {
    double best = 0.0;
    for (std::size_t b = 0; b < nm; ++b) {
      if (o[a][b] == 0) continue;
      const std::uint64_t unionSize = truthSize[a] + machineSize[b] - o[a][b];
      best = std::max(best, static_cast<double>(o[a][b]) / static_cast<double>(unionSize));
      if (iouThreshold.reachedBy(o[a][b], unionSize)) {
        ++ref.matched;
        ++truthPairs[a];
        ++machinePairs[b];
      }
    }
    covered += static_cast<double>(truthSize[a]) * best;
  }
  ref.matchesOneToOne = std::all_of(truthPairs.begin(), truthPairs.end(), [](int c) { return c <= 1; }) &&
                        std::all_of(machinePairs.begin(), machinePairs.end(), [](int c) { return c <= 1; });
  ref.covering = evaluated ? covered / static_cast<double>(evaluated) : 0.0;
  return ref;
}

// Each region lands in exactly one category, so counting the regions each category consumes gives back the region
// totals (metrics.h); and the sparse evaluate() agrees with the dense reference on every count and on the covering.
// With IoU thresholds above 1/2 the pairs passing the threshold are one to one (proof in metrics.cpp), so the
// reference's count of all passing pairs is the match count.
TEST(EvaluateProperty, CategoriesPartitionTheRegionsAndMatchTheReference) {
  // 14/25 is a tolerance whose double lies above the fraction (0.56·25 > 14 in doubles), the others sit below or
  // are exact: both sides of the rounding are covered.
  const Fraction tolerances[] = {{11, 20}, {14, 25}, {7, 10}, {4, 5}, {19, 20}, {1, 1}};
  const Fraction thresholds[] = {{51, 100}, {3, 4}, {9, 10}};
  HooverScores total;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    core::Rng rng(seed);
    const Labelling l = randomLabelling(rng);
    const std::uint32_t minRegionPoints = rng.below(2) ? 0 : 1 + rng.below(8);
    for (const Fraction& t : tolerances) {
      for (const Fraction& thr : thresholds) {
        EvalOptions options;
        options.tolerance = t.value();
        options.iouThreshold = thr.value();
        options.minRegionPoints = minRegionPoints;
        const EvalReport r = evaluate(l.truth, l.machine, options);
        const HooverScores& h = r.hoover;
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", T " << t.value() << ", IoU " << thr.value());

        EXPECT_EQ(h.correct + h.overSegmented + h.truthInUnder + h.missed, h.groundTruthRegions);
        EXPECT_EQ(h.correct + h.machineInOver + h.underSegmented + h.noise, h.machineRegions);
        EXPECT_GE(h.machineInOver, 2 * h.overSegmented);
        EXPECT_GE(h.truthInUnder, 2 * h.underSegmented);
        EXPECT_EQ(static_cast<int>(r.regions.size()), h.groundTruthRegions);
        EXPECT_EQ(std::count_if(r.regions.begin(), r.regions.end(), [](const RegionScore& s) { return s.correct; }),
                  h.correct);
        EXPECT_TRUE(std::is_sorted(r.regions.begin(), r.regions.end(),
                                   [](const RegionScore& a, const RegionScore& b) { return a.label < b.label; }));

        const Reference ref = reference(l, t, thr, minRegionPoints);
        EXPECT_EQ(h.groundTruthRegions, ref.hoover.groundTruthRegions);
        EXPECT_EQ(h.machineRegions, ref.hoover.machineRegions);
        EXPECT_EQ(h.correct, ref.hoover.correct);
        EXPECT_EQ(h.overSegmented, ref.hoover.overSegmented);
        EXPECT_EQ(h.machineInOver, ref.hoover.machineInOver);
        EXPECT_EQ(h.underSegmented, ref.hoover.underSegmented);
        EXPECT_EQ(h.truthInUnder, ref.hoover.truthInUnder);
        EXPECT_EQ(h.missed, ref.hoover.missed);
        EXPECT_EQ(h.noise, ref.hoover.noise);
        EXPECT_TRUE(ref.matchesOneToOne);
        EXPECT_EQ(r.match.matched, ref.matched);
        EXPECT_NEAR(r.weightedOverlap, ref.covering, 1e-12);

        total.correct += h.correct;
        total.overSegmented += h.overSegmented;
        total.underSegmented += h.underSegmented;
        total.missed += h.missed;
        total.noise += h.noise;
        total.machineRegions += h.machineRegions;
      }
    }
  }
  // The generator is meant to exercise every category; a test that only ever saw correct detections would prove
  // little.
  EXPECT_GT(total.correct, 0);
  EXPECT_GT(total.overSegmented, 0);
  EXPECT_GT(total.underSegmented, 0);
  EXPECT_GT(total.missed, 0);
  EXPECT_GT(total.noise, 0);
}

}  // namespace
}  // namespace arsurf::eval
