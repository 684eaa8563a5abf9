// Shared by the command-line tests (one file per command): the scene they detect, running the executable as a user
// runs it (cli_run.h), small PCD files written byte by byte, and the CliTest fixture — a scratch folder per test, and
// the contract for a refused input. The test files take it all with `using namespace arsurf::test::cli`.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "arsurf_test/data.h"
#include "cli_run.h"

namespace arsurf::test::cli {

namespace fs = std::filesystem;

// The scene every detect/eval test uses: the product's default room, small enough to detect in well under a second.
inline constexpr const char* kRoomSpec = "room?width=160&height=120";
inline const std::string kRoomInput = std::string("builtin:") + kRoomSpec;

using arsurf::test::CliRun;
using arsurf::test::contains;
using arsurf::test::listFolder;
using arsurf::test::lower;
using arsurf::test::writeFile;
using arsurf::test::readAll;

// Runs the executable (cli_run.h); `asUser` (a command and its arguments, e.g. setpriv's) runs it as another user.
inline CliRun runArsurf(const std::vector<std::string>& args, const fs::path& logDir,
                        const std::vector<std::string>& asUser = {}) {
  arsurf::test::RunOptions o;
  o.asUser = asUser;
  return arsurf::test::runArsurf(args, logDir, o);
}

// A PCD header with the given field lines and sizes (each test controls WIDTH, HEIGHT, POINTS and DATA).
inline std::string pcdHeader(const std::string& fields, const std::string& size, const std::string& type,
                             const std::string& count, std::uint64_t width, std::uint64_t height, std::uint64_t points,
                             const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
         type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

// A 4 x 3 organized patch of the plane z = 1.5 m, 1 cm apart: a small cloud any reader must accept.
inline constexpr std::uint32_t kPatchWidth = 4, kPatchHeight = 3;
inline Eigen::Vector3f patchPoint(std::uint32_t u, std::uint32_t v) {
  return {0.01f * float(u), 0.01f * float(v), 1.5f};
}

inline std::string validBinaryPcd() {
  std::string body;
  for (std::uint32_t v = 0; v < kPatchHeight; ++v)
    for (std::uint32_t u = 0; u < kPatchWidth; ++u) {
      const Eigen::Vector3f p = patchPoint(u, v);
      for (int k = 0; k < 3; ++k) {
        char b[4];
        const float f = p[k];
        std::memcpy(b, &f, 4);
        body.append(b, 4);
      }
    }
  return pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", kPatchWidth, kPatchHeight, kPatchWidth * kPatchHeight,
                   "binary") +
         body;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = arsurf::test::scratchDir(std::string("cli_") + info->name());
    in_ = root_ / "in";
    out_ = root_ / "out";
    log_ = root_ / "log";
    fs::create_directories(in_);
    fs::create_directories(out_);
    fs::create_directories(log_);
  }

  CliRun run(const std::vector<std::string>& args) { return runArsurf(args, log_); }

  // The contract for a bad input file: exit 1, "arsurf: error: …" naming the file on stderr, and no output created
  // (nor a temporary left behind) in the output folder. `reason` is a word of what readCloud's contract says is
  // wrong with the file (io/cloud_io.h), so that the test also fails when the file is refused for another reason.
  void expectRejected(const fs::path& input, const std::string& reason) {
    SCOPED_TRACE("input " + input.string());
    const fs::path ply = out_ / "out.ply", json = out_ / "out.json";
    const std::set<std::string> before = listFolder(out_);
    const CliRun r = run({"detect", input.string(), "-o", ply.string(), "--json", json.string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, input.string())) << "the message should name the file: " << r.err;
    EXPECT_TRUE(contains(lower(r.err), reason)) << "the message should say \"" << reason << "\": " << r.err;
    EXPECT_FALSE(fs::exists(ply));
    EXPECT_FALSE(fs::exists(json));
    EXPECT_EQ(listFolder(out_), before);
  }

  fs::path root_, in_, out_, log_;
};

}  // namespace arsurf::test::cli
