// The benchmark's clouds: short names for the README's set, where each comes from, and its ground truth.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::bench {

enum class Truth {
  None,    // no labels: speed and memory only
  Labels,  // Cloud::labels as they are (built-in scenes: one label per ground-truth surface, 0 = background)
  Mosd,    // mOSD parts merged into wholes (eval::mergeMosdParts): the table is label 1
};

struct CloudSpec {
  std::string name;           // as shown in the tables: "room", "learn0", "office1"
  std::string source;         // "builtin:room?seed=1", or a file path
  Truth truth = Truth::None;  // what the labels mean, if the loaded cloud has any
  bool model = false;         // "model:…": only its valid points, unorganized, with no sensor (a prebuilt model)
};

// The default set, in table order: room, learn0, learn20, learn36, office1, region_growing.
std::vector<std::string> defaultCloudNames();

// A --clouds entry: a name of the default set, "learnN" (any mOSD learn frame), "builtin:SPEC", or a path to a
// cloud file (absolute, relative to the working directory, or relative to `dataDir`); any of them after "model:"
// to measure it as a prebuilt model would be (unorganized, no sensor). Paths are not checked here.
CloudSpec resolveCloud(const std::string& entry, const std::filesystem::path& dataDir);

// Why the cloud cannot be benchmarked (a missing file), or nullopt when it can.
std::optional<std::string> unavailable(const CloudSpec& spec);

// Reads the file or generates the built-in scene. This is the "loading" every timing leaves out.
core::Result<core::Cloud> loadCloud(const CloudSpec& spec);

// The ground truth per point for scoring, or empty when the cloud carries none.
std::vector<std::uint32_t> groundTruth(const CloudSpec& spec, const core::Cloud& cloud);

}  // namespace arsurf::bench
