#include "trace_json.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli_common.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "dcv/maps/map_io.h"
#include "run_config_json.h"

namespace dcv::cli {
namespace {

nlohmann::ordered_json point(Vec2 p) { return nlohmann::ordered_json::array({p.x, p.y}); }

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}


}  // namespace

std::string milestone_key(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", fraction);
  std::string s = buf;
  if (s.find('.') == std::string::npos) s += ".0";  // "1" → "1.0"
  return s;
}

nlohmann::ordered_json milestones_json(
    const std::array<std::optional<double>, kMilestoneFractions.size()>& milestones) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < kMilestoneFractions.size(); ++k) {
    j[milestone_key(kMilestoneFractions[k])] = optional_number(milestones[k]);
  }
  return j;
}

std::string map_content_hash(const PolygonMap& map) {
  return content_hash(map_to_json(map));
}

nlohmann::ordered_json trace_to_json(const RunConfig& config, const PolygonMap& map,
                                     const Trace& trace) {
  nlohmann::ordered_json j;
  j["config"] = config_to_json(config);
  // Output destinations are not part of the run: the same run written to two files gives
  // byte-identical traces.
  j["config"].erase("out");
  j["config"].erase("svg");
  j["map"] = {{"name", map.name}, {"hash", map_content_hash(map)}};
  j["engine"] = {{"name", "discoverage"}, {"version", DCV_VERSION}};
  auto& samples = j["samples"] = nlohmann::ordered_json::array();
  for (const TraceSample& s : trace.samples) {
    nlohmann::ordered_json js;
    js["t"] = s.t;
    js["explored_fraction"] = s.explored_fraction;
    js["unemployment"] = s.unemployment;
    js["H"] = s.H;
    auto& robots = js["robots"] = nlohmann::ordered_json::array();
    for (const RobotSample& r : s.robots) {
      robots.push_back({{"position", point(r.position)},
                        {"heading", r.heading},
                        {"mode", r.failed ? "failed" : to_string(r.mode)},
                        {"target", point(r.target)},
                        {"gradient_norm", r.gradient_norm},
                        {"H", r.H},
                        {"frontier_length", r.frontier_length}});
    }
    samples.push_back(std::move(js));
  }
  auto& events = j["events"] = nlohmann::ordered_json::array();
  for (const TraceEvent& e : trace.events) {
    nlohmann::ordered_json je{{"t", e.t}, {"kind", e.kind}};
    je["robot"] = e.robot >= 0 ? nlohmann::ordered_json(e.robot) : nlohmann::ordered_json();
    je["detail"] = e.detail;
    events.push_back(std::move(je));
  }
  j["milestones"] = milestones_json(trace.milestones);
  const SolverSummary& s = trace.solver;
  j["solver"] = {{"steps", s.steps},
                 {"rhs_evaluations", s.rhs_evaluations},
                 {"event_evaluations", s.event_evaluations},
                 {"reinitialisations", s.reinitialisations},
                 {"mapping_updates", s.mapping_updates},
                 {"separatrix_perturbations", s.separatrix_perturbations},
                 {"fallback_switches", s.fallback_switches},
                 {"euler_steps", s.euler_steps},
                 {"euler_evaluations", s.euler_evaluations},
                 {"cvode_failures", s.cvode_failures},
                 {"stall_escapes", s.stall_escapes},
                 {"error_test_failures", s.error_test_failures},
                 {"nonlinear_failures", s.nonlinear_failures}};
  j["status"] = to_string(trace.status);
  j["status_message"] = trace.status_message;
  j["final_time"] = trace.final_time;
  if (config.record_mapping_log) j["mapping_log"] = mapping_log_json(trace.mapping_log);
  return j;
}

nlohmann::ordered_json mapping_log_json(const std::vector<MappingLogEntry>& log) {
  auto out = nlohmann::ordered_json::array();
  for (const MappingLogEntry& e : log) {
    nlohmann::ordered_json je;
    je["t"] = e.t;
    auto& positions = je["positions"] = nlohmann::ordered_json::array();
    for (const Vec2 p : e.positions) positions.push_back(point(p));
    je["headings"] = e.headings;
    auto& sensed = je["sensed"] = nlohmann::ordered_json::array();
    for (const MappingLogSensing& s : e.sensed) {
      sensed.push_back(nlohmann::ordered_json::array({s.robot, s.position.x, s.position.y}));
    }
    if (!e.jumps.empty()) {
      auto& jumps = je["jumps"] = nlohmann::ordered_json::array();
      for (const MappingLogJump& m : e.jumps) {
        jumps.push_back({{"robot", m.robot}, {"from", point(m.from)}, {"to", point(m.to)}});
      }
    }
    if (!e.escaping.empty()) je["escaping"] = e.escaping;
    out.push_back(std::move(je));
  }
  return out;
}

namespace {

/// Reads the pieces of a trace document, each check naming the key path.
class TraceReader {
 public:
  TraceReader(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {}

  const nlohmann::json& member(const nlohmann::json& o, const char* key, const std::string& path) const {
    if (!o.is_object() || !o.contains(key)) throw InputError(where_, path + key, "is missing");
    return o.at(key);
  }
  double number(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_number()) throw InputError(where_, path, "must be a number");
    return v.get<double>();
  }
  std::size_t index(const nlohmann::json& v, const std::string& path, std::size_t bound) const {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= bound) {
      throw InputError(where_, path, "must be a robot index below " + std::to_string(bound));
    }
    return static_cast<std::size_t>(v.get<std::uint64_t>());
  }
  Vec2 point_at(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      throw InputError(where_, path, "must be a point [x, y] of two numbers");
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }
  const nlohmann::json& array(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_array()) throw InputError(where_, path, "must be an array");
    return v;
  }
  std::string text(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_string()) throw InputError(where_, path, "must be a string");
    return v.get<std::string>();
  }

  std::vector<MappingLogEntry> mapping_log(const nlohmann::json& log) const {
    std::vector<MappingLogEntry> out;
    array(log, "mapping_log");
    std::size_t robots = 0;
    for (std::size_t k = 0; k < log.size(); ++k) {
      const std::string path = "mapping_log[" + std::to_string(k) + "].";
      const nlohmann::json& e = log[k];
      MappingLogEntry entry;
      entry.t = number(member(e, "t", path), path + "t");
      const nlohmann::json& positions = array(member(e, "positions", path), path + "positions");
      if (k == 0) robots = positions.size();
      if (positions.empty() || positions.size() != robots) {
        throw InputError(where_, path + "positions", "must hold one point per robot");
      }
      for (std::size_t i = 0; i < positions.size(); ++i) {
        entry.positions.push_back(point_at(positions[i], path + "positions[" + std::to_string(i) + "]"));
      }
      const nlohmann::json& headings = array(member(e, "headings", path), path + "headings");
      if (headings.size() != robots) {
        throw InputError(where_, path + "headings", "must hold one number per robot");
      }
      for (std::size_t i = 0; i < headings.size(); ++i) {
        entry.headings.push_back(number(headings[i], path + "headings[" + std::to_string(i) + "]"));
      }
      const nlohmann::json& sensed = array(member(e, "sensed", path), path + "sensed");
      for (std::size_t s = 0; s < sensed.size(); ++s) {
        const std::string sp = path + "sensed[" + std::to_string(s) + "]";
        const nlohmann::json& v = sensed[s];
        if (!v.is_array() || v.size() != 3) throw InputError(where_, sp, "must be [robot, x, y]");
        entry.sensed.push_back({index(v[0], sp, robots), {number(v[1], sp), number(v[2], sp)}});
      }
      if (e.contains("jumps")) {
        const nlohmann::json& jumps = array(e.at("jumps"), path + "jumps");
        for (std::size_t s = 0; s < jumps.size(); ++s) {
          const std::string jp = path + "jumps[" + std::to_string(s) + "].";
          entry.jumps.push_back({index(member(jumps[s], "robot", jp), jp + "robot", robots),
                                 point_at(member(jumps[s], "from", jp), jp + "from"),
                                 point_at(member(jumps[s], "to", jp), jp + "to")});
        }
      }
      if (e.contains("escaping")) {
        const nlohmann::json& escaping = array(e.at("escaping"), path + "escaping");
        for (const nlohmann::json& v : escaping) entry.escaping.push_back(index(v, path + "escaping", robots));
      }
      out.push_back(std::move(entry));
    }
    return out;
  }

  std::vector<TraceSample> samples(const nlohmann::json& samples) const {
    std::vector<TraceSample> out;
    array(samples, "samples");
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const std::string path = "samples[" + std::to_string(k) + "].";
      const nlohmann::json& s = samples[k];
      TraceSample sample;
      sample.t = number(member(s, "t", path), path + "t");
      sample.explored_fraction = number(member(s, "explored_fraction", path), path + "explored_fraction");
      sample.unemployment = number(member(s, "unemployment", path), path + "unemployment");
      sample.H = number(member(s, "H", path), path + "H");
      const nlohmann::json& robots = array(member(s, "robots", path), path + "robots");
      for (std::size_t i = 0; i < robots.size(); ++i) {
        const std::string rp = path + "robots[" + std::to_string(i) + "].";
        RobotSample r;
        r.position = point_at(member(robots[i], "position", rp), rp + "position");
        r.heading = number(member(robots[i], "heading", rp), rp + "heading");
        const std::string mode = text(member(robots[i], "mode", rp), rp + "mode");
        r.mode = mode == "fallback" ? RobotMode::kFallback : RobotMode::kExplore;
        r.failed = mode == "failed";
        r.target = point_at(member(robots[i], "target", rp), rp + "target");
        r.gradient_norm = number(member(robots[i], "gradient_norm", rp), rp + "gradient_norm");
        r.H = number(member(robots[i], "H", rp), rp + "H");
        r.frontier_length = number(member(robots[i], "frontier_length", rp), rp + "frontier_length");
        sample.robots.push_back(r);
      }
      out.push_back(std::move(sample));
    }
    return out;
  }

 private:
  const nlohmann::json& j_;
  std::string where_;
};

}  // namespace

TraceFile read_trace_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the trace file");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = parse_json_input(text.str(), path);
  if (!j.is_object()) throw InputError(path, "(top level)", "must be a JSON object (a trace)");
  const TraceReader r(j, path);
  TraceFile f;
  RunConfig config;
  apply_config_json(r.member(j, "config", ""), config, path + ": config");
  f.config = config;
  const nlohmann::json& map = r.member(j, "map", "");
  f.map_name = r.text(r.member(map, "name", "map."), "map.name");
  f.map_hash = r.text(r.member(map, "hash", "map."), "map.hash");
  f.trace.samples = r.samples(r.member(j, "samples", ""));
  const nlohmann::json& events = r.array(r.member(j, "events", ""), "events");
  for (std::size_t k = 0; k < events.size(); ++k) {
    const std::string ep = "events[" + std::to_string(k) + "].";
    TraceEvent e;
    e.t = r.number(r.member(events[k], "t", ep), ep + "t");
    e.kind = r.text(r.member(events[k], "kind", ep), ep + "kind");
    const nlohmann::json& robot = r.member(events[k], "robot", ep);
    e.robot = robot.is_number_integer() ? robot.get<int>() : -1;
    e.detail = r.text(r.member(events[k], "detail", ep), ep + "detail");
    f.trace.events.push_back(std::move(e));
  }
  const nlohmann::json& milestones = r.member(j, "milestones", "");
  for (std::size_t k = 0; k < kMilestoneFractions.size(); ++k) {
    const std::string key = milestone_key(kMilestoneFractions[k]);
    const nlohmann::json& v = r.member(milestones, key.c_str(), "milestones.");
    if (!v.is_null()) f.trace.milestones[k] = r.number(v, "milestones." + key);
  }
  const std::string status = r.text(r.member(j, "status", ""), "status");
  bool known = false;
  for (RunStatus s : {RunStatus::kExplored, RunStatus::kTMax, RunStatus::kStalled,
                      RunStatus::kSolverFailure}) {
    if (status == to_string(s)) f.trace.status = s, known = true;
  }
  if (!known) throw InputError(path, "status", "unknown run status \"" + status + "\"");
  f.trace.status_message = r.text(r.member(j, "status_message", ""), "status_message");
  f.trace.final_time = r.number(r.member(j, "final_time", ""), "final_time");
  if (j.contains("mapping_log")) f.trace.mapping_log = r.mapping_log(j.at("mapping_log"));
  return f;
}

PolygonMap load_trace_map(const TraceFile& trace, const std::string& trace_path,
                          const std::string& override_path) {
  const std::string file = override_path.empty() ? trace.config.map : override_path;
  if (file.empty()) throw InputError(trace_path, "config.map", "names no map; give --map");
  PolygonMap map = load_map_reporting(file);
  if (map_content_hash(map) != trace.map_hash) {
    throw InputError(file, "", "is not the map the trace " + trace_path +
                                   " was computed on (content hash " + map_content_hash(map) +
                                   ", the trace's " + trace.map_hash + ")");
  }
  return map;
}

}  // namespace dcv::cli
