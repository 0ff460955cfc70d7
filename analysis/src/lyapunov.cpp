// Lyapunov decrease along a recorded run (lyapunov.h, docs/analysis.md "lyapunov").
#include "dcv/analysis/lyapunov.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dcv/analysis/replay.h"
#include "dcv/analysis/team_objective.h"
#include "dcv/analysis/vector_field.h"

namespace dcv {
namespace {

/// The floating-point evaluation of one H_i (sums of ~1e3–1e5 cubature terms, or a
/// geodesic distance) is exact to far better than this relative bound; it is added to the
/// quadrature's error bound so that an objective computed without quadrature (MinDist's
/// d_g) is not found to "rise" by a rounding error. 1e-12 ≈ 4500 ulps.
constexpr double kRoundingRelative = 1e-12;

double tolerance_of(const TeamEvaluation& a, const TeamEvaluation& b) {
  return a.total_error + b.total_error +
         kRoundingRelative * (std::abs(a.total_H) + std::abs(b.total_H));
}

/// Whether the theorem in question makes H non-increasing along the flow: every strategy
/// whose law descends a function of the positions; not orientation, whose law ascends
/// H_orient in the heading (4.44).
bool decrease_claimed(const RunConfig& config) {
  return config.strategy != StrategyType::kOrientation;
}

}  // namespace

LyapunovReport analyse_lyapunov(const RunConfig& config, const MapIndices& indices,
                                const std::vector<MappingLogEntry>& log,
                                const LyapunovOptions& options) {
  if (log.size() < 2) {
    throw std::invalid_argument("the mapping log has " + std::to_string(log.size()) +
                                " entries; the Lyapunov analysis needs at least 2");
  }
  const std::size_t n = log.front().positions.size();
  for (const MappingLogEntry& e : log) {
    if (e.positions.size() != n || e.headings.size() != n) {
      throw std::invalid_argument("mapping log entries disagree on the number of robots");
    }
  }
  const TeamObjective objective(config, indices);
  MappingLogReplay replay(config, indices, log);
  LyapunovReport report;
  report.objective = objective.objective_name();
  report.rate = objective.rate_name();
  const bool claimed = decrease_claimed(config);
  TeamEvaluation start =
      objective.evaluate(replay.snapshot(), log[0].positions, log[0].headings, log[0].escaping);
  std::optional<AssumptionProbe> probe;
  std::vector<AssumptionSample> assumption_samples;
  report.assumption.every = options.assumption_every;
  if (options.assumption_every > 0) {
    if (config.strategy == StrategyType::kOrientation) {
      report.assumption.note = "orientation has no p-gradient to compare";
    } else {
      probe.emplace(config.strategy, strategy_parameters(config));
    }
  }
  std::vector<double> tolerances;
  std::size_t signed_intervals = 0, disagreements = 0;
  for (std::size_t j = 0; j + 1 < log.size(); ++j) {
    const MappingLogEntry& e0 = log[j];
    const MappingLogEntry& e1 = log[j + 1];
    // p(t_{j+1}⁻): where the flow brought the robots, before any perturbation at t_{j+1}.
    std::vector<Vec2> flow_end = e1.positions;
    for (const MappingLogJump& m : e1.jumps) flow_end.at(m.robot) = m.from;
    if (probe && j % options.assumption_every == 0 && e1.t > e0.t) {
      const WorldView view(replay.snapshot(), e0.positions, e0.headings);
      for (std::size_t i = 0; i < n; ++i) {
        const bool escaping = std::find(e0.escaping.begin(), e0.escaping.end(), i) != e0.escaping.end();
        if (escaping || start.commands[i].mode != RobotMode::kExplore) continue;
        const AssumptionSample a = probe->measure(view, i);
        assumption_samples.push_back(a);
        report.assumption.samples.push_back({j, e0.t, i, a.angle_deg, a.relative_error, a.counted()});
      }
    }
    const TeamEvaluation end = objective.evaluate(replay.snapshot(), flow_end, e0.headings, e0.escaping);
    replay.advance_to(j + 1);
    const TeamEvaluation after_update =
        objective.evaluate(replay.snapshot(), flow_end, e1.headings, e1.escaping);
    const TeamEvaluation next =
        e1.jumps.empty() ? after_update
                         : objective.evaluate(replay.snapshot(), e1.positions, e1.headings, e1.escaping);

    LyapunovInterval iv;
    iv.index = j;
    iv.t0 = e0.t;
    iv.t1 = e1.t;
    iv.H0 = start.total_H;
    iv.H1 = end.total_H;
    iv.H1_next = after_update.total_H;
    iv.flow_change = iv.H1 - iv.H0;
    iv.flow_change_outer = end.total_outer - start.total_outer;
    iv.flow_change_reduced = end.total_reduced - start.total_reduced;
    iv.tolerance_reduced = start.total_reduced_error + end.total_reduced_error +
                           kRoundingRelative * (std::abs(start.total_reduced) + std::abs(end.total_reduced));
    iv.jump = iv.H1_next - iv.H1;
    iv.perturbation_change = next.total_H - after_update.total_H;
    iv.tolerance = tolerance_of(start, end);
    if (config.time == TimeMode::kDiscrete) {
      // One iteration: the first-order change Σ ∂H_i/∂p_i(p(t_j))·Δp_i.
      iv.predicted_change = claimed ? 0.0 : std::nan("");
      for (std::size_t i = 0; i < n && claimed; ++i) {
        iv.predicted_change += dot(start.commands[i].objective.gradient, flow_end[i] - e0.positions[i]);
      }
    } else {
      // ∫ Ḣ dt by the trapezoid on the interval's ends (4.13)/(4.32).
      iv.predicted_change = 0.5 * (iv.t1 - iv.t0) * (start.H_dot + end.H_dot);
    }
    double largest_rise = 0.0;
    std::size_t robots_over = 0, robot_over = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double rise = end.H[i] - start.H[i];
      if (rise > largest_rise) largest_rise = rise, iv.largest_robot = i;
      const double own = start.H_error[i] + end.H_error[i] +
                         kRoundingRelative * (std::abs(start.H[i]) + std::abs(end.H[i]));
      if (rise > own) ++robots_over, robot_over = i;
    }
    if (iv.largest_robot) {
      iv.largest_robot_in_fallback = start.commands[*iv.largest_robot].mode == RobotMode::kFallback;
    }
    const bool flows = iv.t1 > iv.t0;
    if (flows) {
      ++report.intervals;
      tolerances.push_back(iv.tolerance);
      report.tolerance = std::max(report.tolerance, iv.tolerance);
      if (claimed && iv.flow_change > iv.tolerance) {
        iv.violation = true;
        ++report.flow_violations;
        if (iv.flow_change - iv.flow_change_outer <= iv.tolerance) ++report.flow_violations_outer;
        LyapunovViolation v;
        v.interval = j;
        v.t0 = iv.t0;
        v.t1 = iv.t1;
        v.delta_H = iv.flow_change;
        v.tolerance = iv.tolerance;
        if (robots_over == 1) v.robot = robot_over;
        v.largest_robot = iv.largest_robot;
        v.largest_robot_in_fallback = iv.largest_robot_in_fallback;
        if (iv.largest_robot_in_fallback) ++report.flow_violations_fallback;
        report.violations.push_back(v);
      }
      report.largest_flow_increase = std::max(report.largest_flow_increase, iv.flow_change);
      if (claimed && iv.flow_change_reduced > iv.tolerance_reduced) ++report.reduced_violations;
      if (std::abs(iv.flow_change) > iv.tolerance && std::isfinite(iv.predicted_change)) {
        ++signed_intervals;
        if ((iv.flow_change > 0.0) != (iv.predicted_change > 0.0)) ++disagreements;
      }
    }
    if (std::abs(iv.jump) > tolerance_of(end, after_update)) {
      ++report.jumps.count;
      ++(iv.jump > 0.0 ? report.jumps.positive : report.jumps.negative);
      if (std::abs(iv.jump) > std::abs(report.jumps.largest)) report.jumps.largest = iv.jump;
    }
    report.series.push_back(iv);
    start = next;
  }
  if (!tolerances.empty()) {
    std::nth_element(tolerances.begin(), tolerances.begin() + tolerances.size() / 2, tolerances.end());
    report.tolerance_median = tolerances[tolerances.size() / 2];
  }
  if (!assumption_samples.empty()) {
    const AssumptionStatistics st = summarise_assumption(assumption_samples);
    report.assumption.counted = st.counted;
    report.assumption.max_angle_deg = st.max_angle_deg;
    report.assumption.median_angle_deg = st.median_angle_deg;
    report.assumption.median_relative_error = st.median_relative_error;
    report.assumption.share_over_90_deg = st.share_over_90_deg;
  }
  report.sign_disagreement_share =
      signed_intervals == 0 ? 0.0 : static_cast<double>(disagreements) / signed_intervals;
  return report;
}

}  // namespace dcv
