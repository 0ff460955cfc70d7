#include "dcv/integrators/run_config.h"

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "dcv/integrators/run_config_fields.h"
#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

template <class E, std::size_t K>
using Names = std::array<std::pair<E, const char*>, K>;

constexpr Names<StrategyType, 6> kStrategies{{
    {StrategyType::kCentroidal, "centroidal"},
    {StrategyType::kOrientation, "orientation"},
    {StrategyType::kMinDist, "mindist"},
    {StrategyType::kCoverageCover, "coverage-cover"},
    {StrategyType::kCoverageArea, "coverage-area"},
    {StrategyType::kCoverageLimited, "coverage-lim"},
}};
constexpr Names<DynamicsKind, 4> kDynamics{{
    {DynamicsKind::kNormalised, "normalised"},
    {DynamicsKind::kSingleIntegrator, "single-integrator"},
    {DynamicsKind::kUnicycle, "unicycle"},
    {DynamicsKind::kDoubleIntegrator, "double-integrator"},
}};
constexpr Names<TimeMode, 2> kTimeModes{{
    {TimeMode::kContinuous, "continuous"},
    {TimeMode::kDiscrete, "discrete"},
}};
constexpr Names<FrontierDensityKind, 2> kDensities{{
    {FrontierDensityKind::kGaussian, "gaussian"},
    {FrontierDensityKind::kNegativeDistance, "negative-distance"},
}};
constexpr Names<HeadingSearchMode, 2> kHeadingSearches{{
    {HeadingSearchMode::kLocal, "local"},
    {HeadingSearchMode::kGlobal, "global"},
}};
constexpr Names<IntegratorKind, 2> kIntegrators{{
    {IntegratorKind::kCvode, "cvode"},
    {IntegratorKind::kRungeKutta23, "rk23"},
}};
constexpr Names<GridMetric, 2> kGridMetrics{{
    {GridMetric::kGeodesic, "geodesic"},
    {GridMetric::kOctile, "octile"},
}};
constexpr Names<FallbackSpeed, 2> kFallbackSpeeds{{
    {FallbackSpeed::kSaturated, "saturated"},
    {FallbackSpeed::kFull, "full"},
}};
constexpr Names<StallEscape, 2> kStallEscapes{{
    {StallEscape::kNearestFrontier, "nearest-frontier"},
    {StallEscape::kNone, "none"},
}};
constexpr Names<SeparatrixPerturb, 2> kSeparatrixPerturbs{{
    {SeparatrixPerturb::kAlways, "always"},
    {SeparatrixPerturb::kByClass, "by_class"},
}};

template <class E>
const char* name_of(NameTable<E> table, E value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return "?";
}

void require(bool ok, const std::string& where, const std::string& field,
             const std::string& fault) {
  if (!ok) throw InputError(where, field, fault);
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// validate() as a visitor of run_config_fields.h: every field's upper limit and lower
/// bound.
class FieldLimitsCheck {
 public:
  explicit FieldLimitsCheck(const std::string& where) : where_(where) {}
  void number(const FieldSpec& f, double v) const {
    check_upper_limit(f, v, where_);
    switch (f.lower) {
      case LowerBound::kNone: break;
      case LowerBound::kPositive:
        require(std::isfinite(v) && v > 0.0, where_, f.key,
                "must be a positive finite number, got " + std::to_string(v));
        break;
      case LowerBound::kNonNegative:
        require(std::isfinite(v) && v >= 0.0, where_, f.key, "must be a finite number >= 0");
        break;
    }
  }
  void integer(const FieldSpec& f, int v) const {
    check_upper_limit(f, v, where_);
    require(v >= f.at_least, where_, f.key,
            "must be an integer >= " + std::to_string(f.at_least));
  }
  void robot_count(const FieldSpec& f, const std::optional<int>& v) const {
    if (v) {
      check_upper_limit(f, *v, where_);
      require(*v >= 1, where_, f.key, "must be at least 1");
    }
  }
  void points(const FieldSpec& f, const std::vector<Vec2>& v) const {
    for (std::size_t i = 0; i < v.size(); ++i) {
      require(std::isfinite(v[i].x) && std::isfinite(v[i].y), where_,
              std::string(f.key) + "[" + std::to_string(i) + "]", "coordinates must be finite");
    }
  }
  void failures(const FieldSpec& f, const std::vector<RobotFailure>& v) const {
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::string at = std::string(f.key) + "[" + std::to_string(k) + "]";
      require(v[k].robot >= 0, where_, at + ".robot", "must be a robot index >= 0");
      check_upper_limit({(at + ".t").c_str(), "", f.max}, v[k].t, where_);
      require(std::isfinite(v[k].t) && v[k].t >= 0.0, where_, at + ".t",
              "must be a finite time >= 0");
      for (std::size_t j = 0; j < k; ++j) {
        require(v[j].robot != v[k].robot, where_, at + ".robot",
                "robot " + std::to_string(v[k].robot) + " already fails in " +
                    std::string(f.key) + "[" + std::to_string(j) + "]");
      }
    }
  }
  void text(const FieldSpec&, const std::string&) const {}
  template <class E>
  void choice(const FieldSpec&, E, NameTable<E>) const {}
  void seed(const FieldSpec&, std::uint64_t) const {}
  void boolean(const FieldSpec&, bool) const {}

 private:
  const std::string& where_;
};

}  // namespace

NameTable<StrategyType> strategy_names() { return kStrategies; }
NameTable<DynamicsKind> dynamics_names() { return kDynamics; }
NameTable<TimeMode> time_mode_names() { return kTimeModes; }
NameTable<FrontierDensityKind> density_names() { return kDensities; }
NameTable<HeadingSearchMode> heading_search_names() { return kHeadingSearches; }
NameTable<StallEscape> stall_escape_names() { return kStallEscapes; }
NameTable<SeparatrixPerturb> separatrix_perturb_names() { return kSeparatrixPerturbs; }
NameTable<IntegratorKind> integrator_names() { return kIntegrators; }
NameTable<FallbackSpeed> fallback_speed_names() { return kFallbackSpeeds; }
NameTable<GridMetric> grid_metric_names() { return kGridMetrics; }

const char* to_string(StrategyType v) {
  return v == StrategyType::kFallback ? "fallback" : name_of(strategy_names(), v);
}
const char* to_string(DynamicsKind v) { return name_of(dynamics_names(), v); }
const char* to_string(TimeMode v) { return name_of(time_mode_names(), v); }
const char* to_string(FrontierDensityKind v) { return name_of(density_names(), v); }
const char* to_string(HeadingSearchMode v) { return name_of(heading_search_names(), v); }
const char* to_string(StallEscape v) { return name_of(stall_escape_names(), v); }
const char* to_string(SeparatrixPerturb v) { return name_of(separatrix_perturb_names(), v); }
const char* to_string(IntegratorKind v) { return name_of(integrator_names(), v); }
const char* to_string(FallbackSpeed v) { return name_of(fallback_speed_names(), v); }
const char* to_string(GridMetric v) { return name_of(grid_metric_names(), v); }

StrategyParameters strategy_parameters(const RunConfig& c) {
  StrategyParameters p;
  p.integration_range = c.integration_range;
  p.epsilon = c.epsilon;
  p.quadrature = c.quadrature;
  p.sigma = c.sigma;
  p.theta = c.theta;
  p.density = c.density;
  p.heading_search = c.heading_search;
  p.frontier_cell = c.frontier_cell;
  p.grid_metric = c.grid_metric;
  return p;
}

void check_upper_limit(const FieldSpec& spec, double v, const std::string& where) {
  if (spec.max > 0.0 && !(std::isfinite(v) && std::abs(v) <= spec.max)) {
    throw InputError(where, spec.key,
                     "must be a finite number of magnitude at most " + number_text(spec.max) +
                         ", got " + number_text(v));
  }
}

void check_limits_between_fields(const RunConfig& c, const std::string& where) {
  using namespace config_limits;
  if (c.theta > 0.0 && c.theta < kMinTheta) {
    throw InputError(where, "theta", "must be at least " + number_text(kMinTheta) + " rad, got " +
                                         number_text(c.theta));
  }
  if (c.sagitta > 0.0 && c.sensing_range > 0.0 && c.sagitta < kMinSagittaRatio * c.sensing_range) {
    throw InputError(where, "sagitta",
                     "must be at least 1e-9 x sensing_range (" +
                         number_text(kMinSagittaRatio * c.sensing_range) + " m), got " +
                         number_text(c.sagitta));
  }
  if (c.solver.min_step > 0.0 && c.t_max / c.solver.min_step > kMaxSteps) {
    throw InputError(where, "solver.min_step",
                     "allows more than 1e9 steps up to t_max (t_max / solver.min_step = " +
                         number_text(c.t_max / c.solver.min_step) + ")");
  }
  if (c.sample_spacing > 0.0 && c.t_max / c.sample_spacing > kMaxSamples) {
    throw InputError(where, "sample_spacing",
                     "gives more than 1e7 trace samples up to t_max (t_max / sample_spacing = " +
                         number_text(c.t_max / c.sample_spacing) + ")");
  }
}

void validate(const RunConfig& c, const std::string& where) {
  require(!c.map.empty(), where, "map", "is required (path of a map file)");
  require(c.strategy != StrategyType::kFallback, where, "strategy",
          "fallback is a robot's mode, not a strategy of a run");
  FieldLimitsCheck check(where);
  visit_fields(c, check);
  // Relations between fields.
  if (c.robots && !c.start.empty()) {
    require(static_cast<std::size_t>(*c.robots) == c.start.size(), where, "robots",
            "is " + std::to_string(*c.robots) + " but `start` lists " +
                std::to_string(c.start.size()) + " positions");
  }
  require(c.time == TimeMode::kContinuous || c.dynamics == DynamicsKind::kNormalised ||
              c.dynamics == DynamicsKind::kSingleIntegrator,
          where, "dynamics",
          std::string(to_string(c.dynamics)) +
              " has state of its own and runs in continuous time only (time: continuous)");
  require(c.sagitta < c.sensing_range, where, "sagitta", "must be smaller than sensing_range");
  // The mapping log's replay (docs/analysis.md) rebuilds every snapshot from all N robots.
  require(c.failures.empty() || !c.record_mapping_log, where, "record_mapping_log",
          "is not supported with failures, nor is run --analyse (the analysis replays the "
          "snapshots of all N robots)");
  if (c.robots && !c.failures.empty()) {
    for (std::size_t k = 0; k < c.failures.size(); ++k) {
      require(c.failures[k].robot < *c.robots, where,
              "failures[" + std::to_string(k) + "].robot",
              "robot " + std::to_string(c.failures[k].robot) + " does not exist (robots = " +
                  std::to_string(*c.robots) + ", numbered from 0)");
    }
    require(c.failures.size() < static_cast<std::size_t>(*c.robots), where, "failures",
            "all " + std::to_string(*c.robots) +
                " robots would fail: at least one must survive to finish the run");
  }
  require(c.solver.min_step <= c.solver.cvode.max_step, where, "solver.min_step",
          "must not exceed solver.max_step");
  check_limits_between_fields(c, where);
}

}  // namespace dcv
