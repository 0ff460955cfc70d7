#pragma once
/// \file
/// `discoverage verify`: what the convergence theorems predict for one map, team and loop,
/// and seeded simulations that test the prediction (docs/verify.md).
///
/// The prediction. Thm 4.4 (convex Q; Cor. 4.1: (4.8), (4.9), (4.10)) and Thm 4.10
/// (nonconvex Q; Thm 4.7: (4.28)–(4.30), Thm 4.8: (4.31)) state S(t) → Q as t → ∞ for
/// centroidal DisCoverage under the first-order law (4.3)/(4.24) in continuous time. The
/// prediction is "complete" when every condition that `bounds` evaluates holds *and* the
/// loop is the one the theorems are about; otherwise "not guaranteed", with one reason per
/// failing condition and per departure from the theorems' hypotheses (strategy, time mode,
/// dynamics). Readings that do not change the prediction are notes (ε = 0, the stall escape,
/// the normalised law).
///
/// The simulation. K runs from random starts uniform in Q_ε; run k (k = 0 … K−1) has the
/// seed S + k (mod 2⁶⁴), S the configured seed, for its starts and its perturbations, so run
/// k is `discoverage run` with `--robots N --seed S+k` and the same other flags. A run that
/// does not explore while every condition holds is a counterexample (a finding, reported
/// with its seed and config).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dcv/analysis/range_bounds.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"
#include "dcv/maps/vec2.h"

namespace dcv {

enum class Prediction {
  kComplete,       ///< the conditions hold and the theorems apply: S(t) → Q
  kNotGuaranteed,  ///< a condition fails, or the loop is outside the theorems' hypotheses
};
const char* to_string(Prediction);  ///< "complete", "not_guaranteed"

struct TheoremPrediction {
  RangeBounds bounds;              ///< what `bounds` reports for the same parameters
  bool conditions_hold = false;    ///< every condition of `bounds` holds
  /// The theorems' hypotheses on the loop hold: centroidal DisCoverage, continuous time,
  /// first-order dynamics (normalised or single integrator).
  bool loop_in_scope = false;
  Prediction prediction = Prediction::kNotGuaranteed;
  std::string theorem;             ///< "Thm 4.4" (convex Q) or "Thm 4.10" (nonconvex Q)
  /// Why the prediction is not "complete" (empty when it is): one line per failing
  /// condition, then one per hypothesis of the theorems the loop does not meet.
  std::vector<std::string> reasons;
  /// Readings that leave the prediction as it is (the bounds' notes first).
  std::vector<std::string> notes;
};

/// The parameters of `bounds` for a run config: N = `robots`, r̄, r, ε from the config, v its
/// speed bound (`speed`, or `max_speed` for the single integrator; m/s or m per iteration),
/// the robot diameter if given.
BoundsQuery bounds_query(const RunConfig& config, int robots,
                         std::optional<double> robot_diameter = {});

/// Evaluates the conditions (evaluate_range_bounds) and the theorems' hypotheses on the loop
/// of `config`. \throws InputError for impossible parameters (as evaluate_range_bounds).
TheoremPrediction predict_exploration(const MapFacts& facts, const RunConfig& config, int robots,
                                      std::optional<double> robot_diameter = {});

/// Seed of simulation run k: base + k (mod 2⁶⁴).
std::uint64_t simulation_seed(std::uint64_t base, std::size_t k);

/// One simulated run.
struct SimulationRun {
  std::size_t index = 0;           ///< k
  std::uint64_t seed = 0;          ///< simulation_seed(S, k)
  RunStatus status = RunStatus::kTMax;
  std::string status_message;
  double final_time = 0.0;         ///< s (or iterations in discrete time)
  double explored_fraction = 0.0;  ///< |S|/|Q| at the end
  std::array<std::optional<double>, kMilestoneFractions.size()> milestones{};
  long mapping_updates = 0;
  std::vector<Vec2> starts;
  std::vector<Vec2> final_positions;  ///< where the robots stopped (the stalled positions)
  /// Not explored although every condition holds.
  bool counterexample = false;
};

struct SimulationReport {
  std::uint64_t base_seed = 0;     ///< S
  std::size_t runs = 0;            ///< K
  std::size_t explored = 0, stalled = 0, t_max = 0, failed = 0;  ///< failed: solver_failure
  std::vector<SimulationRun> results;  ///< in run order k = 0 … K−1
  std::vector<std::size_t> counterexamples;  ///< indices into results
};

/// Called after each run (e.g. a progress line); it only observes.
using SimulationObserver = std::function<void(const SimulationRun&)>;

/// The config of simulation run k: `config` with N random starts (`robots`, no `start`) and
/// seed simulation_seed(config.seed, k); no trace or picture files, no mapping log.
RunConfig simulation_config(const RunConfig& config, int robots, std::size_t k);

/// Runs K = `runs` seeded runs of `config` from random starts (simulation_config) and
/// tallies them; a run that does not explore is a counterexample when `conditions_hold`.
/// \pre validate(config) passed. Deterministic: the same arguments give the same report.
SimulationReport simulate_exploration(const RunConfig& config, const MapIndices& indices,
                                      int robots, std::size_t runs, bool conditions_hold,
                                      const SimulationObserver& observer = {});

}  // namespace dcv
