// End-to-end tests of the `arsurf` command line: the built executable, run as a user runs it, in scratch folders.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "arsurf/core/rng.h"
#include "arsurf/eval/metrics.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/io/png.h"
#include "arsurf/io/gltf.h"
#include "arsurf/io/sequence.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf_test/data.h"
#include "cli_run.h"

namespace fs = std::filesystem;

namespace {

// The scene every detect/eval test uses: the product's default room, small enough to detect in well under a second.
constexpr const char* kRoomSpec = "room?width=160&height=120";
const std::string kRoomInput = std::string("builtin:") + kRoomSpec;

using arsurf::test::CliRun;
using arsurf::test::contains;
using arsurf::test::listFolder;
using arsurf::test::lower;
using arsurf::test::writeFile;
using arsurf::test::readAll;

// Runs the executable (cli_run.h); `asUser` (a command and its arguments, e.g. setpriv's) runs it as another user.
CliRun runArsurf(const std::vector<std::string>& args, const fs::path& logDir,
                 const std::vector<std::string>& asUser = {}) {
  arsurf::test::RunOptions o;
  o.asUser = asUser;
  return arsurf::test::runArsurf(args, logDir, o);
}

// The header of a PLY or PCD file: its text up to and including the line that ends it.
std::string headerText(const std::string& bytes, const std::string& lastLine) {
  const std::size_t at = bytes.find(lastLine);
  if (at == std::string::npos) return {};
  return bytes.substr(0, at + lastLine.size());
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

// A PCD header with the given field lines and sizes (each test controls WIDTH, HEIGHT, POINTS and DATA).
std::string pcdHeader(const std::string& fields, const std::string& size, const std::string& type,
                      const std::string& count, std::uint64_t width, std::uint64_t height, std::uint64_t points,
                      const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
         type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

// A 4 x 3 organized patch of the plane z = 1.5 m, 1 cm apart: a small cloud any reader must accept.
constexpr std::uint32_t kPatchWidth = 4, kPatchHeight = 3;
Eigen::Vector3f patchPoint(std::uint32_t u, std::uint32_t v) {
  return {0.01f * float(u), 0.01f * float(v), 1.5f};
}

std::string validBinaryPcd() {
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

// ---------------------------------------------------------------------------------------------------------------
// Help and usage errors. Expected: the issue's contract — help exits 0 and lists every detect option; a usage error
// exits 2 with "arsurf: error:" on stderr; μ's range is [0, 1] (core::GrowingParams).

TEST_F(CliTest, HelpExitsZeroAndListsTheOptions) {
  const CliRun top = run({"--help"});
  EXPECT_EQ(top.exitCode, 0) << top.err;
  EXPECT_TRUE(contains(top.out, "detect")) << top.out;
  EXPECT_TRUE(contains(top.out, "eval")) << top.out;

  const CliRun detect = run({"detect", "--help"});
  EXPECT_EQ(detect.exitCode, 0) << detect.err;
  for (const char* opt :
       {"--mu", "--angle", "--seed", "--voxel", "--seed-resolution", "--min-supervoxels", "--merge-angle",
        "--merge-distance", "--timings", "-o,", "--json"})  // "-o,": "--out" alone holds "-o"
    EXPECT_TRUE(contains(detect.out, opt)) << "detect --help does not mention " << opt << ":\n" << detect.out;
}

// Without a command arsurf is the viewer; without a display it says how to run it headless.
TEST_F(CliTest, NoCommandWithoutADisplaySaysHowToRunHeadless) {
  const CliRun r = run({});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "xvfb-run")) << r.err;
  EXPECT_TRUE(contains(r.err, "--screenshot")) << r.err;
}

TEST_F(CliTest, ViewerScreenshotWorksWithoutADisplay) {
  const fs::path png = out_ / "app.png";
  const CliRun r = run({kRoomInput, "--screenshot", png.string(), "--frames", "2", "--width", "640", "--height", "400"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto img = arsurf::io::readPng(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 640u);
  EXPECT_EQ(img->height, 400u);
}

TEST_F(CliTest, ViewerOptionsOutOfRangeAreUsageErrors) {
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--frames", "0"}).exitCode, 2);
  EXPECT_EQ(run({"--offscreen"}).exitCode, 2);
  EXPECT_EQ(run({"--screenshot", (out_ / "a.png").string(), "--width", "10"}).exitCode, 2);
  EXPECT_FALSE(fs::exists(out_ / "a.png"));
}

TEST_F(CliTest, UnknownOptionIsAUsageError) {
  const CliRun r = run({"detect", "--no-such-option"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "--no-such-option")) << r.err;
}

TEST_F(CliTest, MuOutOfRangeIsAUsageErrorNamingMuAndItsRange) {
  const CliRun r = run({"detect", "--mu", "1.5", "-o", (out_ / "out.ply").string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "mu")) << r.err;
  EXPECT_TRUE(contains(r.err, "[0, 1]")) << r.err;
  EXPECT_TRUE(listFolder(out_).empty()) << "a usage error must not write anything";
}

// The issue's list of parameters out of range (μ outside [0, 1], zero or negative resolutions, NaN, infinity): each
// a usage error whose message names the option, the parameter and its range (core::validate's), nothing written.
// NaN and infinity are refused as what they are before any range is looked at (as for every number option).
TEST_F(CliTest, ParametersOutOfRangeAreUsageErrorsNamingTheParameterAndItsRange) {
  const std::vector<std::array<std::string, 3>> cases = {
      {"--mu", "-0.1", "mu must be in [0, 1], got -0.1"},
      {"--mu", "nan", "'nan' is not a finite number"},
      {"--voxel", "0", "voxel resolution must be in [0.0001, 10] m, got 0"},
      {"--voxel", "-0.01", "voxel resolution must be in [0.0001, 10] m, got -0.01"},
      {"--seed-resolution", "nan", "'nan' is not a finite number"},
      {"--seed-resolution", "0", "seed resolution must be in [0.0001, 100] m, got 0"},
      {"--angle", "inf", "'inf' is not a finite number"},
      {"--angle", "91", "angle must be in [0, 90] degrees, got 91"},
      {"--merge-distance", "-1", "merge distance must be in [0, 100] m, got -1"},
      {"--noise-sigma", "-0.001", "noise sigma must be in [0, 10] m, got -0.001"},  // 0 means "as measured"
      {"--noise-sigma", "1e30", "noise sigma must be in [0, 10] m, got 1e+30"},
      {"--noise-sigma", "nan", "'nan' is not a finite number"},
  };
  for (const auto& [option, value, says] : cases) {
    const CliRun r = run({"detect", option, value, "-o", (out_ / "out.ply").string()});
    EXPECT_EQ(r.exitCode, 2) << option << " " << value;
    EXPECT_TRUE(contains(r.err, option + ": " + says)) << "names the option too: " << r.err;
  }
  EXPECT_TRUE(listFolder(out_).empty()) << "a usage error must not write anything";
}

TEST_F(CliTest, NonNumericAngleIsAUsageError) {
  const CliRun r = run({"detect", "--angle", "abc"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "angle")) << r.err;
}

// ---------------------------------------------------------------------------------------------------------------
// detect on the built-in room. Expected values come from the same engine called in-process: the scene from
// scene::makeBuiltin (same spec) and the labels from segment::detectSurfaces with default DetectParams, which the
// command line uses when no option is given (core/params.h defaults, seed 1); same seed -> same labels.

TEST_F(CliTest, DetectWritesPlyAndJsonMatchingTheEngine) {
  auto scene = arsurf::scene::makeBuiltin(kRoomSpec);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const arsurf::core::Cloud& cloud = scene->cloud;
  auto seg = arsurf::segment::detectSurfaces(cloud, arsurf::core::DetectParams{});
  ASSERT_TRUE(seg.ok()) << seg.error().message;

  const fs::path ply = out_ / "X.ply", json = out_ / "X.json";
  const CliRun r = run({"detect", kRoomInput, "-o", ply.string(), "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;

  // The summary: surface counts by type and the time of each stage (the stage names of core::StageTiming).
  std::smatch m;
  const std::regex countsRe(R"((\d+) planes, (\d+) curved)");
  ASSERT_TRUE(std::regex_search(r.out, m, countsRe)) << r.out;
  const int planesPrinted = std::stoi(m[1]), curvedPrinted = std::stoi(m[2]);
  for (const char* stage : {"supervoxels", "growing", "refinement", "description", "total"})
    EXPECT_TRUE(contains(r.out, stage)) << "summary lacks the time of " << stage << ":\n" << r.out;

  // The PLY header: binary, one vertex per valid point, exactly the documented properties in order
  // (io/cloud_io.h: "x y z red green blue label curvature").
  const std::string plyBytes = readAll(ply);
  const std::string header = headerText(plyBytes, "end_header\n");
  ASSERT_FALSE(header.empty()) << "no end_header in " << ply;
  std::vector<std::string> props;
  bool binaryLe = false;
  std::size_t vertexCount = 0;
  for (const auto& line : lines(header)) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      std::string fmt;
      ls >> fmt;
      binaryLe = fmt == "binary_little_endian";
    } else if (word == "element") {
      std::string name;
      ls >> name >> vertexCount;
    } else if (word == "property") {
      std::string type, name;
      ls >> type >> name;
      props.push_back(name);
    }
  }
  EXPECT_TRUE(binaryLe) << header;
  EXPECT_EQ(props, (std::vector<std::string>{"x", "y", "z", "red", "green", "blue", "label", "curvature"})) << header;
  EXPECT_EQ(vertexCount, cloud.validCount());

  // Read back: the scene's frame again (the PLY records its camera, so readCloud puts the points back on their
  // pixels), every valid point where it was, with the engine's labels.
  auto back = arsurf::io::readCloud(ply);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->width, cloud.width);
  ASSERT_EQ(back->height, cloud.height);
  ASSERT_EQ(back->validCount(), cloud.validCount());
  ASSERT_TRUE(back->hasLabels());
  std::size_t labelMismatches = 0, firstMismatch = 0;
  std::map<std::uint32_t, std::uint32_t> pointsPerLabel;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(back->isValid(i), cloud.isValid(i)) << "pixel " << i;
    if (!cloud.isValid(i)) continue;
    ASSERT_LE((back->positions[i] - cloud.positions[i]).cwiseAbs().maxCoeff(), 1e-6f)
        << "PLY point at pixel " << i << " is not the scene's";
    if (back->labels[i] != seg->labels[i] && labelMismatches++ == 0) firstMismatch = i;
    ++pointsPerLabel[back->labels[i]];
  }
  EXPECT_EQ(labelMismatches, 0u) << "first at pixel " << firstMismatch;

  // The JSON record (io/surfaces_json.h schema).
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(readAll(json))) << readAll(json);
  ASSERT_TRUE(j.contains("surfaces") && j["surfaces"].is_array());
  EXPECT_EQ(j["surfaces"].size(), seg->surfaces.size());
  int planes = 0, curved = 0;
  for (const auto& s : j["surfaces"]) {
    for (const char* key : {"id", "type", "points", "supervoxels", "centroid", "normal", "plane", "rms", "noise_sigma",
                            "curvature", "area", "extent", "orientation"})
      EXPECT_TRUE(s.contains(key)) << "surface record lacks \"" << key << "\": " << s.dump();
    if (!s.contains("id") || !s.contains("points") || !s.contains("type")) continue;
    // A record's point count is the number of points carrying its id as label (core/surface.h).
    EXPECT_EQ(s["points"].get<std::uint32_t>(), pointsPerLabel[s["id"].get<std::uint32_t>()]) << s.dump();
    planes += s["type"] == "plane";
    curved += s["type"] == "curved";
  }
  EXPECT_EQ(planes, planesPrinted);
  EXPECT_EQ(curved, curvedPrinted);
  EXPECT_TRUE(j.contains("parameters") && j["parameters"].is_object());
  ASSERT_TRUE(j.contains("timings_ms") && j["timings_ms"].is_object());
  for (const char* stage : {"supervoxels", "growing", "refinement", "description", "total"})
    EXPECT_TRUE(j["timings_ms"].contains(stage)) << "timings_ms lacks " << stage << ": " << j["timings_ms"].dump();
  ASSERT_TRUE(j.contains("seed"));
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), arsurf::core::GrowingParams{}.seed);
  // The noise the plane test used: a frame's is its sensor's, σ(z) = 1.2 mm + 1.9 mm·(z − 0.4)², so between
  // 1.2 mm and the 5 m far end's 41 mm, each quantile above the one before.
  ASSERT_TRUE(j.contains("stats") && j["stats"].contains("noise")) << j.dump();
  const auto& noise = j["stats"]["noise"];
  EXPECT_EQ(noise["source"], "sensor");
  EXPECT_GE(noise["sigma_p10_m"].get<double>(), 0.0012);
  EXPECT_LE(noise["sigma_p10_m"].get<double>(), noise["sigma_median_m"].get<double>());
  EXPECT_LE(noise["sigma_median_m"].get<double>(), noise["sigma_p90_m"].get<double>());
  EXPECT_LE(noise["sigma_p90_m"].get<double>(), 0.041);
  EXPECT_TRUE(j["stats"]["octree_cells"].empty());  // a frame: image cells, not the octree

  // Written through a temporary file and a rename (io::writeAtomically): nothing else is left in the folder.
  EXPECT_EQ(listFolder(out_), (std::set<std::string>{"X.ply", "X.json"}));
}

// Expected: io/cloud_io.h — the PCD output keeps the input's points, organized structure and NaNs, with label and
// curvature fields; the grid is the spec's width x height.
TEST_F(CliTest, DetectPcdKeepsTheGridAndMissingPoints) {
  auto scene = arsurf::scene::makeBuiltin(kRoomSpec);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const arsurf::core::Cloud& cloud = scene->cloud;
  ASSERT_LT(cloud.validCount(), cloud.size()) << "the room must have missing points for this test to mean anything";
  auto seg = arsurf::segment::detectSurfaces(cloud, arsurf::core::DetectParams{});
  ASSERT_TRUE(seg.ok()) << seg.error().message;

  const fs::path pcd = out_ / "X.pcd";
  const CliRun r = run({"detect", kRoomInput, "-o", pcd.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;

  const std::string header = headerText(readAll(pcd), "\nDATA ");
  ASSERT_FALSE(header.empty());
  std::vector<std::string> fields;
  for (const auto& line : lines(header))
    if (line.rfind("FIELDS ", 0) == 0) {
      std::istringstream ls(line.substr(7));
      for (std::string f; ls >> f;) fields.push_back(f);
    }
  EXPECT_NE(std::find(fields.begin(), fields.end(), "label"), fields.end()) << header;
  EXPECT_NE(std::find(fields.begin(), fields.end(), "curvature"), fields.end()) << header;
  EXPECT_TRUE(contains(header, "\nWIDTH 160\n")) << header;
  EXPECT_TRUE(contains(header, "\nHEIGHT 120\n")) << header;

  auto back = arsurf::io::readCloud(pcd);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->width, 160u);
  EXPECT_EQ(back->height, 120u);
  ASSERT_EQ(back->size(), cloud.size());
  ASSERT_TRUE(back->hasLabels());
  std::size_t validityMismatches = 0, positionMismatches = 0, labelMismatches = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (back->isValid(i) != cloud.isValid(i)) {
      ++validityMismatches;
      continue;
    }
    if (cloud.isValid(i) && (back->positions[i] - cloud.positions[i]).cwiseAbs().maxCoeff() > 1e-6f)
      ++positionMismatches;
    if (back->labels[i] != seg->labels[i]) ++labelMismatches;
  }
  EXPECT_EQ(validityMismatches, 0u) << "missing points must stay missing, at the same pixels";
  EXPECT_EQ(positionMismatches, 0u);
  EXPECT_EQ(labelMismatches, 0u);
  EXPECT_EQ(listFolder(out_), (std::set<std::string>{"X.pcd"}));
}

// Expected: GrowingParams::seed — "deterministic for a given seed": the same --seed twice gives the same bytes, and
// the seed used is the one given (JSON "seed").
TEST_F(CliTest, SameSeedGivesByteIdenticalPly) {
  const fs::path a = out_ / "a.ply", b = out_ / "b.ply", json = out_ / "a.json";
  const CliRun ra = run({"detect", kRoomInput, "--seed", "7", "-o", a.string(), "--json", json.string()});
  ASSERT_EQ(ra.exitCode, 0) << ra.err;
  const CliRun rb = run({"detect", kRoomInput, "--seed", "7", "-o", b.string()});
  ASSERT_EQ(rb.exitCode, 0) << rb.err;
  const std::string bytesA = readAll(a), bytesB = readAll(b);
  ASSERT_FALSE(bytesA.empty());
  EXPECT_TRUE(bytesA == bytesB) << "two runs with --seed 7 wrote different PLY files";
  nlohmann::json j = nlohmann::json::parse(readAll(json), nullptr, false);
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j.value("seed", std::uint64_t{0}), 7u);
}

// ---------------------------------------------------------------------------------------------------------------
// eval. Expected: app/eval_command.cpp's contract — a prediction written by detect from the same scene aligns with
// its ground truth (exit 0, Hoover and F1 scores); a prediction of other points is refused with exit 1.

TEST_F(CliTest, EvalScoresADetectOutputAgainstItsScene) {
  const fs::path ply = out_ / "X.ply";
  ASSERT_EQ(run({"detect", kRoomInput, "-o", ply.string()}).exitCode, 0);

  const CliRun text = run({"eval", "--gt", kRoomInput, ply.string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "Hoover")) << text.out;
  EXPECT_TRUE(contains(text.out, "F1")) << text.out;

  const CliRun json = run({"eval", "--gt", kRoomInput, ply.string(), "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  nlohmann::json j = nlohmann::json::parse(json.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << json.out;
  EXPECT_TRUE(j.is_object()) << json.out;
}

TEST_F(CliTest, EvalRefusesAPredictionOfOtherPoints) {
  // The 160 x 120 room's valid points are not the 80 x 60 room's (nor as many): they cannot be aligned.
  const fs::path ply = out_ / "X.ply";
  ASSERT_EQ(run({"detect", kRoomInput, "-o", ply.string()}).exitCode, 0);
  const CliRun r = run({"eval", "--gt", "builtin:room?width=80&height=60", ply.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.rfind("arsurf: error:", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "not the same points")) << r.err;
  EXPECT_TRUE(contains(r.err, ply.string())) << r.err;
}

// ---------------------------------------------------------------------------------------------------------------
// Malformed inputs. Expected: io/cloud_io.h's readCloud contract and STYLE.md — a bad file is an expected failure
// naming the file, the command line prints "arsurf: error: …" and exits 1, and nothing is written.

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

// Issue "Detector v2": one viewpoint is one image. A frame exported as PLY (its valid points, and the camera it was
// seen with) and detected again is the frame it was: the same surfaces, each with IoU >= 0.95 against the first
// detection's (the frame's own surfaces; 39 surfaces, 29 curved, came back before, from an unorganized cloud).
TEST_F(CliTest, AFrameExportedAsPlyIsDetectedAsTheFrameItWas) {
  const fs::path first = out_ / "room.ply", again = out_ / "again.ply";
  const CliRun a = run({"detect", "builtin:room", "-o", first.string()});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  const CliRun b = run({"detect", first.string(), "-o", again.string()});
  ASSERT_EQ(b.exitCode, 0) << b.err;
  std::smatch ma, mb;
  const std::regex count(R"((\d+) surfaces: )");
  ASSERT_TRUE(std::regex_search(a.out, ma, count)) << a.out;
  ASSERT_TRUE(std::regex_search(b.out, mb, count)) << b.out;
  EXPECT_EQ(ma[1], mb[1]) << a.out << "\n" << b.out;
  auto one = arsurf::io::readCloud(first), two = arsurf::io::readCloud(again);
  ASSERT_TRUE(one.ok() && two.ok());
  ASSERT_TRUE(one->organized() && two->organized()) << "the PLY was not put back on its image grid";
  ASSERT_EQ(one->size(), two->size());
  const arsurf::eval::EvalReport r = arsurf::eval::evaluate(one->labels, two->labels);
  EXPECT_EQ(r.regions.size(), std::size_t(std::stoi(ma[1])));
  for (const auto& g : r.regions) EXPECT_GE(g.bestIou, 0.95) << "surface " << g.label << " (" << g.points << " points)";
}

// Ten million points (the issue's largest case), written here as a binary PCD of a floor and a wall: detected
// at default parameters without running out of anything, both planes found, every point written back.
TEST_F(CliTest, TenMillionPointsAreDetected) {
  constexpr std::uint32_t kSide = 2236;  // two grids of 2236 x 2236: 9,999,392 points
  const std::uint32_t n = 2 * kSide * kSide;
  const fs::path f = in_ / "ten-million.pcd";
  {
    std::ofstream os(f, std::ios::binary);
    os << pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", n, 1, n, "binary");
    std::vector<float> xyz;
    xyz.reserve(std::size_t{3} * kSide * kSide);
    for (int plane = 0; plane < 2; ++plane) {
      xyz.clear();
      for (std::uint32_t i = 0; i < kSide; ++i)
        for (std::uint32_t j = 0; j < kSide; ++j) {
          const float a = float(i) / float(kSide), b = float(j) / float(kSide);
          if (plane == 0) xyz.insert(xyz.end(), {-2.0f + 4.0f * a, 1.0f, 0.5f + 3.0f * b});  // the floor, 1 m down
          else xyz.insert(xyz.end(), {-2.0f + 4.0f * a, -1.5f + 2.5f * b, 3.5f});          // a wall 3.5 m ahead
        }
      os.write(reinterpret_cast<const char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(float)));
    }
    ASSERT_TRUE(os.good());
  }
  const fs::path ply = out_ / "out.ply", json = out_ / "out.json";
  const CliRun r = run({"detect", f.string(), "-o", ply.string(), "--json", json.string()});
  fs::remove(f);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "9999392 points (9999392 valid)")) << r.out;
  EXPECT_TRUE(contains(r.out, "2 surfaces: 2 planes")) << r.out;
  std::ifstream head(ply, std::ios::binary);
  std::string header(400, '\0');
  head.read(header.data(), std::streamsize(header.size()));
  EXPECT_TRUE(contains(header, "element vertex 9999392")) << "every point written back";
  fs::remove(ply);  // 200 MB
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

// Expected: io::writeAtomically — "a previous file at `path` stays as it was" when the run fails.
TEST_F(CliTest, AFailedRunLeavesAnExistingOutputUntouched) {
  const fs::path ply = out_ / "out.ply";
  const std::string previous = "previous contents, not a PLY\n";
  writeFile(ply, previous);
  const fs::path cut = in_ / "cut.pcd";
  const std::string bytes = validBinaryPcd();
  writeFile(cut, bytes.substr(0, bytes.size() - 18));
  for (const fs::path& input : {in_ / "no-such-cloud.pcd", cut}) {
    SCOPED_TRACE("input " + input.string());
    const CliRun r = run({"detect", input.string(), "-o", ply.string(), "--json", (out_ / "out.json").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(readAll(ply) == previous) << "out.ply changed after a failed run";
    EXPECT_EQ(listFolder(out_), (std::set<std::string>{"out.ply"}));
  }
}

// A disk that fills up during the export: the file size limit (ulimit -f 16, i.e. 16 KB; SIGXFSZ ignored so that a
// write past it fails with EFBIG as on a full disk) cuts the PLY short. The error names the file, the previous
// out.ply is intact, no temporary is left, and the JSON after it is not written.
TEST_F(CliTest, AnExportCutShortByAFullDiskLeavesThePreviousFileIntact) {
  const fs::path ply = out_ / "out.ply";
  const std::string previous = "previous contents, not a PLY\n";
  writeFile(ply, previous);
  const CliRun r = runArsurf({"detect", kRoomInput, "-o", ply.string(), "--json", (out_ / "out.json").string()}, log_,
                             {"sh", "-c", "trap '' XFSZ; ulimit -f 16; exec \"$0\" \"$@\""});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(contains(r.err, ply.string() + ": writing failed")) << r.err;
  EXPECT_TRUE(readAll(ply) == previous) << "out.ply changed after a failed export";
  EXPECT_EQ(listFolder(out_), (std::set<std::string>{"out.ply"}));
}

// Expected: detect writes either every output it was asked for or none — a JSON path in a missing folder is refused
// before the PLY is written.
TEST_F(CliTest, AnUnwritableSecondOutputWritesNeither) {
  const fs::path ply = out_ / "out.ply";
  const fs::path json = root_ / "no-such-folder" / "out.json";
  const CliRun r = run({"detect", "builtin:room?width=80&height=60", "-o", ply.string(), "--json", json.string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "does not exist")) << r.err;
  EXPECT_FALSE(fs::exists(ply));
  EXPECT_TRUE(listFolder(out_).empty());
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// render: the picture is written off screen with no display; bad views and cameras are usage errors (exit 2) that
// write nothing.

TEST_F(CliTest, RenderWritesAPngOfTheAskedSize) {
  const fs::path png = out_ / "room.png";
  const CliRun r = run({"render", kRoomInput, "--view", "labels,outlines", "--width", "200", "--height", "150",
                        "--out", png.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto img = arsurf::io::readPng(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 200u);
  EXPECT_EQ(img->height, 150u);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4)
    colours.insert(img->rgba[i] | (img->rgba[i + 1] << 8) | (img->rgba[i + 2] << 16));
  EXPECT_GT(colours.size(), 20u) << "a picture of surfaces, not a blank";
  EXPECT_TRUE(contains(r.out, "surfaces")) << r.out;
}

TEST_F(CliTest, RenderRefusesAnUnknownViewAndABadCamera) {
  const fs::path png = out_ / "x.png";
  const CliRun view = run({"render", kRoomInput, "--view", "labels,wireframe", "--out", png.string()});
  EXPECT_EQ(view.exitCode, 2);
  EXPECT_TRUE(contains(view.err, "wireframe")) << view.err;
  const CliRun camera = run({"render", kRoomInput, "--camera", "eye=1,2;target=0,0,1", "--out", png.string()});
  EXPECT_EQ(camera.exitCode, 2);
  EXPECT_TRUE(contains(camera.err, "eye")) << camera.err;
  EXPECT_FALSE(fs::exists(png));
}

// A scripted click on the floor in the full app: the floor is highlighted (mixed toward white) and every other
// surface dims to 35 % (cloud.vert), so the floor pixel gets lighter and a wall pixel darker than without a click.
// Pixels: the 1280×800 window's scene starts right of the 400-pixel panel; in the sensor's view of the room the
// floor fills the bottom and the right wall the top right.
TEST_F(CliTest, ClickingASurfaceInTheAppHighlightsIt) {
  const fs::path plain = out_ / "plain.png", clicked = out_ / "clicked.png";
  ASSERT_EQ(run({"--screenshot", plain.string(), "--offscreen"}).exitCode, 0);
  const CliRun r = run({"--screenshot", clicked.string(), "--click", "840,700"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto a = arsurf::io::readPng(plain), b = arsurf::io::readPng(clicked);
  ASSERT_TRUE(a.ok() && b.ok());
  auto sum = [](const arsurf::core::Image& img, std::uint32_t x, std::uint32_t y) {
    const std::uint8_t* p = img.pixel(x, y);
    return p[0] + p[1] + p[2];
  };
  EXPECT_GT(sum(b.value(), 840, 700), sum(a.value(), 840, 700) + 20) << "the clicked floor is highlighted";
  EXPECT_LT(sum(b.value(), 1200, 100), sum(a.value(), 1200, 100) / 2) << "the wall is dimmed";
  EXPECT_EQ(run({"--screenshot", clicked.string(), "--click", "840"}).exitCode, 2) << "X,Y or a usage error";
}

// ---------------------------------------------------------------------------------------------------------------
// place: the built-in tower on the room's floor (its largest surface facing up), a point off the surface refused,
// a broken model refused before any work, naming the file.

TEST_F(CliTest, PlaceStandsTheTowerOnTheFloorAndDrawsIt) {
  const fs::path png = out_ / "placed.png";
  const fs::path glb = out_ / "scene.glb";
  const CliRun r = run({"place", kRoomInput, "--screenshot", png.string(), "--width", "320", "--height", "240",
                        "--out", glb.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto scene = arsurf::io::readGltf(glb);  // the exported scene's model comes back (the cloud is a point primitive)
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FALSE(scene->parts.empty());

  // Combining adds the model's samples to the real points; reprojecting keeps the points and recolours some.
  const fs::path combined = out_ / "combined.ply", reprojected = out_ / "reprojected.pcd";
  ASSERT_EQ(run({"place", kRoomInput, "--cloud-out", combined.string(), "--mode", "combine"}).exitCode, 0);
  ASSERT_EQ(run({"place", kRoomInput, "--cloud-out", reprojected.string(), "--mode", "reproject"}).exitCode, 0);
  auto room = arsurf::scene::makeBuiltin(kRoomSpec);
  ASSERT_TRUE(room.ok());
  auto c = arsurf::io::readCloud(combined);
  auto rp = arsurf::io::readCloud(reprojected);
  ASSERT_TRUE(c.ok() && rp.ok());
  EXPECT_GT(c->size(), room->cloud.validCount());
  EXPECT_EQ(rp->size(), room->cloud.size());
  EXPECT_EQ(rp->width, room->cloud.width) << "reprojection keeps the layout";
  EXPECT_TRUE(contains(r.out, "horizontal-up")) << r.out;
  EXPECT_TRUE(contains(r.out, "RANSAC inliers")) << r.out;
  auto img = arsurf::io::readPng(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 320u);
}

TEST_F(CliTest, PlaceRefusesAPointOffTheSurfaceAndABrokenModel) {
  const CliRun off = run({"place", kRoomInput, "--at", "0,-5,3"});
  EXPECT_EQ(off.exitCode, 1);
  EXPECT_TRUE(contains(off.err, "is not on surface")) << off.err;
  const fs::path bad = in_ / "broken.glb";
  writeFile(bad, "glTF\x02\x00\x00\x00 truncated");
  const CliRun broken = run({"place", kRoomInput, bad.string()});
  EXPECT_EQ(broken.exitCode, 1);
  EXPECT_TRUE(contains(broken.err, "broken.glb")) << broken.err;
  const CliRun unknown = run({"place", kRoomInput, "builtin:dragon"});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_TRUE(contains(unknown.err, "tower, walker")) << unknown.err;
}

// ---------------------------------------------------------------------------------------------------------------
// path: on the full-size built-in room (its floor is known exactly), a path between two floor points stays on the
// floor, goes around a tower put in its way, and an obstacle on the goal gives "no path" with exit code 1.

TEST_F(CliTest, PathStaysOnTheFloorGoesAroundATowerAndSaysNoPath) {
  auto room = arsurf::scene::makeBuiltin("room");
  ASSERT_TRUE(room.ok());
  const arsurf::scene::GroundTruthSurface* floor = nullptr;
  for (const auto& t : room->surfaces)
    if (t.name == "floor") floor = &t;
  ASSERT_NE(floor, nullptr);
  auto readPath = [](const fs::path& p) { return nlohmann::json::parse(readAll(p)); };
  auto point = [](const nlohmann::json& v) {
    return Eigen::Vector3f(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
  };
  const std::vector<std::string> ends = {"path", "builtin:room", "--from", "0.88,0.578,2.03", "--to", "-0.89,-0.015,3.10"};

  const fs::path open = out_ / "open.json";
  auto args = ends;
  args.insert(args.end(), {"--json", open.string()});
  const CliRun r = run(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "path: ")) << r.out;
  const auto j = readPath(open);
  ASSERT_TRUE(j["found"].get<bool>());
  const auto& pts = j["points"];
  ASSERT_GE(pts.size(), 2u);
  const Eigen::Vector3f a = point(pts.front()), b = point(pts.back());
  EXPECT_EQ(a, point(j["start"]));
  EXPECT_EQ(b, point(j["goal"]));
  EXPECT_GE(j["length_m"].get<double>(), double((b - a).norm())) << "never shorter than the straight line";
  for (const auto& p : pts)  // on the floor: within the depth noise there (σ ≤ 2.5 cm at 3.5 m) of its plane
    EXPECT_LT(std::abs(floor->normal.dot(point(p)) + floor->d), 0.03f) << p;

  // A tower of 12 cm radius on the path, a third of the way along: the new path keeps the tower's radius plus the
  // walker's (10 cm) from its axis.
  const Eigen::Vector3f towerAt = point(pts[pts.size() / 3]);
  const fs::path around = out_ / "around.json";
  args = ends;
  args.insert(args.end(), {"--json", around.string(), "--obstacle",
                           std::to_string(towerAt.x()) + "," + std::to_string(towerAt.y()) + "," +
                               std::to_string(towerAt.z()) + ",0.12"});
  ASSERT_EQ(run(args).exitCode, 0);
  const auto k = readPath(around);
  ASSERT_TRUE(k["found"].get<bool>());
  EXPECT_GT(k["length_m"].get<double>(), j["length_m"].get<double>());
  for (const auto& p : k["points"]) {
    const Eigen::Vector3f d = point(p) - towerAt;
    const Eigen::Vector3f across = d - d.dot(floor->normal) * floor->normal;
    EXPECT_GE(across.norm(), 0.12f + 0.10f - 1e-3f) << p;
  }

  // A tower standing on the goal: no path, said plainly, exit 1, and the JSON says so too.
  const fs::path none = out_ / "none.json";
  args = ends;
  args.insert(args.end(), {"--json", none.string(), "--obstacle", "-0.89,-0.015,3.10,0.3"});
  const CliRun blocked = run(args);
  EXPECT_EQ(blocked.exitCode, 1);
  EXPECT_TRUE(contains(blocked.out, "no path")) << blocked.out;
  EXPECT_FALSE(readPath(none)["found"].get<bool>());
}

// A model that is a laser scan's floor, its scan lines 8 cm apart (a point every 5 mm along them, 2 mm of noise;
// set 13 mm off the 5 cm voxels' rows): at the 5 cm of a depth frame no path crosses it; by default the voxel
// grows until the floor is solid, the command says so, and the JSON gives the voxel used. A voxel the user gives is
// used as given. (NavMap.OnAScanTheVoxelGrowsUntilTheFloorBetweenItsLinesIsSolid tests the choice itself.)
TEST_F(CliTest, PathOnAScansSparseFloorGrowsTheVoxelAndSaysSo) {
  arsurf::core::Rng rng(3);
  arsurf::core::Cloud floor;
  for (int line = 0; line * 8 <= 300; ++line)
    for (int k = 0; k <= 600; ++k)
      floor.positions.emplace_back(0.005f * float(k), 0.013f + 0.08f * float(line), 0.002f * float(rng.normal()));
  floor.width = std::uint32_t(floor.positions.size());
  const fs::path model = in_ / "scan_floor.ply";
  arsurf::core::Segmentation none;  // written unlabelled: a model as a scanner exports it
  none.labels.assign(floor.size(), 0);
  none.curvature.assign(floor.size(), 0.0f);
  ASSERT_TRUE(arsurf::io::writeLabelledPly(model, floor, none).ok());
  const std::vector<std::string> ends = {"path", model.string(), "--from", "0.3,0.3,0", "--to", "2.7,2.7,0"};
  auto args = ends;
  const fs::path grown = out_ / "grown.json";
  args.insert(args.end(), {"--json", grown.string()});
  const CliRun r = run(args);
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  EXPECT_TRUE(contains(r.out, "(grown until the model's floor is solid)")) << r.out;
  const auto j = nlohmann::json::parse(readAll(grown));
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_TRUE(j["params"]["voxel_grown"].get<bool>());
  EXPECT_GT(j["params"]["voxel_m"].get<double>(), 0.05);
  args = ends;
  args.insert(args.end(), {"--nav-voxel", "0.05"});
  const CliRun given = run(args);
  EXPECT_NE(given.exitCode, 0) << "at 5 cm the floor is holes: " << given.out;
  EXPECT_FALSE(contains(given.out, "grown")) << given.out;
}

TEST_F(CliTest, PathRefusesPointsOffTheGroundAndBadParameters) {
  const CliRun off = run({"path", "builtin:room", "--from", "0,-3,2", "--to", "0.88,0.578,2.03"});
  EXPECT_EQ(off.exitCode, 1);
  EXPECT_TRUE(contains(off.err, "--from 0.00, -3.00, 2.00: no walkable ground within 0.5 m")) << off.err;
  const CliRun slope = run({"path", "builtin:room", "--from", "0,0,2", "--to", "0,0,3", "--max-slope", "95"});
  EXPECT_EQ(slope.exitCode, 2);
  EXPECT_TRUE(contains(slope.err, "max slope must be in [0, 90) degrees, got 95")) << slope.err;
  const CliRun obstacle = run({"path", "builtin:room", "--from", "0,0,2", "--to", "0,0,3", "--obstacle", "1,2,3"});
  EXPECT_EQ(obstacle.exitCode, 1);
  EXPECT_TRUE(contains(obstacle.err, "--obstacle takes x,y,z,r")) << obstacle.err;
}

// Placing a model by clicking in the app: the tower stands where the floor was clicked, so the pixels just above the
// click (its body, 0.4 m tall at about 2 m: some 100 pixels high here) are the tower's, not the floor's.
TEST_F(CliTest, ClickingTheFloorInPlaceModeStandsTheTowerThere) {
  const fs::path plain = out_ / "plain.png", placed = out_ / "placed.png";
  ASSERT_EQ(run({"--screenshot", plain.string(), "--offscreen"}).exitCode, 0);
  const CliRun r = run({"--screenshot", placed.string(), "--place", "builtin:tower", "--click", "840,700"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto a = arsurf::io::readPng(plain), b = arsurf::io::readPng(placed);
  ASSERT_TRUE(a.ok() && b.ok());
  const std::uint8_t* floor = a->pixel(840, 660);
  const std::uint8_t* tower = b->pixel(840, 660);
  const int diff = std::abs(floor[0] - tower[0]) + std::abs(floor[1] - tower[1]) + std::abs(floor[2] - tower[2]);
  EXPECT_GT(diff, 60) << "the tower hides the floor above the click";
  const std::uint8_t* far = b->pixel(1200, 100);
  const std::uint8_t* farPlain = a->pixel(1200, 100);
  EXPECT_EQ(std::memcmp(far, farPlain, 3), 0) << "the rest of the scene is as it was";
}

// Shift+drag slides the selected model along its surface: after placing at (840, 700) and dragging to
// (1000, 720), the tower is drawn above the new spot and the floor shows again above the old one.
TEST_F(CliTest, ShiftDraggingSlidesThePlacedModelAlongTheFloor) {
  const fs::path plain = out_ / "plain.png", slid = out_ / "slid.png";
  ASSERT_EQ(run({"--screenshot", plain.string(), "--offscreen"}).exitCode, 0);
  const CliRun r = run({"--screenshot", slid.string(), "--place", "builtin:tower", "--click", "840,700",
                        "--shift-drag", "840,700,1000,720"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto a = arsurf::io::readPng(plain), b = arsurf::io::readPng(slid);
  ASSERT_TRUE(a.ok() && b.ok());
  auto differs = [&](std::uint32_t x, std::uint32_t y) {
    const std::uint8_t *p = a->pixel(x, y), *q = b->pixel(x, y);
    return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 60;
  };
  EXPECT_TRUE(differs(1000, 680)) << "the tower stands at the new spot";
  EXPECT_FALSE(differs(840, 660)) << "and no longer at the old one";
  EXPECT_EQ(run({"--screenshot", slid.string(), "--shift-drag", "1,2,3"}).exitCode, 2);
}

// ---------------------------------------------------------------------------------------------------------------
// `arsurf live`, headless: a recording played through with every frame's tracked ids, a broken frame, recording,
// --frames, no device, no display. Recordings are made with io::SequenceRecorder from the small room's camera walk.

// Records frames 0..n-1 of the walk of the small room into `dir` at 30 fps.
void recordSmallWalk(const fs::path& dir, int n) {
  auto rec = arsurf::io::SequenceRecorder::create(dir);
  ASSERT_TRUE(rec) << rec.error().message;
  for (int k = 0; k < n; ++k) {
    auto s = arsurf::scene::makeBuiltin(std::string(kRoomSpec) + "&walk=" + std::to_string(2 * k));
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_TRUE(rec->write(s->cloud, k / 30.0));
  }
}

std::vector<fs::path> framesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".pcd") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST_F(CliTest, LiveHeadlessPlaysARecordingThroughWithEveryFramesSurfaceIds) {
  recordSmallWalk(in_ / "walk", 6);
  const fs::path json = out_ / "live.json";
  const CliRun r = run({"live", (in_ / "walk").string(), "--headless", "--rate", "max", "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "processed 6 frames")) << r.out;
  const auto j = nlohmann::json::parse(readAll(json));
  ASSERT_EQ(j["frames"].size(), 6u);
  std::set<std::uint32_t> floorIds;
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& f = j["frames"][k];
    EXPECT_EQ(f["index"].get<std::size_t>(), k);  // every frame, in order
    ASSERT_FALSE(f["surfaces"].empty());
    // The largest surface of this room is the floor: it keeps its id over the walk.
    const auto& largest = *std::max_element(f["surfaces"].begin(), f["surfaces"].end(), [](const auto& a, const auto& b) {
      return a["points"].template get<int>() < b["points"].template get<int>();
    });
    floorIds.insert(largest["id"].get<std::uint32_t>());
  }
  EXPECT_EQ(floorIds.size(), 1u);
  EXPECT_EQ(j["stats"]["processed"].get<int>(), 6);
  EXPECT_EQ(j["stats"]["dropped"].get<int>(), 0);
}

TEST_F(CliTest, LiveWarnsOfABrokenFrameAndGoesOn) {
  recordSmallWalk(in_ / "walk", 4);
  const auto frames = framesIn(in_ / "walk");
  ASSERT_EQ(frames.size(), 4u);
  fs::resize_file(frames[1], 100);  // cut off inside its points
  const fs::path json = out_ / "live.json";
  const CliRun r = run({"live", (in_ / "walk").string(), "--headless", "--rate", "max", "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "arsurf: warning:")) << r.err;
  EXPECT_TRUE(contains(r.err, frames[1].filename().string())) << "the warning names the frame: " << r.err;
  const auto j = nlohmann::json::parse(readAll(json));
  EXPECT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["stats"]["skipped"].get<int>(), 1);
}

TEST_F(CliTest, LiveRecordsWhatItPlaysAndStopsAfterTheFramesAsked) {
  const fs::path rec = out_ / "rec";
  const CliRun r = run({"live", kRoomInput, "--headless", "--rate", "max", "--frames", "4", "--record", rec.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "processed 4 frames")) << r.out;
  // The reader may have given a frame or two more while the fourth was detected: at least the four, recorded.
  EXPECT_GE(framesIn(rec).size(), 4u);
  auto played = arsurf::io::openSequence(rec);
  ASSERT_TRUE(played) << played.error().message;
  auto first = played->load(0);
  ASSERT_TRUE(first) << first.error().message;
  auto want = arsurf::scene::makeBuiltin(std::string(kRoomSpec) + "&walk=0");
  ASSERT_TRUE(want);
  ASSERT_EQ(first->size(), want->cloud.size());
  EXPECT_EQ(first->validCount(), want->cloud.validCount());
  // Recording into the same folder again is refused before anything runs.
  const CliRun again = run({"live", kRoomInput, "--headless", "--frames", "1", "--record", rec.string()});
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_TRUE(contains(again.err, "already holds frames")) << again.err;
}

TEST_F(CliTest, LiveWithoutADeviceOrADisplaySaysWhatToDo) {
  const CliRun device = run({"live", "openni2", "--headless"});
  if (device.exitCode == 0) GTEST_SKIP() << "an OpenNI2 device is connected to this machine";
  EXPECT_EQ(device.exitCode, 1);
  EXPECT_TRUE(contains(device.err, "no device found")) << device.err;
  const CliRun missing = run({"live", (in_ / "nothing").string(), "--headless"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(contains(missing.err, "no such folder")) << missing.err;
  const CliRun window = run({"live", kRoomInput});  // no --headless, and no display (runArsurf unsets it)
  EXPECT_EQ(window.exitCode, 2);
  EXPECT_TRUE(contains(window.err, "--headless")) << window.err;
}

// The JSON names the supervoxel builder that ran (it once said "vccs" whatever --supervoxels chose).
TEST_F(CliTest, DetectJsonNamesTheSupervoxelBuilderThatRan) {
  for (const std::string builder : {"vccs", "fast"}) {
    const fs::path json = out_ / (builder + ".json");
    const CliRun r = run({"detect", kRoomInput, "--supervoxels", builder, "--json", json.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(readAll(json))["supervoxel_builder"], builder);
  }
}

// A prebuilt model (a floor 2 m square below the origin, a point every 1 cm, ±1 mm of regular relief: no camera
// sees it as an image): the JSON says which noise the plane test used — measured, and not under --noise-sigma's
// 5 mm by default; with --noise-sigma 0 as measured, under 1 mm (the relief's RMS is 0.82 mm) — and the octree's
// cells, the first of 8 cm, whose points add up to at most the valid points.
TEST_F(CliTest, DetectJsonOfAModelSaysItsNoiseAndCells) {
  const fs::path pcd = in_ / "floor.pcd";
  {
    std::ofstream f(pcd);
    f << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 40000\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 40000\nDATA ascii\n";
    for (int i = 0; i < 200; ++i)
      for (int k = 0; k < 200; ++k) f << 0.01 * i << ' ' << 0.01 * k << ' ' << -1.0 + 0.001 * ((i + 2 * k) % 3 - 1) << '\n';
  }
  for (const std::string sigma : {"0.005", "0"}) {
    const fs::path json = out_ / ("model" + sigma + ".json");
    const CliRun r = run({"detect", pcd.string(), "--noise-sigma", sigma, "--json", json.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(readAll(json));
    const auto& noise = j["stats"]["noise"];
    if (sigma == "0") {
      EXPECT_LT(noise["sigma_median_m"].get<double>(), 0.001) << noise.dump();
    }
    EXPECT_EQ(noise["source"], "measured") << noise.dump();
    if (sigma != "0") {
      EXPECT_NEAR(noise["sigma_median_m"].get<double>(), 0.005, 1e-6);
    }
    std::uint64_t onCells = 0;
    for (const auto& c : j["stats"]["octree_cells"]) onCells += c["points"].get<std::uint64_t>();
    EXPECT_GT(onCells, 0u);
    EXPECT_LE(onCells, j["valid_points"].get<std::uint64_t>());
    EXPECT_NEAR(j["stats"]["octree_cells"][0]["side_m"].get<double>(), 0.08, 1e-6);
  }
}
