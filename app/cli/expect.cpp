// --expect GOLDEN.png (expect.h).
#include "cli/expect.h"

#include <cstdio>
#include <filesystem>

#include "arsurf/io/outputs.h"
#include "arsurf/io/png.h"
#include "arsurf/render/image_diff.h"
#include "commands.h"

namespace arsurf::app::cli {
namespace {

// NAME.png → NAME.<what>.png, beside it.
std::string beside(const std::string& picture, const std::string& what) {
  std::filesystem::path p(picture);
  return (p.parent_path() / (p.stem().string() + "." + what + ".png")).string();
}

}  // namespace

void addExpectOptions(CLI::App& cmd, ExpectOptions& e) {
  cmd.add_option("--expect", e.golden,
                 "compare the picture with this golden PNG: exit " + std::to_string(kExitMismatch) +
                     " when it differs, writing NAME.expected.png and NAME.diff.png beside the picture");
  cmd.add_option("--channel-tolerance", e.channel, "with --expect: a pixel matches within this per channel, 0..255")
      ->capture_default_str();
  cmd.add_option("--pixel-budget", e.budgetPercent, "with --expect: % of the pixels that may fail to match")
      ->capture_default_str();
  cmd.add_flag("--update", e.update, "with --expect: write the picture as the golden instead of comparing");
}

std::optional<std::string> expectError(const ExpectOptions& e, const std::string& picture) {
  if (!(e.channel >= 0 && e.channel <= 255)) return "--channel-tolerance must be in 0..255";
  if (!(e.budgetPercent >= 0.0 && e.budgetPercent <= 100.0)) return "--pixel-budget must be in 0..100 %";
  if (e.golden.empty() && e.update) return "--update needs --expect GOLDEN.png";
  if (e.golden.empty()) return std::nullopt;
  std::error_code ec;
  if (e.golden == picture || std::filesystem::equivalent(e.golden, picture, ec))
    return "--expect names the picture being written; the golden must be another file";
  return std::nullopt;
}

int checkExpected(const std::string& picture, const ExpectOptions& e) {
  if (e.golden.empty()) return kExitDone;
  auto actual = io::readPng(picture);
  if (!actual) return fail(actual.error().message);
  if (e.update) {
    if (auto st = io::writeAtomically(e.golden, io::pngWriter(actual.value())); !st) return fail(st.error().message);
    std::printf("updated %s\n", e.golden.c_str());
    return kExitDone;
  }
  auto expected = io::readPng(e.golden);
  if (!expected) return fail(expected.error().message + " (--update writes the golden)");
  const render::ImageTolerance tolerance{e.channel, e.budgetPercent / 100.0};
  const render::ImageDiff d = render::compareImages(actual.value(), expected.value(), e.channel);
  if (d.matches(tolerance)) {
    std::printf("matches %s: %zu of %zu pixels (%.3f %%) differ by more than %d (budget %.3g %%)\n", e.golden.c_str(),
                d.failing, d.total, 100.0 * d.share(), e.channel, e.budgetPercent);
    return kExitDone;
  }
  const std::string expectedOut = beside(picture, "expected"), diffOut = beside(picture, "diff");
  io::OutputSet outputs;
  for (const std::string& out : {expectedOut, d.sizeMismatch ? std::string() : diffOut})
    if (auto st = outputs.claim(out); !st) return fail(st.error().message);
  if (auto st = outputs.write(expectedOut, io::pngWriter(expected.value())); !st) return fail(st.error().message);
  if (!d.sizeMismatch)
    if (auto st = outputs.write(diffOut, io::pngWriter(d.diff)); !st) return fail(st.error().message);
  if (auto st = outputs.commit(); !st) return fail(st.error().message);
  if (d.sizeMismatch)
    std::fprintf(stderr, "arsurf: mismatch: %s is %dx%d but %s is %dx%d; actual %s, expected %s\n", picture.c_str(),
                 actual->width, actual->height, e.golden.c_str(), expected->width, expected->height, picture.c_str(),
                 expectedOut.c_str());
  else
    std::fprintf(stderr,
                 "arsurf: mismatch: %s differs from %s: %zu of %zu pixels (%.3f %%) by more than %d (budget %.3g "
                 "%%, largest difference %d); actual %s, expected %s, diff %s\n",
                 picture.c_str(), e.golden.c_str(), d.failing, d.total, 100.0 * d.share(), e.channel,
                 e.budgetPercent, d.maxDelta, picture.c_str(), expectedOut.c_str(), diffOut.c_str());
  return kExitMismatch;
}

}  // namespace arsurf::app::cli
