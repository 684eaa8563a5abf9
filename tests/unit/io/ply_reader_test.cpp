// readCloud on PLY files: ascii and binary clouds, a mesh's vertices, colour and label properties, malformed files.
#include <gtest/gtest.h>

#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

namespace arsurf::io {
namespace {

using test::append;
using test::writeFile;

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
  EXPECT_NE(msg.find("element vertex 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 12 bytes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 36"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, AsciiTooFewLines) {
  const std::string msg = readError("few",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1 2 3\n");
  EXPECT_NE(msg.find("only 1 vertex lines"), std::string::npos) << msg;
}

TEST(PlyReaderErrors, InfCoordinate) {
  const std::string msg = readError("inf",
                                    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1 2 3\n1 inf 3\n");
  EXPECT_NE(msg.find("vertex 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("y = inf"), std::string::npos) << msg;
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

}  // namespace
}  // namespace arsurf::io
