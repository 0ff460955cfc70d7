#include "run_config_json.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "dcv/maps/map_limits.h"

namespace dcv::cli {
namespace {

// Upper limits of the numeric fields (docs/run-config.md, "Limits"): far beyond any
// meaningful run on a map within |x|, |y| ≤ 1e6 m (map_limits.h), small enough that no
// derived count (chords per circle, trace samples, robots) exhausts memory or time.
constexpr double kLength = 1e7;     // m: ranges, σ, ε, spacings (the map's diagonal ≤ 2.9e6 m)
constexpr double kSpeed = 1e7;      // m/s
constexpr double kRate = 1e9;       // gains, 1/s and rad/s; accelerations, m/s²; thresholds
constexpr double kTime = 1e7;       // s (or iterations): t_max, spacings, steps (115 days)
constexpr double kTolerance = 1.0;  // relative tolerances
constexpr double kQuadratureAbs = 1e12;  // m², m³, m⁴
constexpr double kMinTheta = 1e-3;       // rad; the heading search samples 2π in θ/8 steps
constexpr double kMaxTheta = 1e3;        // rad
constexpr long kMaxRobots = 1000;
constexpr long kMaxEvaluations = 1'000'000'000;
constexpr double kMaxSamples = 1e7;      // t_max / sample_spacing: trace samples
constexpr double kMinSagittaRatio = 1e-9;  // sagitta / sensing_range: ≤ ~7e4 chords a circle
constexpr double kMaxSteps = 1e9;          // t_max / solver.min_step: the most solver steps

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require_at_most(const std::string& where, const std::string& path, double v, double max) {
  if (!(std::isfinite(v) && std::abs(v) <= max)) {
    throw InputError(where, path,
                     "must be a finite number of magnitude at most " + number_text(max) + ", got " +
                         number_text(v));
  }
}

/// An integer in [−max, max] (the JSON number may be of any size).
int read_integer(const nlohmann::json& v, const std::string& where, const std::string& path,
                 long max) {
  if (!v.is_number_integer()) throw InputError(where, path, "must be an integer");
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(max)
                        : v.get<std::int64_t>() >= -max && v.get<std::int64_t>() <= max;
  if (!fits) {
    throw InputError(where, path, "must be an integer of magnitude at most " + std::to_string(max) +
                                      ", got " + v.dump());
  }
  return static_cast<int>(v.get<std::int64_t>());
}

/// Reads the fields of one JSON object, remembering which keys were used, so that the
/// leftovers can be reported as unknown.
class ObjectReader {
 public:
  ObjectReader(const nlohmann::json& j, std::string where, std::string prefix)
      : j_(j), where_(std::move(where)), prefix_(std::move(prefix)) {
    if (!j_.is_object()) throw InputError(where_, prefix_.empty() ? "(top level)" : prefix_,
                                          "must be a JSON object");
  }

  std::string path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  const std::string& where() const { return where_; }

  const nlohmann::json* get(const std::string& key) {
    used_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }

  /// A number; |value| ≤ `max` (kLength, kRate, ... above: the limits of docs/run-config.md).
  void number(const std::string& key, double& out, double max) {
    if (const auto* v = get(key)) {
      if (!v->is_number()) throw InputError(where_, path(key), "must be a number");
      out = v->get<double>();
      require_at_most(where_, path(key), out, max);
    }
  }
  void integer(const std::string& key, int& out, long max) {
    if (const auto* v = get(key)) out = read_integer(*v, where_, path(key), max);
  }
  void string(const std::string& key, std::string& out) {
    if (const auto* v = get(key)) {
      if (!v->is_string()) throw InputError(where_, path(key), "must be a string");
      out = v->get<std::string>();
    }
  }
  template <class E, class Parse>
  void choice(const std::string& key, E& out, Parse parse, const char* allowed) {
    if (!get(key)) return;
    std::string name;
    string(key, name);
    const auto parsed = parse(name);
    if (!parsed) {
      throw InputError(where_, path(key), "unknown value \"" + name + "\"; allowed: " + allowed);
    }
    out = *parsed;
  }

  void reject_unknown() const {
    for (const auto& [key, value] : j_.items()) {
      if (!used_.count(key)) throw InputError(where_, path(key), "unknown key");
    }
  }

 private:
  const nlohmann::json& j_;
  std::string where_;
  std::string prefix_;
  std::set<std::string> used_;
};

Vec2 read_point(const nlohmann::json& v, const std::string& where, const std::string& path) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    throw InputError(where, path, "must be a point [x, y] of two numbers");
  }
  const Vec2 p{v[0].get<double>(), v[1].get<double>()};
  if (!(std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate)) {
    throw InputError(where, path, "lies outside the supported coordinate range |x|, |y| <= 1e6 m");
  }
  return p;
}

/// The limits that relate two fields (each may come from the defaults).
void check_relations(const RunConfig& c, const std::string& where) {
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

}  // namespace

void apply_config_json(const nlohmann::json& j, RunConfig& c, const std::string& where) {
  ObjectReader r(j, where, "");
  r.string("map", c.map);
  r.choice("strategy", c.strategy, strategy_from_string,
           "centroidal, orientation, mindist, coverage-cover, coverage-area, coverage-lim");
  r.choice("dynamics", c.dynamics, dynamics_from_string,
           "normalised, single-integrator, unicycle, double-integrator");
  r.choice("time", c.time, time_mode_from_string, "continuous, discrete");
  r.choice("density", c.density, density_from_string, "gaussian, negative-distance");
  r.choice("heading_search", c.heading_search, heading_search_from_string, "local, global");
  if (const auto* v = r.get("robots"); v && !v->is_null()) {
    c.robots = read_integer(*v, where, "robots", kMaxRobots);
  }
  if (const auto* v = r.get("start")) {
    if (!v->is_array()) throw InputError(where, "start", "must be an array of points [x, y]");
    c.start.clear();
    for (std::size_t i = 0; i < v->size(); ++i) {
      c.start.push_back(read_point((*v)[i], where, "start[" + std::to_string(i) + "]"));
    }
  }
  if (const auto* v = r.get("seed")) {
    if (!v->is_number_unsigned()) {
      throw InputError(where, "seed", "must be a non-negative integer");
    }
    c.seed = v->get<std::uint64_t>();
  }
  r.number("sensing_range", c.sensing_range, kLength);
  r.number("integration_range", c.integration_range, kLength);
  r.number("epsilon", c.epsilon, kLength);
  r.number("sigma", c.sigma, kLength);
  r.number("theta", c.theta, kMaxTheta);
  r.number("speed", c.speed, kSpeed);
  r.number("gain", c.gain, kRate);
  r.number("max_speed", c.max_speed, kSpeed);
  r.number("sagitta", c.sagitta, kLength);
  r.number("t_max", c.t_max, kTime);
  r.number("target_fraction", c.target_fraction, kTolerance);
  r.number("sample_spacing", c.sample_spacing, kTime);
  if (const auto* v = r.get("solver")) {
    ObjectReader s(*v, where, "solver");
    s.number("relative_tolerance", c.solver.relative_tolerance, kTolerance);
    s.number("absolute_tolerance", c.solver.absolute_tolerance, kLength);
    s.number("max_step", c.solver.max_step, kTime);
    s.number("mapping_spacing", c.solver.mapping_spacing, kLength);
    s.number("min_step", c.solver.min_step, kTime);
    s.reject_unknown();
  }
  if (const auto* v = r.get("quadrature")) {
    ObjectReader s(*v, where, "quadrature");
    s.number("relative_tolerance", c.quadrature.relative_tolerance, kTolerance);
    s.number("absolute_tolerance", c.quadrature.absolute_tolerance, kQuadratureAbs);
    s.integer("max_evaluations", c.quadrature.max_evaluations, kMaxEvaluations);
    s.reject_unknown();
  }
  if (const auto* v = r.get("unicycle")) {
    ObjectReader s(*v, where, "unicycle");
    s.number("turn_rate_gain", c.unicycle.turn_rate_gain, kRate);
    s.number("max_turn_rate", c.unicycle.max_turn_rate, kRate);
    s.reject_unknown();
  }
  if (const auto* v = r.get("double_integrator")) {
    ObjectReader s(*v, where, "double_integrator");
    s.number("velocity_gain", c.double_integrator.velocity_gain, kRate);
    s.number("max_acceleration", c.double_integrator.max_acceleration, kRate);
    s.reject_unknown();
  }
  if (const auto* v = r.get("separatrix")) {
    ObjectReader s(*v, where, "separatrix");
    s.number("gradient_threshold", c.separatrix.gradient_threshold, kRate);
    s.number("perturbation", c.separatrix.perturbation, kLength);
    s.choice("stall_escape", c.separatrix.stall_escape, stall_escape_from_string,
             "nearest-frontier, none");
    s.reject_unknown();
  }
  r.string("out", c.out);
  r.string("svg", c.svg);
  r.reject_unknown();
  check_relations(c, where);
}

RunConfig parse_config_text(std::string_view text, const std::string& label) {
  RunConfig c;
  apply_config_json(parse_json_input(text, label), c, label);
  return c;
}

RunConfig read_config_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_config_text(text.str(), path);
}

nlohmann::ordered_json config_to_json(const RunConfig& c) {
  nlohmann::ordered_json j;
  j["map"] = c.map;
  j["strategy"] = to_string(c.strategy);
  j["dynamics"] = to_string(c.dynamics);
  j["time"] = to_string(c.time);
  j["density"] = to_string(c.density);
  j["heading_search"] = to_string(c.heading_search);
  j["robots"] = c.robots ? nlohmann::ordered_json(*c.robots) : nlohmann::ordered_json();
  j["start"] = nlohmann::ordered_json::array();
  for (const Vec2& p : c.start) j["start"].push_back({p.x, p.y});
  j["seed"] = c.seed;
  j["sensing_range"] = c.sensing_range;
  j["integration_range"] = c.integration_range;
  j["epsilon"] = c.epsilon;
  j["sigma"] = c.sigma;
  j["theta"] = c.theta;
  j["speed"] = c.speed;
  j["gain"] = c.gain;
  j["max_speed"] = c.max_speed;
  j["sagitta"] = c.sagitta;
  j["t_max"] = c.t_max;
  j["target_fraction"] = c.target_fraction;
  j["sample_spacing"] = c.sample_spacing;
  j["solver"] = {{"relative_tolerance", c.solver.relative_tolerance},
                 {"absolute_tolerance", c.solver.absolute_tolerance},
                 {"max_step", c.solver.max_step},
                 {"mapping_spacing", c.solver.mapping_spacing},
                 {"min_step", c.solver.min_step}};
  j["quadrature"] = {{"relative_tolerance", c.quadrature.relative_tolerance},
                     {"absolute_tolerance", c.quadrature.absolute_tolerance},
                     {"max_evaluations", c.quadrature.max_evaluations}};
  j["separatrix"] = {{"gradient_threshold", c.separatrix.gradient_threshold},
                     {"perturbation", c.separatrix.perturbation},
                     {"stall_escape", to_string(c.separatrix.stall_escape)}};
  j["unicycle"] = {{"turn_rate_gain", c.unicycle.turn_rate_gain},
                   {"max_turn_rate", c.unicycle.max_turn_rate}};
  j["double_integrator"] = {{"velocity_gain", c.double_integrator.velocity_gain},
                            {"max_acceleration", c.double_integrator.max_acceleration}};
  j["out"] = c.out;
  j["svg"] = c.svg;
  return j;
}

}  // namespace dcv::cli
