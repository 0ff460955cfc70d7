#pragma once
/// \file
/// `discoverage compare`: the continuous loop (the theorems' case) and the discrete iteration
/// of section 5.2 (the thesis's simulations) run from the same starts, side by side
/// (docs/compare.md). Section 6.7 leaves the convergence of the discrete iteration open; this
/// measures how far it is from the flow as a function of the step.
///
/// Discretisation. A step of s metres per iteration is the explicit Euler step
/// p^{k+1} = p^k + τ·u(p^k) (section 6.7) with sample time τ = s / v, v the continuous run's
/// speed bound (`speed`, or `max_speed` for the single integrator; m/s): the discrete config
/// multiplies every velocity parameter by τ (speed, max_speed and gain: so speed = s for the
/// normalised law) and divides the times by τ (t_max → ⌈t_max/τ⌉ iterations, sample_spacing →
/// max(1, sample_spacing/τ) iterations). Everything else is the continuous config's. The
/// thesis's case is s = 0.2 m at v = 0.2 m/s: τ = 1 s.
///
/// Reported in seconds for both loops (iterations × τ): milestones, final time, the samples
/// of the explored fraction and H. Path lengths: per robot, the polyline through the robot's
/// positions in the mapping log (record_mapping_log: one entry per snapshot rebuild, i.e. per
/// integrator step or per iteration), with each perturbation's jump as its own segment, to
/// the final position — exact for the discrete iteration (straight steps), chords of arcs at
/// most one step long for the continuous run.
///
/// "Before they part". d(t) = max_i ‖p_i^disc(t) − p_i^cont(t)‖ at the discrete iteration
/// times t_k = k·τ up to the earlier of the two final times (the continuous positions
/// linear between its rebuilds). The trajectories part at the first t_k with d(t_k) > r̄:
/// then some robot's twin lies outside its integration disk, the two compute their commands
/// on different domains and soon sense different area: no longer the same exploration, and
/// their distance says nothing about the discretisation error any more. The largest
/// distance before parting is max d(t_k) over the t_k before that time (over all t_k if they
/// never part).
///
/// The discrete Lyapunov check (Thm 4.3/4.9 in discrete time): analyse_lyapunov on each
/// run's mapping log; the rise share is flow_violations / intervals, the share of
/// iterations (continuous: integrator steps) in which H rose by more than the quadrature's
/// error bound within a frozen snapshot.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// A point of a robot's path: position at time t (s). Equal times: a jump (perturbation).
struct PathPoint {
  double t = 0.0;
  Vec2 p{};
};
using RobotPath = std::vector<PathPoint>;

/// Every robot's path through the mapping log (entry positions, each jump's `from` before its
/// entry's positions) and the final positions at `final_time`; times multiplied by `tau`.
/// \pre every entry has final_positions.size() positions.
std::vector<RobotPath> robot_paths(const std::vector<MappingLogEntry>& log, double final_time,
                                   const std::vector<Vec2>& final_positions, double tau = 1.0);

/// The length of a path (jumps included), m.
double path_length(const RobotPath& path);

/// The position on `path` at time t: the last point at or before t (the landing point of a
/// jump at t), linear towards the next point; the first point before it, the last after.
/// \pre path not empty, times non-decreasing.
Vec2 position_at(const RobotPath& path, double t);

/// The distance between two runs of the same team, evaluated at the times t_k = k·`spacing`
/// up to `until` (see the file comment for "part").
struct TrajectoryDistance {
  double threshold = 0.0;                ///< parting distance, m (r̄)
  double spacing = 0.0;                  ///< s between compared times (τ)
  double compared_until = 0.0;           ///< s: the earlier final time
  std::size_t compared_times = 0;        ///< number of t_k compared
  std::optional<double> parting_time;    ///< first t_k with d > threshold; empty: never
  double max_distance_before_parting = 0.0;  ///< m
  double max_distance_time = 0.0;            ///< s, where that maximum is
};
TrajectoryDistance trajectory_distance(const std::vector<RobotPath>& a,
                                       const std::vector<RobotPath>& b, double spacing,
                                       double until, double threshold);

/// The Lyapunov check of one run (analyse_lyapunov on its mapping log).
struct LyapunovRise {
  std::string objective;           ///< which H
  bool decrease_claimed = true;    ///< false for orientation (it ascends H_orient in δ)
  std::size_t intervals = 0;       ///< intervals with t_{j+1} > t_j
  std::size_t flow_violations = 0;
  /// flow_violations / intervals; empty without intervals or when no decrease is claimed
  /// (orientation: the analysis is then not run at all).
  std::optional<double> rise_share;
  double largest_flow_increase = 0.0;
  /// Intervals in which the completed objective Σ [J_φ(D_i) − r̄²·A_φ(D_i)] rose
  /// (LyapunovReport::reduced_violations), and their share: (4.22) omits the r̄-circle's
  /// boundary term of its derivative, the completed objective does not (docs/analysis.md).
  std::size_t completed_violations = 0;
  std::optional<double> completed_rise_share;
};

/// A trace sample in seconds.
struct ComparisonSample {
  double t = 0.0;  ///< s
  double explored_fraction = 0.0;
  double H = 0.0;
};

/// One loop's run, its times in seconds.
struct ModeRun {
  RunConfig config;                ///< the config it ran with (discrete: the scaled one)
  double tau = 1.0;                ///< s per unit of the run's time (1 in continuous time)
  RunStatus status = RunStatus::kTMax;
  std::string status_message;
  double final_time = 0.0;         ///< s
  long steps = 0;                  ///< integrator steps, or iterations
  long rhs_evaluations = 0;
  long mapping_updates = 0;
  std::size_t snapshot_rebuilds = 0;  ///< mapping log entries
  std::array<std::optional<double>, kMilestoneFractions.size()> milestones{};  ///< s
  double explored_fraction = 0.0;
  std::vector<double> path_lengths;  ///< per robot, m
  double path_length = 0.0;          ///< their sum, m
  std::vector<Vec2> final_positions;
  std::vector<ComparisonSample> samples;
  LyapunovRise lyapunov;
};

struct DiscreteComparison {
  double step = 0.0;               ///< s, m per iteration
  double tau = 0.0;                ///< s per iteration
  ModeRun run;
  TrajectoryDistance trajectory;   ///< against the continuous run
};

struct TimeModeComparison {
  double speed = 0.0;              ///< v of τ = step / v, m/s
  std::vector<Vec2> starts;
  ModeRun continuous;
  std::vector<DiscreteComparison> discrete;  ///< in the order of the steps
};

/// The continuous loop's speed bound v (m/s): `max_speed` for the single integrator (3.13),
/// else `speed`.
double speed_bound(const RunConfig& config);

/// The discrete config for a step of `step` m per iteration (see the file comment), with the
/// mapping log on and no output files. \throws InputError ("steps") for a step that is not
/// finite and > 0 or gives more than 10⁷ iterations, ("dynamics") for dynamics with a state
/// of their own (the discrete loop has none).
RunConfig discrete_config(const RunConfig& continuous, double step);

/// Runs `config` in continuous time and once per step in discrete time, all from `starts`,
/// with the mapping log on, and compares them. `config.time` is ignored. \pre
/// validate(config). \throws InputError as discrete_config, or ("steps") for an empty list.
TimeModeComparison compare_time_modes(const RunConfig& config, const MapIndices& indices,
                                      const std::vector<Vec2>& starts,
                                      const std::vector<double>& steps);

}  // namespace dcv
