// `discoverage field`: the vector field −∂H_i/∂p of a strategy at one state, its critical
// points classified by the Hessian (4.12), the separatrix (Fig. 4.7) and, with
// --assumption, Assumption 4.2 measured (docs/field.md, docs/field.schema.json). The state is
// a JSON file of sensing positions and robot positions, or a time of a trace recorded with
// its mapping log. Exit 0, 2 for bad input (one line naming the file or flag and the fault),
// 1 for an internal failure.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "atomic_file.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/analysis/replay.h"
#include "dcv/analysis/vector_field.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/centroidal.h"
#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/integrators/run_config_fields.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "dcv/maps/map_limits.h"
#include "field_svg.h"
#include "run_config_json.h"
#include "run_flags.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

using Json = nlohmann::ordered_json;

/// At most this many sensing positions in a state file (each is a visibility polygon).
constexpr std::size_t kMaxSensed = 100000;

struct FieldFlags {
  RunFlags config;
  std::string state;
  std::string trace;
  std::optional<double> at;
  std::vector<std::size_t> robots;
  double resolution = 0.25;
  bool json = false;
  std::string out;
  std::string svg;
  std::string arrows = "normalised";
  bool assumption = false;
  std::optional<double> critical_threshold;
  double hessian_step = 0.0;
  double hessian_tolerance = 1e-3;
  double ridge_angle = 60.0;
  double assumption_step = 0.0;
};

/// The state evaluated, with what keeps its references alive.
struct FieldState {
  RunConfig config;
  std::string map_file;
  std::unique_ptr<PolygonMap> map;
  std::unique_ptr<MapIndices> indices;
  std::unique_ptr<TraceFile> trace;          // trace mode
  std::unique_ptr<MappingLogReplay> replay;  // trace mode
  std::unique_ptr<ExploredSet> explored;     // state mode
  std::unique_ptr<WorldSnapshot> snapshot;   // state mode
  const WorldSnapshot* view_snapshot = nullptr;
  const ExploredSet* explored_set = nullptr;
  std::vector<Vec2> positions;
  std::vector<double> headings;
  Json source;
};

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string point_text(Vec2 p) { return "(" + fixed(p.x, 4) + ", " + fixed(p.y, 4) + ")"; }

Json point_json(Vec2 p) { return Json::array({p.x, p.y}); }

// ------------------------------------------------------------------ the state file

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be read (no such file or no permission)");
  std::ostringstream s;
  s << in.rdbuf();
  if (!in.good() && !in.eof()) throw InputError(path, "", "cannot be read");
  return s.str();
}

Vec2 state_point(const nlohmann::json& j, const std::string& file, const std::string& path) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw InputError(file, path, "must be [x, y] (two numbers)");
  }
  const Vec2 p{j[0].get<double>(), j[1].get<double>()};
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > kMaxCoordinate ||
      std::abs(p.y) > kMaxCoordinate) {
    throw InputError(file, path, "coordinates must be finite and within ±1e6 m");
  }
  return p;
}

std::vector<Vec2> state_points(const nlohmann::json& doc, const std::string& file,
                               const char* key, std::size_t at_most) {
  if (!doc.contains(key)) throw InputError(file, key, "is required (an array of [x, y])");
  const nlohmann::json& a = doc.at(key);
  if (!a.is_array()) throw InputError(file, key, "must be an array of [x, y]");
  if (a.size() > at_most) {
    throw InputError(file, key, "has " + std::to_string(a.size()) + " points, at most " +
                                    std::to_string(at_most));
  }
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < a.size(); ++k) {
    points.push_back(state_point(a[k], file, std::string(key) + "[" + std::to_string(k) + "]"));
  }
  return points;
}

/// `{"sensed": [[x, y], …], "robots": [[x, y], …], "headings": [δ, …]}` (headings optional).
void read_state_file(FieldState& s, const std::string& file) {
  const nlohmann::json doc = parse_json_input(read_text(file), file);
  if (!doc.is_object()) throw InputError(file, "", "must be a JSON object with sensed and robots");
  for (const auto& [key, value] : doc.items()) {
    if (key != "sensed" && key != "robots" && key != "headings") {
      throw InputError(file, key, "unknown key (expected sensed, robots, headings)");
    }
  }
  const std::vector<Vec2> sensed = state_points(doc, file, "sensed", kMaxSensed);
  s.positions = state_points(doc, file, "robots", static_cast<std::size_t>(config_limits::kMaxRobots));
  if (s.positions.empty()) throw InputError(file, "robots", "must hold at least one robot");
  if (doc.contains("headings")) {
    const nlohmann::json& h = doc.at("headings");
    if (!h.is_array() || h.size() != s.positions.size()) {
      throw InputError(file, "headings", "must be an array of one number per robot");
    }
    for (std::size_t k = 0; k < h.size(); ++k) {
      if (!h[k].is_number() || !std::isfinite(h[k].get<double>())) {
        throw InputError(file, "headings[" + std::to_string(k) + "]", "must be a finite number");
      }
      s.headings.push_back(h[k].get<double>());
    }
  } else {
    s.headings.assign(s.positions.size(), 0.0);
  }
  const ContractedVisibility& cv = s.indices->contracted();
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    const Vec2 p = s.positions[k];
    const std::string path = "robots[" + std::to_string(k) + "]";
    if (cv.locate(p) != Side::kInside) {
      throw InputError(file, path, point_text(p) + " is not inside Q (" + s.map_file + ")");
    }
    if (!in_q_epsilon_for_probe(*s.indices, p, s.config.epsilon)) {
      throw InputError(file, path, point_text(p) + " is within epsilon = " +
                                       fixed(s.config.epsilon, 4) + " m of a wall (not in Q_eps)");
    }
  }
  s.explored = std::make_unique<ExploredSet>(s.indices->map());
  std::vector<Ring> rings;
  for (std::size_t k = 0; k < sensed.size(); ++k) {
    if (cv.locate(sensed[k]) != Side::kInside) {
      throw InputError(file, "sensed[" + std::to_string(k) + "]",
                       point_text(sensed[k]) + " is not inside Q (" + s.map_file + ")");
    }
    rings.push_back(s.indices->visibility().limited_visibility_polygon(
        sensed[k], s.config.sensing_range, s.config.sagitta));
  }
  if (!rings.empty()) s.explored->add_all(rings, sensed);
  s.snapshot = std::make_unique<WorldSnapshot>(
      WorldSnapshot::from_explored_set(*s.indices, *s.explored, s.positions));
  s.view_snapshot = s.snapshot.get();
  s.explored_set = s.explored.get();
  s.source = Json{{"kind", "state"}, {"file", file}, {"sensed", sensed.size()},
                  {"t", nullptr}, {"entry", nullptr}, {"entry_t", nullptr}};
}

// ------------------------------------------------------------------ the trace

void read_trace_state(FieldState& s, const FieldFlags& f) {
  if (!f.config.config.empty()) {
    throw InputError("command line", "--config", "not with --trace: the config is the trace's");
  }
  if (!f.at) throw InputError("command line", "--at", "is required with --trace (a time of the run)");
  if (!std::isfinite(*f.at)) throw InputError("command line", "--at", "must be a finite time");
  s.trace = std::make_unique<TraceFile>(read_trace_file(f.trace));
  const std::vector<MappingLogEntry>& log = s.trace->trace.mapping_log;
  if (log.empty()) {
    throw InputError(f.trace, "mapping_log",
                     "absent: the trace was recorded without --record-mapping-log true");
  }
  s.config = s.trace->config;
  // The flags on top of the trace's config; the map is the trace map's override, and the
  // robots are where the trace puts them.
  apply_flags(s.config, f.config, {"map", "robots", "start"});
  validate(s.config, "command line");
  const auto map_flag = f.config.fields.find("map");
  const std::string map_override =
      map_flag != f.config.fields.end() && map_flag->second ? *map_flag->second : "";
  s.map = std::make_unique<PolygonMap>(load_trace_map(*s.trace, f.trace, map_override));
  s.map_file = map_override.empty() ? s.trace->config.map : map_override;
  s.indices = std::make_unique<MapIndices>(*s.map);
  const std::optional<std::size_t> j = entry_at(log, *f.at);
  if (!j) {
    throw InputError("command line", "--at",
                     "t = " + fixed(*f.at, 4) + " is before the mapping log's first entry (t = " +
                         fixed(log.front().t, 4) + ")");
  }
  const MappingLogEntry& entry = log[*j];
  if (entry.positions.size() != entry.headings.size() || entry.positions.empty()) {
    throw InputError(f.trace, "mapping_log[" + std::to_string(*j) + "]",
                     "positions and headings must name the same robots");
  }
  s.replay = std::make_unique<MappingLogReplay>(s.config, *s.indices, log);
  s.replay->advance_to(*j);
  s.view_snapshot = &s.replay->snapshot();
  s.explored_set = &s.replay->explored();
  s.positions = entry.positions;
  s.headings = entry.headings;
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    if (!in_q_epsilon_for_probe(*s.indices, s.positions[k], s.config.epsilon)) {
      throw InputError(f.trace, "mapping_log[" + std::to_string(*j) + "].positions[" +
                                    std::to_string(k) + "]",
                       point_text(s.positions[k]) + " is not in Q_eps");
    }
  }
  s.source = Json{{"kind", "trace"}, {"file", f.trace}, {"sensed", nullptr}, {"t", *f.at},
                  {"entry", *j}, {"entry_t", entry.t}};
}

// ------------------------------------------------------------------ output

const char* mode_name(RobotMode m) { return m == RobotMode::kExplore ? "explore" : "fallback"; }

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json assumption_statistics_json(const AssumptionStatistics& a) {
  Json over = Json::array();
  for (const Vec2& p : a.over_90_deg) over.push_back(point_json(p));
  return Json{{"max_angle_deg", number_or_null(a.max_angle_deg)},
              {"median_relative_error", number_or_null(a.median_relative_error)},
              {"share_over_90_deg", number_or_null(a.share_over_90_deg)},
              {"median_angle_deg", number_or_null(a.median_angle_deg)},
              {"max_relative_error", number_or_null(a.max_relative_error)},
              {"samples", a.samples},
              {"counted", a.counted},
              {"excluded_voronoi", a.excluded_voronoi},
              {"excluded_unresolved", a.excluded_unresolved},
              {"excluded_fallback", a.excluded_fallback},
              {"over_90_deg", std::move(over)}};
}

Json field_json(const FieldState& s, const FieldAnalysis& fa, const FieldOptions& options,
                const std::vector<Command>& own) {
  const StrategyParameters p = strategy_parameters(s.config);
  Json robots = Json::array();
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const bool evaluated = std::find(fa.robots.begin(), fa.robots.end(), i) != fa.robots.end();
    robots.push_back(Json{{"index", i},
                          {"position", point_json(s.positions[i])},
                          {"heading", s.headings[i]},
                          {"share_length", s.view_snapshot->share(i).length},
                          {"mode", mode_name(own[i].mode)},
                          {"measure", equilibrium_measure(own[i])},
                          {"evaluated", evaluated}});
  }
  Json state = s.source;
  state["robots"] = std::move(robots);
  Json points = Json::array();
  for (const FieldPoint& q : fa.points) {
    Json j{{"position", point_json(q.position)}, {"robot", q.robot},
           {"field", point_json(q.field)},       {"measure", q.measure},
           {"H", q.H},                           {"mode", mode_name(q.mode)}};
    if (q.assumption) {
      const AssumptionSample& a = *q.assumption;
      j["assumption"] = Json{{"analytic", point_json(a.analytic)},
                             {"finite_difference", point_json(a.finite_difference)},
                             {"relative_error", number_or_null(a.relative_error)},
                             {"angle_deg", number_or_null(a.angle_deg)},
                             {"error_bound", a.error_bound},
                             {"counted", a.counted()},
                             {"voronoi_cut", a.voronoi_cut},
                             {"resolved", a.resolved}};
    }
    points.push_back(std::move(j));
  }
  Json critical = Json::array();
  for (const CriticalPoint& c : fa.critical_points) {
    const HessianReport& h = c.hessian;
    critical.push_back(Json{
        {"position", point_json(c.position)},
        {"robot", c.robot},
        {"class", to_string(h.kind)},
        {"eigenvalues", Json::array({h.eigen.values[0], h.eigen.values[1]})},
        {"eigenvectors", Json::array({point_json(h.eigen.vectors[0]), point_json(h.eigen.vectors[1])})},
        {"hessian", Json::array({Json::array({h.hessian.xx, h.hessian.xy}),
                                 Json::array({h.hessian.xy, h.hessian.yy})})},
        {"asymmetry", h.asymmetry},
        {"scale", h.scale},
        {"tolerance", h.tolerance},
        {"measure", c.measure},
        {"one_sided", h.one_sided},
        {"newton_iterations", c.iterations}});
  }
  Json separatrix = Json::array();
  for (const SeparatrixLine& line : fa.separatrix) {
    Json pts = Json::array();
    for (const Vec2& v : line.points) pts.push_back(point_json(v));
    separatrix.push_back(Json{{"robot", line.robot}, {"points", std::move(pts)}});
  }
  Json j{
      {"map", Json{{"name", s.map->name}, {"file", s.map_file}}},
      {"strategy", to_string(s.config.strategy)},
      {"state", std::move(state)},
      {"parameters", Json{{"sensing_range", s.config.sensing_range},
                          {"integration_range", p.integration_range},
                          {"epsilon", p.epsilon},
                          {"sigma", p.sigma},
                          {"sagitta", s.config.sagitta},
                          {"quadrature_relative", p.quadrature.relative}}},
      {"method", Json{{"resolution", fa.grid.spacing},
                      {"critical_threshold", options.critical_threshold},
                      {"hessian_step", fa.hessian_step},
                      {"hessian_relative_tolerance", options.hessian.relative_tolerance},
                      {"hessian_quadrature_relative", options.hessian.quadrature.relative},
                      {"newton_iterations", options.newton_iterations},
                      {"ridge_angle_deg", options.ridge_angle_deg},
                      {"assumption_step", options.assumption ? Json(fa.assumption_step) : Json(nullptr)},
                      {"assumption_quadrature_relative",
                       options.assumption ? Json(options.assumption_options.quadrature.relative)
                                          : Json(nullptr)}}},
      {"grid", Json{{"origin", point_json(fa.grid.origin)},
                    {"spacing", fa.grid.spacing},
                    {"nx", fa.grid.nx},
                    {"ny", fa.grid.ny},
                    {"failed_nodes", fa.failed_nodes},
                    {"points", std::move(points)}}},
      {"critical_points", std::move(critical)},
      {"separatrix", std::move(separatrix)}};
  if (fa.assumption) j["assumption_4_2"] = assumption_statistics_json(*fa.assumption);
  return j;
}

FieldPicture field_picture(const FieldState& s, const FieldAnalysis& fa, ArrowStyle arrows) {
  FieldPicture pic;
  pic.map = s.map.get();
  for (const ExploredPolygon& p : s.explored_set->polygons()) {
    std::vector<Ring> rings{p.outer};
    rings.insert(rings.end(), p.holes.begin(), p.holes.end());
    pic.explored.push_back(std::move(rings));
  }
  pic.frontier = s.view_snapshot->frontier();
  pic.robots = s.positions;
  pic.integration_range = s.config.integration_range;
  pic.spacing = fa.grid.spacing;
  pic.arrows = arrows;
  for (const FieldPoint& q : fa.points) {
    FieldArrow a{q.position, q.field, q.robot, std::numeric_limits<double>::quiet_NaN()};
    if (q.assumption && q.assumption->counted()) a.angle_deg = q.assumption->angle_deg;
    pic.field.push_back(a);
  }
  for (const CriticalPoint& c : fa.critical_points) {
    pic.critical_points.push_back({c.position, to_string(c.hessian.kind)});
  }
  for (const SeparatrixLine& line : fa.separatrix) pic.separatrix.push_back(line.points);
  pic.assumption = fa.assumption.has_value();
  pic.title = s.map->name + ": " + to_string(s.config.strategy) + " field, H = " +
              fixed(fa.grid.spacing, 3) + " m";
  return pic;
}

void print_summary(const FieldState& s, const FieldAnalysis& fa, const FieldOptions& options,
                   double wall) {
  std::ostream& o = std::cout;
  o << "field: " << s.map->name << ", " << to_string(s.config.strategy) << ", ";
  if (s.trace) {
    o << "trace t = " << fixed(s.source["t"].get<double>(), 2) << " (mapping-log entry "
      << s.source["entry"].get<std::size_t>() << " at t = "
      << fixed(s.source["entry_t"].get<double>(), 2) << ")";
  } else {
    o << "state " << s.source["file"].get<std::string>();
  }
  o << ", " << s.positions.size() << " robots, H = " << fixed(fa.grid.spacing, 3) << " m: "
    << fa.points.size() << " nodes";
  if (fa.failed_nodes) o << " (" << fa.failed_nodes << " refused)";
  o << "\n";
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const CriticalPoint& c : fa.critical_points) ++counts[static_cast<int>(c.hessian.kind)];
  o << "critical points: " << fa.critical_points.size() << " (maximum " << counts[0] << ", saddle "
    << counts[1] << ", minimum " << counts[2] << ", degenerate " << counts[3]
    << "; threshold " << options.critical_threshold << " m, Hessian step "
    << fixed(fa.hessian_step, 5) << " m)\n";
  for (const CriticalPoint& c : fa.critical_points) {
    o << "  robot " << c.robot << " at " << point_text(c.position) << ": "
      << to_string(c.hessian.kind) << ", eigenvalues " << c.hessian.eigen.values[0] << ", "
      << c.hessian.eigen.values[1] << " (tolerance " << c.hessian.tolerance << ")\n";
  }
  double length = 0.0;
  for (const SeparatrixLine& line : fa.separatrix) length += polyline_length(line.points);
  o << "separatrix: " << fa.separatrix.size() << " polylines, " << fixed(length, 2) << " m\n";
  if (fa.assumption) {
    const AssumptionStatistics& a = *fa.assumption;
    o << "assumption 4.2: " << a.counted << " of " << a.samples << " nodes counted ("
      << a.excluded_voronoi << " Voronoi-cut, " << a.excluded_unresolved << " unresolved, "
      << a.excluded_fallback << " fallback); max angle " << fixed(a.max_angle_deg, 3)
      << " deg, median relative error " << a.median_relative_error << ", over 90 deg "
      << fixed(100.0 * a.share_over_90_deg, 2) << " % (step " << fa.assumption_step << " m)\n";
  }
  o << "wall " << fixed(wall, 2) << " s\n";
}

void run_field(const FieldFlags& f) {
  const auto begin = std::chrono::steady_clock::now();
  if (f.state.empty() == f.trace.empty()) {
    throw InputError("command line", "--state/--trace", "give exactly one of --state FILE or --trace FILE --at T");
  }
  if (f.at && f.trace.empty()) throw InputError("command line", "--at", "only with --trace");
  if (!std::isfinite(f.resolution) || !(f.resolution > 0)) {
    throw InputError("command line", "--resolution",
                     "must be finite and > 0 (grid spacing in m), got " + number_text(f.resolution));
  }
  if (!std::isfinite(f.hessian_step) || f.hessian_step < 0) {
    throw InputError("command line", "--hessian-step", "must be finite and >= 0 (0: 1e-2·r̄)");
  }
  if (!std::isfinite(f.hessian_tolerance) || !(f.hessian_tolerance > 0)) {
    throw InputError("command line", "--hessian-tolerance", "must be finite and > 0");
  }
  if (!std::isfinite(f.assumption_step) || f.assumption_step < 0) {
    throw InputError("command line", "--assumption-step", "must be finite and >= 0 (0: 1e-3·r̄)");
  }
  if (!std::isfinite(f.ridge_angle) || !(f.ridge_angle > 0) || !(f.ridge_angle < 180)) {
    throw InputError("command line", "--ridge-angle", "must be in (0, 180) degrees");
  }
  if (f.critical_threshold && (!std::isfinite(*f.critical_threshold) || !(*f.critical_threshold > 0))) {
    throw InputError("command line", "--critical-threshold", "must be finite and > 0");
  }

  FieldState s;
  if (!f.trace.empty()) {
    read_trace_state(s, f);
  } else {
    s.config = assemble_config(f.config);
    s.map_file = s.config.map;
    s.map = std::make_unique<PolygonMap>(load_map_reporting(s.config.map));
    if (const std::string why = explored_set_limit_violation(*s.map); !why.empty()) {
      throw InputError(s.config.map, "", "cannot be explored: " + why);
    }
    s.indices = std::make_unique<MapIndices>(*s.map);
    read_state_file(s, f.state);
  }
  if (f.assumption && s.config.strategy == StrategyType::kOrientation) {
    throw InputError("command line", "--assumption",
                     "needs a strategy with a position gradient (orientation's variable is the heading)");
  }
  for (const std::size_t i : f.robots) {
    if (i >= s.positions.size()) {
      throw InputError("command line", "--robot",
                       "robot " + std::to_string(i) + " of " + std::to_string(s.positions.size()) +
                           " (indices from 0)");
    }
  }
  FieldOptions options;
  options.resolution = f.resolution;
  options.robots = f.robots;
  options.hessian.step = f.hessian_step;
  options.hessian.relative_tolerance = f.hessian_tolerance;
  options.critical_threshold =
      f.critical_threshold ? *f.critical_threshold : s.config.separatrix.gradient_threshold;
  options.ridge_angle_deg = f.ridge_angle;
  options.assumption = f.assumption;
  options.assumption_options.step = f.assumption_step;
  try {
    (void)field_grid(*s.map, options.resolution, options.max_nodes);
  } catch (const std::invalid_argument& e) {
    throw InputError("command line", "--resolution", e.what());
  }
  const StrategyParameters parameters = strategy_parameters(s.config);
  const WorldView view(*s.view_snapshot, s.positions, s.headings);
  const FieldAnalysis fa = analyse_field(s.config.strategy, parameters, view, options);
  const std::unique_ptr<Strategy> strategy = make_strategy(s.config.strategy, parameters);
  std::vector<Command> own;
  for (std::size_t i = 0; i < s.positions.size(); ++i) own.push_back(strategy->command(view, i));

  const Json j = field_json(s, fa, options, own);
  if (!f.out.empty()) write_file_atomically(f.out, json_text(j, 1) + "\n");
  if (!f.svg.empty()) {
    const ArrowStyle style = f.arrows == "length" ? ArrowStyle::kLength : ArrowStyle::kNormalised;
    write_file_atomically(f.svg, render_field_svg(field_picture(s, fa, style)));
  }
  if (f.json) {
    std::cout << json_text(j) << "\n";
  } else {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    print_summary(s, fa, options, wall);
  }
}

}  // namespace

void add_field_command(CLI::App& app) {
  auto f = std::make_shared<FieldFlags>();
  CLI::App* cmd = app.add_subcommand(
      "field", "Vector field of a strategy at one state: critical points, separatrix, Assumption 4.2");
  cmd->add_option("--state", f->state,
                  "State JSON: {\"sensed\": [[x, y], ...], \"robots\": [[x, y], ...]} (docs/field.md)");
  cmd->add_option("--trace", f->trace, "A trace recorded with --record-mapping-log true");
  cmd->add_option("--at", f->at, "With --trace: the time whose snapshot is evaluated [s or iterations]");
  cmd->add_option("--robot", f->robots, "Evaluate this robot's cell (repeatable; default all)");
  cmd->add_option("--resolution", f->resolution, "Grid spacing H [m] (default 0.25)");
  cmd->add_flag("--json", f->json, "Print the JSON report (docs/field.schema.json) on stdout");
  cmd->add_option("--out", f->out, "Write the JSON report to this file (atomically)");
  cmd->add_option("--svg", f->svg, "Write the picture to this SVG file");
  cmd->add_option("--arrows", f->arrows, "Arrows: normalised (shaded by magnitude) or length")
      ->check(CLI::IsMember({"normalised", "length"}));
  cmd->add_flag("--assumption", f->assumption,
                "Measure Assumption 4.2: analytic gradient vs differences of H* with the domain moving");
  cmd->add_option("--critical-threshold", f->critical_threshold,
                  "Equilibrium measure of a critical point [m] (default separatrix.gradient_threshold)");
  cmd->add_option("--hessian-step", f->hessian_step, "Difference step of the Hessian [m] (0: 1e-2·r̄)");
  cmd->add_option("--hessian-tolerance", f->hessian_tolerance,
                  "Eigenvalues within this × 2|A_phi| count as zero (default 1e-3)");
  cmd->add_option("--ridge-angle", f->ridge_angle,
                  "Jump of the path direction that marks the separatrix [deg] (default 60)");
  cmd->add_option("--assumption-step", f->assumption_step,
                  "Difference step of H* for --assumption [m] (0: 1e-3·r̄)");
  // The run config's flags (run_flags.h), but not the run's outputs and starts.
  add_run_config_flags(*cmd, f->config, {"out", "svg", "robots", "start"});
  cmd->callback([f] { run_field(*f); });
}

}  // namespace dcv::cli
