// The continuous loop against the discrete iteration from the same starts
// (time_mode_comparison.h, docs/compare.md).
#include "dcv/analysis/time_mode_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "dcv/analysis/lyapunov.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

/// The config reader's limit on times (docs/run-config.md, "Limits"): at most 10⁷ iterations.
constexpr double kMaxIterations = 1e7;

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// analyse_lyapunov's flow violations as a share of the intervals that flow (t_{j+1} > t_j).
LyapunovRise lyapunov_rise(const RunConfig& config, const MapIndices& indices,
                           const std::vector<MappingLogEntry>& log) {
  LyapunovRise out;
  // Orientation ascends H_orient in the heading (4.44): no decrease to check, no share.
  out.decrease_claimed = config.strategy != StrategyType::kOrientation;
  if (!out.decrease_claimed || log.size() < 2) return out;  // < 2: no interval to check
  const LyapunovReport report = analyse_lyapunov(config, indices, log);
  out.objective = report.objective;
  out.intervals = report.intervals;
  out.flow_violations = report.flow_violations;
  out.largest_flow_increase = report.largest_flow_increase;
  out.completed_violations = report.reduced_violations;
  if (report.intervals > 0) {
    out.rise_share =
        static_cast<double>(report.flow_violations) / static_cast<double>(report.intervals);
    out.completed_rise_share =
        static_cast<double>(report.reduced_violations) / static_cast<double>(report.intervals);
  }
  return out;
}

/// One run with the mapping log on, its times converted to seconds (× tau); `paths` gets the
/// robots' paths (for the trajectory distance).
ModeRun run_mode(const RunConfig& config, const MapIndices& indices,
                 const std::vector<Vec2>& starts, double tau, std::vector<RobotPath>& paths) {
  ModeRun m;
  m.config = config;
  m.tau = tau;
  const ExplorationResult r = run_exploration(config, indices, starts);
  const Trace& tr = r.trace;
  m.status = tr.status;
  m.status_message = tr.status_message;
  m.final_time = tr.final_time * tau;
  m.steps = tr.solver.steps;
  m.rhs_evaluations = tr.solver.rhs_evaluations;
  m.mapping_updates = tr.solver.mapping_updates;
  m.snapshot_rebuilds = tr.mapping_log.size();
  for (std::size_t k = 0; k < tr.milestones.size(); ++k) {
    if (tr.milestones[k]) m.milestones[k] = *tr.milestones[k] * tau;
  }
  m.explored_fraction = r.explored.explored_fraction();
  m.final_positions = r.final_positions;
  paths = robot_paths(tr.mapping_log, tr.final_time, r.final_positions, tau);
  for (const RobotPath& path : paths) {
    m.path_lengths.push_back(path_length(path));
    m.path_length += m.path_lengths.back();
  }
  for (const TraceSample& s : tr.samples) {
    m.samples.push_back({s.t * tau, s.explored_fraction, s.H});
  }
  m.lyapunov = lyapunov_rise(config, indices, tr.mapping_log);
  return m;
}

}  // namespace

std::vector<RobotPath> robot_paths(const std::vector<MappingLogEntry>& log, double final_time,
                                   const std::vector<Vec2>& final_positions, double tau) {
  std::vector<RobotPath> paths(final_positions.size());
  for (const MappingLogEntry& e : log) {
    for (const MappingLogJump& jump : e.jumps) {  // made just before this entry's rebuild
      paths.at(jump.robot).push_back({e.t * tau, jump.from});
      paths.at(jump.robot).push_back({e.t * tau, jump.to});
    }
    for (std::size_t i = 0; i < paths.size(); ++i) paths[i].push_back({e.t * tau, e.positions.at(i)});
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const PathPoint end{final_time * tau, final_positions[i]};
    if (paths[i].empty() || paths[i].back().t != end.t || paths[i].back().p.x != end.p.x ||
        paths[i].back().p.y != end.p.y) {
      paths[i].push_back(end);
    }
  }
  return paths;
}

double path_length(const RobotPath& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += distance(path[k - 1].p, path[k].p);
  return length;
}

Vec2 position_at(const RobotPath& path, double t) {
  // The first point after t; the one before it is the last at or before t.
  const auto after = std::upper_bound(path.begin(), path.end(), t,
                                      [](double time, const PathPoint& q) { return time < q.t; });
  if (after == path.begin()) return path.front().p;
  if (after == path.end()) return path.back().p;
  const PathPoint& a = *(after - 1);
  const PathPoint& b = *after;  // b.t > t >= a.t
  const double s = (t - a.t) / (b.t - a.t);
  return a.p + s * (b.p - a.p);
}

TrajectoryDistance trajectory_distance(const std::vector<RobotPath>& a,
                                       const std::vector<RobotPath>& b, double spacing,
                                       double until, double threshold) {
  TrajectoryDistance out;
  out.threshold = threshold;
  out.spacing = spacing;
  out.compared_until = until;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * spacing;
    if (t > until) break;
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      d = std::max(d, distance(position_at(a[i], t), position_at(b.at(i), t)));
    }
    ++out.compared_times;
    if (d > threshold) {
      out.parting_time = t;
      break;
    }
    if (d > out.max_distance_before_parting || k == 0) {
      out.max_distance_before_parting = d;
      out.max_distance_time = t;
    }
  }
  return out;
}

double speed_bound(const RunConfig& config) {
  return config.dynamics == DynamicsKind::kSingleIntegrator ? config.max_speed : config.speed;
}

RunConfig discrete_config(const RunConfig& continuous, double step) {
  if (!std::isfinite(step) || step <= 0.0) {
    throw InputError("", "steps", "every step must be a positive finite number of metres, got " +
                                      number(step));
  }
  if (continuous.dynamics == DynamicsKind::kUnicycle ||
      continuous.dynamics == DynamicsKind::kDoubleIntegrator) {
    throw InputError("", "dynamics",
                     std::string(to_string(continuous.dynamics)) +
                         " has a state of its own, which the discrete iteration does not have: "
                         "compare needs normalised or single-integrator dynamics");
  }
  const double tau = step / speed_bound(continuous);
  const double iterations = std::ceil(continuous.t_max / tau);
  if (!(iterations <= kMaxIterations)) {
    throw InputError("", "steps",
                     "step " + number(step) + " m gives t_max / τ = " + number(iterations) +
                         " iterations, more than 1e+07 (use a longer step or a shorter t_max)");
  }
  RunConfig d = continuous;
  d.time = TimeMode::kDiscrete;
  // p^{k+1} = p^k + τ·u(p^k) (section 6.7): every velocity parameter times τ.
  d.speed = continuous.speed * tau;
  d.max_speed = continuous.max_speed * tau;
  d.gain = continuous.gain * tau;
  d.t_max = iterations;
  d.sample_spacing = std::max(1.0, continuous.sample_spacing / tau);
  d.record_mapping_log = true;
  d.out.clear();
  d.svg.clear();
  return d;
}

TimeModeComparison compare_time_modes(const RunConfig& config, const MapIndices& indices,
                                      const std::vector<Vec2>& starts,
                                      const std::vector<double>& steps) {
  if (steps.empty()) throw InputError("", "steps", "must list at least one step");
  if (!config.failures.empty()) {
    throw InputError("", "failures",
                     "are not supported by compare (it replays the mapping log of all N robots)");
  }
  std::vector<RunConfig> discrete;  // every config first: bad input before any run
  for (const double s : steps) discrete.push_back(discrete_config(config, s));

  TimeModeComparison out;
  out.speed = speed_bound(config);
  out.starts = starts;
  RunConfig continuous = config;
  continuous.time = TimeMode::kContinuous;
  continuous.record_mapping_log = true;
  continuous.out.clear();
  continuous.svg.clear();
  std::vector<RobotPath> continuous_paths;
  out.continuous = run_mode(continuous, indices, starts, 1.0, continuous_paths);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    DiscreteComparison c;
    c.step = steps[k];
    c.tau = steps[k] / out.speed;
    std::vector<RobotPath> paths;
    c.run = run_mode(discrete[k], indices, starts, c.tau, paths);
    c.trajectory = trajectory_distance(continuous_paths, paths, c.tau,
                                       std::min(out.continuous.final_time, c.run.final_time),
                                       config.integration_range);
    out.discrete.push_back(std::move(c));
  }
  return out;
}

}  // namespace dcv
