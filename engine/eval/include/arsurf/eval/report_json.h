// An EvalReport written out: as JSON (for scripts and result files) and as a short summary (for `arsurf eval`).
#pragma once

#include <string>

#include "arsurf/eval/metrics.h"

namespace arsurf::eval {

// The whole report as a JSON object (keys as the struct fields: evaluatedPoints, hoover{...}, match{...},
// weightedOverlap, regions[...]). indent < 0 writes one line; otherwise that many spaces per level.
std::string toJsonString(const EvalReport& report, int indent = 2);

// A few lines for a person: Hoover counts at T, precision / recall / F1 at the IoU threshold, the weighted overlap.
// Ends with a newline.
std::string toText(const EvalReport& report);

}  // namespace arsurf::eval
