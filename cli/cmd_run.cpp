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
#include "cli_common.h"
#include "commands.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/integrators/run_config_fields.h"
#include "dcv/maps/input_error.h"
#include "run_config_json.h"
#include "svg_picture.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

struct RunFlags {
  std::string config;
  /// The raw text of every field's flag that was given, by the field's key
  /// (run_config_fields.h); std::map: the references CLI11 holds stay valid.
  std::map<std::string, std::optional<std::string>> fields;
  std::vector<std::string> start;  ///< --start x,y (repeatable)
  std::optional<double> progress;  ///< simulated time between progress lines on stderr
};

/// `sensing_range` → `--sensing-range`, `solver.max_step` → `--solver.max-step`.
std::string flag_name(const char* key) {
  std::string flag = std::string("--") + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

/// One flag per field of run_config_fields.h (a visitor).
class FlagRegistrar {
 public:
  FlagRegistrar(CLI::App& cmd, RunFlags& flags) : cmd_(cmd), flags_(flags) {}
  void text(const FieldSpec& f, const std::string&) { add(f, f.help); }
  template <class E>
  void choice(const FieldSpec& f, E, NameTable<E> names) {
    std::string help = std::string(f.help) + ": " + names_list(names);
    add(f, help);
  }
  void number(const FieldSpec& f, double) { add(f, f.help); }
  void integer(const FieldSpec& f, int) { add(f, f.help); }
  void seed(const FieldSpec& f, std::uint64_t) { add(f, f.help); }
  void robot_count(const FieldSpec& f, const std::optional<int>&) {
    cmd_.add_option(flag_name(f.key) + ",-N", flags_.fields[f.key], f.help);
  }
  void points(const FieldSpec& f, const std::vector<Vec2>&) {
    cmd_.add_option(flag_name(f.key), flags_.start, f.help);
  }

 private:
  void add(const FieldSpec& f, const std::string& help) {
    cmd_.add_option(flag_name(f.key), flags_.fields[f.key], help);
  }
  CLI::App& cmd_;
  RunFlags& flags_;
};

Vec2 parse_point(const std::string& text, std::size_t index);

/// The flags given, as a JSON object of the config's keys (a visitor): applied on top of
/// the config file by the same reader, so flags obey the same types and limits.
class FlagOverlay {
 public:
  explicit FlagOverlay(const RunFlags& flags) : flags_(flags) {}
  void text(const FieldSpec& f, const std::string&) {
    if (const auto* t = given(f)) slot(f) = *t;
  }
  template <class E>
  void choice(const FieldSpec& f, E, NameTable<E>) {
    if (const auto* t = given(f)) slot(f) = *t;
  }
  void number(const FieldSpec& f, double) { whole<double>(f, "must be a finite number"); }
  void integer(const FieldSpec& f, int) { whole<std::int64_t>(f, "must be an integer"); }
  void robot_count(const FieldSpec& f, const std::optional<int>&) {
    whole<std::int64_t>(f, "must be an integer");
  }
  void seed(const FieldSpec& f, std::uint64_t) {
    whole<std::uint64_t>(f, "must be a non-negative integer");
  }
  void points(const FieldSpec& f, const std::vector<Vec2>&) {
    if (flags_.start.empty()) return;
    nlohmann::json& a = slot(f);
    a = nlohmann::json::array();
    for (std::size_t i = 0; i < flags_.start.size(); ++i) {
      const Vec2 p = parse_point(flags_.start[i], i);
      a.push_back({p.x, p.y});
    }
  }
  nlohmann::json result() && { return std::move(j_); }

 private:
  const std::string* given(const FieldSpec& f) const {
    const auto it = flags_.fields.find(f.key);
    return it == flags_.fields.end() || !it->second ? nullptr : &*it->second;
  }
  /// The flag's whole text as a T (std::from_chars; a double must also be finite) into the
  /// overlay, else InputError naming the flag with `fault`.
  template <class T>
  void whole(const FieldSpec& f, const char* fault) {
    const std::string* t = given(f);
    if (!t) return;
    T v{};
    const auto [end, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
    bool ok = ec == std::errc() && end == t->data() + t->size();
    if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(v);
    if (!ok) {
      throw InputError("command line", flag_name(f.key), std::string(fault) + ", got '" + *t + "'");
    }
    slot(f) = v;
  }
  nlohmann::json& slot(const FieldSpec& f) { return field_slot(j_, f.key); }
  const RunFlags& flags_;
  nlohmann::json j_ = nlohmann::json::object();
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

RunConfig assemble_config(const RunFlags& f) {
  RunConfig c = f.config.empty() ? RunConfig{} : read_config_file(f.config);
  FlagOverlay overlay_builder(f);
  visit_fields(std::as_const(c), overlay_builder);
  const nlohmann::json overlay = std::move(overlay_builder).result();
  // --start without --robots drops the file's robot count; --robots N alone asks for
  // random starts (drops the file's starts).
  const bool robots_given = overlay.contains("robots");
  if (overlay.contains("start") && !robots_given) c.robots.reset();
  if (robots_given && !overlay.contains("start")) c.start.clear();
  apply_config_json(overlay, c, "command line");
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
  // One flag per config field (run_config_fields.h); a flag overrides the file's value.
  FlagRegistrar registrar(*cmd, *f);
  const RunConfig defaults;
  visit_fields(defaults, registrar);
  cmd->add_option("--progress", f->progress,
                  "A progress line on stderr every T of simulated time [s or iterations]");
  cmd->callback([f] { run(*f); });
}

}  // namespace dcv::cli
