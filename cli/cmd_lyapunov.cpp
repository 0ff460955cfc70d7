// `discoverage lyapunov TRACE.json [--json] [--svg plot.svg]`: Lyapunov decrease along a
// recorded run, flow and mapping jumps (docs/analysis.md). The trace must carry a
// mapping_log (`run --record-mapping-log true` or `run --analyse`). Violations are findings:
// exit 0 whatever they are; exit 2 for a file that is not such a trace.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "atomic_file.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/analysis/lyapunov.h"
#include "dcv/maps/input_error.h"
#include "lyapunov_json.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

struct LyapunovCommandOptions {
  std::string trace;
  std::string map;  ///< overrides the trace's config.map (same content required)
  bool json = false;
  std::string out;  ///< JSON report to a file (atomically)
  std::string svg;
  bool assumption = false;
  std::size_t assumption_every = 10;
};

void print_text(const LyapunovReport& r) {
  std::cout << "objective: " << r.objective << "\n";
  std::cout << "predicted rate: " << r.rate << "\n";
  std::cout << "intervals " << r.intervals << ", flow violations " << r.flow_violations
            << " (" << r.flow_violations_outer << " in the outer terms alone, "
            << r.flow_violations_fallback << " led by a robot in fallback)"
            << ", largest flow increase " << r.largest_flow_increase << ", tolerance (largest) "
            << r.tolerance << ", median " << r.tolerance_median << "\n";
  std::cout << "completed objective without its Voronoi term, sum J_phi(D) - rbar^2 A_phi(D): "
            << r.reduced_violations << " intervals rise beyond its tolerance\n";
  std::cout << "sign disagreement share " << fixed(r.sign_disagreement_share, 4) << "\n";
  std::cout << "jumps " << r.jumps.count << " (positive " << r.jumps.positive << ", negative "
            << r.jumps.negative << "), largest " << r.jumps.largest << "\n";
  if (r.assumption.every > 0) {
    const AssumptionAlongRun& a = r.assumption;
    std::cout << "assumption 4.2 (every " << a.every << " intervals): ";
    if (!a.note.empty()) {
      std::cout << a.note << "\n";
    } else {
      std::cout << a.counted << " of " << a.samples.size() << " robot states counted, max angle "
                << fixed(a.max_angle_deg, 3) << " deg, median angle " << fixed(a.median_angle_deg, 3)
                << " deg, median relative error " << a.median_relative_error << ", over 90 deg "
                << fixed(100.0 * a.share_over_90_deg, 2) << " %\n";
    }
  }
  const std::size_t shown = std::min<std::size_t>(r.violations.size(), 10);
  for (std::size_t k = 0; k < shown; ++k) {
    const LyapunovViolation& v = r.violations[k];
    std::cout << "violation: interval " << v.interval << ", t = [" << v.t0 << ", " << v.t1
              << "], robot " << (v.robot ? std::to_string(*v.robot) : std::string("-"))
              << ", delta_H " << v.delta_H << " > tolerance " << v.tolerance << "\n";
  }
  if (r.violations.size() > shown) {
    std::cout << "(" << r.violations.size() - shown << " more violations: see --json)\n";
  }
}

void run_lyapunov(const LyapunovCommandOptions& opt) {
  const TraceFile trace = read_trace_file(opt.trace);
  if (trace.trace.mapping_log.empty()) {
    throw InputError(opt.trace, "mapping_log",
                     "is missing: record the run with --record-mapping-log true or --analyse");
  }
  if (trace.trace.mapping_log.size() < 2) {
    throw InputError(opt.trace, "mapping_log", "has fewer than 2 entries: no interval to analyse");
  }
  const PolygonMap map = load_trace_map(trace, opt.trace, opt.map);
  const MapIndices indices(map);
  const std::size_t robots = trace.trace.mapping_log.front().positions.size();
  if (trace.config.robots && static_cast<std::size_t>(*trace.config.robots) != robots) {
    throw InputError(opt.trace, "mapping_log[0].positions", "has " + std::to_string(robots) +
                                                                " robots, the config " +
                                                                std::to_string(*trace.config.robots));
  }
  dcv::LyapunovOptions options;
  if (opt.assumption) options.assumption_every = opt.assumption_every;
  const LyapunovReport report = analyse_lyapunov(trace.config, indices, trace.trace.mapping_log, options);
  nlohmann::ordered_json j = lyapunov_json(report);
  if (!opt.out.empty()) write_file_atomically(opt.out, json_text(j, 1) + "\n");
  if (!opt.svg.empty()) {
    write_file_atomically(opt.svg, lyapunov_svg(report, map.name + ": H(t), " + to_string(trace.config.strategy) +
                                                            ", " + to_string(trace.config.time) + " time"));
  }
  if (opt.json) {
    std::cout << json_text(j, 1) << "\n";
  } else {
    print_text(report);
  }
}

}  // namespace

void add_lyapunov_command(CLI::App& app) {
  auto opt = std::make_shared<LyapunovCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "lyapunov", "Lyapunov decrease along a recorded run: flow changes, predictions, jumps");
  cmd->add_option("trace", opt->trace, "Trace JSON with a mapping_log (run --analyse)")->required();
  cmd->add_option("--map", opt->map, "The map file, if not at the trace's config.map");
  cmd->add_flag("--json", opt->json, "JSON report on stdout (docs/lyapunov.schema.json)");
  cmd->add_option("--out", opt->out, "Write the JSON report to this file");
  cmd->add_option("--svg", opt->svg, "Plot of H(t) with the jumps and violations marked");
  cmd->add_flag("--assumption", opt->assumption,
                "Also measure Assumption 4.2 (analytic against difference gradient) along the run");
  cmd->add_option("--assumption-every", opt->assumption_every,
                  "With --assumption: at every K-th interval (default 10)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  cmd->callback([opt] { run_lyapunov(*opt); });
}

}  // namespace dcv::cli
