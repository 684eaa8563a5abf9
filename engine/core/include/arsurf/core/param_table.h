// Every detector parameter described once: its name, option, JSON key, unit, valid range, help, the stage a change
// re-runs, and the viewer's slider. Validation (params.cpp), the command line's options and help
// (app/cli/command_line.cpp), the viewer's Detect panel and the JSON's parameter block (io/surfaces_json.cpp) all
// read this table, so adding a parameter is one row here (and its field in params.h); a test proves they agree.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "arsurf/core/params.h"

namespace arsurf::core {

// The pipeline's stages, in order: changing a parameter re-runs its stage and the ones after it.
enum class Stage : std::uint8_t { Supervoxels, Growing, Refinement, Description };
std::string_view toString(Stage s);  // "supervoxels", "growing", "refinement", "description": the JSON's blocks

struct ParamSpec {
  std::string_view name;     // as messages name it: "merge angle"
  std::string_view option;   // the command line's: "--merge-angle"; empty: not on the command line
  std::string_view jsonKey;  // in the JSON block of its stage: "merge_angle_deg"; empty: not written
  std::string_view unit;     // "m", "degrees" or "" (in messages after the range)
  std::string_view help;     // the command line's help and the viewer's tooltip
  Stage stage;

  // Numbers: the valid range, [lo, hi] or, with openLow, (lo, hi].
  double lo = 0.0, hi = 0.0;
  bool openLow = false;
  // Words: the ones the parameter takes (the first is what the viewer's first button sets).
  std::span<const std::string_view> words;

  // The viewer's control: a slider (numbers; a count gets an input box) or radio buttons (words). Empty label: the
  // viewer does not show the parameter. Parameters of the supervoxel stage re-run when the control is released,
  // the others while it moves (the pipeline's staleness decides what runs).
  struct Control {
    std::string_view label;  // "merge angle (deg)"
    float lo = 0.0f, hi = 0.0f;
    std::string_view format;  // printf format of the slider's value
    bool logarithmic = false;
    std::span<const std::string_view> wordLabels;  // radio buttons' labels, one per word
    std::string_view tooltip;                      // empty: none
  } control;

  // The value in DetectParams: exactly one of these is set.
  float* (*real)(DetectParams&) = nullptr;
  int* (*integer)(DetectParams&) = nullptr;
  std::uint64_t* (*count)(DetectParams&) = nullptr;
  std::optional<Eigen::Vector3f>* (*vector)(DetectParams&) = nullptr;  // written "x,y,z"; unset = the default
  std::string_view (*word)(const DetectParams&) = nullptr;
  void (*setWord)(DetectParams&, std::string_view) = nullptr;  // one of `words`

  bool isNumber() const { return real || integer || count; }
  double number(const DetectParams& p) const;  // numbers only
};

// The table, in the order the command line's help and the viewer's panel list the parameters.
std::span<const ParamSpec> detectParamTable();

// The row whose name, option (with its dashes) or JSON key this is; null when none.
const ParamSpec* findParam(std::string_view nameOrOption);

// Sets a word or vector parameter from its text form; the message (naming the parameter) when the text is not one.
std::optional<std::string> setFromText(const ParamSpec& spec, DetectParams& p, std::string_view text);

}  // namespace arsurf::core
