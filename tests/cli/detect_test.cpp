// End-to-end tests of `arsurf detect`: the built executable, run as a user runs it, in scratch folders — help and
// usage errors, the outputs against the engine called in-process, large inputs, and outputs written all or nothing.
// (Inputs it must refuse are in inputs_test.cpp.)
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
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

#include "arsurf/core/param_table.h"
#include "arsurf/eval/metrics.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, kRoomInput, runArsurf, pcdHeader, ... (cli_fixture.h)

namespace {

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

// The options come from the parameter table (core/param_table.h): every parameter the command line takes is in
// `detect --help` with its help text, and a number past its range is a usage error (exit 2) naming the option and
// the parameter.
TEST_F(CliTest, DetectHelpListsEveryParameterOfTheTableAndItsRangeIsEnforced) {
  const CliRun help = run({"detect", "--help"});
  ASSERT_EQ(help.exitCode, 0) << help.err;
  for (const arsurf::core::ParamSpec& spec : arsurf::core::detectParamTable()) {
    if (spec.option.empty()) continue;
    const std::string option(spec.option);
    EXPECT_TRUE(contains(help.out, option + " ")) << option << " is not in detect --help:\n" << help.out;
    const std::string helpText(spec.help.substr(0, 30));
    EXPECT_TRUE(contains(help.out, helpText)) << option << "'s help '" << helpText << "' is not in detect --help";
    if (!(spec.real || spec.integer) || spec.hi >= 1e6) continue;  // counts (the seed) and open-ended weights
    const std::string past = std::to_string(int(spec.hi) + 1);
    const CliRun r = run({"detect", kRoomInput, option, past});
    EXPECT_EQ(r.exitCode, 2) << option << " " << past << ": " << r.err;
    EXPECT_TRUE(contains(r.err, option + ": " + std::string(spec.name) + " must be in")) << r.err;
  }
}

// Why this machine cannot give a pseudo-terminal (a chroot without /dev/pts, say), or "" when it can.
std::string noPseudoTerminal() {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) return "no pseudo-terminal here: posix_openpt failed";
  std::string why;
  const char* slave = ::grantpt(master) == 0 && ::unlockpt(master) == 0 ? ::ptsname(master) : nullptr;
  const int fd = slave ? ::open(slave, O_RDWR | O_NOCTTY) : -1;
  if (fd < 0) why = std::string("no pseudo-terminal here: cannot open ") + (slave ? slave : "its slave side");
  if (fd >= 0) ::close(fd);
  ::close(master);
  return why;
}

// Work over a second shows its progress on a terminal (here a pseudo-terminal made by util-linux's `script`), then
// clears the line before the results; --quiet shows none, and a run whose stderr is no terminal never does (every
// other test here). The input: a 2560 x 1920 room with VCCS, several seconds of work.
TEST_F(CliTest, ATerminalSeesTheProgressOfLongWorkAndQuietSilencesIt) {
  if (const std::string why = noPseudoTerminal(); !why.empty()) GTEST_SKIP() << why;
  const std::string command = std::string(ARSURF_CLI_PATH) + " detect 'builtin:room?width=2560&height=1920' " +
                              "--supervoxels vccs";
  arsurf::test::RunOptions o;
  o.program = "script";
  const CliRun shown = arsurf::test::runArsurf({"-q", "-e", "-c", command, "/dev/null"}, out_ / "logs", o);
  ASSERT_EQ(shown.exitCode, 0) << shown.out << shown.err;
  EXPECT_TRUE(contains(shown.out, "\r\x1b[Karsurf: builtin:room?width=2560&height=1920: ")) << shown.out;
  EXPECT_TRUE(contains(shown.out, "supervoxels")) << shown.out;
  EXPECT_TRUE(contains(shown.out, "\r\x1b[Kbuiltin:room?width=2560&height=1920: 4915200 points"))
      << "the bar's line is cleared before the results:\n" << shown.out;
  const CliRun quiet = arsurf::test::runArsurf({"-q", "-e", "-c", command + " --quiet", "/dev/null"}, out_ / "logs", o);
  ASSERT_EQ(quiet.exitCode, 0) << quiet.out << quiet.err;
  EXPECT_FALSE(contains(quiet.out, "\x1b[K")) << quiet.out;
  EXPECT_TRUE(contains(quiet.out, "4915200 points")) << quiet.out;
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
  // (docs/formats.md: x y z red green blue label scalar_label scalar_curvature_per_m).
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
  EXPECT_EQ(props, (std::vector<std::string>{"x", "y", "z", "red", "green", "blue", "label", "scalar_label",
                                             "scalar_curvature_per_m"}))
      << header;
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

  // The JSON record (docs/json.md; the schema test checks every key's type).
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(readAll(json))) << readAll(json);
  ASSERT_TRUE(j.contains("surfaces") && j["surfaces"].is_array());
  EXPECT_EQ(j["surfaces"].size(), seg->surfaces.size());
  int planes = 0, curved = 0;
  for (const auto& s : j["surfaces"]) {
    for (const char* key : {"id", "type", "points", "supervoxels", "centroid_m", "normal", "plane_offset_m", "rms_m",
                            "noise_sigma_m", "curvature_per_m", "area_m2", "extent_m", "orientation"})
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

// The PCD export keeps every field of the input (docs/formats.md, "PCD"): a PCL scan's intensity, its unitless
// `curvature`, a 16-bit ring number and two-valued `xy_angle` come back byte for byte under their own names and
// types, and the input's ground-truth labels as `input_label` beside arsurf's `label`.
TEST_F(CliTest, DetectPcdKeepsEveryFieldOfTheInput) {
  struct Point {
    float x, y, z, intensity, curvature;
    std::uint16_t ring;
    float angle[2];
    std::uint32_t label;
  };
  std::string body;
  std::vector<Point> points;
  for (std::uint32_t v = 0; v < kPatchHeight; ++v)
    for (std::uint32_t u = 0; u < kPatchWidth; ++u) {
      const Eigen::Vector3f p = patchPoint(u, v);
      const std::uint32_t k = v * kPatchWidth + u;
      points.push_back({p.x(), p.y(), p.z(), 10.0f + float(k), 0.001f * float(k), std::uint16_t(100 + k),
                        {0.5f * float(k), -0.25f * float(k)}, k % 3});
      const Point& q = points.back();
      body.append(reinterpret_cast<const char*>(&q.x), 20);  // x y z intensity curvature
      body.append(reinterpret_cast<const char*>(&q.ring), 2);
      body.append(reinterpret_cast<const char*>(q.angle), 8);
      body.append(reinterpret_cast<const char*>(&q.label), 4);
    }
  const fs::path in = in_ / "scan.pcd", out = out_ / "scan.pcd";
  writeFile(in, pcdHeader("x y z intensity curvature ring xy_angle label", "4 4 4 4 4 2 4 4", "F F F F F U F U",
                          "1 1 1 1 1 1 2 1", kPatchWidth, kPatchHeight, kPatchWidth * kPatchHeight, "binary") +
                    body);
  const CliRun r = run({"detect", in.string(), "-o", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string header = headerText(readAll(out), "\nDATA ");
  EXPECT_TRUE(contains(header, "FIELDS x y z label curvature_per_m input_label intensity curvature ring xy_angle\n"))
      << header;
  EXPECT_TRUE(contains(header, "TYPE F F F U F U F F U F\n")) << header;
  EXPECT_TRUE(contains(header, "SIZE 4 4 4 4 4 4 4 4 2 4\n")) << header;
  EXPECT_TRUE(contains(header, "COUNT 1 1 1 1 1 1 1 1 1 2\n")) << header;

  auto back = arsurf::io::readCloud(out);
  ASSERT_TRUE(back.ok()) << back.error().message;
  // Read back, arsurf's own curvature_per_m is a field it does not read either: kept too.
  std::map<std::string, const arsurf::core::ExtraField*> extras;
  for (const auto& e : back->extras) extras[e.name] = &e;
  ASSERT_EQ(extras.size(), 6u);
  for (const char* name : {"curvature_per_m", "input_label", "intensity", "curvature", "ring", "xy_angle"})
    ASSERT_TRUE(extras.count(name)) << name;
  EXPECT_EQ(extras["ring"]->type, 'U');
  EXPECT_EQ(extras["ring"]->size, 2);
  EXPECT_EQ(extras["xy_angle"]->count, 2u);
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::uint32_t inputLabel = 0;
    float intensity = 0, curvature = 0, angle[2] = {0, 0};
    std::uint16_t ring = 0;
    std::memcpy(&inputLabel, extras["input_label"]->bytes.data() + 4 * k, 4);
    std::memcpy(&intensity, extras["intensity"]->bytes.data() + 4 * k, 4);
    std::memcpy(&curvature, extras["curvature"]->bytes.data() + 4 * k, 4);
    std::memcpy(&ring, extras["ring"]->bytes.data() + 2 * k, 2);
    std::memcpy(angle, extras["xy_angle"]->bytes.data() + 8 * k, 8);
    EXPECT_EQ(inputLabel, points[k].label) << k;
    EXPECT_EQ(intensity, points[k].intensity) << k;
    EXPECT_EQ(curvature, points[k].curvature) << k;
    EXPECT_EQ(ring, points[k].ring) << k;
    EXPECT_EQ(angle[0], points[k].angle[0]) << k;
    EXPECT_EQ(angle[1], points[k].angle[1]) << k;
  }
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
  EXPECT_NE(std::find(fields.begin(), fields.end(), "curvature_per_m"), fields.end()) << header;
  EXPECT_EQ(std::find(fields.begin(), fields.end(), "curvature"), fields.end()) << "PCL's curvature is no unit's";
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

// ---------------------------------------------------------------------------------------------------------------
// Frames and sizes: a frame exported as PLY comes back as the frame it was; ten million points are detected.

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

// ---------------------------------------------------------------------------------------------------------------
// Outputs. Expected: io::writeAtomically and STYLE.md — a failed run exits 1 naming the file, leaves what was there
// as it was, and writes every output asked for or none.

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
