// The benchmark's cloud catalogue: names to sources, loading, and ground truth per point.
#include "bench_clouds.h"

#include <algorithm>

#include "arsurf/eval/metrics.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::bench {
namespace {

struct Known {
  const char* name;
  const char* source;  // "builtin:…" or a path relative to the data folder
  Truth truth;
};

// The README's set: the product's own scene (seed 1, so that every run sees the same frame), three mOSD frames
// with ground truth (boxes, stacked boxes, cylindric objects), and two room-scale Kinect frames without.
constexpr Known kKnown[] = {
    {"room", "builtin:room?seed=1", Truth::Labels},
    {"learn0", "organized/mosd/learn0.pcd", Truth::Mosd},
    {"learn20", "organized/mosd/learn20.pcd", Truth::Mosd},
    {"learn36", "organized/mosd/learn36.pcd", Truth::Mosd},
    {"office1", "organized/pcl/office1.pcd", Truth::None},
    {"region_growing", "organized/pcl/region_growing_rgb_tutorial.pcd", Truth::None},
};

// "learn12" for prefix "learn": the prefix, then one or more digits.
bool isNumbered(std::string_view s, std::string_view prefix) {
  if (s.size() <= prefix.size() || s.substr(0, prefix.size()) != prefix) return false;
  s.remove_prefix(prefix.size());
  return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// mOSD frames by their folder or by the dataset's file names (learnN.pcd, testN.pcd).
bool isMosdFrame(const std::filesystem::path& p) {
  const std::string stem = p.stem().string();
  return p.parent_path().filename() == "mosd" ||
         (p.extension() == ".pcd" && (isNumbered(stem, "learn") || isNumbered(stem, "test")));
}

}  // namespace

std::vector<std::string> defaultCloudNames() {
  std::vector<std::string> names;
  for (const auto& k : kKnown) names.emplace_back(k.name);
  return names;
}

CloudSpec resolveCloud(const std::string& entry, const std::filesystem::path& dataDir) {
  constexpr std::string_view kModel = "model:";
  if (entry.rfind(kModel, 0) == 0) {
    CloudSpec spec = resolveCloud(entry.substr(kModel.size()), dataDir);
    spec.name = std::string(kModel) + spec.name;
    spec.model = true;
    return spec;
  }
  for (const auto& k : kKnown) {
    if (entry != k.name) continue;
    const std::string src = k.source;
    return {entry, scene::isBuiltinSpec(src) ? src : (dataDir / src).string(), k.truth};
  }
  if (scene::isBuiltinSpec(entry)) return {entry.substr(8), entry, Truth::Labels};
  if (isNumbered(entry, "learn")) return {entry, (dataDir / "organized/mosd" / (entry + ".pcd")).string(), Truth::Mosd};

  std::filesystem::path p = entry;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec) && p.is_relative()) p = dataDir / p;
  // Labels from another file are taken as they are; the loaded cloud decides whether there are any.
  return {p.stem().string(), p.string(), isMosdFrame(p) ? Truth::Mosd : Truth::Labels};
}

std::optional<std::string> unavailable(const CloudSpec& spec) {
  if (scene::isBuiltinSpec(spec.source)) return std::nullopt;
  std::error_code ec;
  if (std::filesystem::is_regular_file(spec.source, ec)) return std::nullopt;
  return "file not found: " + spec.source + " (set --data or ARSURF_DATA to the shared/data folder)";
}

core::Result<core::Cloud> loadCloud(const CloudSpec& spec) {
  core::Result<core::Cloud> cloud = core::makeError("");
  if (scene::isBuiltinSpec(spec.source)) {
    auto s = scene::makeBuiltin(std::string_view(spec.source).substr(8));
    if (!s) return s.error();
    cloud = std::move(s->cloud);
  } else {
    cloud = io::readCloud(spec.source);
  }
  if (!cloud || !spec.model) return cloud;
  return scene::asModel(cloud.value());
}

std::vector<std::uint32_t> groundTruth(const CloudSpec& spec, const core::Cloud& cloud) {
  if (!cloud.hasLabels() || spec.truth == Truth::None) return {};
  if (spec.truth == Truth::Mosd) return eval::mergeMosdParts(cloud.labels);
  return cloud.labels;
}

}  // namespace arsurf::bench
