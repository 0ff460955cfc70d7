// The prediction of the convergence theorems (Thm 4.4, 4.10) and its test by seeded
// simulation (theorem_verification.h, docs/verify.md).
#include "dcv/analysis/theorem_verification.h"

#include <cstdio>
#include <string>
#include <utility>

#include "dcv/integrators/run_exploration.h"
#include "dcv/integrators/start_positions.h"

namespace dcv {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// What a condition asks, by its equation number (the thesis's statement it comes from).
std::string condition_meaning(const Condition& c, bool convex) {
  if (c.equation == "4.8") return "r̄ >= diam_robot / 2, the safety distance of Thm 4.1";
  if (c.equation == "4.9") {
    return convex ? "r̄ <= δ_max: Q_r̄ must not be empty (Cor. 4.1)"
                  : "r̄ <= δ_max − ε: Q_{ε+r̄} must not be empty (Thm 4.6)";
  }
  if (c.equation == "4.28") return "r̄ > 0 (Thm 4.10)";
  if (c.equation == "4.29") {
    return "r̄ <= (d_pass − 2ε) / 2: the robot must pass the narrowest passage (Cor. 4.6)";
  }
  if (c.equation == "4.30") {
    return "r̄ <= (d_pass − 2ε) / (2N): the N robots must pass the narrowest passage together "
           "(Thm 4.7)";
  }
  if (c.equation == "4.10") return "r >= r̄ / sin(α / 2N): the frontier within sensing range (Thm 4.2)";
  if (c.equation == "4.31") {
    return "r >= (ε + r̄) / sin(α / 2N): the frontier within sensing range (Thm 4.8)";
  }
  if (c.equation == "4.26") return "ε >= diam_robot / 2: collision avoidance (Cor. 4.5)";
  return "a condition of the theorems";
}

/// "(4.30) fails: integration_range 0.55 is not <= 0.3; r̄ <= … (Thm 4.7)".
std::string failure_reason(const Condition& c, bool convex) {
  return "(" + c.equation + ") fails: " + c.quantity + " " + number(c.value) + " is not " +
         c.relation + " " + number(c.limit) + "; " + condition_meaning(c, convex);
}

/// The hypotheses of Thm 4.4/4.10 on the loop that `config` does not meet, one line each.
std::vector<std::string> scope_reasons(const RunConfig& config, const std::string& theorem) {
  std::vector<std::string> out;
  switch (config.strategy) {
    case StrategyType::kCentroidal: break;
    case StrategyType::kOrientation:
      out.push_back("strategy orientation: " + theorem +
                    " is proved for centroidal DisCoverage; a convergence proof of "
                    "orientation DisCoverage is open (section 6.3)");
      break;
    case StrategyType::kMinDist:
      out.push_back("strategy mindist: " + theorem +
                    " is proved for centroidal DisCoverage; MinDist (section 5.2.1) is a "
                    "comparison strategy without a convergence proof");
      break;
    case StrategyType::kCoverageCover:
    case StrategyType::kCoverageArea:
    case StrategyType::kCoverageLimited:
    case StrategyType::kFallback:
      out.push_back(std::string("strategy ") + to_string(config.strategy) +
                    ": static coverage (section 3.1) has no exploration goal; " + theorem +
                    " is about centroidal DisCoverage");
      break;
  }
  if (config.time == TimeMode::kDiscrete) {
    out.push_back("time discrete: the proofs are in continuous time; convergence of the "
                  "discrete-time iteration is open (section 6.7)");
  }
  if (config.dynamics == DynamicsKind::kUnicycle ||
      config.dynamics == DynamicsKind::kDoubleIntegrator) {
    out.push_back(std::string("dynamics ") + to_string(config.dynamics) + ": " + theorem +
                  " is proved for the first-order law (4.3)/(4.24); section 4.2.6 only "
                  "points to controllers for other dynamics");
  }
  return out;
}

}  // namespace

const char* to_string(Prediction p) {
  return p == Prediction::kComplete ? "complete" : "not_guaranteed";
}

BoundsQuery bounds_query(const RunConfig& config, int robots,
                         std::optional<double> robot_diameter) {
  BoundsQuery q;
  q.robots = robots;
  q.integration_range = config.integration_range;
  q.sensing_range = config.sensing_range;
  q.epsilon = config.epsilon;
  q.robot_diameter = robot_diameter;
  q.speed = config.dynamics == DynamicsKind::kSingleIntegrator ? config.max_speed : config.speed;
  return q;
}

TheoremPrediction predict_exploration(const MapFacts& facts, const RunConfig& config, int robots,
                                      std::optional<double> robot_diameter) {
  TheoremPrediction out;
  out.bounds = evaluate_range_bounds(facts, bounds_query(config, robots, robot_diameter));
  out.theorem = facts.convex ? "Thm 4.4" : "Thm 4.10";
  out.conditions_hold = true;
  for (const Condition& c : out.bounds.conditions) {
    if (!c.holds) {
      out.conditions_hold = false;
      out.reasons.push_back(failure_reason(c, facts.convex));
    }
  }
  const std::vector<std::string> scope = scope_reasons(config, out.theorem);
  out.loop_in_scope = scope.empty();
  out.reasons.insert(out.reasons.end(), scope.begin(), scope.end());
  out.prediction = out.conditions_hold && out.loop_in_scope ? Prediction::kComplete
                                                            : Prediction::kNotGuaranteed;

  out.notes = out.bounds.notes;
  if (!facts.convex && config.epsilon == 0.0) {
    out.notes.push_back("ε = 0: Thm 4.5/4.10 ask for an arbitrarily small ε > 0; ε = 0 is read "
                        "as its limit, as in the thesis's simulations (section 5.3)");
  }
  if (config.dynamics == DynamicsKind::kNormalised) {
    out.notes.push_back("dynamics normalised: ṗ = v·u/‖u‖ follows the paths of (4.24) at "
                        "constant speed (a change of time where u ≠ 0); at u = 0 it is "
                        "discontinuous and chatters instead of converging (docs/analysis.md)");
  }
  if (config.separatrix.stall_escape != StallEscape::kNone) {
    out.notes.push_back("the stall escape is on (not in the thesis): runs the thesis's loop "
                        "would leave stalled may still explore; --separatrix.stall-escape none "
                        "tests the thesis's loop");
  }
  return out;
}

std::uint64_t simulation_seed(std::uint64_t base, std::size_t k) {
  return base + static_cast<std::uint64_t>(k);  // unsigned: wraps mod 2^64
}

RunConfig simulation_config(const RunConfig& config, int robots, std::size_t k) {
  RunConfig c = config;
  c.robots = robots;
  c.start.clear();
  c.seed = simulation_seed(config.seed, k);
  c.out.clear();
  c.svg.clear();
  c.record_mapping_log = false;  // only the outcome is kept
  return c;
}

SimulationReport simulate_exploration(const RunConfig& config, const MapIndices& indices,
                                      int robots, std::size_t runs, bool conditions_hold,
                                      const SimulationObserver& observer) {
  SimulationReport report;
  report.base_seed = config.seed;
  report.runs = runs;
  for (std::size_t k = 0; k < runs; ++k) {
    const RunConfig c = simulation_config(config, robots, k);
    SimulationRun run;
    run.index = k;
    run.seed = c.seed;
    run.starts = start_positions(c, indices, "verify");  // as `run` would: random, seeded
    const ExplorationResult r = run_exploration(c, indices, run.starts);
    run.status = r.trace.status;
    run.status_message = r.trace.status_message;
    run.final_time = r.trace.final_time;
    run.explored_fraction = r.explored.explored_fraction();
    run.milestones = r.trace.milestones;
    run.mapping_updates = r.trace.solver.mapping_updates;
    run.final_positions = r.final_positions;
    run.counterexample = conditions_hold && run.status != RunStatus::kExplored;
    switch (run.status) {
      case RunStatus::kExplored: ++report.explored; break;
      case RunStatus::kStalled: ++report.stalled; break;
      case RunStatus::kTMax: ++report.t_max; break;
      case RunStatus::kSolverFailure: ++report.failed; break;
    }
    if (run.counterexample) report.counterexamples.push_back(k);
    if (observer) observer(run);
    report.results.push_back(std::move(run));
  }
  return report;
}

}  // namespace dcv
