// readCloud on PCD files: the three encodings, the fields we map, NaN handling, and every malformed case we reject.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

namespace arsurf::io {
namespace {

using test::append;
using test::pcdHeader;
using test::writeFile;
using test::XyzPoint;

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

TEST(PcdReaderErrors, HeaderLiesAboutPointsAscii) {
  const std::string msg = readError("lie_ascii", "t.pcd",
                                    pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 5, 1, 5, "ascii") + "1 2 3\n4 5 6\n");
  EXPECT_NE(msg.find("POINTS 5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 2 point lines"), std::string::npos) << msg;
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
  EXPECT_NE(msg.find("x = inf"), std::string::npos) << msg;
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

}  // namespace
}  // namespace arsurf::io
