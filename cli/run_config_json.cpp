#include "run_config_json.h"

#include <fstream>
#include <set>
#include <sstream>

#include "dcv/maps/input_error.h"

namespace dcv::cli {
namespace {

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

  void number(const std::string& key, double& out) {
    if (const auto* v = get(key)) {
      if (!v->is_number()) throw InputError(where_, path(key), "must be a number");
      out = v->get<double>();
    }
  }
  void integer(const std::string& key, int& out) {
    if (const auto* v = get(key)) {
      if (!v->is_number_integer()) throw InputError(where_, path(key), "must be an integer");
      out = v->get<int>();
    }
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
  return {v[0].get<double>(), v[1].get<double>()};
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
    if (!v->is_number_integer()) throw InputError(where, "robots", "must be an integer");
    c.robots = v->get<int>();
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
  r.number("sensing_range", c.sensing_range);
  r.number("integration_range", c.integration_range);
  r.number("epsilon", c.epsilon);
  r.number("sigma", c.sigma);
  r.number("theta", c.theta);
  r.number("speed", c.speed);
  r.number("gain", c.gain);
  r.number("max_speed", c.max_speed);
  r.number("sagitta", c.sagitta);
  r.number("t_max", c.t_max);
  r.number("target_fraction", c.target_fraction);
  r.number("sample_spacing", c.sample_spacing);
  if (const auto* v = r.get("solver")) {
    ObjectReader s(*v, where, "solver");
    s.number("relative_tolerance", c.solver.relative_tolerance);
    s.number("absolute_tolerance", c.solver.absolute_tolerance);
    s.number("max_step", c.solver.max_step);
    s.number("mapping_spacing", c.solver.mapping_spacing);
    s.number("min_step", c.solver.min_step);
    s.reject_unknown();
  }
  if (const auto* v = r.get("quadrature")) {
    ObjectReader s(*v, where, "quadrature");
    s.number("relative_tolerance", c.quadrature.relative_tolerance);
    s.number("absolute_tolerance", c.quadrature.absolute_tolerance);
    s.integer("max_evaluations", c.quadrature.max_evaluations);
    s.reject_unknown();
  }
  if (const auto* v = r.get("unicycle")) {
    ObjectReader s(*v, where, "unicycle");
    s.number("turn_rate_gain", c.unicycle.turn_rate_gain);
    s.number("max_turn_rate", c.unicycle.max_turn_rate);
    s.reject_unknown();
  }
  if (const auto* v = r.get("double_integrator")) {
    ObjectReader s(*v, where, "double_integrator");
    s.number("velocity_gain", c.double_integrator.velocity_gain);
    s.number("max_acceleration", c.double_integrator.max_acceleration);
    s.reject_unknown();
  }
  if (const auto* v = r.get("separatrix")) {
    ObjectReader s(*v, where, "separatrix");
    s.number("gradient_threshold", c.separatrix.gradient_threshold);
    s.number("perturbation", c.separatrix.perturbation);
    s.reject_unknown();
  }
  r.string("out", c.out);
  r.string("svg", c.svg);
  r.reject_unknown();
}

RunConfig read_config_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "", std::string("not valid JSON: ") + e.what());
  }
  RunConfig c;
  apply_config_json(j, c, path);
  return c;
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
                     {"perturbation", c.separatrix.perturbation}};
  j["unicycle"] = {{"turn_rate_gain", c.unicycle.turn_rate_gain},
                   {"max_turn_rate", c.unicycle.max_turn_rate}};
  j["double_integrator"] = {{"velocity_gain", c.double_integrator.velocity_gain},
                            {"max_acceleration", c.double_integrator.max_acceleration}};
  j["out"] = c.out;
  j["svg"] = c.svg;
  return j;
}

}  // namespace dcv::cli
