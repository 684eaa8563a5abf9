// The command line's shared pieces (command_line.h).
#include "cli/command_line.h"
#include "cli/progress.h"

#include <algorithm>
#include <filesystem>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#include "arsurf/core/limits.h"
#include "arsurf/core/param_table.h"
#include "arsurf/core/parse.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/scene/builtin.h"

namespace arsurf::app::cli {
namespace {

// The message of core::validate with the option to change in front, when it names a parameter of the table: the
// longest name the message starts with ("seed resolution …" is not the seed's).
std::string withOption(const std::string& message) {
  const core::ParamSpec* best = nullptr;
  for (const core::ParamSpec& spec : core::detectParamTable())
    if (!spec.option.empty() && message.size() > spec.name.size() &&
        message.compare(0, spec.name.size(), spec.name) == 0 && message[spec.name.size()] == ' ' &&
        (!best || spec.name.size() > best->name.size()))
      best = &spec;
  return best ? std::string(best->option) + ": " + message : message;
}

}  // namespace

std::string builtinList() {
  std::string s = "Built-in scenes (INPUT = builtin:NAME[?seed=N&noise=0|1&laser=SIGMA_M]):\n";
  for (const auto& b : scene::builtinScenes()) s += "  builtin:" + b.name + "  " + b.description + "\n";
  s += "\nExit codes: " + std::to_string(kExitDone) + " done, " + std::to_string(kExitError) + " error, " +
       std::to_string(kExitUsage) + " usage error, " + std::to_string(kExitNoPath) + " no path (arsurf path), " +
       std::to_string(kExitMismatch) + " the picture differs from --expect's golden.\n";
  return s;
}

namespace {

// Levenshtein's distance between two short words.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> mistypedCommand(const CLI::App& app, const std::string& word) {
  // A word that could name an input is one: a built-in scene, a path, a file that is there.
  if (word.empty() || word[0] == '-' || word.find_first_of("./:") != std::string::npos) return std::nullopt;
  std::error_code ec;
  if (std::filesystem::exists(word, ec)) return std::nullopt;
  std::optional<std::string> best;
  std::size_t bestDistance = 3;  // at most two letters wrong, missing or extra
  for (const CLI::App* sub : app.get_subcommands({})) {
    const std::size_t d = editDistance(word, sub->get_name());
    if (d > 0 && d < bestDistance) best = sub->get_name(), bestDistance = d;
  }
  return best;
}

void addDetectOptions(CLI::App& cmd, DetectOptions& o, DetectArgs& args, const char* inputHelp,
                      std::vector<std::string>* inputs) {
  if (inputs) cmd.add_option("INPUT", *inputs, std::string(inputHelp) + " [default: " + o.input + "]");
  else cmd.add_option("INPUT", o.input, inputHelp)->capture_default_str();
  cmd.add_flag_callback(
      "--quiet", [] { setQuiet(true); },
      "no progress bar (shown on a terminal's stderr for work over a second: the stage, the time left)");
  // The detector's parameters, from the table: numbers bound to their field, words and vectors read as text and
  // applied by applyDetectArgs.
  for (const core::ParamSpec& spec : core::detectParamTable()) {
    if (spec.option.empty()) continue;
    const std::string option(spec.option), help(spec.help);
    if (spec.real) {
      cmd.add_option(option, *spec.real(o.params), help)->capture_default_str();
    } else if (spec.integer) {
      cmd.add_option(option, *spec.integer(o.params), help)->capture_default_str();
    } else if (spec.count) {
      cmd.add_option(option, *spec.count(o.params), help)->capture_default_str();
    } else {
      std::string& text = args.texts[option];  // a map's element stays where it is
      CLI::Option* opt = cmd.add_option(option, text, help);
      if (spec.word) {
        text = std::string(spec.word(o.params));
        opt->check(CLI::IsMember(std::vector<std::string>(spec.words.begin(), spec.words.end())))
            ->capture_default_str();
      }
    }
  }
  cmd.add_option("--color", o.rgbd.color, "RGB-D: colour image for a depth-image INPUT");
  cmd.add_option("--intrinsics", args.intrinsics, "RGB-D: fx,fy,cx,cy in pixels, or an intrinsics file (.xml, .json)");
  cmd.add_option("--depth-scale", o.rgbd.depthScale, "RGB-D: metres per depth unit (default 0.001)");
}

std::optional<std::string> applyDetectArgs(const DetectArgs& args, DetectOptions& o) {
  for (const auto& [option, text] : args.texts) {
    const core::ParamSpec* spec = core::findParam(option);
    if (!spec || (spec->vector && text.empty())) continue;  // a vector not given keeps its default
    if (auto bad = core::setFromText(*spec, o.params, text)) return bad;
  }
  if (!args.intrinsics.empty()) {
    if (const auto v = core::parseNumbers(args.intrinsics, 4))
      o.rgbd.intrinsics = core::Intrinsics{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    else if (args.intrinsics.find(',') == std::string::npos)
      o.rgbd.intrinsicsFile = args.intrinsics;
    else
      return "--intrinsics takes fx,fy,cx,cy or a file, got '" + args.intrinsics + "'";
  }
  // The camera's values in the ranges every real camera lies in (io::validate: a focal length of 10^-30 px or a depth
  // unit of 10^30 m puts points where no octree can hold them), named by the option that set them.
  if (auto bad = io::validate(o.rgbd))
    return (bad->rfind("depth scale", 0) == 0 ? "--depth-scale: " : "--intrinsics: ") + *bad;
  if (auto bad = core::validate(o.params)) return withOption(*bad);
  return std::nullopt;
}

std::optional<std::string> sizeError(int width, int height, int min) {
  using namespace core::limits;
  if (!(width >= min && height >= min && width <= kMaxPictureSide && height <= kMaxPictureSide))
    return "--width and --height must be in " + std::to_string(min) + ".." + std::to_string(kMaxPictureSide) +
           " pixels";
  if (std::uint64_t(width) * std::uint64_t(height) > kMaxPicturePixels)
    return "--width x --height is " + std::to_string(std::uint64_t(width) * std::uint64_t(height)) +
           " pixels, more than the " + std::to_string(kMaxPicturePixels) + " (8192 x 4096) a picture may have";
  return std::nullopt;
}

// Why: CLI11 reads `--yaw nan` as NaN (a placement of NaNs) and strtoull reads "-1" as 2^64 - 1 (`--seed -1`
// became 18446744073709551615). Each parameter's own range is checked later.
void refuseSilentNumbers(CLI::App& cmd) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && !std::isfinite(v)) return "'" + text + "' is not a finite number";
        return {};
      },
      "");
  const CLI::Validator unsignedNumber(
      [](std::string& text) -> std::string {
        const auto first = text.find_first_not_of(" \t");
        if (first != std::string::npos && text[first] == '-')
          return "'" + text + "' is negative; a count or seed is >= 0";
        return {};
      },
      "");
  for (CLI::Option* opt : cmd.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.rfind("FLOAT", 0) == 0) opt->check(finite);
    if (type.rfind("UINT", 0) == 0) opt->check(unsignedNumber);
  }
  for (CLI::App* sub : cmd.get_subcommands([](CLI::App*) { return true; })) refuseSilentNumbers(*sub);
}

int usage(const std::string& message) {
  std::fprintf(stderr, "arsurf: error: %s\n", message.c_str());
  return kExitUsage;
}

}  // namespace arsurf::app::cli
