// The parameter table (core/param_table.h) is the one description of the detector's parameters: these tests prove
// that validation, the pipeline's staleness, the JSON's parameter block and the viewer's controls agree with it.
// (The command line's options are checked against it by tests/cli/detect_test.cpp:
// DetectHelpListsEveryParameterOfTheTableAndItsRangeIsEnforced.)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <string>

#include "arsurf/core/param_table.h"
#include "arsurf/io/surfaces_json.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf::core {
namespace {

// A valid value other than the row's default: inside its range (the slider's, where it has one).
void changeWithinRange(const ParamSpec& spec, DetectParams& p) {
  if (spec.real) {
    float& v = *spec.real(p);
    const double lo = spec.control.label.empty() ? spec.lo : double(spec.control.lo);
    const double hi = spec.control.label.empty() ? spec.hi : double(spec.control.hi);
    const double now = double(v), next = now + 0.1 * (hi - now);
    v = static_cast<float>(next > lo ? next : (lo + hi) / 2);
  } else if (spec.integer) {
    int& v = *spec.integer(p);
    v = v + 1 <= spec.hi ? v + 1 : v - 1;
  } else if (spec.count) {
    *spec.count(p) += 7;
  } else if (spec.vector) {
    *spec.vector(p) = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  } else {
    for (std::string_view w : spec.words)
      if (w != spec.word(p)) {
        spec.setWord(p, w);
        break;
      }
  }
}

TEST(ParamTable, EachRowIsOneFieldWithUniqueNamesAndADefaultItsRangeTakes) {
  std::set<std::string_view> names, options, keys;
  const DetectParams defaults;
  EXPECT_FALSE(validate(defaults)) << *validate(defaults);
  for (const ParamSpec& spec : detectParamTable()) {
    SCOPED_TRACE(std::string(spec.name));
    const int fields = (spec.real != nullptr) + (spec.integer != nullptr) + (spec.count != nullptr) +
                       (spec.vector != nullptr) + (spec.word != nullptr);
    EXPECT_EQ(fields, 1);
    EXPECT_EQ(spec.word != nullptr, spec.setWord != nullptr);
    EXPECT_EQ(spec.word != nullptr, !spec.words.empty());
    EXPECT_FALSE(spec.help.empty());
    EXPECT_TRUE(names.insert(spec.name).second);
    if (!spec.option.empty()) {
      EXPECT_TRUE(options.insert(spec.option).second);
    }
    if (!spec.jsonKey.empty()) {
      EXPECT_TRUE(keys.insert(spec.jsonKey).second);
      // docs/json.md: a key names its unit, so metres end in _m and degrees in _deg.
      const auto endsWith = [&](std::string_view tail) {
        return spec.jsonKey.size() > tail.size() && spec.jsonKey.substr(spec.jsonKey.size() - tail.size()) == tail;
      };
      if (spec.unit == " m") {
        EXPECT_TRUE(endsWith("_m")) << spec.jsonKey;
      }
      if (spec.unit == " degrees") {
        EXPECT_TRUE(endsWith("_deg")) << spec.jsonKey;
      }
      EXPECT_TRUE(spec.unit.empty() || spec.unit == " m" || spec.unit == " degrees") << spec.unit;
    }
    EXPECT_EQ(findParam(spec.name), &spec);
    if (spec.isNumber()) {
      const double v = spec.number(defaults);
      EXPECT_TRUE(spec.openLow ? v > spec.lo : v >= spec.lo) << v;
      EXPECT_LE(v, spec.hi);
    }
  }
}

TEST(ParamTable, AValuePastItsRangeIsRefusedByName) {
  for (const ParamSpec& spec : detectParamTable()) {
    if (!(spec.real || spec.integer)) continue;  // a seed is any count; words and vectors are parsed
    SCOPED_TRACE(std::string(spec.name));
    for (const double bad : {spec.hi + 1.0, spec.openLow ? spec.lo : spec.lo - 1.0}) {
      DetectParams p;
      if (spec.real)
        *spec.real(p) = static_cast<float>(bad);
      else
        *spec.integer(p) = static_cast<int>(bad);
      const auto message = validate(p);
      ASSERT_TRUE(message) << bad;
      EXPECT_EQ(message->rfind(std::string(spec.name) + " must be in ", 0), 0u) << *message;
    }
  }
}

TEST(ParamTable, AWordOrVectorIsReadFromItsTextOrRefusedByName) {
  for (const ParamSpec& spec : detectParamTable()) {
    if (spec.isNumber()) continue;
    SCOPED_TRACE(std::string(spec.name));
    DetectParams p;
    if (spec.word) {
      for (std::string_view w : spec.words) {
        EXPECT_FALSE(setFromText(spec, p, w));
        EXPECT_EQ(spec.word(p), w);
      }
    } else {
      EXPECT_FALSE(setFromText(spec, p, "0,0,1"));
      EXPECT_EQ(*spec.vector(p), Eigen::Vector3f(0, 0, 1));
    }
    EXPECT_TRUE(setFromText(spec, p, "sideways"));
  }
}

// The stage a row names is the one the pipeline re-runs when the value changes: that stage and those after it,
// none before (the viewer re-runs supervoxel parameters on release because of this).
TEST(ParamTable, ChangingAParameterReRunsItsStageAndTheOnesAfter) {
  auto s = scene::makeBuiltin("room?width=160&height=120");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto cloud = std::make_shared<const Cloud>(std::move(s->cloud));
  for (const ParamSpec& spec : detectParamTable()) {
    SCOPED_TRACE(std::string(spec.name));
    segment::Pipeline pipeline;
    pipeline.setCloud(cloud);
    ASSERT_TRUE(pipeline.update().ok());
    DetectParams p = pipeline.params();
    changeWithinRange(spec, p);
    ASSERT_FALSE(p == pipeline.params());
    ASSERT_FALSE(validate(p)) << *validate(p);
    pipeline.setParams(p);
    ASSERT_TRUE(pipeline.update().ok());
    const auto runs = pipeline.runCounts();
    const int k = static_cast<int>(spec.stage);
    EXPECT_EQ(runs.supervoxels, k <= 0 ? 2 : 1);
    EXPECT_EQ(runs.growing, k <= 1 ? 2 : 1);
    EXPECT_EQ(runs.refinement, k <= 2 ? 2 : 1);
    EXPECT_EQ(runs.description, 2);
  }
}

TEST(ParamTable, TheJsonWritesEveryKeyedRowInItsStagesBlock) {
  auto s = scene::makeBuiltin("room?width=160&height=120");
  ASSERT_TRUE(s.ok()) << s.error().message;
  DetectParams p;
  p.describe.up = Eigen::Vector3f(0, -1, 0);
  auto seg = segment::detectSurfaces(s->cloud, p);
  ASSERT_TRUE(seg.ok()) << seg.error().message;
  const auto j = nlohmann::json::parse(io::surfacesJson({"builtin:room", "fast", 1, 1}, p, *seg))["parameters"];
  std::size_t written = 0;
  for (const ParamSpec& spec : detectParamTable()) {
    if (spec.jsonKey.empty()) continue;
    SCOPED_TRACE(std::string(spec.name));
    const auto& block = j[std::string(toString(spec.stage))];
    ASSERT_TRUE(block.contains(std::string(spec.jsonKey))) << block.dump();
    const auto& v = block[std::string(spec.jsonKey)];
    if (spec.isNumber())
      EXPECT_NEAR(v.get<double>(), spec.number(p), 1e-6 * std::max(1.0, std::abs(spec.number(p))));
    else if (spec.word)
      EXPECT_EQ(v.get<std::string>(), spec.word(p));
    else
      EXPECT_EQ(v.size(), 3u);
    ++written;
  }
  std::size_t inJson = 0;
  for (const auto& [stage, block] : j.items()) inJson += block.size();
  EXPECT_EQ(inJson, written);  // nothing in the block that the table does not describe
}

// A viewer control cannot set a value validation refuses: each slider lies inside its row's range, and the default
// inside the slider.
TEST(ParamTable, TheViewersSlidersStayInsideTheValidRange) {
  const DetectParams defaults;
  for (const ParamSpec& spec : detectParamTable()) {
    if (spec.control.label.empty() || !(spec.real || spec.integer)) continue;
    SCOPED_TRACE(std::string(spec.name));
    const double lo = spec.control.lo, hi = spec.control.hi;
    EXPECT_TRUE(spec.openLow ? lo > spec.lo : lo >= spec.lo);
    EXPECT_LE(hi, spec.hi);
    EXPECT_GE(spec.number(defaults), lo);
    EXPECT_LE(spec.number(defaults), hi);
  }
}

}  // namespace
}  // namespace arsurf::core
