// readCloud on PCD files: the three encodings, the fields we map, NaN handling, and every malformed case we reject;
// sizes a header cannot back up, files PCL reads compared with PCL's own reader, messages that quote the file.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

#include "arsurf/core/limits.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

// PCL's own readers, for comparing what arsurf reads with what they read: their headers are found when io_tests
// has PCL's include directories (tests/unit/io/CMakeLists.txt: arsurf_use_pcl(io_tests)); their code is linked
// through arsurf::io either way.
#if __has_include(<pcl/io/pcd_io.h>)
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#define ARSURF_TEST_HAS_PCL 1
#endif

namespace arsurf::test {

// What PCL's own reader gives for `path` (pcl::PCDReader for .pcd, pcl::PLYReader for .ply) against arsurf's
// `cloud`: the same points in the same order (those missing by arsurf's rule, all NaN or (0, 0, NaN), dropped when
// the cloud is unorganized, as arsurf drops them), and the same width and height when it is organized. Skipped
// without PCL's headers. Also used by ply_reader_test.cpp.
void expectPointsAsPcl(const std::filesystem::path& path, const core::Cloud& cloud) {
#ifdef ARSURF_TEST_HAS_PCL
  pcl::PCLPointCloud2 blob;
  const int rc = path.extension() == ".ply" ? pcl::PLYReader().read(path.string(), blob)
                                            : pcl::PCDReader().read(path.string(), blob);
  ASSERT_GE(rc, 0) << "PCL cannot read " << path;
  const auto coordinate = [&](std::size_t i, const std::string& axis) -> float {
    for (const auto& f : blob.fields) {
      if (f.name != axis) continue;
      const std::uint8_t* p = blob.data.data() + i * blob.point_step + f.offset;
      if (f.datatype == pcl::PCLPointField::FLOAT64) {
        double v;
        std::memcpy(&v, p, 8);
        return static_cast<float>(v);
      }
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    ADD_FAILURE() << "PCL's cloud of " << path << " has no field " << axis;
    return 0;
  };
  if (cloud.organized()) {
    EXPECT_EQ(cloud.width, blob.width);
    EXPECT_EQ(cloud.height, blob.height);
  }
  std::size_t j = 0;
  for (std::size_t i = 0; i < std::size_t{blob.width} * blob.height; ++i) {
    const Eigen::Vector3f p(coordinate(i, "x"), coordinate(i, "y"), coordinate(i, "z"));
    const bool missing = p.array().isNaN().all() || (p.x() == 0 && p.y() == 0 && std::isnan(p.z()));
    if (missing && !cloud.organized()) continue;
    ASSERT_LT(j, cloud.size()) << "PCL has more points than arsurf";
    if (missing)
      EXPECT_FALSE(cloud.isValid(j)) << "point " << i;
    else
      EXPECT_EQ(cloud.positions[j], p) << "point " << i;
    ++j;
  }
  EXPECT_EQ(j, cloud.size()) << "arsurf has more points than PCL";
#else
  (void)path;
  (void)cloud;
  GTEST_SKIP() << "PCL's headers are not on io_tests' include path: arsurf_use_pcl(io_tests) compares with PCL";
#endif
}

// The message of `read` run in a child process whose address space may grow by `extra` bytes only (RLIMIT_AS), as
// on a machine with that little memory left ("" when it read the file). Also used by ply_reader_test.cpp.
std::string errorWithMemoryLeft(std::uint64_t extra, const std::function<std::string()>& read) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe() failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::uint64_t mapped = 0;
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmSize:", 0) == 0) mapped = std::stoull(line.substr(7)) * 1024;
    const rlimit lim{mapped + extra, mapped + extra};
    setrlimit(RLIMIT_AS, &lim);
    const std::string msg = read();
    if (write(fds[1], msg.data(), msg.size()) < 0) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "the child process failed: " + out;
  return out;
}

}  // namespace arsurf::test

namespace arsurf::io {
namespace {

using test::expectPointsAsPcl;

using test::append;
using test::pcdHeader;
using test::writeFile;
using test::XyzPoint;
using namespace std::string_literals;

const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// Reads `bytes` as a file named `file` in a fresh scratch folder and returns the error message ("" on success).
std::string readError(const std::string& test, const std::string& file, const std::string& bytes) {
  const auto dir = test::scratchDir("io_pcd_" + test);
  writeFile(dir / file, bytes);
  auto r = readCloud(dir / file);
  return r.ok() ? std::string() : r.error().message;
}

// Expected values are the ones written into the file by the test itself.
TEST(PcdReader, AsciiFieldsColourAndLabel) {
  const auto dir = test::scratchDir("io_pcd_ascii");
  // rgb as uint 0x00RRGGBB: 0x102030 = 1056816 (r 16, g 32, b 48); 0xFF8000 = 16744448 (r 255, g 128, b 0).
  writeFile(dir / "a.pcd", pcdHeader("x y z rgb label", "4 4 4 4 4", "F F F U U", "1 1 1 1 1", 2, 1, 2, "ascii") +
                               "1.5 -2 3 1056816 7\n0.25 0.5 0.75 16744448 9\n");
  auto r = readCloud(dir / "a.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const core::Cloud& c = r.value();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_EQ(c.positions[0], Eigen::Vector3f(1.5f, -2.0f, 3.0f));
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(0.25f, 0.5f, 0.75f));
  ASSERT_EQ(c.colors.size(), 2u);
  EXPECT_EQ(c.colors[0], (core::Rgb{16, 32, 48}));
  EXPECT_EQ(c.colors[1], (core::Rgb{255, 128, 0}));
  EXPECT_EQ(c.labels, (std::vector<std::uint32_t>{7, 9}));
  EXPECT_TRUE(c.normals.empty());
  EXPECT_FALSE(c.intrinsics.has_value());  // PCD files do not carry intrinsics
  EXPECT_FALSE(c.viewpoint.has_value());   // VIEWPOINT 0 0 0 1 0 0 0 is the default: nothing known
}

// rgba as float (PCL's PointXYZRGB convention), alpha in the top byte ignored; label as float; normals.
TEST(PcdReader, BinaryPackedFloatColourFloatLabelNormals) {
  const auto dir = test::scratchDir("io_pcd_binary");
  std::string body;
  const std::uint32_t packed = 0xFF0A141Eu;  // a 255, r 10, g 20, b 30
  float packedAsFloat;
  std::memcpy(&packedAsFloat, &packed, 4);
  append(body, 1.0f);
  append(body, 2.0f);
  append(body, 3.0f);
  append(body, packedAsFloat);
  append(body, 0.0f);
  append(body, 0.0f);
  append(body, 1.0f);
  append(body, 42.0f);
  writeFile(dir / "b.pcd", pcdHeader("x y z rgba normal_x normal_y normal_z label", "4 4 4 4 4 4 4 4",
                                     "F F F F F F F F", "1 1 1 1 1 1 1 1", 1, 1, 1, "binary") +
                               body);
  auto r = readCloud(dir / "b.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ(r->colors.at(0), (core::Rgb{10, 20, 30}));
  EXPECT_EQ(r->normals.at(0), Eigen::Vector3f(0, 0, 1));
  EXPECT_EQ(r->labels.at(0), 42u);
}

// Signed 16-bit label: -1 (a common "unlabelled") becomes 0, the "no surface" label; 5 stays 5.
TEST(PcdReader, SignedLabelNegativeBecomesZero) {
  const auto dir = test::scratchDir("io_pcd_int_label");
  writeFile(dir / "l.pcd",
            pcdHeader("x y z label", "4 4 4 2", "F F F I", "1 1 1 1", 2, 1, 2, "ascii") + "0 0 1 -1\n0 0 2 5\n");
  auto r = readCloud(dir / "l.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->labels, (std::vector<std::uint32_t>{0, 5}));
}

TEST(PcdReader, BinaryCompressed) {
  const auto dir = test::scratchDir("io_pcd_compressed");
  const std::vector<XyzPoint> pts = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {-1, -2, -3}};
  writeFile(dir / "c.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 4, 1, 4, "binary_compressed") + test::xyzCompressed(pts));
  auto r = readCloud(dir / "c.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 4u);
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_EQ(r->positions[i], Eigen::Vector3f(pts[i].x, pts[i].y, pts[i].z)) << i;
}

// Organized: a 2x2 grid keeps its NaN point, so index v * width + u still addresses pixel (u, v).
TEST(PcdReader, OrganizedKeepsNanPoints) {
  const auto dir = test::scratchDir("io_pcd_organized");
  writeFile(dir / "o.pcd", pcdHeader("x y z label", "4 4 4 4", "F F F U", "1 1 1 1", 2, 2, 4, "ascii") +
                               "0 0 1 1\nnan nan nan 0\n0 1 1 3\n1 1 1 4\n");
  auto r = readCloud(dir / "o.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->width, 2u);
  EXPECT_EQ(r->height, 2u);
  ASSERT_EQ(r->size(), 4u);
  EXPECT_EQ(r->validCount(), 3u);
  EXPECT_FALSE(r->isValid(1));
  EXPECT_EQ(r->labels, (std::vector<std::uint32_t>{1, 0, 3, 4}));
}

// Unorganized: NaN points are dropped together with their label, so the labels stay with their points.
TEST(PcdReader, UnorganizedDropsNanPointsWithTheirAttributes) {
  const auto dir = test::scratchDir("io_pcd_unorganized");
  writeFile(dir / "u.pcd", pcdHeader("x y z label", "4 4 4 4", "F F F U", "1 1 1 1", 4, 1, 4, "ascii") +
                               "0 0 1 1\nnan nan nan 2\n0 0 3 3\nNaN NaN NaN 4\n");
  auto r = readCloud(dir / "u.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->width, 2u);
  EXPECT_EQ(r->height, 1u);
  EXPECT_EQ(r->positions[1].z(), 3.0f);
  EXPECT_EQ(r->labels, (std::vector<std::uint32_t>{1, 3}));
}

// mOSD's learn5/25/26.pcd mark missing pixels as (0, 0, NaN) (MANIFEST: same format as the other learn frames);
// that pattern is a missing point, while (1, 0, NaN) stays an error (PcdReaderErrors.PartialNan covers NaN x).
TEST(PcdReader, ZeroXyNanZIsAMissingPoint) {
  const auto dir = test::scratchDir("io_pcd_zero_xy_nan_z");
  writeFile(dir / "m.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 2, 2, "binary") +
                               test::xyzBinary({{-0.0f, 0.0f, kNan}, {1, 2, 3}}));
  auto r = readCloud(dir / "m.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 2u);
  EXPECT_FALSE(r->isValid(0));
  EXPECT_TRUE(std::isnan(r->positions[0].y()));
  EXPECT_EQ(r->validCount(), 1u);

  writeFile(dir / "bad.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 2, 2, "binary") +
                                 test::xyzBinary({{1.0f, 0.0f, kNan}, {1, 2, 3}}));
  auto bad = readCloud(dir / "bad.pcd");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("point 0 has some but not all"), std::string::npos) << bad.error().message;
}

TEST(PcdReader, NonDefaultViewpointIsKept) {
  const auto dir = test::scratchDir("io_pcd_viewpoint");
  writeFile(dir / "v.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii", "0.5 -1 2 1 0 0 0") + "0 0 1\n");
  auto r = readCloud(dir / "v.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->viewpoint.has_value());
  EXPECT_EQ(*r->viewpoint, Eigen::Vector3f(0.5f, -1.0f, 2.0f));
}

// PCD v0.6 headers have neither COUNT nor VIEWPOINT; PCL reads them with counts 1, and so do we.
TEST(PcdReader, HeaderWithoutCountAndViewpoint) {
  const auto dir = test::scratchDir("io_pcd_v06");
  writeFile(dir / "old.pcd",
            "VERSION .6\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  auto r = readCloud(dir / "old.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->positions.at(0), Eigen::Vector3f(1, 2, 3));
}

// Double coordinates, a 4-byte padding field "_" (PCL writes these for aligned point types) and a 1-byte label.
TEST(PcdReader, DoublesPaddingAndByteLabel) {
  const auto dir = test::scratchDir("io_pcd_doubles");
  std::string body;
  for (double v : {1.5, -2.5, 3.25}) append(body, v);
  body.append(4, '\0');
  body.push_back(7);
  writeFile(dir / "d.pcd",
            "VERSION 0.7\nFIELDS x y z _ label\nSIZE 8 8 8 1 1\nTYPE F F F U U\nCOUNT 1 1 1 4 1\n"
            "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n" +
                body);
  auto r = readCloud(dir / "d.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->positions.at(0), Eigen::Vector3f(1.5f, -2.5f, 3.25f));
  EXPECT_EQ(r->labels, std::vector<std::uint32_t>{7});
}

// --- Malformed files: each must give an error that says what is wrong. ---

TEST(PcdReaderErrors, EmptyFile) {
  const std::string msg = readError("emptyfile", "t.pcd", "");
  EXPECT_NE(msg.find("the file is empty"), std::string::npos) << msg;
}

// Sizes consistent with the header, but the LZF block starts with a back-reference into nothing (control byte
// 0xE0 = a 9+-byte match, offset past the start): PCL's decoder rejects it and we report that.
TEST(PcdReaderErrors, CorruptCompressedBlock) {
  std::string body;
  append(body, std::uint32_t{8});
  append(body, std::uint32_t{24});
  body += std::string("\xe0\xff\xff\xff\xff\xff\xff\xff", 8);
  const std::string msg = readError("corrupt_lzf", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "binary_compressed") + body);
  EXPECT_NE(msg.find("could not read"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, TruncatedBinary) {
  // 4 points of 12 bytes = 48 bytes promised, 24 present.
  const std::string msg = readError(
      "trunc_bin", "t.pcd",
      pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 4, 1, 4, "binary") + test::xyzBinary({{1, 2, 3}, {4, 5, 6}}));
  EXPECT_NE(msg.find("t.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("POINTS 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 24 bytes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 48"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, TruncatedBinaryCompressed) {
  std::string body = test::xyzCompressed({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  body.resize(body.size() - 10);  // cut into the LZF block
  const std::string msg = readError("trunc_comp", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, 3, "binary_compressed") + body);
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, BinaryCompressedWithoutSizes) {
  const std::string msg = readError("comp_nosizes", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, 3, "binary_compressed") + "ab");
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

// The header promises 5 points; the compressed block holds 3 points' worth (36 bytes, not 60).
TEST(PcdReaderErrors, HeaderLiesAboutPointsCompressed) {
  const std::string msg = readError("lie_comp", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 5, 1, 5, "binary_compressed") +
                                        test::xyzCompressed({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}));
  EXPECT_NE(msg.find("POINTS 5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("36"), std::string::npos) << msg;
}

// Long numbers, so that the body's bytes could hold 5 points (15 values of 2 bytes): its lines are counted.
TEST(PcdReaderErrors, HeaderLiesAboutPointsAscii) {
  const std::string msg = readError("lie_ascii", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 5, 1, 5, "ascii") +
                                        "1.000000 2.000000 3.000000\n4.000000 5.000000 6.000000\n");
  EXPECT_NE(msg.find("POINTS 5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 2 point lines"), std::string::npos) << msg;
}

// Short numbers: 12 bytes of body cannot hold the 15 values of 5 points (2 bytes a value, the last one may end the
// file: 12 / 2 + 1 = 7), refused before a line is read.
TEST(PcdReaderErrors, HeaderLiesAboutPointsAsciiShortBody) {
  const std::string msg = readError("lie_ascii_short", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 5, 1, 5, "ascii") + "1 2 3\n4 5 6\n");
  EXPECT_NE(msg.find("t.pcd: header says POINTS 5 of 3 values"), std::string::npos) << msg;
  EXPECT_NE(msg.find("15 values, but 12 bytes of ascii data hold at most 7"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, WidthTimesHeightIsNotPoints) {
  const std::string msg = readError(
      "wh", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 2, 3, "ascii") + "1 2 3\n4 5 6\n7 8 9\n");
  EXPECT_NE(msg.find("POINTS 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("WIDTH*HEIGHT is 4"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, EmptyCloud) {
  const std::string msg = readError("empty", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 0, 1, 0, "ascii"));
  EXPECT_NE(msg.find("no points"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, AllNan) {
  const std::string msg = readError("allnan", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "binary") +
                                        test::xyzBinary({{kNan, kNan, kNan}, {kNan, kNan, kNan}}));
  EXPECT_NE(msg.find("no valid points (all NaN)"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, AllNanOrganized) {
  const std::string msg = readError("allnan_org", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 2, 2, "binary") +
                                        test::xyzBinary({{kNan, kNan, kNan}, {kNan, kNan, kNan}}));
  EXPECT_NE(msg.find("no valid points (all NaN)"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, InfCoordinateBinary) {
  const std::string msg = readError(
      "inf_bin", "t.pcd",
      pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "binary") + test::xyzBinary({{1, 2, 3}, {1, -kInf, 3}}));
  EXPECT_NE(msg.find("point 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("y = -inf"), std::string::npos) << msg;
}

// PCL's ascii reader would turn "inf" into 0 (an istream cannot read it); we must catch it first.
TEST(PcdReaderErrors, InfCoordinateAscii) {
  const std::string msg = readError(
      "inf_ascii", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "ascii") + "1 2 3\ninf 2 3\n");
  EXPECT_NE(msg.find("point 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("x = 'inf' is not finite"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, AbsurdCoordinate) {
  const std::string msg = readError(
      "huge", "t.pcd",
      pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "binary") + test::xyzBinary({{1, 2, 3}, {1, 2, 2e9f}}));
  EXPECT_NE(msg.find("point 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("z = 2e+09"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, PartialNan) {
  const std::string msg = readError(
      "partial", "t.pcd",
      pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 2, 2, "binary") + test::xyzBinary({{1, 2, 3}, {kNan, 2, 3}}));
  EXPECT_NE(msg.find("point 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("some but not all"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, AsciiLineWithMissingValue) {
  const std::string msg = readError("short_line", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "ascii") + "1 2 3\n4 5\n");
  EXPECT_NE(msg.find("line 13"), std::string::npos) << msg;  // 11 header lines, then points on lines 12 and 13
  EXPECT_NE(msg.find("has 2 values"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, AsciiGarbageValue) {
  const std::string msg =
      readError("garbage", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 two 3\n");
  EXPECT_NE(msg.find("'two'"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, MissingDataLine) {
  const std::string msg = readError("nodata", "t.pcd",
                                    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                    "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n");
  EXPECT_NE(msg.find("no DATA"), std::string::npos) << msg;
}

// Each of these makes PCL's reader fail or read something else than the file says (checked against PCL 1.13).
TEST(PcdReaderErrors, HeaderLinesOutOfOrder) {
  const std::string msg = readError("order", "t.pcd",
                                    "VERSION 0.7\nFIELDS x y z\nTYPE F F F\nSIZE 4 4 4\n"
                                    "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(msg.find("line 3: TYPE comes before SIZE"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, BlankLineInHeader) {
  const std::string msg = readError("blank", "t.pcd",
                                    "VERSION 0.7\nFIELDS x y z\n  \nSIZE 4 4 4\nTYPE F F F\n"
                                    "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(msg.find("line 3: a line of only blanks"), std::string::npos) << msg;
}

// PCL 1.13's reader throws std::out_of_range out of its API on this one.
TEST(PcdReaderErrors, DataWithoutValue) {
  const std::string msg = readError("data_novalue", "t.pcd",
                                    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                    "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA\n1 2 3\n");
  EXPECT_NE(msg.find("line 8: DATA needs exactly one value"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, UpperCaseDataValue) {
  const std::string msg =
      readError("upper_data", "t.pcd",
                pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "BINARY") + test::xyzBinary({{1, 2, 3}}));
  EXPECT_NE(msg.find("DATA 'BINARY'"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, HeaderKeywordAfterData) {
  const std::string msg = readError(
      "after_data", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "POINTS 2\n1 2 3\n");
  EXPECT_NE(msg.find("starts with 'POINTS'"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, SizeCountDiffersFromFields) {
  const std::string msg =
      readError("sizecount", "t.pcd", pcdHeader("x y z", "4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(msg.find("SIZE has 2 entries but FIELDS has 3"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, BadSize) {
  const std::string msg =
      readError("badsize", "t.pcd", pcdHeader("x y z", "4 4 3", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(msg.find("SIZE '3'"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, BadType) {
  const std::string msg =
      readError("badtype", "t.pcd", pcdHeader("x y z", "4 4 4", "F F X", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(msg.find("TYPE 'X'"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, NoZField) {
  const std::string msg =
      readError("noz", "t.pcd", pcdHeader("x y i", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(msg.find("no 'z'"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, IntegerCoordinate) {
  const std::string msg =
      readError("intx", "t.pcd", pcdHeader("x y z", "4 4 4", "I F F", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(msg.find("'x' must be a single float"), std::string::npos) << msg;
}

TEST(PcdReaderErrors, NotAPcd) {
  const std::string msg = readError("notpcd", "t.pcd", "hello world\n");
  EXPECT_NE(msg.find("unknown header keyword 'hello'"), std::string::npos) << msg;
}

TEST(CloudReaderErrors, MissingFile) {
  const auto dir = test::scratchDir("io_missing");
  auto r = readCloud(dir / "nope.pcd");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("nope.pcd: no such file"), std::string::npos) << r.error().message;
}

TEST(CloudReaderErrors, Directory) {
  const auto dir = test::scratchDir("io_directory");
  std::filesystem::create_directory(dir / "folder.pcd");
  auto r = readCloud(dir / "folder.pcd");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is a directory"), std::string::npos) << r.error().message;
}

TEST(CloudReaderErrors, UnknownExtension) {
  const auto dir = test::scratchDir("io_unknown_ext");
  writeFile(dir / "cloud.xyz", "1 2 3\n");
  auto r = readCloud(dir / "cloud.xyz");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("unknown extension '.xyz'"), std::string::npos) << r.error().message;
}

// --- Sizes from the header, checked against the bytes the file holds before anything is allocated. ---

// An LZF stream of `n` zero bytes (n >= 1) at about the format's best ratio: a 1-byte literal (2 bytes), then
// back-references of 264 bytes (3 bytes: control 0xE0, length 255, offset 0, the byte before) and one for the rest.
std::string lzfZeros(std::uint64_t n) {
  std::string out("\x00\x00", 2);
  for (std::uint64_t left = n - 1; left > 0;) {
    const std::uint64_t len = std::min<std::uint64_t>(left, 264);
    if (len < 3) {
      out.push_back(static_cast<char>(len - 1));
      out.append(len, '\0');
    } else if (len <= 8) {
      out.push_back(static_cast<char>((len - 2) << 5));
      out.push_back('\0');
    } else {
      out += std::string{'\xe0', static_cast<char>(len - 9), '\0'};
    }
    left -= len;
  }
  return out;
}

// The binary_compressed body: the two sizes, then the block.
std::string compressedBody(const std::string& block, std::uint64_t uncompressed) {
  std::string out;
  append(out, static_cast<std::uint32_t>(block.size()));
  append(out, static_cast<std::uint32_t>(uncompressed));
  return out + block;
}

// Reads `bytes` as `file` in a fresh scratch folder, expecting a cloud, and compares it with PCL's reading.
core::Cloud readAsPcl(const std::string& test, const std::string& file, const std::string& bytes) {
  const auto dir = test::scratchDir("io_pcd_" + test);
  writeFile(dir / file, bytes);
  auto r = readCloud(dir / file);
  EXPECT_TRUE(r.ok()) << r.error().message;
  if (!r.ok()) return {};
  expectPointsAsPcl(dir / file, r.value());
  return std::move(r).value();
}

// The header lines of x y z and `n` 4-byte float fields of COUNT `count`, the last of COUNT `last`.
struct Fields {
  std::string names = "x y z", sizes = "4 4 4", types = "F F F", counts = "1 1 1";
};
Fields manyFields(int n, std::uint64_t count, std::uint64_t last) {
  Fields f;
  for (int i = 0; i < n; ++i) {
    f.names.append(" f").append(std::to_string(i));
    f.sizes += " 4";
    f.types += " F";
    f.counts.append(" ").append(std::to_string(i + 1 < n ? count : last));
  }
  return f;
}

// The review's 209-byte file: POINTS 357913941 of 12 bytes is 4294967292 bytes (the largest a 32-bit size can say),
// from a 39-byte block, which expands to at most 88 * 39 = 3432 bytes. PCL allocated the 4 GB and more.
TEST(PcdReaderLimits, CompressedBlockClaimingGigabytes) {
  const std::uint64_t n = 357913941;
  const std::string msg = readError(
      "lzf_4g", "t.pcd",
      pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", n, 1, n, "binary_compressed") +
          compressedBody(std::string(1, '\x1f') + std::string(32, '\0') + "\xe0\xff\x00\xe0\xff\x00"s, n * 12));
  EXPECT_NE(msg.find("t.pcd: the binary_compressed block of 39 bytes cannot hold the 4294967292 bytes"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("88-fold at most: 3432"), std::string::npos) << msg;
}

// The bound is 88 times the block: this block of 35 bytes (lzfZeros: 2 + 11 back-references of 3) holds 2652
// zero bytes, 221 points (0, 0, 0), read as PCL reads them. Claimed as 257 points (3084 bytes > 88 * 35 = 3080) it
// is a lie; as 256 (3072 bytes) it passes the bound and PCL's decompression finds the block short.
TEST(PcdReaderLimits, LzfExpansionBound) {
  const std::string block = lzfZeros(2652);
  ASSERT_EQ(block.size(), 35u);
  auto header = [](std::uint64_t n) {
    return pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", n, 1, n, "binary_compressed");
  };
  const core::Cloud c = readAsPcl("lzf_honest", "t.pcd", header(221) + compressedBody(block, 2652));
  EXPECT_EQ(c.size(), 221u);
  const std::string lie = readError("lzf_lie", "t.pcd", header(257) + compressedBody(block, 3084));
  EXPECT_NE(lie.find("t.pcd: the binary_compressed block of 35 bytes cannot hold the 3084 bytes"), std::string::npos)
      << lie;
  const std::string short_ = readError("lzf_short", "t.pcd", header(256) + compressedBody(block, 3072));
  EXPECT_NE(short_.find("t.pcd: PCL's PCD reader could not read the file"), std::string::npos) << short_;
}

// The review's 17 kB ascii file: x y z and 997 fields of COUNT 1048576 ask 3 + 997 * 2^20 = 1045430275 values of
// one point; its 6-byte body holds 6 / 2 + 1 = 4. It took 8.5 GB (arsurf's own column table) and a minute before.
TEST(PcdReaderLimits, AsciiCountsBeyondTheBody) {
  const Fields f = manyFields(997, 1048576, 1048576);
  const std::string msg =
      readError("ascii_counts", "t.pcd", pcdHeader(f.names, f.sizes, f.types, f.counts, 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(msg.find("t.pcd: header says POINTS 1 of 1045430275 values"), std::string::npos) << msg;
  EXPECT_NE(msg.find("6 bytes of ascii data hold at most 4"), std::string::npos) << msg;
  // A COUNT past 2^20 is refused in the header.
  const std::string big =
      readError("ascii_count_big", "t.pcd",
                pcdHeader("x y z i", "4 4 4 4", "F F F F", "1 1 1 1048577", 1, 1, 1, "ascii") + "1 2 3 4\n");
  EXPECT_NE(big.find("COUNT '1048577' of field 'i' is not a whole number from 1 to 1048576"), std::string::npos) << big;
}

// 2^31 points of 12 + 4 * (2047 * 2^20 + 1048573) = 2^33 bytes: the product is 2^64, which wrapped to 0 and passed
// the size check; computed with overflow checks it needs more than 2^64 bytes.
TEST(PcdReaderLimits, SizeOverflow) {
  const Fields f = manyFields(2048, 1048576, 1048573);
  const std::uint64_t n = std::uint64_t{1} << 31;
  const std::string header = pcdHeader(f.names, f.sizes, f.types, f.counts, n, 1, n, "binary");
  const std::string msg = readError("overflow_bin", "t.pcd", header + "x");
  EXPECT_NE(msg.find("t.pcd: header says POINTS 2147483648 of 8589934592 bytes but the file holds only 1 bytes"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("needs more than 2^64"), std::string::npos) << msg;
  const std::string compressed = readError(
      "overflow_comp", "t.pcd",
      pcdHeader(f.names, f.sizes, f.types, f.counts, n, 1, n, "binary_compressed") + compressedBody(lzfZeros(100), 0));
  EXPECT_NE(compressed.find("(more than 2^64 bytes uncompressed) but the compressed block says 0"), std::string::npos)
      << compressed;
}

// PCL's header reader reads on after DATA to the first line break and splits what it read into words: a binary
// body of "a a a ..." (1048577 words in 2097154 bytes, 174762 points of 12 bytes) is refused; a body of zeros as
// long, one word, is points at 0.
TEST(PcdReaderLimits, BinaryBodyReadAsWords) {
  const std::uint64_t n = 174762;
  std::string words;
  for (int i = 0; i < 1048577; ++i) words += "a ";
  const std::string msg =
      readError("body_words", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", n, 1, n, "binary") + words);
  EXPECT_NE(msg.find("t.pcd: the binary data after the DATA line reads as 1048577 words of text"), std::string::npos)
      << msg;
  const core::Cloud zeros =
      readAsPcl("body_zeros", "t.pcd",
                pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", n, 1, n, "binary") + std::string(words.size(), '\0'));
  EXPECT_EQ(zeros.size(), n);
}

// An honest file of core::limits::kMaxPoints + 1 = 33554433 points (zeros, 402653196 bytes, in a 4.6 MB block at
// 88-fold): what the file holds passes, the limit on points does not.
TEST(PcdReaderLimits, PointsBeyondTheLimit) {
  const std::uint64_t n = core::limits::kMaxPoints + 1;
  const std::string msg = readError("too_many", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", n, 1, n, "binary_compressed") +
                                        compressedBody(lzfZeros(n * 12), n * 12));
  EXPECT_NE(msg.find("t.pcd: POINTS 33554433 is more than the 33554432 points arsurf reads"), std::string::npos) << msg;
}

// An honest file too large for the memory left is refused before PCL allocates, with what reading it needs: 10^6
// points are 12 MB of data, as much of the file mapped and 31 MB of Cloud (55 * 10^6 bytes, 52 MiB), with 16 MB
// left (a process whose address space is limited so).
TEST(PcdReaderLimits, AllocationIsAskedFirst) {
  const auto dir = test::scratchDir("io_pcd_allocation");
  std::vector<XyzPoint> pts(1000000);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = {0.001f * float(i % 1000), 0.001f * float(i / 1000), 1.0f};
  writeFile(dir / "big.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", pts.size(), 1, pts.size(), "binary") + test::xyzBinary(pts));
  const std::string msg = test::errorWithMemoryLeft(16u << 20, [&] {
    auto r = readCloud(dir / "big.pcd");
    return r.ok() ? std::string() : r.error().message;
  });
  EXPECT_NE(msg.find("big.pcd: reading 1000000 points needs 52 MB, more than the 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("this machine can give now"), std::string::npos) << msg;
  auto r = readCloud(dir / "big.pcd");  // with the memory there is
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->size(), pts.size());
}

// --- Files PCL reads, which arsurf read wrongly or refused: read as PCL reads them. ---

// C's printf writes a negative NaN as "-nan"; PCL reads "nan" in any case as NaN and the other spellings through
// atof, which gives NaN too (checked with PCL 1.13: -nan, +nan, -NaN, nan(0x1), NAN all read as NaN, and as 0 in an
// integer field). So they are missing values: points 0, 1 and 3 of this 3 x 2 grid are missing points.
TEST(PcdReader, NanSpellingsAreMissingValues) {
  const std::string body = "-nan -nan -nan 4\nnan NaN +nan 5\n0 0 1 -nan\n-NaN nan(0x1) NAN 6\n1 2 3 7\n+1 -2 3e0 8\n";
  const core::Cloud c = readAsPcl("nan_spellings", "t.pcd",
                                  pcdHeader("x y z label", "4 4 4 4", "F F F U", "1 1 1 1", 3, 2, 6, "ascii") + body);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c.validCount(), 3u);
  EXPECT_FALSE(c.isValid(0));
  EXPECT_FALSE(c.isValid(1));
  EXPECT_FALSE(c.isValid(3));
  EXPECT_EQ(c.positions[5], Eigen::Vector3f(1, -2, 3));
  EXPECT_EQ(c.labels, (std::vector<std::uint32_t>{4, 5, 0, 6, 7, 8}));
  // Unorganized, the missing points are dropped.
  const core::Cloud u =
      readAsPcl("nan_spellings_unorganized", "t.pcd",
                pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, 3, "ascii") + "-nan -nan -nan\n0 0 1\n1 1 1\n");
  EXPECT_EQ(u.size(), 2u);
  // A point NaN in one coordinate only is still an error; "+-1" is no number PCL reads as such (it gives 0).
  const std::pair<std::string, std::string> refused[] = {
      {"-nan 1 2\n0 0 1\n", "t.pcd: point 0 has some but not all coordinates NaN"},
      {"+-1 1 2\n0 0 1\n", "t.pcd: line 12 (point 0): value '+-1' of field 'x' is not a number"}};
  for (const auto& [lines, expected] : refused) {
    const std::string msg =
        readError("nan_refused", "t.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "ascii") + lines);
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
}

// PCL 1.13's readHeader (pcd_io.cpp): without WIDTH and HEIGHT (PCD v0.5) the cloud is POINTS x 1; without HEIGHT
// alone, WIDTH x 1; HEIGHT without WIDTH fails. VERSION is skipped, and without SIZE and TYPE every field is a 4-byte
// float.
TEST(PcdReader, HeadersOfOlderVersions) {
  const core::Cloud v5 = readAsPcl("v05", "t.pcd",
                                   "# .PCD v.5 - Point Cloud Data file format\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                   "POINTS 3\nDATA ascii\n0 0 1\n0.5 0 1\n0 0.5 1\n");
  EXPECT_EQ(v5.width, 3u);
  EXPECT_EQ(v5.height, 1u);
  EXPECT_EQ(v5.positions.at(1), Eigen::Vector3f(0.5f, 0, 1));
  const core::Cloud widthOnly = readAsPcl(
      "width_only", "t.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_EQ(widthOnly.size(), 2u);
  const core::Cloud floats =
      readAsPcl("no_size_type", "t.pcd",
                "VERSION .5\nFIELDS x y z\nPOINTS 2\nDATA binary\n" + test::xyzBinary({{1, 2, 3}, {4, 5, 6}}));
  EXPECT_EQ(floats.positions.at(1), Eigen::Vector3f(4, 5, 6));
  const std::string heightOnly = readError(
      "height_only", "t.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(heightOnly.find("t.pcd: the PCD header has HEIGHT but no WIDTH"), std::string::npos) << heightOnly;
  const std::string sizeOnly =
      readError("size_only", "t.pcd", "FIELDS x y z\nSIZE 8 8 8\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(sizeOnly.find("t.pcd: the PCD header has SIZE but no TYPE"), std::string::npos) << sizeOnly;
}

// PCL skips a comment whatever its length; arsurf read 1 MiB of header and stopped. A 2 MiB comment (and the
// "# arsurf up" comment after it) is read; the header's own lines stay bounded (1 MiB), and comments are bounded
// on their own (8 MiB in all).
TEST(PcdReader, LongCommentsAreSkipped) {
  const std::string longComment = "# " + std::string(2u << 20, 'c') + "\n";
  const core::Cloud c =
      readAsPcl("long_comment", "t.pcd",
                longComment + "# arsurf up 0 0 1\n" + pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, 2, "ascii") +
                    "1 2 3\n4 5 6\n");
  EXPECT_EQ(c.size(), 2u);
  ASSERT_TRUE(c.up.has_value());
  EXPECT_EQ(*c.up, Eigen::Vector3f(0, 0, 1));
  // The line numbers of the body count the comment's line.
  const std::string line =
      readError("long_comment_line", "t.pcd",
                longComment + pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 2\n");
  EXPECT_NE(line.find("t.pcd: line 13 (point 0): has 2 values"), std::string::npos) << line;
  // Four comments of 2 MiB + 3 bytes pass 8 MiB by 12 bytes, at the fourth line.
  const std::string comments =
      readError("comments_8mib", "t.pcd",
                longComment + longComment + longComment + longComment +
                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(comments.find("t.pcd: line 4: the header's comments pass 8 MiB in all"), std::string::npos) << comments;
  const std::string own = readError("header_line_2mib", "t.pcd",
                                    "VERSION 0.7 " + std::string(2u << 20, 'v') + "\n" +
                                        pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii") + "1 2 3\n");
  EXPECT_NE(own.find("t.pcd: line 1: the header passes 1 MiB (comments aside)"), std::string::npos) << own;
}

// PCL reads the point data of files like these (binary, binary_compressed, an organized one): the same points.
TEST(PcdReader, SameAsPclReader) {
  const std::vector<XyzPoint> pts = {{1, 2, 3}, {4, 5, 6}, {kNan, kNan, kNan}, {-1, -2, -3}};
  readAsPcl("pcl_binary", "t.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 4, 1, 4, "binary") + test::xyzBinary(pts));
  readAsPcl("pcl_compressed", "t.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, 2, 4, "binary_compressed") + test::xyzCompressed(pts));
}

// --- Text of the file in messages: cut and masked (core::quoted). ---

// A 10 MiB value was quoted whole; a keyword with an escape sequence reached the terminal. A value of 100000
// letters is quoted cut; a line of 10 MiB is not even held whole: 3 values take at most 64 * 3 + 2^20 = 1048768
// bytes (maxDataLineBytes).
TEST(PcdReaderErrors, FileTextIsQuotedCutAndMasked) {
  const std::string header = pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, 1, "ascii");
  const std::string msg = readError("quoted_long", "t.pcd", header + "1 2 " + std::string(100000, 'a') + "\n");
  EXPECT_LT(msg.size(), 400u) << msg.substr(0, 400);
  EXPECT_NE(msg.find("value 'aaaa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(100000 characters) of field 'z' is not a number"), std::string::npos) << msg;
  const std::string line = readError("quoted_line", "t.pcd", header + "1 2 " + std::string(10u << 20, 'a') + "\n");
  EXPECT_LT(line.size(), 400u) << line.substr(0, 400);
  EXPECT_NE(line.find("t.pcd: line 12 (point 0): the line is longer than 1048768 bytes, more than 3 numbers take"),
            std::string::npos)
      << line;
  const std::string escape = readError("quoted_escape", "t.pcd", "\x1b[2J\x1b[31mVERSION 0.7\n");
  EXPECT_NE(escape.find("unknown header keyword '?[2J?[31mVERSION'"), std::string::npos) << escape;
  EXPECT_EQ(escape.find('\x1b'), std::string::npos) << escape;
}

}  // namespace
}  // namespace arsurf::io
