// Test helpers: where the shared third-party data lives, and running the arsurf executable.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace arsurf::test {

// The folder of third-party clouds: $ARSURF_DATA, else the CMake cache value ARSURF_DATA_DIR
// (default ../shared/data beside the checkout). std::nullopt when it does not exist.
inline std::optional<std::filesystem::path> dataDir() {
  const char* env = std::getenv("ARSURF_DATA");
  std::filesystem::path p = (env && *env) ? env : ARSURF_DATA_DIR_DEFAULT;
  std::error_code ec;
  if (!std::filesystem::is_directory(p, ec)) return std::nullopt;
  return p;
}

// A path inside the data folder, or std::nullopt when the folder or the file is absent.
inline std::optional<std::filesystem::path> dataFile(const std::string& rel) {
  auto d = dataDir();
  if (!d) return std::nullopt;
  auto p = *d / rel;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) return std::nullopt;
  return p;
}

// The mOSD frames in the data folder's organized/mosd/, as file stems: the 45 of the learn set, then the 32 odd
// frames of the test set (its mixed-objects and complex-scene groups).
inline std::vector<std::string> mosdFrames() {
  std::vector<std::string> frames;
  for (int k = 0; k < 45; ++k) frames.push_back("learn" + std::to_string(k));
  for (int k = 1; k <= 63; k += 2) frames.push_back("test" + std::to_string(k));
  return frames;
}

// A fresh, empty scratch folder under the build tree for one test.
inline std::filesystem::path scratchDir(const std::string& name) {
  auto p = std::filesystem::path(ARSURF_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace arsurf::test

// Skips the current test, saying why, when a shared data file is absent; else binds `var` to its path.
#define ARSURF_REQUIRE_DATA(var, rel)                                                                        \
  auto var##_opt = ::arsurf::test::dataFile(rel);                                                            \
  if (!var##_opt) GTEST_SKIP() << "shared test data not found: " << (rel)                                     \
                               << " (set ARSURF_DATA or -DARSURF_DATA_DIR to the shared/data folder)";        \
  const std::filesystem::path var = *var##_opt
