// `discoverage verify MAP --robots N --integration-range R̄ --sensing-range R [--simulate K]`:
// the conditions of the convergence theorems (eq. 4.8–4.10, 4.26, 4.28–4.31, as `bounds`),
// the prediction they imply for the configured loop (Thm 4.4 / 4.10) and, with --simulate,
// K seeded runs from random starts that test it (docs/verify.md). A counterexample — every
// condition holds and a run does not explore — is a finding: exit 0.

#include <CLI/CLI.hpp>

#include <array>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "dcv/analysis/theorem_verification.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/maps/input_error.h"
#include "run_config_json.h"
#include "run_flags.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

/// Beyond this many runs a typo (`--simulate 1000000`) would keep the machine busy for days.
constexpr long kMaxSimulations = 10000;

struct VerifyFlags {
  /// --config and the run flags; --robots, --integration-range and --sensing-range are
  /// required here, and go through the config reader (types, limits, messages) like any flag.
  RunFlags config;
  std::string map;
  std::optional<double> robot_diameter;
  long simulate = 0;              ///< K
  bool json = false;
};

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

nlohmann::ordered_json point_list(const std::vector<Vec2>& points) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Vec2& p : points) a.push_back({p.x, p.y});
  return a;
}

nlohmann::ordered_json run_json(const SimulationRun& r) {
  return {{"index", r.index},
          {"seed", r.seed},
          {"status", to_string(r.status)},
          {"final_time", r.final_time},
          {"explored_fraction", r.explored_fraction},
          {"milestones", milestones_json(r.milestones)},
          {"mapping_updates", r.mapping_updates},
          {"starts", point_list(r.starts)},
          {"final_positions", point_list(r.final_positions)},
          {"counterexample", r.counterexample}};
}

nlohmann::ordered_json simulation_json(const SimulationReport& s, const RunConfig& config,
                                       int robots) {
  nlohmann::ordered_json j;
  j["runs"] = s.runs;
  j["explored"] = s.explored;
  j["stalled"] = s.stalled;
  j["t_max"] = s.t_max;
  j["failed"] = s.failed;
  j["counterexamples"] = nlohmann::ordered_json::array();
  for (const std::size_t k : s.counterexamples) {
    const SimulationRun& r = s.results[k];
    j["counterexamples"].push_back({{"seed", r.seed},
                                    {"status", to_string(r.status)},
                                    {"index", r.index},
                                    {"final_time", r.final_time},
                                    {"explored_fraction", r.explored_fraction},
                                    {"final_positions", point_list(r.final_positions)},
                                    {"config", config_to_json(simulation_config(config, robots, k))}});
  }
  j["base_seed"] = s.base_seed;
  j["seed_rule"] = "seed of run k = base_seed + k (mod 2^64), k = 0 … runs − 1";
  j["stalled_positions"] = nlohmann::ordered_json::array();
  for (const SimulationRun& r : s.results) {
    if (r.status == RunStatus::kStalled) {
      j["stalled_positions"].push_back(
          {{"seed", r.seed}, {"positions", point_list(r.final_positions)}});
    }
  }
  j["results"] = nlohmann::ordered_json::array();
  for (const SimulationRun& r : s.results) j["results"].push_back(run_json(r));
  return j;
}

nlohmann::ordered_json verify_json(const PolygonMap& map, const RunConfig& config, int robots,
                                   const TheoremPrediction& p,
                                   const std::optional<SimulationReport>& sim) {
  nlohmann::ordered_json j;
  j["map"] = map.name;
  j["robots"] = robots;
  j["integration_range"] = config.integration_range;
  j["sensing_range"] = config.sensing_range;
  j["epsilon"] = config.epsilon;
  j["strategy"] = to_string(config.strategy);
  j["time"] = to_string(config.time);
  j["dynamics"] = to_string(config.dynamics);
  j["stall_escape"] = to_string(config.separatrix.stall_escape);
  j["integration_range_min"] = p.bounds.integration_range_min;
  j["integration_range_max"] = optional_json(p.bounds.integration_range_max);
  j["sensing_range_min"] = p.bounds.sensing_range_min;
  j["time_optimal_iterations"] = optional_json(p.bounds.time_optimal_iterations);
  j["conditions"] = conditions_json(p.bounds);
  j["conditions_hold"] = p.conditions_hold;
  j["loop_in_scope"] = p.loop_in_scope;
  j["theorem"] = p.theorem;
  j["prediction"] = to_string(p.prediction);
  j["reasons"] = p.reasons;
  j["notes"] = p.notes;
  if (sim) j["simulation"] = simulation_json(*sim, config, robots);
  j["config"] = config_to_json(config);
  return j;
}

std::string optional_time(const std::optional<double>& t) { return t ? fixed(*t, 2) : "-"; }

std::string point_text(const std::vector<Vec2>& points) {
  std::string s;
  for (const Vec2& p : points) {
    s += (s.empty() ? "(" : " (") + fixed(p.x, 3) + ", " + fixed(p.y, 3) + ")";
  }
  return s;
}

void print_text(const PolygonMap& map, const RunConfig& config, int robots,
                const TheoremPrediction& p, const std::optional<SimulationReport>& sim) {
  std::cout << "map " << map.name << ", N = " << robots << ", r̄ = "
            << fixed(config.integration_range, 4) << " m, r = " << fixed(config.sensing_range, 4)
            << " m, ε = " << fixed(config.epsilon, 4) << " m; " << to_string(config.strategy)
            << ", " << to_string(config.time) << " time, " << to_string(config.dynamics)
            << ", stall escape " << to_string(config.separatrix.stall_escape) << "\n";
  if (p.bounds.integration_range_max) {
    std::cout << "r̄_max = " << fixed(*p.bounds.integration_range_max, 4) << " m\n";
  }
  std::cout << "r_min = " << fixed(p.bounds.sensing_range_min, 4) << " m\n";
  if (p.bounds.time_optimal_iterations) {
    std::cout << "time-optimal bound = " << fixed(*p.bounds.time_optimal_iterations, 2) << " "
              << (config.time == TimeMode::kDiscrete ? "iterations" : "s") << " (5.4/5.5)\n";
  }
  for (const Condition& c : p.bounds.conditions) {
    std::cout << "(" << c.equation << ") " << c.quantity << " " << fixed(c.value, 4) << " "
              << c.relation << " " << fixed(c.limit, 4) << ": " << (c.holds ? "holds" : "FAILS")
              << "\n";
  }
  if (p.prediction == Prediction::kComplete) {
    std::cout << "prediction: complete exploration guaranteed (" << p.theorem << ")\n";
  } else {
    std::cout << "prediction: complete exploration not guaranteed\n";
    for (const std::string& r : p.reasons) std::cout << "  because " << r << "\n";
  }
  for (const std::string& n : p.notes) std::cout << "note: " << n << "\n";
  if (!sim) return;
  std::cout << "simulation: " << sim->runs << " runs from random starts, seeds " << sim->base_seed
            << " + k: " << sim->explored << " explored, " << sim->stalled << " stalled, "
            << sim->t_max << " t_max, " << sim->failed << " failed\n";
  for (const SimulationRun& r : sim->results) {
    std::cout << "run " << r.index << " seed " << r.seed << ": " << to_string(r.status)
              << ", t = " << fixed(r.final_time, 2) << ", explored "
              << fixed(r.explored_fraction, 6) << ", t90 = " << optional_time(r.milestones[0])
              << ", t100 = " << optional_time(r.milestones[3]);
    if (r.status != RunStatus::kExplored) std::cout << ", at " << point_text(r.final_positions);
    std::cout << "\n";
  }
  for (const std::size_t k : sim->counterexamples) {
    const SimulationRun& r = sim->results[k];
    std::cout << "counterexample: seed " << r.seed << ", " << to_string(r.status)
              << " at t = " << fixed(r.final_time, 2) << " with " << fixed(r.explored_fraction, 6)
              << " explored although every condition holds; config "
              << json_text(config_to_json(simulation_config(config, robots, k))) << "\n";
  }
}

void verify(VerifyFlags f) {
  // MAP goes through the config reader like a flag (the file's `map` is overridden).
  f.config.fields["map"] = f.map;
  if (f.simulate < 0 || f.simulate > kMaxSimulations) {
    throw InputError("", "--simulate",
                     "must be an integer from 0 to " + std::to_string(kMaxSimulations) +
                         ", got " + std::to_string(f.simulate));
  }
  RunConfig config = assemble_config(f.config);
  config.out.clear();  // K runs write no traces or pictures and keep no mapping log
  config.svg.clear();
  config.record_mapping_log = false;
  if (!config.robots) throw InputError("command line", "--robots", "is required");
  const int robots = *config.robots;

  const PolygonMap map = load_map_reporting(config.map);
  const MapFacts facts = analyse_map(map).facts();
  TheoremPrediction prediction;
  try {
    prediction = predict_exploration(facts, config, robots, f.robot_diameter);
  } catch (const InputError& e) {
    throw InputError("", "--" + e.path(), e.fault());  // name the flag as typed
  }
  for (const Condition& c : prediction.bounds.conditions) {
    if (!c.holds) {
      std::cerr << "discoverage: warning: condition (" << c.equation << ") fails: " << c.quantity
                << " " << c.value << " is not " << c.relation << " " << c.limit << "\n";
    }
  }
  std::optional<SimulationReport> sim;
  if (f.simulate > 0) {
    if (const std::string why = explored_set_limit_violation(map); !why.empty()) {
      throw InputError(config.map, "", "cannot be explored: " + why);
    }
    const MapIndices indices(map);
    sim = simulate_exploration(config, indices, robots, static_cast<std::size_t>(f.simulate),
                               prediction.conditions_hold);
  }
  if (f.json) {
    std::cout << json_text(verify_json(map, config, robots, prediction, sim), 2) << "\n";
  } else {
    print_text(map, config, robots, prediction, sim);
  }
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto f = std::make_shared<VerifyFlags>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Theorem conditions, their prediction, and seeded runs that test it");
  cmd->add_option("map", f->map, "Map file")->required();
  cmd->add_option("--robot-diameter", f->robot_diameter,
                  "Robot diameter [m]: adds (4.8) (convex) or (4.26) (nonconvex)");
  cmd->add_option("--simulate", f->simulate,
                  "K seeded runs from random starts (run k has seed S + k)");
  cmd->add_flag("--json", f->json, "Machine-readable output");
  // --config and the run flags (--seed, --epsilon, --strategy, --time, --t-max, ...). MAP
  // is positional, N, r̄ and r are required, the starts are random (no --start), and no
  // trace, picture or mapping log is kept (no --out, --svg, --record-mapping-log).
  add_run_config_flags(*cmd, f->config, {"map", "start", "out", "svg", "record_mapping_log"});
  cmd->get_option("--robots")->required();
  cmd->get_option("--integration-range")->required();
  cmd->get_option("--sensing-range")->required();
  cmd->callback([f] { verify(*f); });
}

}  // namespace dcv::cli
