// arsurf's .glb opened by the tools its users open it with: three.js's GLTFLoader (as every Y-up glTF viewer reads
// it) and the Khronos glTF validator, both under Node.js (three_gltf.mjs, validate_gltf.mjs). The truth is the
// glTF 2.0 specification (+Y up, metres, right-handed: §3.4) and the placement arsurf printed in the cloud's frame.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "arsurf_test/data.h"
#include "cli_run.h"

namespace arsurf::test {
namespace {

namespace fs = std::filesystem;

constexpr float kDeg = 3.14159265f / 180.0f;

// Where scripts/install-deps put the npm packages (ARSURF_CLIENTS, by default ~/.cache/arsurf-clients).
fs::path nodeModules() {
  if (const char* dir = std::getenv("ARSURF_CLIENTS")) return fs::path(dir) / "node_modules";
  const char* home = std::getenv("HOME");
  return fs::path(home ? home : "/root") / ".cache" / "arsurf-clients" / "node_modules";
}

// The reason the clients cannot run here, or "" when they can.
std::string missingClients() {
  if (std::string(ARSURF_NODE).empty()) return "node (Debian's nodejs) was not found when the tests were configured";
  for (const char* package : {"three", "gltf-validator"})
    if (!fs::is_regular_file(nodeModules() / package / "package.json"))
      return std::string("npm package ") + package + " is not in " + nodeModules().string() +
             " (scripts/install-deps installs it)";
  return "";
}

#define SKIP_WITHOUT_CLIENTS()                                                 \
  do {                                                                         \
    if (const std::string why = missingClients(); !why.empty()) GTEST_SKIP() << why; \
  } while (0)

// Runs a client script on `glb` and parses the JSON it prints.
nlohmann::json runClient(const std::string& script, const fs::path& glb, const fs::path& logDir) {
  RunOptions o;
  o.program = ARSURF_NODE;
  o.timeoutSeconds = 120.0;
  const CliRun r =
      runArsurf({std::string(ARSURF_CLIENT_SCRIPTS) + "/" + script, nodeModules().string(), glb.string()}, logDir, o);
  EXPECT_EQ(r.exitCode, 0) << script << ": " << r.err;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << script << " printed no JSON:\n" << r.out << r.err;
  return j;
}

Eigen::Matrix4f matrixOf(const nlohmann::json& node) {
  Eigen::Matrix4f m;
  for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = node["matrixWorld"][static_cast<std::size_t>(k)].get<float>();
  return m;
}

const nlohmann::json* nodeNamed(const nlohmann::json& loaded, const std::string& name) {
  for (const auto& n : loaded["nodes"])
    if (n["name"] == name) return &n;
  return nullptr;
}

// The normal of a label's points in world coordinates: the covariance's least eigenvector.
Eigen::Vector3f normalOf(const nlohmann::json& label) {
  const auto& c = label["covariance"];
  Eigen::Matrix3f m;
  m << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f>(m).eigenvectors().col(0);
}

// `arsurf place INPUT builtin:tower --out DIR/scene.glb`: the surface it stood on and where, in the cloud's frame.
struct Placed {
  std::uint32_t surface = 0;
  Eigen::Vector3f at = Eigen::Vector3f::Zero();
};
Placed place(const std::string& input, const fs::path& glb, const fs::path& logDir) {
  const CliRun r = runArsurf({"place", input, "builtin:tower", "--out", glb.string()}, logDir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  Placed p;
  std::smatch m;
  if (std::regex_search(r.out, m, std::regex(R"(surface #(\d+))"))) p.surface = std::stoul(m[1]);
  if (std::regex_search(r.out, m, std::regex(R"(placed \S+ at (\S+), (\S+), (\S+) m)")))
    p.at = {std::stof(m[1]), std::stof(m[2]), std::stof(m[3])};
  EXPECT_NE(p.surface, 0u) << r.out;
  return p;
}

// The room as three.js loads it: its floor level (normal +Y, at y = 0), the tower standing upright on it, and the
// cloud's own coordinates given back by the "sensor" node's inverse.
TEST(GltfClients, ThreeJsShowsThePlacedSceneStandingOnItsFloor) {
  SKIP_WITHOUT_CLIENTS();
  const fs::path dir = scratchDir("clients-three");
  const Placed placed = place("builtin:room", dir / "scene.glb", dir / "logs");
  const nlohmann::json loaded = runClient("three_gltf.mjs", dir / "scene.glb", dir / "logs");

  const auto& floor = loaded["labels"][std::to_string(placed.surface)];
  ASSERT_TRUE(floor.is_object()) << "no points of surface #" << placed.surface;
  EXPECT_GT(std::abs(normalOf(floor).y()), std::cos(1.0f * kDeg))
      << "the floor's normal is +Y: " << normalOf(floor).transpose();
  EXPECT_NEAR(floor["mean"][1].get<float>(), 0.0f, 0.005f) << "the floor lies at y = 0 (to its points' noise)";

  const nlohmann::json* tower = nodeNamed(loaded, "tower");
  ASSERT_TRUE(tower);
  const Eigen::Matrix4f towerWorld = matrixOf(*tower);
  const Eigen::Vector3f towerUp = towerWorld.block<3, 1>(0, 1).normalized();
  EXPECT_GT(towerUp.y(), std::cos(1.0f * kDeg))
      << "the model stands upright: its +Y is the world's " << towerUp.transpose();
  EXPECT_NEAR((*tower)["min"][1].get<float>(), 0.0f, 0.01f) << "its base on the floor";
  EXPECT_GT((*tower)["max"][1].get<float>(), 0.1f) << "and the rest above it";

  // The floor's outline (its traced boundary, a LINES primitive) lies on the floor, y = 0.
  const nlohmann::json* outline = nodeNamed(loaded, "outline-" + std::to_string(placed.surface));
  ASSERT_TRUE(outline) << "no outline of surface #" << placed.surface;
  EXPECT_NEAR((*outline)["min"][1].get<float>(), 0.0f, 0.005f);
  EXPECT_NEAR((*outline)["max"][1].get<float>(), 0.0f, 0.005f);
  EXPECT_GT((*outline)["max"][0].get<float>() - (*outline)["min"][0].get<float>(), 1.0f) << "the floor is metres wide";

  const nlohmann::json* sensor = nodeNamed(loaded, "sensor");
  ASSERT_TRUE(sensor);
  EXPECT_EQ(loaded["nodes"][0]["name"], "sensor") << "the one root";
  const Eigen::Vector3f inCloud = (matrixOf(*sensor).inverse() * towerWorld).block<3, 1>(0, 3);
  EXPECT_LT((inCloud - placed.at).norm(), 0.001f) << "the cloud's coordinates back: " << inCloud.transpose()
                                                  << " against " << placed.at.transpose();
  const Eigen::Matrix3f r = matrixOf(*sensor).topLeftCorner<3, 3>();
  EXPECT_NEAR(r.determinant(), 1.0f, 1e-4f) << "a rotation: right-handed, metres (no scale)";
}

// The room's upright cylinder has its outline too, as three.js loads it: its two rims over the points' angular
// range and the sides between them, standing on the floor (y = 0) as tall as the JSON's height_m and no wider than
// its diameter, around the cylinder's points.
TEST(GltfClients, ThreeJsShowsTheCylindersOutlineOnTheCylinder) {
  SKIP_WITHOUT_CLIENTS();
  const fs::path dir = scratchDir("clients-three-cylinder");
  (void)place("builtin:room", dir / "scene.glb", dir / "logs");
  // The same detection (the same input and parameters) as JSON, for the cylinder's id and its record.
  const CliRun r = runArsurf({"detect", "builtin:room", "--json", (dir / "room.json").string()}, dir / "logs");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(dir / "room.json");
  const nlohmann::json detected = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(detected.is_discarded());
  const nlohmann::json* cylinder = nullptr;
  for (const auto& s : detected["surfaces"])
    if (s.contains("primitive") && s["primitive"]["shape"] == "cylinder") cylinder = &s;
  ASSERT_TRUE(cylinder) << "the room's cylinder is a cylinder";
  const std::string id = std::to_string((*cylinder)["id"].get<int>());
  const float radius = (*cylinder)["primitive"]["radius_m"].get<float>();
  const float height = (*cylinder)["primitive"]["height_m"].get<float>();

  const nlohmann::json loaded = runClient("three_gltf.mjs", dir / "scene.glb", dir / "logs");
  const nlohmann::json* outline = nodeNamed(loaded, "outline-" + id);
  ASSERT_TRUE(outline) << "no outline of the cylinder, surface #" << id;
  const Eigen::Vector3f lo((*outline)["min"][0].get<float>(), (*outline)["min"][1].get<float>(),
                           (*outline)["min"][2].get<float>());
  const Eigen::Vector3f hi((*outline)["max"][0].get<float>(), (*outline)["max"][1].get<float>(),
                           (*outline)["max"][2].get<float>());
  EXPECT_NEAR(hi.y() - lo.y(), height, 0.01f) << "upright: its rims are level, height_m apart";
  EXPECT_NEAR(lo.y(), 0.0f, 0.05f) << "standing on the floor";
  EXPECT_LE(std::max(hi.x() - lo.x(), hi.z() - lo.z()), 2.0f * radius + 0.002f) << "no wider than its diameter";
  EXPECT_GE(std::max(hi.x() - lo.x(), hi.z() - lo.z()), radius) << "the seen half of it at least";
  const auto& points = loaded["labels"][id];
  ASSERT_TRUE(points.is_object());
  for (const int k : {0, 2}) {
    EXPECT_GT(points["mean"][std::size_t(k)].get<float>(), lo[k]) << "around the cylinder's points";
    EXPECT_LT(points["mean"][std::size_t(k)].get<float>(), hi[k]) << "around the cylinder's points";
  }
}

TEST(GltfClients, TheKhronosValidatorFindsNoErrorOrWarning) {
  SKIP_WITHOUT_CLIENTS();
  const fs::path dir = scratchDir("clients-validator");
  (void)place("builtin:room", dir / "scene.glb", dir / "logs");
  for (const fs::path& glb : {dir / "scene.glb", fs::path(ARSURF_ASSETS_DIR) / "tower.glb",
                              fs::path(ARSURF_ASSETS_DIR) / "walker.glb"}) {
    SCOPED_TRACE(glb.string());
    const nlohmann::json report = runClient("validate_gltf.mjs", glb, dir / "logs");
    EXPECT_EQ(report["errors"], 0) << report.dump(1);
    EXPECT_EQ(report["warnings"], 0) << report.dump(1);
  }
}

}  // namespace
}  // namespace arsurf::test
