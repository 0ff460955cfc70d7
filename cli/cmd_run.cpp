// `discoverage run --config RUN.json [flags]`: one exploration run (docs/cli.md,
// docs/run-config.md). Flags override the config file's values; the trace is written
// atomically (docs/trace-format.md) and the picture in the style of Fig. 4.14 / 5.4.
// Exit 0 whatever the run's status, 2 for bad input, 1 for an internal failure.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "atomic_file.h"
#include "dcv/analysis/lyapunov.h"
#include "lyapunov_json.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/integrators/run_config_fields.h"
#include "dcv/maps/input_error.h"
#include "run_config_json.h"
#include "run_flags.h"
#include "svg_picture.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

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
    robot.failed = !samples.empty() && samples.back().robots[i].failed;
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

/// `run`'s flags: the config's (run_flags.h) and its own.
struct RunCommandFlags {
  RunFlags config;
  std::optional<double> progress;  ///< simulated time between progress lines on stderr
  /// --analyse: record the mapping log and write the Lyapunov analysis into the trace.
  bool analyse = false;
};

void run(const RunCommandFlags& command_flags) {
  const RunFlags& flags = command_flags.config;
  RunConfig config = assemble_config(flags);
  if (command_flags.analyse) {
    config.record_mapping_log = true;
    validate(config, flags.config.empty() ? std::string("command line") : flags.config);
  }
  const PolygonMap map = load_map_reporting(config.map);
  if (const std::string why = explored_set_limit_violation(map); !why.empty()) {
    throw InputError(config.map, "", "cannot be explored: " + why);
  }
  const MapIndices indices(map);
  const std::vector<Vec2> starts =
      start_positions(config, indices, flags.config.empty() ? "command line" : flags.config);
  const auto begin = std::chrono::steady_clock::now();
  ExplorationResult result =
      run_exploration(config, indices, starts, progress_observer(command_flags.progress, begin));
  result.trace.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const Trace& tr = result.trace;
  std::optional<LyapunovReport> lyapunov;
  if (command_flags.analyse && tr.mapping_log.size() >= 2) {
    lyapunov = analyse_lyapunov(config, indices, tr.mapping_log);
  }
  if (!config.out.empty()) {
    nlohmann::ordered_json j = trace_to_json(config, map, tr);
    if (lyapunov) j["analysis"]["lyapunov"] = lyapunov_json(*lyapunov);
    write_file_atomically(config.out, json_text(j, 1) + "\n");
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
  if (lyapunov) {
    std::cout << "lyapunov: intervals " << lyapunov->intervals << ", flow violations "
              << lyapunov->flow_violations << ", largest flow increase "
              << lyapunov->largest_flow_increase << ", jumps " << lyapunov->jumps.count
              << " (positive " << lyapunov->jumps.positive << ")\n";
  }
  if (tr.status == RunStatus::kSolverFailure) {
    std::cerr << "discoverage: warning: solver failure: " << tr.status_message << "\n";
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto f = std::make_shared<RunCommandFlags>();
  CLI::App* cmd = app.add_subcommand("run", "Run an exploration (trace JSON and SVG picture)");
  // --config and one flag per config field (run_flags.h); a flag overrides the file's value.
  add_run_config_flags(*cmd, f->config);
  cmd->add_option("--progress", f->progress,
                  "A progress line on stderr every T of simulated time [s or iterations]");
  cmd->add_flag("--analyse", f->analyse,
                "Record the mapping log and write the Lyapunov analysis into the trace "
                "(docs/analysis.md)");
  cmd->callback([f] { run(*f); });
}

}  // namespace dcv::cli
