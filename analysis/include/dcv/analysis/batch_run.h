#pragma once
/// \file
/// What a batch keeps of one run (docs/batch.md): the line of the results file, without its
/// JSON form (cli/batch_results_json.h). Self-contained, so that statistics need neither the
/// batch file nor the map: the varied parameters, the seed, the outcome, the milestones, and
/// the explored fraction and unemployment at every trace sample (section 5.4's statistics).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dcv/integrators/trace.h"

namespace dcv {

struct BatchRunResult {
  std::string batch;           ///< id of the batch file's content (16 hex digits)
  std::size_t index = 0;       ///< k: the run's place in the batch's expansion
  std::size_t replicate = 0;   ///< r: which of the `runs` repetitions of its combination
  std::uint64_t seed = 0;      ///< the run's seed (derived from the batch seed and r)
  /// What varied, in the batch's key order: (config key, value as compact JSON text).
  std::vector<std::pair<std::string, std::string>> params;
  /// explored | t_max | stalled | solver_failure, or "failed" (the run threw; `message`).
  std::string status;
  std::string message;
  std::array<std::optional<double>, kMilestoneFractions.size()> milestones{};
  double final_time = 0.0;
  long mapping_updates = 0;
  double wall_seconds = 0.0;
  /// The time-optimal bound (5.4)/(5.5) |Q|/(N·2·r·v) of the run's map and parameters, in the
  /// run's time unit (iterations or seconds).
  double time_optimal = 0.0;
  double sample_spacing = 1.0;         ///< time between the samples below
  std::vector<double> explored;        ///< explored fraction at t = 0, Δ, 2Δ, … (trace samples)
  std::vector<double> unemployment;    ///< share of robots without frontier, 0 once explored
  /// The trace file written for this run (keep "trace"), relative to the results file.
  std::string trace;
};

}  // namespace dcv
