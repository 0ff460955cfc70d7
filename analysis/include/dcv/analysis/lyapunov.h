#pragma once
/// \file
/// Lyapunov decrease along a recorded run, with flow and mapping jumps (Thm 4.3, 4.9;
/// (4.13)/(4.14) convex, (4.32)/(4.33) nonconvex): for every interval [t_j, t_{j+1}] of the
/// mapping log, with S_j frozen,
///   ΔH_flow      = H(p(t_{j+1}⁻); S_j) − H(p(t_j); S_j)       (must be ≤ 0 by the theorems)
///   predicted    = ∫ Ḣ dt with Ḣ = Σ ∂H_i/∂p_i·ṗ_i of the law in use (trapezoid on the ends
///                  in continuous time; Σ ∂H_i/∂p_i(p(t_j))·Δp_i in discrete time)
///   ΔH_jump      = H(p(t_{j+1}⁻); S_{j+1}) − H(p(t_{j+1}⁻); S_j) (the mapping update)
/// p(t_{j+1}⁻) is where the flow brought the robots, before a perturbation moved any.
/// A violation is ΔH_flow > tolerance, the tolerance being the sum of the quadrature's error
/// bounds of the two values of H compared (team_objective.h). See docs/analysis.md.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"

namespace dcv {

struct LyapunovInterval {
  std::size_t index = 0;        ///< j
  double t0 = 0.0, t1 = 0.0;
  double H0 = 0.0;              ///< H(p(t_j); S_j)
  double H1 = 0.0;              ///< H(p(t_{j+1}⁻); S_j)
  double H1_next = 0.0;         ///< H(p(t_{j+1}⁻); S_{j+1})
  double flow_change = 0.0;     ///< H1 − H0
  /// The part of flow_change in the r̄²·A_φ(V_i \ V_{i,r̄}) terms of (4.1)/(3.21) (0 without
  /// them): it moves only through the Voronoi cells, whose boundary terms cancel in
  /// ∂H/∂p_i only where neighbouring robots have the same density.
  double flow_change_outer = 0.0;
  /// The flow change of the completed objective without its Voronoi term
  /// (TeamEvaluation::total_reduced), and its tolerance.
  double flow_change_reduced = 0.0;
  double tolerance_reduced = 0.0;
  double predicted_change = 0.0;  ///< NaN where the law has no p-gradient
  double jump = 0.0;            ///< H1_next − H1
  /// H(p(t_{j+1}); S_{j+1}) − H1_next: the change made by perturbations at t_{j+1} (0 if none).
  double perturbation_change = 0.0;
  double tolerance = 0.0;
  /// The robot with the largest rise of its own H_i over the interval (null if none rose),
  /// and whether it was in fallback mode (s̃_i = ∅, §4.2.5) at the interval's start.
  std::optional<std::size_t> largest_robot;
  bool largest_robot_in_fallback = false;
  bool violation = false;
};

struct LyapunovViolation {
  std::size_t interval = 0;
  double t0 = 0.0, t1 = 0.0;
  /// The robot whose own H_i rose by more than the tolerance, alone; null when the rise is
  /// the team's only (H_i of different robots move with the Voronoi cells).
  std::optional<std::size_t> robot;
  double delta_H = 0.0;
  double tolerance = 0.0;
  std::optional<std::size_t> largest_robot;  ///< as LyapunovInterval::largest_robot
  bool largest_robot_in_fallback = false;
};

struct JumpStatistics {
  std::size_t count = 0;     ///< intervals whose mapping update changed H by more than its tolerance
  std::size_t positive = 0;
  std::size_t negative = 0;
  double largest = 0.0;      ///< the jump of largest magnitude (signed)
};

/// Assumption 4.2 along the run (analyse_lyapunov with assumption_every > 0): the analytic
/// gradient against the difference gradient of H* with the domain moving with p
/// (vector_field.h, AssumptionProbe), at the start of every k-th interval, for every
/// exploring robot.
struct AssumptionAlongRun {
  std::size_t every = 0;  ///< 0: not measured
  struct Sample {
    std::size_t interval = 0;
    double t = 0.0;
    std::size_t robot = 0;
    double angle_deg = 0.0;
    double relative_error = 0.0;
    bool counted = false;  ///< in the statistics (AssumptionSample::counted)
  };
  std::vector<Sample> samples;
  std::size_t counted = 0;
  double max_angle_deg = 0.0;
  double median_angle_deg = 0.0;
  double median_relative_error = 0.0;
  double share_over_90_deg = 0.0;
  std::string note;  ///< why nothing was measured (e.g. orientation has no p-gradient)
};

struct LyapunovOptions {
  /// Measure Assumption 4.2 at every k-th interval's start (0: not at all; each measurement
  /// costs ~5 commands at a tightened quadrature per robot).
  std::size_t assumption_every = 0;
};

struct LyapunovReport {
  std::string objective;     ///< which H (TeamObjective::objective_name)
  std::string rate;          ///< which Ḣ the prediction uses
  std::vector<LyapunovInterval> series;
  std::size_t intervals = 0;
  std::size_t flow_violations = 0;
  /// Violations whose rise lies in the outer terms alone (the J_φ terms did not rise beyond
  /// the tolerance).
  std::size_t flow_violations_outer = 0;
  /// Violations whose largest rise is a robot in fallback mode: its objective J_1 over the
  /// visible part of its cell grows as more of the cell comes into view (Assumption 4.2).
  std::size_t flow_violations_fallback = 0;
  /// Intervals in which the completed objective without its Voronoi term,
  /// Σ [J_φ(D_i) − r̄²·A_φ(D_i)], rose beyond its tolerance: what remains when the r̄-circle's
  /// boundary term, absent from (4.22) but not from its gradient (4.23), is accounted for.
  std::size_t reduced_violations = 0;
  double largest_flow_increase = 0.0;  ///< max(0, max ΔH_flow)
  double tolerance = 0.0;              ///< the largest tolerance of any interval
  double tolerance_median = 0.0;
  /// Share of the intervals with |ΔH_flow| > tolerance whose sign differs from the prediction's.
  double sign_disagreement_share = 0.0;
  JumpStatistics jumps;
  std::vector<LyapunovViolation> violations;
  AssumptionAlongRun assumption;
};

/// Analyses a recorded run. \throws std::invalid_argument for a log of fewer than 2 entries
/// or entries whose robot counts differ from the config's.
LyapunovReport analyse_lyapunov(const RunConfig& config, const MapIndices& indices,
                                const std::vector<MappingLogEntry>& log,
                                const LyapunovOptions& options = {});

}  // namespace dcv
