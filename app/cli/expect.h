// Screenshot regression for users: `arsurf render … --expect GOLDEN.png` and `arsurf --screenshot … --expect
// GOLDEN.png` compare the picture they wrote with a golden, by the golden tests' own comparison
// (render/image_diff.h: a per-channel tolerance and a budget of failing pixels, both settable). A mismatch exits
// kExitMismatch and writes NAME.expected.png and NAME.diff.png beside the picture NAME.png (the actual); --update
// writes the golden instead.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace arsurf::app::cli {

struct ExpectOptions {
  std::string golden;           // empty: no comparison
  int channel = 8;              // per-channel tolerance, 0..255
  double budgetPercent = 0.2;   // failing pixels allowed, % of the picture
  bool update = false;          // write the picture as the golden instead of comparing
};

// --expect, --channel-tolerance, --pixel-budget and --update on `cmd`.
void addExpectOptions(CLI::App& cmd, ExpectOptions& e);

// The usage error of `e`, or nothing: a tolerance or budget out of range, --update or a tolerance without
// --expect, a golden that is the picture itself.
std::optional<std::string> expectError(const ExpectOptions& e, const std::string& picture);

// After `picture` (a PNG) was written: compares it with e.golden (or, with --update, writes it there) and prints
// the result. kExitDone when it matches or was written, kExitMismatch when it differs, kExitError when the golden
// cannot be read or an artefact cannot be written.
int checkExpected(const std::string& picture, const ExpectOptions& e);

}  // namespace arsurf::app::cli
