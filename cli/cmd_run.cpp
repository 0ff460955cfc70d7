// `discoverage run --config RUN.json [flags]`: one exploration run (docs/cli.md,
// docs/run-config.md). Flags override the config file's values; the trace is written
// atomically (docs/trace-format.md) and the picture in the style of Fig. 4.14 / 5.4.
// Exit 0 whatever the run's status, 2 for bad input, 1 for an internal failure.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/integrators/exploration.h"
#include "dcv/maps/input_error.h"
#include "run_config_json.h"
#include "svg_picture.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

struct RunFlags {
  std::string config;
  std::optional<std::string> map, strategy, dynamics, time, out, svg;
  std::optional<int> robots;
  std::vector<std::string> start;
  std::optional<std::uint64_t> seed;
  std::optional<double> sensing_range, integration_range, epsilon, sigma, theta, speed, gain,
      t_max;
  std::optional<double> progress;  ///< simulated time between progress lines on stderr
};

/// `--progress T`: one line on stderr at the first mapping update at or after every multiple
/// of T (seconds, or iterations in discrete time), for runs that take minutes. Only observes:
/// the run and its trace are the same with or without it.
MappingUpdateObserver progress_observer(const std::optional<double>& every,
                                        std::chrono::steady_clock::time_point begin) {
  if (!every) return {};
  if (!std::isfinite(*every) || !(*every > 0)) {
    throw InputError("command line", "progress", "must be finite and > 0 (simulated time between lines)");
  }
  auto next = std::make_shared<double>(*every);
  auto updates = std::make_shared<std::size_t>(0);
  return [every = *every, next, updates, begin](const MappingUpdate& u) {
    ++*updates;
    if (u.t < *next) return;
    while (*next <= u.t) *next += every;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::cerr << "progress: t = " << fixed(u.t, 2) << ", explored "
              << fixed(u.explored.explored_fraction(), 6) << ", mapping updates " << *updates
              << ", wall " << fixed(wall, 1) << " s" << std::endl;
  };
}

Vec2 parse_point(const std::string& text, std::size_t index) {
  const std::string where = "--start[" + std::to_string(index) + "]";
  std::istringstream in(text);
  double x = 0, y = 0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof()) {
    throw InputError("", where, "must be x,y (two numbers), got '" + text + "'");
  }
  return Vec2{x, y};
}

template <class E>
E parse_enum(const std::string& flag, const std::string& value, std::optional<E> parsed,
             const char* choices) {
  if (!parsed) {
    throw InputError("", flag, "unknown value '" + value + "' (one of " + choices + ")");
  }
  return *parsed;
}

RunConfig assemble_config(const RunFlags& f) {
  RunConfig c = f.config.empty() ? RunConfig{} : read_config_file(f.config);
  if (f.map) c.map = *f.map;
  if (f.strategy) {
    c.strategy = parse_enum("--strategy", *f.strategy, strategy_from_string(*f.strategy),
                            "centroidal, orientation, mindist, coverage-cover, coverage-area, "
                            "coverage-lim");
  }
  if (f.dynamics) {
    c.dynamics = parse_enum("--dynamics", *f.dynamics, dynamics_from_string(*f.dynamics),
                            "normalised, single-integrator");
  }
  if (f.time) {
    c.time = parse_enum("--time", *f.time, time_mode_from_string(*f.time), "continuous, discrete");
  }
  if (f.robots) c.robots = *f.robots;
  if (!f.start.empty()) {
    c.start.clear();
    for (std::size_t i = 0; i < f.start.size(); ++i) c.start.push_back(parse_point(f.start[i], i));
    if (!f.robots) c.robots.reset();
  } else if (f.robots) {
    c.start.clear();  // --robots N alone asks for random starts
  }
  if (f.seed) c.seed = *f.seed;
  if (f.sensing_range) c.sensing_range = *f.sensing_range;
  if (f.integration_range) c.integration_range = *f.integration_range;
  if (f.epsilon) c.epsilon = *f.epsilon;
  if (f.sigma) c.sigma = *f.sigma;
  if (f.theta) c.theta = *f.theta;
  if (f.speed) c.speed = *f.speed;
  if (f.gain) c.gain = *f.gain;
  if (f.t_max) c.t_max = *f.t_max;
  if (f.out) c.out = *f.out;
  if (f.svg) c.svg = *f.svg;
  // The flags obey the same limits as the config file's keys (docs/run-config.md): the
  // assembled config goes once more through the reader. The file's own values passed it
  // already, so a failure here names a flag's field, e.g. "command line: t_max: …".
  {
    RunConfig checked;
    apply_config_json(nlohmann::json::parse(json_text(config_to_json(c))), checked, "command line");
  }
  validate(c, f.config.empty() ? std::string("command line") : f.config);
  return c;
}

Picture make_picture(const PolygonMap& map, const MapIndices& indices, const RunConfig& config,
                     const ExplorationResult& result) {
  Picture pic;
  pic.map = &map;
  for (const ExploredPolygon& p : result.explored.polygons()) {
    std::vector<Ring> rings{p.outer};
    rings.insert(rings.end(), p.holes.begin(), p.holes.end());
    pic.explored.push_back(std::move(rings));
  }
  pic.frontier = result.explored.frontier();
  const GeodesicVoronoi voronoi(indices.geodesic(), result.final_positions);
  for (const std::vector<Ring>& cell : voronoi.cells(0.25)) {
    for (const Ring& ring : cell) pic.cells.push_back(ring);
  }
  const std::vector<TraceSample>& samples = result.trace.samples;
  for (std::size_t i = 0; i < result.final_positions.size(); ++i) {
    PictureRobot robot;
    robot.position = result.final_positions[i];
    for (const TraceSample& s : samples) robot.trajectory.push_back(s.robots[i].position);
    robot.fallback = !samples.empty() && samples.back().robots[i].mode == RobotMode::kFallback;
    pic.robots.push_back(std::move(robot));
  }
  pic.sensing_range = config.sensing_range;
  pic.integration_range = config.integration_range;
  pic.title = map.name + ": " + to_string(config.strategy) + ", " + to_string(config.time) +
              " time, " + to_string(result.trace.status) + " at t = " +
              fixed(result.trace.final_time, 1);
  return pic;
}

std::string optional_time(const std::optional<double>& t) { return t ? fixed(*t, 2) : "-"; }

void run(const RunFlags& flags) {
  const RunConfig config = assemble_config(flags);
  const PolygonMap map = load_map_reporting(config.map);
  if (const std::string why = explored_set_limit_violation(map); !why.empty()) {
    throw InputError(config.map, "", "cannot be explored: " + why);
  }
  const MapIndices indices(map);
  const std::vector<Vec2> starts =
      start_positions(config, indices, flags.config.empty() ? "command line" : flags.config);
  const auto begin = std::chrono::steady_clock::now();
  ExplorationResult result =
      run_exploration(config, indices, starts, progress_observer(flags.progress, begin));
  result.trace.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const Trace& tr = result.trace;
  if (!config.out.empty()) {
    write_file_atomically(config.out, json_text(trace_to_json(config, map, tr), 1) + "\n");
  }
  if (!config.svg.empty()) {
    write_file_atomically(config.svg, render_svg(make_picture(map, indices, config, result)));
  }
  const double fraction = result.explored.explored_fraction();
  std::cout << "status " << to_string(tr.status) << ", t = " << fixed(tr.final_time, 2)
            << ", explored " << fixed(fraction, 6) << ", t90 = " << optional_time(tr.milestones[0])
            << ", t100 = " << optional_time(tr.milestones[3]) << ", mapping updates "
            << tr.solver.mapping_updates << ", steps " << tr.solver.steps
            << ", rhs evaluations " << tr.solver.rhs_evaluations << ", wall "
            << fixed(tr.wall_seconds, 2) << " s\n";
  if (tr.status == RunStatus::kSolverFailure) {
    std::cerr << "discoverage: warning: solver failure: " << tr.status_message << "\n";
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto f = std::make_shared<RunFlags>();
  CLI::App* cmd = app.add_subcommand("run", "Run an exploration (trace JSON and SVG picture)");
  cmd->add_option("--config", f->config, "Run config JSON (docs/run-config.md)");
  cmd->add_option("--map", f->map, "Map file");
  cmd->add_option("--strategy", f->strategy, "centroidal|orientation|mindist|coverage-...");
  cmd->add_option("--robots,-N", f->robots, "Number of robots (random starts in Q_eps)");
  cmd->add_option("--start", f->start, "Start position x,y (repeatable)");
  cmd->add_option("--seed", f->seed, "Seed of random starts and perturbations");
  cmd->add_option("--sensing-range", f->sensing_range, "Sensing range r [m]");
  cmd->add_option("--integration-range", f->integration_range, "Integration range r̄ [m]");
  cmd->add_option("--epsilon", f->epsilon, "ε-contraction [m]");
  cmd->add_option("--sigma", f->sigma, "σ of the density (4.5) [m]");
  cmd->add_option("--theta", f->theta, "θ of the performance function (4.41) [rad]");
  cmd->add_option("--speed", f->speed, "Speed v [m/s or m per iteration]");
  cmd->add_option("--gain", f->gain, "Gain k of u = -k dH/dp");
  cmd->add_option("--dynamics", f->dynamics,
                  "normalised|single-integrator|unicycle|double-integrator");
  cmd->add_option("--time", f->time, "continuous|discrete");
  cmd->add_option("--t-max", f->t_max, "End time [s or iterations]");
  cmd->add_option("--out", f->out, "Trace file (JSON)");
  cmd->add_option("--svg", f->svg, "Picture file (SVG)");
  cmd->add_option("--progress", f->progress,
                  "A progress line on stderr every T of simulated time [s or iterations]");
  cmd->callback([f] { run(*f); });
}

}  // namespace dcv::cli
