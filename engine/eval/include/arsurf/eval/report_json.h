// An EvalReport written out: as JSON (for scripts and result files) and as a short summary (for `arsurf eval`).
#pragma once

#include <string>

#include "arsurf/eval/metrics.h"
#include "arsurf/io/json_style.h"

namespace arsurf::eval {

// The whole report as the body of a JSON document (docs/json.md, "eval"), in snake case: "evaluated_points",
// "hoover" {...}, "match" {...}, "weighted_overlap", "regions" [...].
io::Json reportJson(const EvalReport& report);

// A few lines for a person: Hoover counts at T, precision / recall / F1 at the IoU threshold, the weighted overlap.
// Ends with a newline.
std::string toText(const EvalReport& report);

}  // namespace arsurf::eval
