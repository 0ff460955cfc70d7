#pragma once
/// \file
/// The run config's fields, listed once. visit_fields(config, visitor) calls the visitor on
/// every field of RunConfig, in the order of the trace's "config" object; the JSON reader
/// and writer (cli/run_config_json.cpp), the flags of `discoverage run` (cli/cmd_run.cpp:
/// `--` + the key with `_` → `-`, e.g. `--sensing-range`, `--solver.max-step`) and
/// validate() (run_config.cpp) are visitors. Adding a field: its member in RunConfig, one
/// line here, its row in docs/run-config.md.
///
/// A visitor has one member function per kind of field, each taking the field's FieldSpec
/// and a reference to the member (const when visiting a const RunConfig):
///   text(spec, std::string&)           choice(spec, E&, NameTable<E>)
///   number(spec, double&)              integer(spec, int&)
///   robot_count(spec, std::optional<int>&)   points(spec, std::vector<Vec2>&)
///   seed(spec, std::uint64_t&)       boolean(spec, bool&)
///   failures(spec, std::vector<RobotFailure>&)

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dcv/integrators/run_config.h"

namespace dcv {

/// Upper limits of the numeric fields (docs/run-config.md, "Limits"): far beyond any
/// meaningful run on a map within |x|, |y| ≤ 1e6 m (map_limits.h), small enough that no
/// derived count (chords per circle, trace samples, robots) exhausts memory or time.
namespace config_limits {
inline constexpr double kLength = 1e7;     ///< m: ranges, σ, ε, spacings (diagonal ≤ 2.9e6 m)
inline constexpr double kSpeed = 1e7;      ///< m/s
inline constexpr double kRate = 1e9;       ///< gains, 1/s and rad/s; accelerations; thresholds
inline constexpr double kTime = 1e7;       ///< s (or iterations): t_max, spacings, steps
inline constexpr double kTolerance = 1.0;  ///< relative tolerances, fractions
inline constexpr double kQuadratureAbs = 1e12;  ///< m², m³, m⁴
inline constexpr double kMaxTheta = 1e3;        ///< rad
inline constexpr double kMinTheta = 1e-3;       ///< rad; the heading search samples 2π in θ/8 steps
inline constexpr long kMaxRobots = 1000;
inline constexpr long kMaxEvaluations = 1'000'000'000;
inline constexpr double kMaxSamples = 1e7;        ///< t_max / sample_spacing: trace samples
inline constexpr double kMinSagittaRatio = 1e-9;  ///< sagitta / sensing_range: ≤ ~7e4 chords a circle
inline constexpr double kMaxSteps = 1e9;          ///< t_max / solver.min_step: the most solver steps
}  // namespace config_limits

/// What validate() requires of a number besides |v| ≤ max, which the reader checks.
enum class LowerBound { kNone, kPositive, kNonNegative };

struct FieldSpec {
  const char* key;   ///< JSON key; "group.key" for a key of a nested object
  const char* help;  ///< one line: meaning and unit (the flag's help)
  double max = 0.0;  ///< numbers and integers: |value| ≤ max (reader); 0: no limit
  LowerBound lower = LowerBound::kNone;  ///< numbers (validate)
  long at_least = 0;                     ///< integers (validate)
};

template <class E>
using NameTable = std::span<const std::pair<E, const char*>>;

/// The names of each choice (the config's, the flags' and the trace's spelling).
NameTable<StrategyType> strategy_names();  ///< every type but kFallback (not configurable)
NameTable<DynamicsKind> dynamics_names();
NameTable<TimeMode> time_mode_names();
NameTable<FrontierDensityKind> density_names();
NameTable<HeadingSearchMode> heading_search_names();
NameTable<StallEscape> stall_escape_names();
NameTable<SeparatrixPerturb> separatrix_perturb_names();
NameTable<IntegratorKind> integrator_names();
NameTable<FallbackSpeed> fallback_speed_names();
NameTable<GridMetric> grid_metric_names();

/// The value named `name` in the table, or empty.
template <class E>
std::optional<E> value_named(NameTable<E> table, const std::string& name) {
  for (const auto& [value, n] : table) {
    if (name == n) return value;
  }
  return std::nullopt;
}
/// "a, b, c": the names of a table, for messages.
template <class E>
std::string names_list(NameTable<E> table) {
  std::string s;
  for (const auto& [value, n] : table) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

/// |value| ≤ spec.max (when spec.max > 0), else InputError(where, spec.key, "must be a
/// finite number of magnitude at most …, got …"). The reader and validate() check it.
void check_upper_limit(const FieldSpec& spec, double value, const std::string& where);
/// The limits that relate two fields (docs/run-config.md, "Limits"): θ ≥ kMinTheta,
/// sagitta ≥ kMinSagittaRatio·sensing_range, t_max/solver.min_step ≤ kMaxSteps,
/// t_max/sample_spacing ≤ kMaxSamples. InputError naming the field otherwise.
void check_limits_between_fields(const RunConfig& config, const std::string& where);

/// Calls `v` on every field of `c` (RunConfig or const RunConfig), in this order.
template <class Config, class Visitor>
void visit_fields(Config& c, Visitor& v) {
  using namespace config_limits;
  using enum LowerBound;
  v.text({"map", "Map file (docs/map-format.md)"}, c.map);
  v.choice({"strategy", "Strategy"}, c.strategy, strategy_names());
  v.choice({"dynamics", "Robot dynamics"}, c.dynamics, dynamics_names());
  v.choice({"time", "Time mode"}, c.time, time_mode_names());
  v.choice({"density", "Density of centroidal DisCoverage, (4.5) or (4.6)"}, c.density,
           density_names());
  v.choice({"heading_search", "How orientation finds δ* (Remark 4.17)"}, c.heading_search,
           heading_search_names());
  v.robot_count({"robots", "Number of robots N (random starts in Q_ε)", kMaxRobots}, c.robots);
  v.points({"start", "Start position x,y (repeatable)"}, c.start);
  v.seed({"seed", "Seed of random starts and perturbations"}, c.seed);
  v.failures({"failures", "Robot failure ROBOT@T: robot ROBOT stops at time T (repeatable)",
              kTime},
             c.failures);
  v.number({"sensing_range", "Sensing range r [m]", kLength, kPositive}, c.sensing_range);
  v.number({"integration_range", "Integration range r̄ [m]", kLength, kPositive},
           c.integration_range);
  v.number({"epsilon", "ε of the contraction Q_ε [m]", kLength, kNonNegative}, c.epsilon);
  v.number({"sigma", "σ of the density (4.5) [m]", kLength, kPositive}, c.sigma);
  v.number({"theta", "θ of the performance function (4.41) [rad]", kMaxTheta, kPositive},
           c.theta);
  v.number({"speed", "Speed v [m/s or m per iteration]", kSpeed, kPositive}, c.speed);
  v.choice({"fallback_speed", "Fallback law's speed (section 5.2.2)"}, c.fallback_speed,
           fallback_speed_names());
  v.number({"gain", "Gain k of u = -k ∂H/∂p", kRate, kPositive}, c.gain);
  v.number({"max_speed", "u_max of the saturation (3.13) [m/s]", kSpeed, kPositive},
           c.max_speed);
  v.number({"sagitta", "Chord tolerance of sensing arcs [m]", kLength, kPositive}, c.sagitta);
  v.number({"frontier_cell", "MinDist: frontier as grid cells of this size, 0 exact [m]", kLength,
            kNonNegative},
           c.frontier_cell);
  v.choice({"grid_metric", "MinDist on frontier cells: distance to a cell"}, c.grid_metric,
           grid_metric_names());
  v.number({"t_max", "End time [s or iterations]", kTime, kPositive}, c.t_max);
  v.number({"target_fraction", "Explored when |S|/|Q| reaches this", kTolerance, kPositive},
           c.target_fraction);
  v.number({"measure_cell", "Explored fraction as cells of this size inside S, 0 exact [m]",
            kLength, kNonNegative},
           c.measure_cell);
  v.number({"sample_spacing", "Time between trace samples [s or iterations]", kTime,
            kPositive},
           c.sample_spacing);
  v.boolean({"record_mapping_log",
             "Record every mapping update in the trace (mapping_log, docs/analysis.md)"},
            c.record_mapping_log);
  v.choice({"solver.integrator", "Continuous-time integrator"}, c.solver.integrator,
           integrator_names());
  v.number({"solver.relative_tolerance", "Integrator relative tolerance", kTolerance, kPositive},
           c.solver.cvode.relative_tolerance);
  v.number({"solver.absolute_tolerance", "Integrator absolute tolerance [m, rad]", kLength,
            kPositive},
           c.solver.cvode.absolute_tolerance);
  v.number({"solver.max_step", "Longest integrator step [s]", kTime, kPositive},
           c.solver.cvode.max_step);
  v.number({"solver.mapping_spacing", "Path between sensing samples [m]", kLength, kPositive},
           c.solver.mapping_spacing);
  v.number({"solver.min_step", "Explicit steps below this integrator step [s]", kTime, kPositive},
           c.solver.min_step);
  v.number({"quadrature.relative_tolerance", "Cubature relative tolerance", kTolerance,
            kPositive},
           c.quadrature.relative);
  v.number({"quadrature.absolute_tolerance", "Cubature absolute tolerance", kQuadratureAbs,
            kPositive},
           c.quadrature.absolute);
  v.integer({"quadrature.max_evaluations", "Integrand calls per integral", kMaxEvaluations,
             kNone, 1000},
            c.quadrature.max_evaluations);
  v.number({"separatrix.gradient_threshold", "Equilibrium measure of the separatrix event",
            kRate, kPositive},
           c.separatrix.gradient_threshold);
  v.number({"separatrix.perturbation", "Seeded perturbation [m]", kLength, kNonNegative},
           c.separatrix.perturbation);
  v.choice({"separatrix.stall_escape", "After the stall perturbations"},
           c.separatrix.stall_escape, stall_escape_names());
  v.choice({"separatrix.perturb", "Which separatrix events are perturbed (by the Hessian's class)"},
           c.separatrix.perturb, separatrix_perturb_names());
  v.number({"unicycle.turn_rate_gain", "k_ω of the unicycle [1/s]", kRate, kPositive},
           c.unicycle.turn_rate_gain);
  v.number({"unicycle.max_turn_rate", "ω_max of the unicycle [rad/s]", kRate, kPositive},
           c.unicycle.max_turn_rate);
  v.number({"double_integrator.velocity_gain", "k_d of the PD law [1/s]", kRate, kPositive},
           c.double_integrator.velocity_gain);
  v.number({"double_integrator.max_acceleration", "a_max of the PD law [m/s²]", kRate,
            kPositive},
           c.double_integrator.max_acceleration);
  v.text({"out", "Trace file (JSON)"}, c.out);
  v.text({"svg", "Picture file (SVG)"}, c.svg);
}

}  // namespace dcv
