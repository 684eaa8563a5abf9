// One JSON for every command (docs/json.md): each command's `--json -` document is valid against
// docs/arsurf.schema.json (checked by Debian's python3-jsonschema, a reader that is not ours), opens with the same
// header, names the unit of every number in its key, carries no float noise, and goes to standard output alone.
// The schema is shown to refuse what the documentation forbids, so the validation can fail.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, runArsurf, ... (cli_fixture.h)

namespace {

const std::string kSchema = std::string(ARSURF_DOCS_DIR) + "/arsurf.schema.json";

class JsonTest : public CliTest {
 protected:
  // Runs the validator on `docs`: its exit code (0 valid, 1 not, 77 no python3-jsonschema) and what it said.
  CliRun validate(const std::vector<fs::path>& docs) {
    arsurf::test::RunOptions o;
    o.program = ARSURF_PYTHON3;
    o.timeoutSeconds = 120.0;
    std::vector<std::string> args = {ARSURF_VALIDATE_JSON, kSchema};
    for (const fs::path& d : docs) args.push_back(d.string());
    return arsurf::test::runArsurf(args, log_, o);
  }

  // Runs `args` with --json -, checks standard output holds one JSON document and nothing else, and keeps it in a
  // file named `name` for the validator.
  nlohmann::json document(std::vector<std::string> args, const std::string& name, int exitCode = 0) {
    args.insert(args.end(), {"--json", "-"});
    const CliRun r = run(args);
    EXPECT_EQ(r.exitCode, exitCode) << r.err;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << "standard output must hold the document alone:\n" << r.out.substr(0, 400);
    EXPECT_FALSE(contains(r.err, "wrote -")) << r.err;
    writeFile(out_ / name, r.out);
    docs_.push_back(out_ / name);
    return j;
  }

  void skipWithoutValidator() {
    if (std::string(ARSURF_PYTHON3).empty()) GTEST_SKIP() << "no python3: scripts/install-deps installs it";
    const CliRun probe = validate({});
    if (probe.exitCode == 77) GTEST_SKIP() << probe.err;
    ASSERT_EQ(probe.exitCode, 0) << "the schema itself must be a valid JSON Schema 2020-12: " << probe.err;
  }

  std::vector<fs::path> docs_;
};

// The keys whose numbers have no unit (docs/json.md, "Units"): counts, ids, unit directions, shares, weights.
const std::set<std::string> kUnitless = {
    "schema", "id", "track", "points", "supervoxels", "valid_points", "seed", "index", "normal", "direction",
    "adjacency_edges", "seeds", "noise_candidates", "recombined_planes", "criterion_tests", "mu", "spatial_weight",
    "normal_weight", "color_weight", "min_supervoxels", "plane_rms_sigmas", "up", "walkable_voxels",
    "slope_penalty", "points_fitted", "inlier_share", "model_pose", "gltf_from_input", "received", "processed",
    "dropped", "skipped", "tracks", "evaluated_points", "tolerance", "ground_truth_regions", "machine_regions",
    "correct", "over_segmented", "under_segmented", "machine_in_over", "truth_in_under", "missed", "noise",
    "iou_threshold", "matched", "precision", "recall", "f1", "weighted_overlap", "label", "best_machine", "best_iou",
    "min_region_points", "axis", "reference", "kind_confidence", "x_axis",
    "z_axis", "snapped_to", "by"};

bool hasUnitSuffix(const std::string& key) {
  for (const char* suffix : {"_m", "_m2", "_per_m", "_deg", "_ms", "_s", "_fps"}) {
    const std::string s(suffix);
    if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return true;
  }
  return false;
}

bool holdsNumbers(const nlohmann::json& v) {
  if (v.is_number()) return true;
  if (!v.is_array()) return false;
  for (const auto& e : v)
    if (holdsNumbers(e)) return true;
  return false;
}

// Every key that holds numbers either names its unit or is one of the unitless (the timings' stages sit inside
// "timings_ms", whose key names their unit).
void expectUnitsInKeys(const nlohmann::json& j, const std::string& where, std::set<std::string>& unnamed) {
  if (!j.is_object()) {
    if (j.is_array())
      for (const auto& e : j) expectUnitsInKeys(e, where, unnamed);
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (where == "timings_ms") continue;
    if (holdsNumbers(*it) && !hasUnitSuffix(key) && !kUnitless.count(key)) unnamed.insert(key);
    expectUnitsInKeys(*it, key, unnamed);
  }
}

TEST_F(JsonTest, EveryCommandsDocumentIsValidAndNamesItsUnitsFrameAndUp) {
  skipWithoutValidator();
  const fs::path ply = out_ / "pred.ply";
  ASSERT_EQ(run({"detect", kRoomInput, "-o", ply.string()}).exitCode, 0);
  const std::vector<std::string> ends = {"--from", "0.88,0.578,2.03", "--to", "-0.89,-0.015,3.10"};
  std::vector<std::string> path = {"path", "builtin:room"};  // at full size: its floor is walkable there
  path.insert(path.end(), ends.begin(), ends.end());
  std::vector<std::string> blocked = path;
  blocked.insert(blocked.end(), {"--obstacle", "-0.89,-0.015,3.10,0.3"});

  const std::vector<nlohmann::json> all = {
      document({"detect", kRoomInput}, "detect.json"),
      document(path, "path.json"),
      document(blocked, "no_path.json", 3),
      document({"place", kRoomInput, "builtin:tower"}, "place.json"),
      document({"live", kRoomInput, "--headless", "--frames", "2", "--rate", "max"}, "live.json"),
      document({"eval", "--gt", kRoomInput, ply.string()}, "eval.json"),
  };
  const CliRun v = validate(docs_);
  EXPECT_EQ(v.exitCode, 0) << v.err;

  const std::vector<std::string> commands = {"detect", "path", "path", "place", "live", "eval"};
  for (std::size_t k = 0; k < all.size(); ++k) {
    const nlohmann::json& j = all[k];
    SCOPED_TRACE(commands[k]);
    EXPECT_EQ(j.value("schema", 0), 1);
    EXPECT_EQ(j.value("command", ""), commands[k]);
    EXPECT_EQ(j.value("arsurf", ""), ARSURF_VERSION);
    std::set<std::string> unnamed;
    expectUnitsInKeys(j, "", unnamed);
    EXPECT_TRUE(unnamed.empty()) << "numbers under keys that name no unit: " << ::testing::PrintToString(unnamed);
    if (commands[k] == "eval") continue;
    // The room is a sensor's frame with the scene's own up: the up used is the cloud's, normals face the sensor.
    EXPECT_EQ(j.value("frame", ""), "input");
    EXPECT_EQ(j["up"].value("source", ""), commands[k] == "path" ? "floor" : "cloud");
    EXPECT_EQ(j.value("normals_face", ""), "sensor");
  }
  EXPECT_FALSE(all[2]["found"].get<bool>());
  EXPECT_TRUE(all[2]["length_m"].is_null());
}

// A float is written as the shortest decimal that reads back to it: the --from the user typed comes back as typed,
// not as 0.8799999952316284.
TEST_F(JsonTest, NumbersCarryNoFloatNoise) {
  const CliRun r =
      run({"path", "builtin:room", "--from", "0.88,0.578,2.03", "--to", "-0.89,-0.015,3.10", "--json", "-"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["from_m"].dump(), "[0.88,0.578,2.03]");
  EXPECT_EQ(j["parameters"]["agent_radius_m"].dump(), "0.1") << "the default radius, 10 cm (nav/navmap.h)";
  EXPECT_FALSE(contains(r.out, "99999")) << r.out.substr(0, 400);
}

// The schema is not a check that cannot fail: a document missing its version, with a key that names no unit, with a
// count that is text, or a curved surface with a plane's offset, is refused, each with the key it is about.
TEST_F(JsonTest, TheSchemaRefusesWhatTheDocumentationForbids) {
  skipWithoutValidator();
  const nlohmann::json good = document({"detect", kRoomInput}, "good.json");
  ASSERT_TRUE(good.contains("surfaces") && !good["surfaces"].empty());
  struct Case {
    const char* name;
    std::function<void(nlohmann::json&)> spoil;
    const char* named;
  };
  const std::vector<Case> cases = {
      {"no_schema", [](nlohmann::json& j) { j.erase("schema"); }, "'schema' is a required property"},
      {"unitless_key",
       [](nlohmann::json& j) {
         auto& s = j["surfaces"][0];
         s["rms"] = s["rms_m"];
         s.erase("rms_m");
       },
       "rms"},
      {"text_count", [](nlohmann::json& j) { j["surfaces"][0]["points"] = "many"; }, "points"},
      {"curved_with_offset",
       [](nlohmann::json& j) {
         auto& s = j["surfaces"][0];
         s["type"] = "curved";
         s["plane_offset_m"] = 1.0;
       },
       "plane_offset_m"},
      {"unknown_up", [](nlohmann::json& j) { j["up"]["source"] = "guessed"; }, "up/source"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    nlohmann::json j = good;
    c.spoil(j);
    const fs::path f = out_ / (std::string(c.name) + ".json");
    writeFile(f, j.dump());
    const CliRun v = validate({f});
    EXPECT_EQ(v.exitCode, 1) << v.err;
    EXPECT_TRUE(contains(v.err, c.named)) << v.err;
  }
}

}  // namespace
