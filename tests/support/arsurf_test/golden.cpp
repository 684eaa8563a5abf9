// Golden-image comparison and the failure artefacts.
#include "arsurf_test/golden.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "arsurf/io/png.h"

namespace arsurf::test {

std::filesystem::path goldenPath(const std::string& suite, const std::string& name) {
  return std::filesystem::path(ARSURF_SOURCE_DIR) / "screenshots" / "golden" / suite / (name + ".png");
}

::testing::AssertionResult matchesGolden(const core::Image& actual, const std::string& suite, const std::string& name,
                                         GoldenTolerance tolerance) {
  const auto golden = goldenPath(suite, name);
  const char* update = std::getenv("ARSURF_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    if (auto s = io::writePng(golden, actual); !s) return ::testing::AssertionFailure() << s.error().message;
    std::printf("updated golden %s\n", golden.string().c_str());
    return ::testing::AssertionSuccess();
  }
  const auto outDir = std::filesystem::path(ARSURF_BINARY_DIR) / "golden-failures" / suite;
  std::filesystem::create_directories(outDir);
  const auto actualPath = outDir / (name + ".actual.png");
  auto expected = io::readPng(golden);
  if (!expected) {
    (void)io::writePng(actualPath, actual);
    return ::testing::AssertionFailure() << "golden " << golden << " is missing or unreadable ("
                                         << expected.error().message << "); the actual image is " << actualPath
                                         << " — review it, then run `cmake --build build --target update-goldens`";
  }
  const ImageDiff d = compareImages(actual, expected.value(), tolerance.channel);
  if (d.matches(tolerance)) return ::testing::AssertionSuccess();
  (void)io::writePng(actualPath, actual);
  const auto expectedPath = outDir / (name + ".expected.png"), diffPath = outDir / (name + ".diff.png");
  (void)io::writePng(expectedPath, expected.value());
  std::ostringstream m;
  if (d.sizeMismatch) {
    m << name << ": size " << actual.width << "x" << actual.height << " but the golden is " << expected->width << "x"
      << expected->height;
  } else {
    (void)io::writePng(diffPath, d.diff);
    m << name << ": " << d.failing << " of " << d.total << " pixels (" << 100.0 * d.share() << " %) differ by more than "
      << tolerance.channel << " (budget " << 100.0 * tolerance.failingShare << " %, largest difference "
      << d.maxDelta << "); diff " << diffPath;
  }
  m << "; actual " << actualPath << ", expected " << expectedPath;
  return ::testing::AssertionFailure() << m.str();
}

}  // namespace arsurf::test
