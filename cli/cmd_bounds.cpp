// `discoverage bounds MAP --robots N --integration-range R [...]`: the conditions of the
// convergence theorems (eq. 4.8–4.10, 4.26, 4.28–4.31) and the time-optimal bound
// (5.4/5.5) on this map. A failing condition is a warning (exit 0), not an error.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli_common.h"
#include "commands.h"
#include "dcv/maps/input_error.h"

namespace dcv::cli {
namespace {

struct BoundsOptions {
  std::string map;
  int robots = 0;
  double integration_range = 0.0;
  std::optional<double> sensing_range;
  double epsilon = 0.0;
  std::optional<double> robot_diameter;
  std::optional<double> speed;
  bool json = false;
};

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

nlohmann::ordered_json bounds_json(const PolygonMap& map, const BoundsOptions& opt,
                                   const RangeBounds& b) {
  nlohmann::ordered_json j;
  j["map"] = map.name;
  j["robots"] = opt.robots;
  j["integration_range"] = opt.integration_range;
  j["sensing_range"] = optional_json(opt.sensing_range);
  j["epsilon"] = opt.epsilon;
  j["integration_range_min"] = b.integration_range_min;
  j["integration_range_max"] = optional_json(b.integration_range_max);
  j["sensing_range_min"] = b.sensing_range_min;
  j["time_optimal_iterations"] = optional_json(b.time_optimal_iterations);
  j["conditions"] = conditions_json(b);
  j["notes"] = b.notes;
  return j;
}

void print_text(const PolygonMap& map, const BoundsOptions& opt, const RangeBounds& b) {
  std::cout << "map " << map.name << ", N = " << opt.robots
            << ", r̄ = " << fixed(opt.integration_range, 4) << " m, ε = " << fixed(opt.epsilon, 4)
            << " m\n";
  std::cout << "r̄_min = " << fixed(b.integration_range_min, 4) << " m\n";
  if (b.integration_range_max) {
    std::cout << "r̄_max = " << fixed(*b.integration_range_max, 4) << " m\n";
  }
  std::cout << "r_min = " << fixed(b.sensing_range_min, 4) << " m\n";
  if (b.time_optimal_iterations) {
    std::cout << "time-optimal bound = " << fixed(*b.time_optimal_iterations, 2)
              << " iterations (s at v per second)\n";
  }
  for (const Condition& c : b.conditions) {
    std::cout << "(" << c.equation << ") " << c.quantity << " " << fixed(c.value, 4) << " "
              << c.relation << " " << fixed(c.limit, 4) << ": " << (c.holds ? "holds" : "FAILS")
              << "\n";
  }
  for (const std::string& n : b.notes) std::cout << "note: " << n << "\n";
}

}  // namespace

void add_bounds_command(CLI::App& app) {
  auto opt = std::make_shared<BoundsOptions>();
  CLI::App* cmd =
      app.add_subcommand("bounds", "Evaluate the theorems' range conditions on a map");
  cmd->add_option("map", opt->map, "Map file")->required();
  cmd->add_option("--robots,-N", opt->robots, "Number of robots N")->required();
  cmd->add_option("--integration-range", opt->integration_range, "Integration range r̄ [m]")
      ->required();
  cmd->add_option("--sensing-range", opt->sensing_range, "Sensing range r [m]");
  cmd->add_option("--epsilon", opt->epsilon, "ε-contraction [m] (default 0)");
  cmd->add_option("--robot-diameter", opt->robot_diameter, "Robot diameter [m]");
  cmd->add_option("--speed", opt->speed, "Speed v [m per iteration]");
  cmd->add_flag("--json", opt->json, "Machine-readable output");
  cmd->callback([opt] {
    const PolygonMap map = load_map_reporting(opt->map);
    BoundsQuery q;
    q.robots = opt->robots;
    q.integration_range = opt->integration_range;
    q.sensing_range = opt->sensing_range;
    q.epsilon = opt->epsilon;
    q.robot_diameter = opt->robot_diameter;
    q.speed = opt->speed;
    const MapFacts facts = analyse_map(map).facts();
    RangeBounds b;
    try {
      b = evaluate_range_bounds(facts, q);
    } catch (const InputError& e) {
      throw InputError("", "--" + e.path(), e.fault());  // name the flag as typed
    }
    for (const Condition& c : b.conditions) {
      if (!c.holds) {
        std::cerr << "discoverage: warning: condition (" << c.equation << ") fails: "
                  << c.quantity << " " << c.value << " is not " << c.relation << " " << c.limit
                  << "\n";
      }
    }
    if (opt->json) {
      std::cout << json_text(bounds_json(map, *opt, b), 2) << "\n";
    } else {
      print_text(map, *opt, b);
    }
  });
}

}  // namespace dcv::cli
