#pragma once
/// \file
/// The JSON and SVG forms of a Lyapunov report (docs/analysis.md, docs/lyapunov.schema.json):
/// written by `discoverage lyapunov --json` and into a trace by `discoverage run --analyse`.

#include <nlohmann/json.hpp>
#include <string>

#include "dcv/analysis/lyapunov.h"

namespace dcv::cli {

/// Top-level keys objective, rate, intervals, flow_violations, largest_flow_increase,
/// tolerance, tolerance_median, sign_disagreement_share, jumps, violations, series.
nlohmann::ordered_json lyapunov_json(const LyapunovReport& report);

/// H(t) over the intervals (flow segments H0 → H1 with S_j frozen, jumps between them),
/// violations marked.
std::string lyapunov_svg(const LyapunovReport& report, const std::string& title);

}  // namespace dcv::cli
