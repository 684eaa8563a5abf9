// Shared by the hostile-input tests (hostile_test.cpp; hostile_gl_test.cpp for the one that draws): the standard
// each run is held to (its exit code and "arsurf: error:" words, a few seconds, under 2 GB), small inputs written
// byte by byte, and the Hostile fixture. The test files take it all with `using namespace arsurf::test::hostile`.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "arsurf_test/data.h"
#include "cli_run.h"

namespace arsurf::test::hostile {

namespace fs = std::filesystem;
using arsurf::test::CliRun;
using arsurf::test::contains;
using arsurf::test::listFolder;
using arsurf::test::lower;
using arsurf::test::writeFile;
// The standard's "a few seconds" and "under 2 GB". Under AddressSanitizer a run is several times slower and its
// shadow memory counts in its resident size, so there the time bound is widened and the memory bound not applied.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr double kMaxSeconds = 30.0;
inline constexpr bool kCheckMemory = false;
#else
inline constexpr double kMaxSeconds = 10.0;
inline constexpr bool kCheckMemory = true;
#endif
inline constexpr double kMaxPeakMb = 2048.0;

// The product's default room, small enough to detect in well under a second.
inline const std::string kRoom = "builtin:room?width=160&height=120";

// An ascii PCD of a 20 x 20 patch of the plane z = 1.5 m, 1 cm apart, plus the points in `extra` (one per line).
inline std::string planePcd(const std::vector<std::string>& extra = {}) {
  std::string body;
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 20; ++u) body += std::to_string(0.01 * u) + " " + std::to_string(0.01 * v) + " 1.5\n";
  for (const auto& e : extra) body += e + "\n";
  const std::size_t n = 400 + extra.size();
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA ascii\n" + body;
}

// A 16-bit binary PGM depth image (big-endian samples, as Netpbm defines), every pixel `mm`.
inline std::string depthPgm(int w, int h, std::uint16_t mm) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n65535\n";
  for (int i = 0; i < w * h; ++i) s += char(mm >> 8), s += char(mm & 0xff);
  return s;
}

inline std::string colourPpm(int w, int h) {
  std::string s = "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int i = 0; i < w * h; ++i) s += "\xc8\x64\x32";
  return s;
}

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = arsurf::test::scratchDir(std::string("hostile_") + info->name());
    in_ = root_ / "in", out_ = root_ / "out", log_ = root_ / "log";
    fs::create_directories(in_);
    fs::create_directories(out_);
  }

  CliRun run(const std::vector<std::string>& args, const arsurf::test::RunOptions& o = {}) {
    CliRun r = arsurf::test::runArsurf(args, log_, o);
    std::printf("%-60.60s exit %d, %.2f s, %.0f MB\n", args.empty() ? "" : (args[0] + " " + (args.size() > 1 ? args[1] : "")).c_str(),
                r.exitCode, r.seconds, r.peakMb);
    return r;
  }

  // The standard for a refused run: this exit code, an "arsurf: error:" holding each of `words` (case-insensitive),
  // within the time and memory bounds.
  // (A stream's warnings about skipped frames may come before the error: the error is the line that starts so.)
  void expectRefused(const CliRun& r, int code, const std::vector<std::string>& words) {
    EXPECT_FALSE(r.timedOut) << "hung";
    EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ": " << r.err;
    EXPECT_EQ(r.exitCode, code) << r.err;
    const std::size_t at = r.err.rfind("arsurf: error:", 0) == 0 ? 0 : r.err.find("\narsurf: error:");
    ASSERT_NE(at, std::string::npos) << "no \"arsurf: error:\" line: " << r.err.substr(0, 2000);
    const std::string error = r.err.substr(at, r.err.find('\n', at + 1) - at);
    for (const auto& w : words) EXPECT_TRUE(contains(lower(error), lower(w))) << "says '" << w << "': " << error;
    expectBounded(r);
  }
  void expectBounded(const CliRun& r) {
    EXPECT_LT(r.seconds, kMaxSeconds) << r.err;
    if (kCheckMemory) {
      EXPECT_LT(r.peakMb, kMaxPeakMb) << r.err;
    }
  }

  fs::path root_, in_, out_, log_;
};

}  // namespace arsurf::test::hostile
