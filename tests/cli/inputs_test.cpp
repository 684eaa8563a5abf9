// End-to-end tests of reading inputs through the `arsurf` executable: a missing path, a folder, an unreadable file
// and malformed PCD files. Expected: io/cloud_io.h's readCloud contract and STYLE.md — a bad file is an expected
// failure naming the file, the command line prints "arsurf: error: …" and exits 1, and nothing is written
// (CliTest::expectRejected, cli_fixture.h). The corpus of bad files is run by hostile_test.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "arsurf/io/cloud_io.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, runArsurf, pcdHeader, the 4 x 3 patch, ... (cli_fixture.h)

namespace {

// ASCII rows "x y z", one per point of the patch; `row(u, v)` may replace a row's text.
template <class RowFn>
std::string asciiRows(RowFn row) {
  std::string body;
  for (std::uint32_t v = 0; v < kPatchHeight; ++v)
    for (std::uint32_t u = 0; u < kPatchWidth; ++u) body += row(u, v) + "\n";
  return body;
}

std::string patchRow(std::uint32_t u, std::uint32_t v) {
  const Eigen::Vector3f p = patchPoint(u, v);
  std::ostringstream ss;
  ss << p.x() << " " << p.y() << " " << p.z();
  return ss.str();
}

TEST_F(CliTest, RejectsAMissingFile) {
  expectRejected(in_ / "no-such-cloud.pcd", "no such file");
}

TEST_F(CliTest, RejectsADirectory) {
  const fs::path dir = in_ / "folder.pcd";  // named like a cloud, so only the "is a regular file" check stops it
  fs::create_directories(dir);
  expectRejected(dir, "directory");
}

// A file it may not read (mode 000). Root reads every file whatever its mode, and CI runs as root: there arsurf
// runs as the user nobody (setpriv), so that the permission is really checked either way.
TEST_F(CliTest, RejectsAFileItMayNotRead) {
  const fs::path f = in_ / "locked.pcd";
  writeFile(f, validBinaryPcd());
  fs::permissions(f, fs::perms::none);
  std::vector<std::string> asUser;
  if (geteuid() == 0) {
    asUser = {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
    for (fs::path d = root_; !d.empty() && d != d.root_path(); d = d.parent_path())  // nobody must reach the file
      if ((fs::status(d).permissions() & fs::perms::others_exec) == fs::perms::none)
        GTEST_SKIP() << d << " is closed to other users, so nobody could not even reach the file";
    fs::permissions(out_, fs::perms::all);  // and write the output (claimed before the input is read)
  }
  const CliRun r = runArsurf({"detect", f.string(), "-o", (out_ / "out.ply").string()}, log_, asUser);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, f.string())) << r.err;
  EXPECT_TRUE(contains(lower(r.err), "permission denied")) << r.err;
  EXPECT_TRUE(listFolder(out_).empty());
  fs::permissions(f, fs::perms::owner_all);
}

TEST_F(CliTest, RejectsAnEmptyPcd) {
  const fs::path f = in_ / "empty.pcd";
  writeFile(f, "");
  expectRejected(f, "empty");
}

TEST_F(CliTest, RejectsATruncatedBinaryPcd) {
  const fs::path good = in_ / "good.pcd", cut = in_ / "cut.pcd";
  const std::string bytes = validBinaryPcd();
  writeFile(good, bytes);
  // The uncut file is valid: the failure below is the truncation's.
  auto ok = arsurf::io::readCloud(good);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  ASSERT_EQ(ok->size(), std::size_t{kPatchWidth * kPatchHeight});
  writeFile(cut, bytes.substr(0, bytes.size() - 18));  // 12-byte points: ends inside the second-to-last point
  expectRejected(cut, "points 12");                    // the header's count, which the data does not hold
}

TEST_F(CliTest, RejectsAPcdWhoseHeaderLiesAboutPoints) {
  // POINTS 20 with WIDTH x HEIGHT = 12 and 12 rows of data.
  const fs::path f = in_ / "lying.pcd";
  writeFile(
      f, pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", kPatchWidth, kPatchHeight, 20, "ascii") + asciiRows(patchRow));
  expectRejected(f, "points 20");
}

TEST_F(CliTest, RejectsAnAsciiPcdWithNoPoints) {
  const fs::path f = in_ / "zero.pcd";
  writeFile(f, pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 0, 1, 0, "ascii"));
  expectRejected(f, "no points");
}

TEST_F(CliTest, RejectsAnAllNanOrganizedPcd) {
  const fs::path f = in_ / "all-nan.pcd";
  writeFile(
      f, pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", kPatchWidth, kPatchHeight, kPatchWidth * kPatchHeight, "ascii") +
             asciiRows([](std::uint32_t, std::uint32_t) { return std::string("nan nan nan"); }));
  expectRejected(f, "no valid point");
}

TEST_F(CliTest, RejectsAPcdWithAnInfiniteCoordinate) {
  const fs::path f = in_ / "inf.pcd";
  writeFile(
      f, pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", kPatchWidth, kPatchHeight, kPatchWidth * kPatchHeight, "ascii") +
             asciiRows([](std::uint32_t u, std::uint32_t v) {
               return (u == 1 && v == 1) ? std::string("0.01 0.01 inf") : patchRow(u, v);
             }));
  expectRejected(f, "inf");
}

TEST_F(CliTest, RejectsAnUnknownExtension) {
  const fs::path f = in_ / "cloud.xyz";
  writeFile(f, "0 0 1.5\n0.01 0 1.5\n0 0.01 1.5\n");
  expectRejected(f, ".xyz");
}

}  // namespace
