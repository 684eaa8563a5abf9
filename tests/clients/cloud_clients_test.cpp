// arsurf's labelled PLY and PCD opened by the tools its users open them with: Debian's CloudCompare (command-line
// mode under Xvfb) and PCL's own converter (pcl-tools). The truth is the file arsurf wrote, read byte by byte as
// docs/formats.md lays it out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "cli_run.h"

namespace arsurf::test {
namespace {

namespace fs = std::filesystem;

const std::string kRoom = "builtin:room?width=160&height=120";

// The labelled PLY's records (docs/formats.md, "PLY"): label and curvature per valid point, in order.
struct PlyRecords {
  std::vector<std::uint32_t> labels;
  std::vector<float> curvatures;
};
PlyRecords readRecords(const fs::path& ply) {
  const std::string bytes = readAll(ply);
  PlyRecords r;
  const std::size_t body = bytes.find("end_header\n");
  if (body == std::string::npos) return r;
  constexpr std::size_t kRecord = 3 * 4 + 3 + 4 + 4 + 4;  // x y z, r g b, label, scalar_label, curvature
  for (std::size_t at = body + 11; at + kRecord <= bytes.size(); at += kRecord) {
    std::uint32_t label = 0;
    float curvature = 0.0f;
    std::memcpy(&label, bytes.data() + at + 15, 4);
    std::memcpy(&curvature, bytes.data() + at + 23, 4);
    r.labels.push_back(label);
    r.curvatures.push_back(curvature);
  }
  return r;
}

fs::path detectRoom(const fs::path& dir) {
  const fs::path ply = dir / "room.ply";
  const CliRun r = runArsurf({"detect", kRoom, "-o", ply.string()}, dir / "logs");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return ply;
}

// Detects the room into dir/room.pcd and has PCL's pcl_pcd2ply convert it to dir/pcl.ply.
void pclPlyOfDetectedRoom(const fs::path& dir) {
  const CliRun detect = runArsurf({"detect", kRoom, "-o", (dir / "room.pcd").string()}, dir / "logs");
  ASSERT_EQ(detect.exitCode, 0) << detect.err;
  RunOptions o;
  o.program = ARSURF_PCL_PCD2PLY;
  const CliRun conv = runArsurf({(dir / "room.pcd").string(), (dir / "pcl.ply").string()}, dir / "logs", o);
  ASSERT_EQ(conv.exitCode, 0) << conv.out << conv.err;
}

// CloudCompare 2.11 loads properties named scalar_* as scalar fields and skips the rest: the label and the
// curvature must arrive as "label" and "curvature_per_m", point for point.
TEST(CloudClients, CloudCompareLoadsTheLabelAndCurvatureAsScalarFields) {
  if (std::string(ARSURF_CLOUDCOMPARE).empty() || std::string(ARSURF_XVFB_RUN).empty())
    GTEST_SKIP() << "CloudCompare and xvfb-run (Debian's cloudcompare and xvfb, installed by scripts/install-deps) "
                    "were not found when the tests were configured";
  const fs::path dir = scratchDir("clients-cloudcompare");
  const fs::path ply = detectRoom(dir);
  const PlyRecords written = readRecords(ply);
  ASSERT_FALSE(written.labels.empty());

  RunOptions o;
  o.program = ARSURF_XVFB_RUN;
  o.cwd = dir;
  o.timeoutSeconds = 120.0;
  const CliRun cc = runArsurf({"-a", ARSURF_CLOUDCOMPARE, "-SILENT", "-O", ply.filename().string(), "-C_EXPORT_FMT",
                               "ASC", "-ADD_HEADER", "-SAVE_CLOUDS"},
                              dir / "logs", o);
  ASSERT_EQ(cc.exitCode, 0) << cc.out << cc.err;
  fs::path asc;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".asc") asc = e.path();
  ASSERT_FALSE(asc.empty()) << "CloudCompare saved nothing:\n" << cc.out;

  std::istringstream in(readAll(asc));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "//X Y Z R G B label curvature_per_m");
  std::size_t row = 0, wrongLabels = 0, wrongCurvatures = 0;
  double x, y, z, r, g, b, label, curvature;
  while (in >> x >> y >> z >> r >> g >> b >> label >> curvature) {
    if (row < written.labels.size()) {
      wrongLabels += label != double(written.labels[row]);
      wrongCurvatures += std::abs(curvature - double(written.curvatures[row])) > 1e-6 * (1.0 + std::abs(curvature));
    }
    ++row;
  }
  EXPECT_EQ(row, written.labels.size()) << "a row per point";
  EXPECT_EQ(wrongLabels, 0u);
  EXPECT_EQ(wrongCurvatures, 0u);
}

// PCL's own converter reads the PLY, and the PCD it writes still has every point's label.
TEST(CloudClients, PclReadsTheLabelOfEveryPoint) {
  if (std::string(ARSURF_PCL_PLY2PCD).empty())
    GTEST_SKIP() << "pcl_ply2pcd (Debian's pcl-tools, installed by scripts/install-deps) was not found when the tests "
                    "were configured";
  const fs::path dir = scratchDir("clients-pcl");
  const fs::path ply = detectRoom(dir);
  RunOptions o;
  o.program = ARSURF_PCL_PLY2PCD;
  const CliRun conv = runArsurf({ply.string(), (dir / "pcl.pcd").string()}, dir / "logs", o);
  ASSERT_EQ(conv.exitCode, 0) << conv.out << conv.err;
  auto mine = io::readCloud(ply);
  auto theirs = io::readCloud(dir / "pcl.pcd");
  ASSERT_TRUE(mine.ok()) << mine.error().message;
  ASSERT_TRUE(theirs.ok()) << theirs.error().message;
  std::vector<std::uint32_t> a, b;
  for (std::size_t i = 0; i < mine->size(); ++i)
    if (mine->isValid(i)) a.push_back(mine->labels.at(i));
  for (std::size_t i = 0; i < theirs->size(); ++i)
    if (theirs->isValid(i)) b.push_back(theirs->labels.at(i));
  EXPECT_EQ(a, b);
}

// PCL's own converter makes a PLY of an organized PCD with an `element camera` (its viewport the grid): arsurf
// reads it onto that grid, and PCL's reader, which does not handle all of that element, prints nothing.
TEST(CloudClients, PclsOrganizedPlyIsReadOnItsGridWithoutPclsWarnings) {
  if (std::string(ARSURF_PCL_PCD2PLY).empty())
    GTEST_SKIP() << "pcl_pcd2ply (Debian's pcl-tools, installed by scripts/install-deps) was not found when the tests "
                    "were configured";
  const fs::path dir = scratchDir("clients-pcl-camera");
  ASSERT_NO_FATAL_FAILURE(pclPlyOfDetectedRoom(dir));
  ASSERT_TRUE(readAll(dir / "pcl.ply").find("element camera 1") != std::string::npos) << "PCL wrote its camera";
  const CliRun back = runArsurf({"detect", (dir / "pcl.ply").string()}, dir / "logs");
  EXPECT_EQ(back.exitCode, 0) << back.err;
  EXPECT_NE(back.out.find("160x120"), std::string::npos) << "back on its grid:\n" << back.out;
  EXPECT_EQ(back.err.find("[pcl::"), std::string::npos) << "PCL spoke:\n" << back.err;
}

// The PCD keeps the input's fields (docs/formats.md, "PCD"): the built-in room's ground-truth labels go out as
// `input_label` beside arsurf's `label`, and PCL's converter carries both through to its PLY, point for point.
TEST(CloudClients, PclCarriesTheInputsFieldsThroughThePcd) {
  if (std::string(ARSURF_PCL_PCD2PLY).empty())
    GTEST_SKIP() << "pcl_pcd2ply (Debian's pcl-tools, installed by scripts/install-deps) was not found when the tests "
                    "were configured";
  const fs::path dir = scratchDir("clients-pcl-fields");
  ASSERT_NO_FATAL_FAILURE(pclPlyOfDetectedRoom(dir));
  const std::string ply = readAll(dir / "pcl.ply");
  EXPECT_NE(ply.find("property uint input_label\n"), std::string::npos) << ply.substr(0, 600);
  // The input_label of every valid point, as a reader finds it among the fields it does not know.
  auto inputLabels = [](const core::Cloud& c) {
    std::vector<std::uint32_t> out;
    for (const auto& e : c.extras) {
      if (e.name != "input_label" || e.bytes.size() != 4 * c.size()) continue;
      for (std::size_t i = 0; i < c.size(); ++i) {
        std::uint32_t l = 0;
        std::memcpy(&l, e.bytes.data() + 4 * i, 4);
        if (c.isValid(i)) out.push_back(l);
      }
    }
    return out;
  };
  auto mine = io::readCloud(dir / "room.pcd");
  auto theirs = io::readCloud(dir / "pcl.ply");
  ASSERT_TRUE(mine.ok() && theirs.ok());
  const std::vector<std::uint32_t> a = inputLabels(mine.value()), b = inputLabels(theirs.value());
  ASSERT_EQ(a.size(), mine->validCount());
  EXPECT_EQ(a, b);
  std::size_t labelled = 0;
  for (std::uint32_t l : a) labelled += l != 0;
  EXPECT_GT(labelled, a.size() / 2) << "the room's truth labels most of its points";
}

// Open3D (Debian's python3-open3d 0.16, its tensor reader) finds the surface labels too: the PCD's `label` (uint),
// and in the PLY the float `scalar_label`, since its PLY reader skips uint properties ("unsupported datatype") and
// PCL's typed readers want `label` as a uint. Both hold every valid point's label, in order.
TEST(CloudClients, Open3dFindsTheLabelOfEveryPoint) {
  if (std::string(ARSURF_PYTHON3).empty()) GTEST_SKIP() << "no python3 (scripts/install-deps installs it)";
  const fs::path dir = scratchDir("clients-open3d");
  const fs::path ply = detectRoom(dir);
  const CliRun pcd = runArsurf({"detect", kRoom, "-o", (dir / "room.pcd").string()}, dir / "logs");
  ASSERT_EQ(pcd.exitCode, 0) << pcd.err;
  auto read = [&](const fs::path& file, const char* field) -> nlohmann::json {
    RunOptions o;
    o.program = ARSURF_PYTHON3;
    o.timeoutSeconds = 120.0;
    const CliRun r = runArsurf({std::string(ARSURF_CLIENT_SCRIPTS) + "/open3d_fields.py", file.string(), field},
                               dir / "logs", o);
    if (r.exitCode == 77) return nlohmann::json{{"skip", r.err}};
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out, nullptr, false);
  };
  const nlohmann::json fromPly = read(ply, "scalar_label");
  if (fromPly.contains("skip")) GTEST_SKIP() << fromPly["skip"].get<std::string>();
  const nlohmann::json fromPcd = read(dir / "room.pcd", "label");
  const PlyRecords truth = readRecords(ply);
  ASSERT_FALSE(truth.labels.empty());
  ASSERT_TRUE(fromPly.contains("scalar_label")) << fromPly.dump().substr(0, 300);
  ASSERT_TRUE(fromPcd.contains("label")) << fromPcd.dump().substr(0, 300);
  std::vector<std::uint32_t> ply3d, pcd3d;
  for (const auto& v : fromPly["scalar_label"]) ply3d.push_back(static_cast<std::uint32_t>(v.get<double>()));
  // The PCD keeps the grid's missing points (label 0); the PLY holds the valid ones only.
  auto mine = io::readCloud(dir / "room.pcd");
  ASSERT_TRUE(mine.ok());
  ASSERT_EQ(fromPcd["label"].size(), mine->size());
  for (std::size_t i = 0; i < mine->size(); ++i)
    if (mine->isValid(i)) pcd3d.push_back(static_cast<std::uint32_t>(fromPcd["label"][i].get<double>()));
  EXPECT_EQ(ply3d, truth.labels);
  EXPECT_EQ(pcd3d, truth.labels);
}

}  // namespace
}  // namespace arsurf::test
