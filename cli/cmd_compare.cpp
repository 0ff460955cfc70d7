// `discoverage compare --config RUN.json [--steps 0.05,0.1,0.2,0.4] [--json] [--svg F]`: the
// continuous loop and the discrete iteration (one per step, τ = step / v) from the same
// starts, side by side: milestones, path lengths, the explored fraction and H over time, the
// largest distance between the trajectories before they part, and the discrete Lyapunov rise
// share (docs/compare.md; the definitions are in dcv/analysis/time_mode_comparison.h).

#include <CLI/CLI.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/analysis/time_mode_comparison.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/integrators/start_positions.h"
#include "dcv/maps/input_error.h"
#include "line_plot_svg.h"
#include "run_config_json.h"
#include "run_flags.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

/// More steps than this make a table nobody reads and a run that takes an afternoon.
constexpr std::size_t kMaxSteps = 16;
/// The config reader's limit on speeds (docs/run-config.md, "Limits").
constexpr double kMaxStep = 1e7;

struct CompareFlags {
  RunFlags config;
  std::string steps = "0.05,0.1,0.2,0.4";
  std::string svg;
  bool json = false;
};

/// "0.05,0.1" → {0.05, 0.1}: each a whole finite number in (0, 1e7].
std::vector<double> parse_steps(const std::string& text) {
  std::vector<double> steps;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() ||
        !std::isfinite(v) || v <= 0.0 || v > kMaxStep) {
      throw InputError("", "--steps",
                       "must be a comma-separated list of step lengths in (0, 1e7] m, got '" +
                           item + "' in '" + text + "'");
    }
    steps.push_back(v);
    if (steps.size() > kMaxSteps) {
      throw InputError("", "--steps", "lists more than " + std::to_string(kMaxSteps) + " steps");
    }
    if (end == text.size()) break;
    begin = end + 1;
  }
  return steps;
}

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

nlohmann::ordered_json point_list(const std::vector<Vec2>& points) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Vec2& p : points) a.push_back({p.x, p.y});
  return a;
}

/// One loop's run into `j` (after the keys already there).
void write_mode(nlohmann::ordered_json& j, const ModeRun& m) {
  j["status"] = to_string(m.status);
  j["status_message"] = m.status_message;
  j["milestones"] = milestones_json(m.milestones);  // in seconds
  j["final_time"] = m.final_time;
  j["explored_fraction"] = m.explored_fraction;
  j["path_length"] = m.path_length;
  j["path_lengths"] = m.path_lengths;
  j["steps"] = m.steps;
  j["rhs_evaluations"] = m.rhs_evaluations;
  j["mapping_updates"] = m.mapping_updates;
  j["snapshot_rebuilds"] = m.snapshot_rebuilds;
  j["final_positions"] = point_list(m.final_positions);
  j["lyapunov_rise_share"] = optional_json(m.lyapunov.rise_share);
  j["lyapunov_rise_share_completed"] = optional_json(m.lyapunov.completed_rise_share);
  j["lyapunov"] = {{"objective", m.lyapunov.objective},
                   {"decrease_claimed", m.lyapunov.decrease_claimed},
                   {"intervals", m.lyapunov.intervals},
                   {"flow_violations", m.lyapunov.flow_violations},
                   {"completed_violations", m.lyapunov.completed_violations},
                   {"largest_flow_increase", m.lyapunov.largest_flow_increase}};
  nlohmann::ordered_json t = nlohmann::ordered_json::array();
  nlohmann::ordered_json f = nlohmann::ordered_json::array();
  nlohmann::ordered_json h = nlohmann::ordered_json::array();
  for (const ComparisonSample& s : m.samples) {
    t.push_back(s.t);
    f.push_back(s.explored_fraction);
    h.push_back(s.H);
  }
  j["samples"] = {{"t", t}, {"explored_fraction", f}, {"H", h}};
}

nlohmann::ordered_json compare_json(const PolygonMap& map, const RunConfig& config,
                                    const TimeModeComparison& c) {
  nlohmann::ordered_json j;
  j["map"] = map.name;
  j["speed"] = c.speed;
  j["starts"] = point_list(c.starts);
  write_mode(j["continuous"], c.continuous);
  j["discrete"] = nlohmann::ordered_json::array();
  for (const DiscreteComparison& d : c.discrete) {
    nlohmann::ordered_json e;
    e["step"] = d.step;
    e["tau"] = d.tau;
    e["iterations"] = d.run.steps;
    write_mode(e, d.run);
    const TrajectoryDistance& t = d.trajectory;
    e["trajectory"] = {{"parting_threshold", t.threshold},
                       {"parting_time", optional_json(t.parting_time)},
                       {"max_distance_before_parting", t.max_distance_before_parting},
                       {"max_distance_time", t.max_distance_time},
                       {"compared_until", t.compared_until},
                       {"compared_times", t.compared_times}};
    j["discrete"].push_back(std::move(e));
  }
  j["definitions"] = {
      {"tau", "s per iteration: step / speed; discrete times are iterations × tau"},
      {"path_length", "m, sum over the robots of the polyline through the mapping log's "
                      "positions (one per snapshot rebuild), jumps included, to the final "
                      "position"},
      {"parting_time", "s, the first t = k·tau at which the largest distance between a robot "
                       "and its twin of the continuous run exceeds the parting threshold r̄ "
                       "(null: never, up to compared_until)"},
      {"max_distance_before_parting", "m, the largest of those distances before parting_time"},
      {"lyapunov_rise_share", "flow_violations / intervals of analyse_lyapunov: the share of "
                              "iterations (continuous: integrator steps) in which H rose by more "
                              "than the quadrature's error bound within a frozen snapshot"}};
  j["config"] = config_to_json(config);
  return j;
}

std::string cell(const std::optional<double>& v, int digits) {
  return v ? fixed(*v, digits) : "-";
}

void print_text(const PolygonMap& map, const RunConfig& config, const TimeModeComparison& c) {
  std::cout << "map " << map.name << ", " << to_string(config.strategy) << ", "
            << to_string(config.dynamics) << ", N = " << c.starts.size()
            << ", v = " << fixed(c.speed, 4) << " m/s, r̄ = " << fixed(config.integration_range, 4)
            << " m; times in s (discrete: iterations × τ)\n";
  char line[320];
  std::snprintf(line, sizeof line, "%-10s %6s %6s %-9s %8s %8s %8s %8s %8s %9s %8s %10s %9s %8s\n",
                "loop", "step", "tau", "status", "t_end", "t90", "t95", "t98", "t100",
                "path[m]", "explored", "rise share", "parted at", "max d[m]");
  std::cout << line;
  const auto row = [&](const char* name, const std::string& step, const std::string& tau,
                       const ModeRun& m, const std::string& parted, const std::string& dmax) {
    std::snprintf(line, sizeof line,
                  "%-10s %6s %6s %-9s %8s %8s %8s %8s %8s %9s %8s %10s %9s %8s\n", name,
                  step.c_str(), tau.c_str(), to_string(m.status), fixed(m.final_time, 2).c_str(),
                  cell(m.milestones[0], 2).c_str(), cell(m.milestones[1], 2).c_str(),
                  cell(m.milestones[2], 2).c_str(), cell(m.milestones[3], 2).c_str(),
                  fixed(m.path_length, 2).c_str(), fixed(m.explored_fraction, 6).c_str(),
                  cell(m.lyapunov.rise_share, 4).c_str(), parted.c_str(), dmax.c_str());
    std::cout << line;
  };
  row("continuous", "-", "-", c.continuous, "-", "-");
  for (const DiscreteComparison& d : c.discrete) {
    row("discrete", fixed(d.step, 3), fixed(d.tau, 3), d.run, cell(d.trajectory.parting_time, 2),
        fixed(d.trajectory.max_distance_before_parting, 4));
  }
  std::cout << "rise share: iterations (continuous: steps) with H rising in a frozen snapshot; "
               "parted at: first time a robot is farther than r̄ from its continuous twin\n";
}

/// The explored fraction (left axis, solid) and H (right axis, dashed) of every run.
std::string comparison_svg(const PolygonMap& map, const RunConfig& config,
                           const TimeModeComparison& c) {
  static const char* colours[] = {"#000000", "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                  "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};
  LinePlot plot;
  plot.title = map.name + ": " + to_string(config.strategy) + ", continuous vs discrete time";
  plot.x_label = "t [s]";
  plot.y_label = "explored fraction (solid)";
  plot.y2_label = "H (dashed)";
  const auto add = [&](const std::string& name, const ModeRun& m, std::size_t k) {
    PlotSeries f, h;
    f.label = name + " explored";
    h.label = name + " H";
    f.color = h.color = colours[k % (sizeof colours / sizeof *colours)];
    h.right_axis = true;
    h.dashed = true;
    for (const ComparisonSample& s : m.samples) {
      f.x.push_back(s.t);
      f.y.push_back(s.explored_fraction);
      h.x.push_back(s.t);
      h.y.push_back(s.H);
    }
    plot.series.push_back(std::move(f));
    plot.series.push_back(std::move(h));
  };
  add("continuous", c.continuous, 0);
  for (std::size_t k = 0; k < c.discrete.size(); ++k) {
    add("step " + fixed(c.discrete[k].step, 3) + " m", c.discrete[k].run, k + 1);
  }
  return render_line_plot(plot);
}

void compare(const CompareFlags& f) {
  const std::vector<double> steps = parse_steps(f.steps);
  if (!f.svg.empty()) {  // before the runs, which may take minutes (written atomically after)
    const std::filesystem::path dir = std::filesystem::path(f.svg).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir)) {
      throw InputError(f.svg, "", "cannot be written: directory " + dir.string() + " does not exist");
    }
  }
  const RunConfig config = assemble_config(f.config);
  const PolygonMap map = load_map_reporting(config.map);
  if (const std::string why = explored_set_limit_violation(map); !why.empty()) {
    throw InputError(config.map, "", "cannot be explored: " + why);
  }
  const MapIndices indices(map);
  // The same starts for every run: the config's, the map's, or the random ones of its seed.
  const std::vector<Vec2> starts =
      start_positions(config, indices, f.config.config.empty() ? "command line" : f.config.config);
  TimeModeComparison c;
  try {
    c = compare_time_modes(config, indices, starts, steps);
  } catch (const InputError& e) {
    throw InputError("", "--" + e.path(), e.fault());  // --steps, --dynamics
  }
  if (!f.svg.empty()) write_file_atomically(f.svg, comparison_svg(map, config, c));
  if (f.json) {
    std::cout << json_text(compare_json(map, config, c), 2) << "\n";
  } else {
    print_text(map, config, c);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto f = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Continuous against discrete time from the same starts, per step length");
  // --config and the run flags; `time` is both, the mapping log is always recorded, and the
  // runs write no trace or picture (--svg is the comparison's plot).
  add_run_config_flags(*cmd, f->config, {"time", "record_mapping_log", "out", "svg"});
  cmd->add_option("--steps", f->steps,
                  "Discrete step lengths [m per iteration], comma-separated; τ = step / v")
      ->capture_default_str();
  cmd->add_option("--svg", f->svg, "Plot of the explored fraction and H over time (SVG)");
  cmd->add_flag("--json", f->json, "Machine-readable output");
  cmd->callback([f] { compare(*f); });
}

}  // namespace dcv::cli
