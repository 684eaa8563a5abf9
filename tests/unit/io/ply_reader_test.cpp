// readCloud on PLY files: ascii and binary clouds, a mesh's vertices, colour and label properties, malformed files;
// counts a header cannot back up, files PCL reads compared with PCL's own reader, messages that quote the file.
#include <gtest/gtest.h>

#include <functional>
#include <optional>

#include "arsurf/core/limits.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

namespace arsurf::test {
// Defined in pcd_reader_test.cpp, for both formats: the points PCL's own reader gives for the file against arsurf's
// cloud, and a read in a process with little memory left.
void expectPointsAsPcl(const std::filesystem::path& path, const core::Cloud& cloud);
std::string errorWithMemoryLeft(std::uint64_t extra, const std::function<std::string()>& read);
}  // namespace arsurf::test

namespace arsurf::io {
namespace {

using test::append;
using test::writeFile;

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

// Binary little-endian x y z of `n` points of a small plane.
std::string planeVertices(std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    append(out, 0.01f * float(i % 100));
    append(out, 0.01f * float(i / 100));
    append(out, 1.0f);
  }
  return out;
}

// Reads `bytes` as t.ply in a fresh scratch folder, expecting a cloud, and compares it with PCL's reading.
core::Cloud readAsPcl(const std::string& test, const std::string& bytes) {
  const auto dir = test::scratchDir("io_ply_" + test);
  writeFile(dir / "t.ply", bytes);
  auto r = readCloud(dir / "t.ply");
  EXPECT_TRUE(r.ok()) << r.error().message;
  if (!r.ok()) return {};
  test::expectPointsAsPcl(dir / "t.ply", r.value());
  return std::move(r).value();
}

std::string readError(const std::string& test, const std::string& bytes) {
  const auto dir = test::scratchDir("io_ply_" + test);
  writeFile(dir / "t.ply", bytes);
  auto r = readCloud(dir / "t.ply");
  return r.ok() ? std::string() : r.error().message;
}

// Expected values are those written by the test.
TEST(PlyReader, AsciiColourAndLabel) {
  const auto dir = test::scratchDir("io_ply_ascii");
  writeFile(dir / "a.ply",
            "ply\nformat ascii 1.0\ncomment test\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty uint label\n"
            "end_header\n1 2 3 10 20 30 5\n-1 -2 -3 255 0 128 6\n");
  auto r = readCloud(dir / "a.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->positions[1], Eigen::Vector3f(-1, -2, -3));
  ASSERT_EQ(r->colors.size(), 2u);
  EXPECT_EQ(r->colors[0], (core::Rgb{10, 20, 30}));
  EXPECT_EQ(r->colors[1], (core::Rgb{255, 0, 128}));
  EXPECT_EQ(r->labels, (std::vector<std::uint32_t>{5, 6}));
}

// A binary mesh (vertices, then faces): the vertices are the cloud, the faces are ignored.
TEST(PlyReader, BinaryMeshVertices) {
  const auto dir = test::scratchDir("io_ply_mesh");
  std::string body;
  const float v[4][3] = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 2}};
  for (const auto& p : v)
    for (float c : p) append(body, c);
  for (int f = 0; f < 2; ++f) {
    body.push_back(3);
    for (int i : {f, f + 1, f + 2}) append(body, static_cast<std::int32_t>(i));
  }
  writeFile(dir / "m.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
            "property float y\nproperty float z\nelement face 2\n"
            "property list uchar int vertex_indices\nend_header\n" +
                body);
  auto r = readCloud(dir / "m.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 4u);
  EXPECT_EQ(r->positions[3], Eigen::Vector3f(1, 1, 2));
  EXPECT_FALSE(r->hasColors());
}

// obj_info num_cols / num_rows (as PCL's PLY writer puts them) make an organized cloud that keeps its NaN point.
TEST(PlyReader, OrganizedByObjInfo) {
  const auto dir = test::scratchDir("io_ply_organized");
  writeFile(dir / "o.ply",
            "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\nelement vertex 4\n"
            "property float x\nproperty float y\nproperty float z\nend_header\n"
            "0 0 1\nnan nan nan\n0 1 1\n1 1 1\n");
  auto r = readCloud(dir / "o.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->width, 2u);
  EXPECT_EQ(r->height, 2u);
  ASSERT_EQ(r->size(), 4u);
  EXPECT_FALSE(r->isValid(1));
  EXPECT_EQ(r->validCount(), 3u);
}

TEST(PlyReader, BinaryBigEndianDoubles) {
  const auto dir = test::scratchDir("io_ply_be");
  std::string body;
  for (double c : {0.5, -1.5, 2.25}) {
    char b[8];
    std::memcpy(b, &c, 8);
    for (int i = 7; i >= 0; --i) body.push_back(b[i]);  // big-endian
  }
  writeFile(dir / "be.ply",
            "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\n"
            "property double y\nproperty double z\nend_header\n" +
                body);
  auto r = readCloud(dir / "be.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->positions.at(0), Eigen::Vector3f(0.5f, -1.5f, 2.25f));
}

TEST(PlyReaderErrors, TruncatedBinary) {
  std::string body;
  for (float c : {1.f, 2.f, 3.f}) append(body, c);
  // 3 vertices x 12 bytes = 36 promised, 12 present.
  const std::string msg = readError("trunc",
                                    "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                                    "property float x\nproperty float y\nproperty float z\nend_header\n" +
                                        body);
  EXPECT_NE(msg.find("element 'vertex' 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 12 bytes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 36"), std::string::npos) << msg;
}

// A byte more per vertex than the header names (what pcl_pcd2ply writes for a PCD whose rgb is an unsigned
// integer: four bytes under red, green, blue): every vertex after the first would be read from the wrong bytes.
TEST(PlyReaderErrors, AFieldTheHeaderDoesNotNameIsRefusedNotMisread) {
  std::string body;
  for (int v = 0; v < 4; ++v) {
    for (float c : {1.f, 2.f, 3.f}) append(body, c);
    body += std::string("\x10\x20\x30\x00", 4);  // red green blue and the byte the header does not declare
  }
  const std::string msg = readError("surplus",
                                    "ply\nformat binary_little_endian 1.0\nelement vertex 4\n"
                                    "property float x\nproperty float y\nproperty float z\n"
                                    "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n" +
                                        body);
  EXPECT_NE(msg.find("1 byte(s) per vertex more than its header declares"), std::string::npos) << msg;
  EXPECT_NE(msg.find("60 bytes of data, found 64"), std::string::npos) << msg;
}

// Long numbers, so that the body's bytes could hold the 9 values of 3 vertices: its lines are counted.
TEST(PlyReaderErrors, AsciiTooFewLines) {
  const std::string msg = readError("few",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1.000000 2.000000 3.000000\n");
  EXPECT_NE(msg.find("only 1 vertex lines"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, InfCoordinate) {
  const std::string msg = readError("inf",
                                    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1 2 3\n1 inf 3\n");
  EXPECT_NE(msg.find("vertex 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("y = 'inf' is not finite"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, NoVertexElement) {
  const std::string msg = readError("novertex",
                                    "ply\nformat ascii 1.0\nelement face 0\n"
                                    "property list uchar int vertex_indices\nend_header\n");
  EXPECT_NE(msg.find("no 'element vertex'"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, NoZProperty) {
  const std::string msg = readError("noz",
                                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                    "property float y\nend_header\n1 2\n");
  EXPECT_NE(msg.find("no property 'z'"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, NoVertices) {
  const std::string msg = readError("empty",
                                    "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n");
  EXPECT_NE(msg.find("no points"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, NotAPly) {
  const std::string msg = readError("notply", "solid cube\n");
  EXPECT_NE(msg.find("not a PLY file"), std::string::npos) << msg;
}

// PCL's reader would make a 2x2 cloud of 3 vertices, the fourth point a made-up (0, 0, 0).
TEST(PlyReaderErrors, ObjInfoSizeDisagreesWithVertices) {
  const std::string msg = readError("objinfo",
                                    "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\n"
                                    "element vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nend_header\n1 2 3\n4 5 6\n7 8 9\n");
  EXPECT_NE(msg.find("num_cols 2 x num_rows 2 is 4 but element vertex is 3"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, EmptyFile) {
  const std::string msg = readError("emptyfile", "");
  EXPECT_NE(msg.find("the file is empty"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, NoEndHeader) {
  const std::string msg = readError("noend", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  EXPECT_NE(msg.find("no 'end_header'"), std::string::npos) << msg;
}

// --- Counts from the header, checked against the bytes the file holds before anything is allocated. ---

// The review's file: a range_grid element after the vertices claims 4 * 10^9 cells, 2 * 10^9 x 2 by obj_info (PCL
// sizes its data by these and reserves a vector of 24 bytes a cell); the size check stopped at the vertices.
// Binary: 36 bytes of vertices and at least 1 byte a cell (an empty list's count) are 4000000036 bytes; the body
// has 41. Ascii: 9 + 4 * 10^9 values, 2 bytes each.
TEST(PlyReaderLimits, RangeGridAfterTheVerticesIsBoundedByTheBody) {
  const std::string header = "obj_info num_cols 2000000000\nobj_info num_rows 2\nelement vertex 3\n" + kXyz +
                             "element range_grid 4000000000\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body = planeVertices(3) + "\x01";
  append(body, std::int32_t{0});
  const std::string binary = readError("grid_binary", "ply\nformat binary_little_endian 1.0\n" + header + body);
  EXPECT_NE(binary.find("t.ply: header says element 'vertex' 3, element 'range_grid' 4000000000 but the file holds "
                        "only 41 bytes of data (needs at least 4000000036)"),
            std::string::npos)
      << binary;
  const std::string ascii = readError("grid_ascii", "ply\nformat ascii 1.0\n" + header + "0 0 1\n1 0 1\n0 1 1\n1 0\n");
  EXPECT_NE(ascii.find("t.ply: header says element 'vertex' 3, element 'range_grid' 4000000000, 4000000009 values, "
                       "but 22 bytes of ascii data hold at most 12"),
            std::string::npos)
      << ascii;
}

// 2^63 items of 4 bytes overflow 64 bits (they wrapped to 0); obj_info sides are PCL's ints, and their product
// (2147483647^2 = 4611686014132420609) must be the cloud's points.
TEST(PlyReaderLimits, SizeOverflowAndObjInfo) {
  const std::string overflow =
      readError("overflow", "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + kXyz +
                                "element big 9223372036854775808\nproperty int v\nend_header\n" + planeVertices(3));
  EXPECT_NE(overflow.find("t.ply: header says element 'vertex' 3, element 'big' 9223372036854775808"),
            std::string::npos)
      << overflow;
  EXPECT_NE(overflow.find("(needs more than 2^64)"), std::string::npos) << overflow;
  const std::string sides = readError("objinfo_sides",
                                      "ply\nformat binary_little_endian 1.0\nobj_info num_cols 2147483647\n"
                                      "obj_info num_rows 2147483647\nelement vertex 3\n" +
                                          kXyz + "end_header\n" + planeVertices(3));
  EXPECT_NE(sides.find("t.ply: obj_info num_cols 2147483647 x num_rows 2147483647 is 4611686014132420609 but element "
                       "vertex is 3"),
            std::string::npos)
      << sides;
  const std::string big =
      readError("objinfo_big", "ply\nformat ascii 1.0\nobj_info num_cols 2147483648\nelement vertex 1\n" + kXyz +
                                   "end_header\n0 0 1\n");
  EXPECT_NE(big.find("t.ply: line 3: obj_info num_cols '2147483648' is not a whole number from 0 to 2^31 - 1"),
            std::string::npos)
      << big;
}

// An honest range grid of core::limits::kMaxPoints + 1 = 33554433 cells (33.5 MB of empty lists): what the file holds
// passes, the limit on points does not.
TEST(PlyReaderLimits, PointsBeyondTheLimit) {
  const std::uint64_t n = core::limits::kMaxPoints + 1;
  const std::string msg =
      readError("too_many", "ply\nformat binary_little_endian 1.0\nobj_info num_cols " + std::to_string(n) +
                                "\nobj_info num_rows 1\nelement vertex 1\n" + kXyz + "element range_grid " +
                                std::to_string(n) + "\nproperty list uchar int vertex_indices\nend_header\n" +
                                planeVertices(1) + std::string(n, '\0'));
  EXPECT_NE(msg.find("t.ply: element range_grid 33554433 is more than the 33554432 points arsurf reads"),
            std::string::npos)
      << msg;
}

// An honest file too large for the memory left is refused before PCL allocates: 10^6 vertices are 12 MB of data
// and 31 MB of Cloud (43 * 10^6 bytes, 41 MiB), with 16 MB left.
TEST(PlyReaderLimits, AllocationIsAskedFirst) {
  const auto dir = test::scratchDir("io_ply_allocation");
  writeFile(dir / "big.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\n" + kXyz + "end_header\n" +
                                 planeVertices(1000000));
  const std::string msg = test::errorWithMemoryLeft(16u << 20, [&] {
    auto r = readCloud(dir / "big.ply");
    return r.ok() ? std::string() : r.error().message;
  });
  EXPECT_NE(msg.find("big.ply: reading 1000000 points needs 41 MB, more than the 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("this machine can give now"), std::string::npos) << msg;
}

// --- Range grids: every cell names a vertex. ---

// `v` big-endian.
template <class T>
void appendBigEndian(std::string& out, T v) {
  std::string b;
  append(b, v);
  out.append(b.rbegin(), b.rend());
}

// A 2 x 2 grid of 3 vertices, after a face list PCL does not read: cell 2 is empty (missing data), the others name
// vertices 0, 1, 2 (`third` for cell 3), big-endian with uint counts and indices in the grid (one of the list types
// PCL's reader takes; it ignores the others) and uchar counts in the faces, so the walk over the body reads each
// width in the file's byte order.
std::string bigEndianGrid(std::uint32_t third) {
  std::string out =
      "ply\nformat binary_big_endian 1.0\nobj_info num_cols 2\nobj_info num_rows 2\nelement vertex 3\n" + kXyz +
      "element face 1\nproperty list uchar int vertex_indices\nelement range_grid 4\n"
      "property list uint uint vertex_indices\nend_header\n";
  for (float v : {0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f, 0.0f, 1.0f, 1.0f}) appendBigEndian(out, v);
  appendBigEndian(out, std::uint8_t{3});
  for (std::int32_t i : {0, 1, 2}) appendBigEndian(out, i);
  const std::optional<std::uint32_t> cells[] = {0u, 1u, std::nullopt, third};
  for (const auto& cell : cells) {
    appendBigEndian(out, cell ? 1u : 0u);
    if (cell) appendBigEndian(out, *cell);
  }
  return out;
}

TEST(PlyReader, RangeGridIsReadAsPclReadsIt) {
  const core::Cloud c = readAsPcl("grid_big_endian", bigEndianGrid(2));
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_EQ(c.positions.at(3), Eigen::Vector3f(0, 1, 1));  // cell 3 names vertex 2
  EXPECT_FALSE(c.positions.at(2).allFinite());             // the empty cell
}

// Found by fuzzing: PCL multiplies a cell's index by the point's size in 32 bits and checks the product plus the
// size against its data, which wraps for -1 (4294967295 x 12 + 12 = 0 in 32 bits) and read 4 GiB before the data.
TEST(PlyReaderErrors, RangeGridCellOutsideTheVertices) {
  const std::string uintMinusOne = readError("grid_uint_max", bigEndianGrid(~0u));
  EXPECT_NE(uintMinusOne.find("t.ply: range_grid cell 3 names vertex 4294967295, but the vertices are 0 to 2"),
            std::string::npos)
      << uintMinusOne;
  std::string body = planeVertices(2);
  for (std::int32_t cell : {0, -1}) {
    body += '\x01';
    append(body, cell);
  }
  const std::string minusOne =
      readError("grid_minus_one", "ply\nformat binary_little_endian 1.0\nobj_info num_cols 2\nobj_info num_rows 1\n"
                                  "element vertex 2\n" + kXyz +
                                      "element range_grid 2\nproperty list uchar int vertex_indices\nend_header\n" +
                                      body);
  EXPECT_NE(minusOne.find("t.ply: range_grid cell 1 names vertex -1, but the vertices are 0 to 1"), std::string::npos)
      << minusOne;
  const std::string ascii =
      readError("grid_ascii_index", "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 1\n"
                                    "element vertex 2\n" + kXyz +
                                        "element range_grid 2\nproperty list uchar int vertex_index\nend_header\n"
                                        "0 0 1\n1 0 1\n1 0\n1 0.5\n");
  EXPECT_NE(ascii.find("t.ply: range_grid cell 1 names vertex 0.5, but the vertices are 0 to 1"), std::string::npos)
      << ascii;
}

// PCL starts its cloud anew at a second vertex element; arsurf read the first.
TEST(PlyReaderErrors, SecondVertexElement) {
  const std::string msg = readError("second_vertex", "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz +
                                                         "element vertex 1\n" + kXyz + "end_header\n0 0 1\n0 0 1\n");
  EXPECT_NE(msg.find("t.ply: line 7: a second element 'vertex'"), std::string::npos) << msg;
}

// --- Files PCL reads: read as PCL reads them. ---

// PCL's parser reads a comment or obj_info line whatever its length (and takes num_cols as atoi of its third
// word); arsurf read 1 MiB of header. Comments count apart from the header's own lines (8 MiB in all).
TEST(PlyReader, LongCommentAndObjInfoLines) {
  const std::string junk(2u << 20, 'j');
  const core::Cloud c =
      readAsPcl("long_comment", "ply\nformat ascii 1.0\ncomment " + junk + "\nobj_info " + junk +
                                    "\nobj_info num_cols 2 " + junk + "\nobj_info num_rows 2\n" + "element vertex 4\n" +
                                    kXyz + "end_header\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n");
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_EQ(c.positions.at(3), Eigen::Vector3f(1, 1, 1));
  const std::string comments =
      readError("comments_8mib", "ply\nformat ascii 1.0\ncomment " + junk + "\ncomment " + junk + "\ncomment " + junk +
                                     "\ncomment " + junk + "\nelement vertex 1\n" + kXyz + "end_header\n0 0 1\n");
  EXPECT_NE(comments.find("t.ply: line 6: the header's comments pass 8 MiB in all"), std::string::npos) << comments;
  const std::string own =
      readError("header_line", "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz + "property float " +
                                   std::string(2u << 20, 'p') + "\nend_header\n0 0 1 2\n");
  EXPECT_NE(own.find("t.ply: line 7: the header passes 1 MiB (comments aside)"), std::string::npos) << own;
}

// NaN in the spellings C writes: PCL's parser reads each through boost::lexical_cast (NaN, and NaN again for what
// it cannot read); all-NaN vertices of an unorganized cloud are dropped, as from a PCD.
TEST(PlyReader, NanSpellingsAreMissingValues) {
  const core::Cloud c = readAsPcl(
      "nan", "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz + "end_header\n-nan -nan -nan\n0 0 1\nnan NaN +nan\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.positions[0], Eigen::Vector3f(0, 0, 1));
}

// Binary big-endian doubles, a mesh's vertices, colours and labels: the points PCL's reader gives.
TEST(PlyReader, SameAsPclReader) {
  std::string be;
  for (double c : {0.5, -1.5, 2.25, 1.0, 2.0, 3.0}) {
    char b[8];
    std::memcpy(b, &c, 8);
    for (int i = 7; i >= 0; --i) be.push_back(b[i]);
  }
  readAsPcl("pcl_be",
            "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
            "property double z\nend_header\n" +
                be);
  std::string mesh = planeVertices(4);
  mesh.push_back(3);
  for (std::int32_t i : {0, 1, 2}) append(mesh, i);
  readAsPcl("pcl_mesh", "ply\nformat binary_little_endian 1.0\nelement vertex 4\n" + kXyz +
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + mesh);
  readAsPcl("pcl_colour", "ply\nformat ascii 1.0\nelement vertex 2\n" + kXyz +
                              "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uint label\n"
                              "end_header\n1 2 3 10 20 30 5\n-1 -2 -3 255 0 128 6\n");
}

// Found by fuzzing: PCL asserts (aborts the process) on an obj_info line indented by a blank, whose first word is
// then empty; such a line is refused, and an indented comment, which PCL does not split, is read.
TEST(PlyReaderErrors, IndentedObjInfo) {
  for (const char* indent : {"\t", " ", "\r"}) {
    const std::string msg =
        readError("objinfo_indent", "ply\nformat ascii 1.0\n" + std::string(indent) +
                                        "obj_info scanner\nelement vertex 1\n" + kXyz + "end_header\n0 0 1\n");
    EXPECT_NE(msg.find("t.ply: line 3: an obj_info line that does not start at the line's first byte"),
              std::string::npos)
        << msg;
  }
  const core::Cloud c = readAsPcl(
      "comment_indent", "ply\nformat ascii 1.0\n\tcomment scanner\nelement vertex 1\n" + kXyz + "end_header\n0 0 1\n");
  EXPECT_EQ(c.size(), 1u);
}

// --- Text of the file in messages: cut and masked (core::quoted). ---

// A value of 100000 letters is quoted cut; a line of 10 MiB is not held whole (3 values: 1048768 bytes at most).
TEST(PlyReaderErrors, FileTextIsQuotedCutAndMasked) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz + "end_header\n";
  const std::string msg = readError("quoted_long", header + "1 2 " + std::string(100000, 'a') + "\n");
  EXPECT_LT(msg.size(), 400u) << msg.substr(0, 400);
  EXPECT_NE(msg.find("t.ply: vertex 0: z 'aaaa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(100000 characters) is not a number"), std::string::npos) << msg;
  const std::string line = readError("quoted_line", header + "1 2 " + std::string(10u << 20, 'a') + "\n");
  EXPECT_NE(line.find("t.ply: vertex 0: the line is longer than 1048768 bytes, more than 3 numbers take"),
            std::string::npos)
      << line;
  const std::string escape = readError("quoted_escape", "ply\nformat ascii 1.0\n\x1b]0;owned\x07 x\n");
  EXPECT_NE(escape.find("t.ply: line 3: unknown header keyword '?]0;owned?'"), std::string::npos) << escape;
  EXPECT_EQ(escape.find('\x1b'), std::string::npos) << escape;
}

}  // namespace
}  // namespace arsurf::io
