#pragma once
/// \file
/// One line of a batch's results file (JSON lines, docs/batch.md "Results"): the
/// BatchRunResult of analysis/batch_run.h as one compact JSON object.

#include <string>

#include "dcv/analysis/batch_run.h"

namespace dcv::cli {

/// The line (no newline). Keys: batch, index, replicate, seed, params, status, message,
/// milestones, final_time, mapping_updates, wall_seconds, time_optimal, sample_spacing,
/// explored, unemployment, and trace when a trace was kept.
std::string result_line(const BatchRunResult& result);

/// Parses one line. \throws InputError naming `where` (file:line) and the key.
BatchRunResult parse_result_line(const std::string& line, const std::string& where);

}  // namespace dcv::cli
