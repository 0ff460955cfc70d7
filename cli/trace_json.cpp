#include "trace_json.h"

#include <cstdint>
#include <cstdio>

#include "dcv/maps/map_io.h"
#include "run_config_json.h"

namespace dcv::cli {
namespace {

nlohmann::ordered_json point(Vec2 p) { return nlohmann::ordered_json::array({p.x, p.y}); }

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

std::string milestone_key(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", fraction);
  std::string s = buf;
  if (s.find('.') == std::string::npos) s += ".0";  // "1" → "1.0"
  return s;
}

}  // namespace

std::string map_content_hash(const PolygonMap& map) {
  const std::string text = map_to_json(map);
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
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
                        {"mode", to_string(r.mode)},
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
  auto& milestones = j["milestones"] = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < kMilestoneFractions.size(); ++k) {
    milestones[milestone_key(kMilestoneFractions[k])] = optional_number(trace.milestones[k]);
  }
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
  return j;
}

}  // namespace dcv::cli
