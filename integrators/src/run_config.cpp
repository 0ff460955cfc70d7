#include "dcv/integrators/run_config.h"

#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

template <class E, std::size_t K>
using NameTable = std::array<std::pair<E, const char*>, K>;

constexpr NameTable<StrategyKind, 6> kStrategies{{
    {StrategyKind::kCentroidal, "centroidal"},
    {StrategyKind::kOrientation, "orientation"},
    {StrategyKind::kMinDist, "mindist"},
    {StrategyKind::kCoverageCover, "coverage-cover"},
    {StrategyKind::kCoverageArea, "coverage-area"},
    {StrategyKind::kCoverageLimited, "coverage-lim"},
}};
constexpr NameTable<DynamicsKind, 4> kDynamics{{
    {DynamicsKind::kNormalised, "normalised"},
    {DynamicsKind::kSingleIntegrator, "single-integrator"},
    {DynamicsKind::kUnicycle, "unicycle"},
    {DynamicsKind::kDoubleIntegrator, "double-integrator"},
}};
constexpr NameTable<TimeMode, 2> kTimeModes{{
    {TimeMode::kContinuous, "continuous"},
    {TimeMode::kDiscrete, "discrete"},
}};
constexpr NameTable<DensityKind, 2> kDensities{{
    {DensityKind::kGaussian, "gaussian"},
    {DensityKind::kNegativeDistance, "negative-distance"},
}};
constexpr NameTable<HeadingSearch, 2> kHeadingSearches{{
    {HeadingSearch::kLocal, "local"},
    {HeadingSearch::kGlobal, "global"},
}};
constexpr NameTable<StallEscape, 2> kStallEscapes{{
    {StallEscape::kNone, "none"},
    {StallEscape::kNearestFrontier, "nearest-frontier"},
}};

template <class E, std::size_t K>
const char* name_of(const NameTable<E, K>& table, E value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return "?";
}

template <class E, std::size_t K>
std::optional<E> value_of(const NameTable<E, K>& table, const std::string& name) {
  for (const auto& [v, n] : table) {
    if (name == n) return v;
  }
  return std::nullopt;
}

void require(bool ok, const std::string& where, const char* field, const std::string& fault) {
  if (!ok) throw InputError(where, field, fault);
}

void require_positive(double v, const std::string& where, const char* field) {
  require(std::isfinite(v) && v > 0.0, where, field,
          "must be a positive finite number, got " + std::to_string(v));
}

}  // namespace

const char* to_string(StrategyKind v) { return name_of(kStrategies, v); }
const char* to_string(DynamicsKind v) { return name_of(kDynamics, v); }
const char* to_string(TimeMode v) { return name_of(kTimeModes, v); }
const char* to_string(DensityKind v) { return name_of(kDensities, v); }
const char* to_string(HeadingSearch v) { return name_of(kHeadingSearches, v); }
const char* to_string(StallEscape v) { return name_of(kStallEscapes, v); }
std::optional<StrategyKind> strategy_from_string(const std::string& s) {
  return value_of(kStrategies, s);
}
std::optional<DynamicsKind> dynamics_from_string(const std::string& s) {
  return value_of(kDynamics, s);
}
std::optional<TimeMode> time_mode_from_string(const std::string& s) {
  return value_of(kTimeModes, s);
}
std::optional<DensityKind> density_from_string(const std::string& s) {
  return value_of(kDensities, s);
}
std::optional<HeadingSearch> heading_search_from_string(const std::string& s) {
  return value_of(kHeadingSearches, s);
}
std::optional<StallEscape> stall_escape_from_string(const std::string& s) {
  return value_of(kStallEscapes, s);
}

void validate(const RunConfig& c, const std::string& where) {
  require(!c.map.empty(), where, "map", "is required (path of a map file)");
  if (c.robots) require(*c.robots >= 1, where, "robots", "must be at least 1");
  if (c.robots && !c.start.empty()) {
    require(static_cast<std::size_t>(*c.robots) == c.start.size(), where, "robots",
            "is " + std::to_string(*c.robots) + " but `start` lists " +
                std::to_string(c.start.size()) + " positions");
  }
  for (std::size_t i = 0; i < c.start.size(); ++i) {
    require(std::isfinite(c.start[i].x) && std::isfinite(c.start[i].y), where,
            ("start[" + std::to_string(i) + "]").c_str(), "coordinates must be finite");
  }
  require(c.time == TimeMode::kContinuous || c.dynamics == DynamicsKind::kNormalised ||
              c.dynamics == DynamicsKind::kSingleIntegrator,
          where, "dynamics",
          std::string(to_string(c.dynamics)) +
              " has state of its own and runs in continuous time only (time: continuous)");
  require_positive(c.unicycle.turn_rate_gain, where, "unicycle.turn_rate_gain");
  require_positive(c.unicycle.max_turn_rate, where, "unicycle.max_turn_rate");
  require_positive(c.double_integrator.velocity_gain, where, "double_integrator.velocity_gain");
  require_positive(c.double_integrator.max_acceleration, where,
                   "double_integrator.max_acceleration");
  require_positive(c.sensing_range, where, "sensing_range");
  require_positive(c.integration_range, where, "integration_range");
  require(std::isfinite(c.epsilon) && c.epsilon >= 0.0, where, "epsilon",
          "must be a finite number >= 0");
  require_positive(c.sigma, where, "sigma");
  require_positive(c.theta, where, "theta");
  require_positive(c.speed, where, "speed");
  require_positive(c.gain, where, "gain");
  require_positive(c.max_speed, where, "max_speed");
  require_positive(c.sagitta, where, "sagitta");
  require(c.sagitta < c.sensing_range, where, "sagitta", "must be smaller than sensing_range");
  require_positive(c.t_max, where, "t_max");
  require(std::isfinite(c.target_fraction) && c.target_fraction > 0.0 &&
              c.target_fraction <= 1.0,
          where, "target_fraction", "must be in (0, 1]");
  require_positive(c.sample_spacing, where, "sample_spacing");
  require_positive(c.solver.relative_tolerance, where, "solver.relative_tolerance");
  require_positive(c.solver.absolute_tolerance, where, "solver.absolute_tolerance");
  require_positive(c.solver.max_step, where, "solver.max_step");
  require_positive(c.solver.mapping_spacing, where, "solver.mapping_spacing");
  require_positive(c.solver.min_step, where, "solver.min_step");
  require(c.solver.min_step <= c.solver.max_step, where, "solver.min_step",
          "must not exceed solver.max_step");
  require_positive(c.quadrature.relative_tolerance, where, "quadrature.relative_tolerance");
  require_positive(c.quadrature.absolute_tolerance, where, "quadrature.absolute_tolerance");
  require(c.quadrature.max_evaluations >= 1000, where, "quadrature.max_evaluations",
          "must be an integer >= 1000");
  require_positive(c.separatrix.gradient_threshold, where, "separatrix.gradient_threshold");
  require(std::isfinite(c.separatrix.perturbation) && c.separatrix.perturbation >= 0.0, where,
          "separatrix.perturbation", "must be a finite number >= 0");
}

}  // namespace dcv
