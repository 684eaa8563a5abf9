// evaluate() and mergeMosdParts(): Hoover classification, IoU matching and covering from one sparse overlap table.
#include "arsurf/eval/metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <unordered_map>

namespace arsurf::eval {

namespace {

// What a region became in Hoover's classification (§3); each region ends in exactly one state.
enum class Role : std::uint8_t { kNone, kCorrect, kOver, kUnder };

// One non-zero entry O_mn of the overlap table, in dense region indices.
struct Overlap {
  std::uint32_t truth = 0;    // index into the kept ground-truth regions
  std::uint32_t machine = 0;  // index into the machine regions
  std::uint32_t count = 0;    // O_mn: points in both
};

// part / whole >= t, decided on the quotient rather than on part >= t * whole: the tolerances people type (0.56)
// have no exact binary value, and 0.56 * 25 evaluates to 14.000000000000002, which would reject O = 14 of
// |m| = 25. A correctly rounded quotient equal to a decimal is that decimal's double, and rounding is monotone, so
// the quotient test decides part / whole >= t exactly for a decimal t and any realistic counts.
bool atLeast(std::uint64_t part, std::uint64_t whole, double t) {
  return static_cast<double>(part) / static_cast<double>(whole) >= t;
}

// IoU(m, n) = O_mn / (|m| + |n| - O_mn): the Jaccard index of the two point sets.
double iou(std::uint64_t overlap, std::uint64_t truthSize, std::uint64_t machineSize) {
  return static_cast<double>(overlap) / static_cast<double>(truthSize + machineSize - overlap);
}

// Dense indices for sparse uint32 labels. Label images come in long runs, so the last lookup is cached; that keeps
// a 640x480 frame at a few hash probes per run rather than one per point.
class LabelIndex {
 public:
  // The index of `label`, adding it (with the next free index) when `insert` is true; kMissing otherwise.
  static constexpr std::uint32_t kMissing = std::numeric_limits<std::uint32_t>::max();

  std::uint32_t find(std::uint32_t label, bool insert) {
    if (label == lastLabel_ && lastIndex_ != kMissing) return lastIndex_;
    auto it = map_.find(label);
    if (it == map_.end()) {
      if (!insert) return kMissing;
      it = map_.emplace(label, static_cast<std::uint32_t>(labels_.size())).first;
      labels_.push_back(label);
    }
    lastLabel_ = label;
    lastIndex_ = it->second;
    return lastIndex_;
  }
  void add(std::uint32_t label) { find(label, true); }
  const std::vector<std::uint32_t>& labels() const { return labels_; }

 private:
  std::unordered_map<std::uint32_t, std::uint32_t> map_;
  std::vector<std::uint32_t> labels_;
  std::uint32_t lastLabel_ = 0;
  std::uint32_t lastIndex_ = kMissing;
};

// The ranges of EvalOptions, for release builds where the assert in evaluate() is compiled out: the nearest value
// inside the range (NaN goes to the default).
EvalOptions clampOptions(const EvalOptions& in) {
  EvalOptions out = in;
  if (std::isnan(out.tolerance)) out.tolerance = EvalOptions{}.tolerance;
  if (!(out.tolerance > 0.5)) out.tolerance = std::nextafter(0.5, 1.0);
  if (out.tolerance > 1.0) out.tolerance = 1.0;
  if (std::isnan(out.iouThreshold)) out.iouThreshold = EvalOptions{}.iouThreshold;
  if (!(out.iouThreshold > 0.0)) out.iouThreshold = std::numeric_limits<double>::min();
  if (out.iouThreshold > 1.0) out.iouThreshold = 1.0;
  return out;
}

struct SplitCount {
  int wholes = 0;  // regions split
  int parts = 0;   // regions of the other labelling that are their parts
};

// Hoover's one-to-many classification: a "whole" region of one labelling covered by x >= 2 "part" regions of the
// other, each part lying at least T inside the whole (O >= T|part|) and the parts together covering at least T of it
// (sum O >= T|whole|). Over-segmentation when the whole is ground truth, under-segmentation when it is the
// machine's. Only regions without a role yet take part. Taking every unclassified part that passes the per-part
// test gives the largest sum, so if any set of parts qualifies, this one does.
template <class WholeOf, class PartOf>
SplitCount classifySplits(const std::vector<Overlap>& overlaps, std::vector<Role>& wholeRole,
                          const std::vector<std::uint64_t>& wholeSize, WholeOf wholeOf, std::vector<Role>& partRole,
                          const std::vector<std::uint64_t>& partSize, PartOf partOf, Role role, double tol) {
  SplitCount out;
  std::vector<std::uint32_t> parts(wholeSize.size(), 0);
  std::vector<std::uint64_t> sum(wholeSize.size(), 0);
  auto isPart = [&](const Overlap& o) {
    return partRole[partOf(o)] == Role::kNone && atLeast(o.count, partSize[partOf(o)], tol);
  };
  for (const Overlap& o : overlaps) {
    if (wholeRole[wholeOf(o)] != Role::kNone || !isPart(o)) continue;
    ++parts[wholeOf(o)];
    sum[wholeOf(o)] += o.count;
  }
  for (std::size_t w = 0; w < wholeSize.size(); ++w) {
    if (wholeRole[w] == Role::kNone && parts[w] >= 2 && atLeast(sum[w], wholeSize[w], tol)) {
      wholeRole[w] = role;
      ++out.wholes;
    }
  }
  for (const Overlap& o : overlaps) {
    if (wholeRole[wholeOf(o)] == role && isPart(o)) {
      partRole[partOf(o)] = role;
      ++out.parts;
    }
  }
  return out;
}

}  // namespace

core::Status checkOptions(const EvalOptions& options) {
  // Written as !(in range) so that NaN is rejected too.
  if (!(options.tolerance > 0.5 && options.tolerance <= 1.0)) {
    return core::makeError("eval: tolerance " + std::to_string(options.tolerance) +
                           " is outside (0.5, 1]: Hoover's classification is only one-to-one above 0.5");
  }
  if (!(options.iouThreshold > 0.0 && options.iouThreshold <= 1.0)) {
    return core::makeError("eval: IoU threshold " + std::to_string(options.iouThreshold) + " is outside (0, 1]");
  }
  return {};
}

EvalReport evaluate(std::span<const std::uint32_t> groundTruth, std::span<const std::uint32_t> machine,
                    const EvalOptions& requested) {
  assert(groundTruth.size() == machine.size() &&
         "evaluate: ground truth and machine labels must label the same points (check the sizes first)");
  assert(checkOptions(requested).ok() && "evaluate: options out of range (call checkOptions first)");
  const EvalOptions options = clampOptions(requested);

  EvalReport report;
  report.hoover.tolerance = options.tolerance;
  report.match.iouThreshold = options.iouThreshold;
  if (groundTruth.size() != machine.size()) return report;  // release builds: documented empty report
  const std::size_t n = groundTruth.size();

  // Pass 1: ground-truth region sizes, so that regions below minRegionPoints can be dropped before anything
  // else sees them (their points then count as ignored, like label 0).
  std::vector<std::uint32_t> rawTruthSize;
  LabelIndex rawTruth;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t g = groundTruth[i];
    if (g == 0) continue;
    const std::uint32_t k = rawTruth.find(g, true);
    if (k == rawTruthSize.size()) rawTruthSize.push_back(0);
    ++rawTruthSize[k];
  }
  // Kept regions in label order, so that dense index order is the order of EvalReport::regions.
  std::vector<std::uint32_t> truthLabels;
  for (std::size_t k = 0; k < rawTruthSize.size(); ++k) {
    if (rawTruthSize[k] >= options.minRegionPoints) truthLabels.push_back(rawTruth.labels()[k]);
  }
  std::sort(truthLabels.begin(), truthLabels.end());
  LabelIndex truth;
  for (std::uint32_t label : truthLabels) truth.add(label);
  const std::size_t truthCount = truthLabels.size();
  std::vector<std::uint64_t> truthSize(truthCount, 0);

  // Pass 2: |m| (machine label 0 included), |n| and O_mn over the non-ignored points only (Hoover §3: the
  // ground truth's unlabelled points take part in no region). A machine region is created by its first point on
  // a non-ignored point, so one lying wholly on ignored points never exists.
  LabelIndex machineIndex;
  std::vector<std::uint64_t> machineSize;
  std::unordered_map<std::uint64_t, std::uint32_t> pairs;  // (truth << 32 | machine) -> O_mn
  std::uint64_t lastKey = std::numeric_limits<std::uint64_t>::max();
  std::uint32_t* lastCount = nullptr;  // node-based map: the pointer survives rehashing
  std::uint64_t evaluated = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t g = groundTruth[i];
    if (g == 0) continue;
    const std::uint32_t t = truth.find(g, false);
    if (t == LabelIndex::kMissing) continue;  // a dropped small region: ignored
    ++evaluated;
    ++truthSize[t];
    const std::uint32_t label = machine[i];
    if (label == 0) continue;
    const std::uint32_t m = machineIndex.find(label, true);
    if (m == machineSize.size()) machineSize.push_back(0);
    ++machineSize[m];
    const std::uint64_t key = (static_cast<std::uint64_t>(t) << 32) | m;
    if (key != lastKey) {
      lastKey = key;
      lastCount = &pairs[key];
    }
    ++*lastCount;
  }
  const std::size_t machineCount = machineSize.size();
  std::vector<Overlap> overlaps;
  overlaps.reserve(pairs.size());
  for (const auto& [key, count] : pairs) {
    overlaps.push_back({static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFu), count});
  }

  report.evaluatedPoints = static_cast<std::uint32_t>(evaluated);
  report.hoover.groundTruthRegions = static_cast<int>(truthCount);
  report.hoover.machineRegions = static_cast<int>(machineCount);

  // Hoover et al. PAMI 1996 §3, in the order the brief fixes: correct detections, then over-, then
  // under-segmentations, each only among regions not yet classified. Because T > 0.5 (clamped above), a region
  // meets each test's per-pair condition with at most one partner (O_mn >= T|n| > |n|/2 leaves less than half of n
  // for any other m), so the result does not depend on the order the overlaps come out of the hash map.
  const double tol = options.tolerance;
  std::vector<Role> truthRole(truthCount, Role::kNone);
  std::vector<Role> machineRole(machineCount, Role::kNone);

  // The "not yet classified" tests below mirror the definition; for T > 0.5 most of them can never fail (a region
  // already classified keeps more than half of its partner's points), but they keep the code the definition.
  // Correct detection: O_mn >= T|m| and O_mn >= T|n|.
  for (const Overlap& o : overlaps) {
    if (truthRole[o.truth] != Role::kNone || machineRole[o.machine] != Role::kNone) continue;
    if (atLeast(o.count, truthSize[o.truth], tol) && atLeast(o.count, machineSize[o.machine], tol)) {
      truthRole[o.truth] = Role::kCorrect;
      machineRole[o.machine] = Role::kCorrect;
      ++report.hoover.correct;
    }
  }

  // Over-segmentation of m into n_1..n_x (x >= 2): every O_{m,n_i} >= T|n_i| and sum_i O_{m,n_i} >= T|m|.
  // Under-segmentation is the same test with the two labellings' roles swapped.
  const auto truthOf = [](const Overlap& o) { return o.truth; };
  const auto machineOf = [](const Overlap& o) { return o.machine; };
  const SplitCount over = classifySplits(overlaps, truthRole, truthSize, truthOf, machineRole, machineSize, machineOf,
                                         Role::kOver, tol);
  report.hoover.overSegmented = over.wholes;
  report.hoover.machineInOver = over.parts;
  const SplitCount under = classifySplits(overlaps, machineRole, machineSize, machineOf, truthRole, truthSize,
                                          truthOf, Role::kUnder, tol);
  report.hoover.underSegmented = under.wholes;
  report.hoover.truthInUnder = under.parts;
  report.hoover.missed = static_cast<int>(std::count(truthRole.begin(), truthRole.end(), Role::kNone));
  report.hoover.noise = static_cast<int>(std::count(machineRole.begin(), machineRole.end(), Role::kNone));

  // Per region best IoU (ties: the smaller machine label, so the report does not depend on hash order) and the
  // matches. Above a threshold of 0.5 each region is in at most one pair: IoU > 1/2 means 3·O > |m| + |n|, and
  // with O <= |n| that gives 2·O > |m| (and likewise 2·O > |n|) — more than half of m lies in n, and two disjoint
  // machine regions cannot both hold more than half of m. At or below 0.5 that fails (m of 2 points, each in its
  // own n: two pairs of IoU 1/2), so the pairs are taken greedily by decreasing IoU, keeping P and R <= 1.
  std::vector<double> bestIou(truthCount, 0.0);
  std::vector<std::uint32_t> bestMachine(truthCount, 0);
  struct Candidate {
    double iou;
    std::uint32_t truth, machine;
  };
  std::vector<Candidate> candidates;
  for (const Overlap& o : overlaps) {
    const double v = iou(o.count, truthSize[o.truth], machineSize[o.machine]);
    const std::uint32_t label = machineIndex.labels()[o.machine];
    if (v > bestIou[o.truth] || (v == bestIou[o.truth] && label < bestMachine[o.truth])) {
      bestIou[o.truth] = v;
      bestMachine[o.truth] = label;
    }
    if (v >= options.iouThreshold) candidates.push_back({v, o.truth, o.machine});
  }
  if (options.iouThreshold <= 0.5) {
    std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
      if (a.iou != b.iou) return a.iou > b.iou;
      if (a.truth != b.truth) return a.truth < b.truth;
      return machineIndex.labels()[a.machine] < machineIndex.labels()[b.machine];
    });
  }
  {
    std::vector<bool> truthUsed(truthCount, false), machineUsed(machineCount, false);
    for (const Candidate& c : candidates) {
      if (truthUsed[c.truth] || machineUsed[c.machine]) continue;
      truthUsed[c.truth] = machineUsed[c.machine] = true;
      ++report.match.matched;
    }
  }
  MatchScores& match = report.match;
  match.precision = machineCount ? static_cast<double>(match.matched) / static_cast<double>(machineCount) : 0.0;
  match.recall = truthCount ? static_cast<double>(match.matched) / static_cast<double>(truthCount) : 0.0;
  match.f1 = (match.precision + match.recall) > 0.0
                 ? 2.0 * match.precision * match.recall / (match.precision + match.recall)
                 : 0.0;

  // Segmentation covering (Arbelaez, Maire, Fowlkes, Malik, PAMI 2011, §3.1): sum_m |m| · max_n IoU(m, n) / sum_m
  // |m|, the sum running over the kept ground-truth regions, so its denominator is evaluatedPoints.
  double covered = 0.0;
  report.regions.reserve(truthCount);
  for (std::size_t t = 0; t < truthCount; ++t) {
    covered += static_cast<double>(truthSize[t]) * bestIou[t];
    report.regions.push_back({truthLabels[t], static_cast<std::uint32_t>(truthSize[t]), bestMachine[t], bestIou[t],
                              truthRole[t] == Role::kCorrect});
  }
  report.weightedOverlap = evaluated ? covered / static_cast<double>(evaluated) : 0.0;
  return report;
}

std::vector<std::uint32_t> mergeMosdParts(std::span<const std::uint32_t> labels) {
  std::vector<std::uint32_t> out(labels.size());
  // mOSD's README ("Merging object parts"): labels 1–9 are parts of the table, 20–29 the first object, 30–39 the
  // second, ... Its own script divides by 10; 10·(L/10) keeps the same grouping but can never land an object on
  // the table's 1 (a stray 10–19 would), and keeps merged labels recognisable as mOSD object labels.
  std::transform(labels.begin(), labels.end(), out.begin(), [](std::uint32_t l) -> std::uint32_t {
    if (l == 0) return 0;
    if (l < 10) return 1;
    return 10 * (l / 10);
  });
  return out;
}

}  // namespace arsurf::eval
