// Shared machinery of the exploration runs (see exploration_loop.h).
#include "exploration_loop.h"

#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/integrators/admissible_move.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dcv::detail {
namespace {

std::string fraction_name(double f) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", f);
  return buf;
}

}  // namespace

ExplorationLoop::ExplorationLoop(const RunConfig& config, const MapIndices& indices,
                                 MappingUpdateObserver observer)
    : config_(config),
      indices_(indices),
      observer_(std::move(observer)),
      strategy_(make_strategy(config.strategy, strategy_parameters(config))),
      control_(control_settings(config)),
      explored_(indices.map()),
      rng_(config.seed),
      failures_(config.failures) {
  std::stable_sort(failures_.begin(), failures_.end(),
                   [](const RobotFailure& a, const RobotFailure& b) { return a.t < b.t; });
  if (config.separatrix.stall_escape == StallEscape::kNearestFrontier &&
      !is_coverage(config.strategy) && config.strategy != StrategyType::kMinDist) {
    escape_strategy_ = make_strategy(StrategyType::kMinDist, strategy_parameters(config));
    escape_.strategy = escape_strategy_.get();
    escape_.control = control_;
    // MinDist in continuous time slides along walls (control_settings): so does its escape.
    if (config.time == TimeMode::kContinuous) {
      escape_.control.wall_slide_distance = config.integration_range;
    }
  }
  if (!is_coverage(config.strategy) && config.strategy != StrategyType::kOrientation &&
      config.strategy != StrategyType::kMinDist) {
    hessian_.emplace(config.strategy, strategy_parameters(config));
  }
}

Command ExplorationLoop::command(const WorldView& view, std::size_t i) const {
  if (memo_.positions != view.positions() || memo_.headings != view.headings()) {
    memo_.positions = view.positions();
    memo_.headings = view.headings();
    memo_.commands.assign(view.robot_count(), std::nullopt);
  }
  std::optional<Command>& c = memo_.commands.at(i);
  if (!c) c = escape_.command(*strategy_, view, i);
  return *c;
}

bool ExplorationLoop::begin_escape(double t) {
  if (!escape_strategy_ || !escape_.robots.empty()) return false;
  std::vector<bool> robots(snapshot_->robot_count(), false);
  bool any = false;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    robots[i] = !snapshot_->share(i).empty();
    any = any || robots[i];
  }
  if (!any) return false;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i]) {
      trace_.events.push_back({t, "stall_escape", static_cast<int>(robot_id(i)),
                               "follows the nearest frontier point (MinDist) until new area "
                               "is sensed"});
    }
  }
  escape_.robots = std::move(robots);
  if (config_.record_mapping_log && !trace_.mapping_log.empty()) {
    // In discrete time the escape's law takes over within the current snapshot's interval
    // (continuous runs rebuild at once, which starts a new entry).
    std::vector<std::size_t>& escaping = trace_.mapping_log.back().escaping;
    escaping.clear();
    for (std::size_t i = 0; i < escape_.robots.size(); ++i) {
      if (escape_.robots[i]) escaping.push_back(i);
    }
  }
  memo_.clear();
  escape_area_ = explored_.explored_area();
  ++trace_.solver.stall_escapes;
  check_t_ = t;
  check_perturbations_ = 0;
  return true;
}

void ExplorationLoop::sense(double t, const std::vector<Vec2>& positions) {
  sense_along({t}, {positions});
}

void ExplorationLoop::sense_along(const std::vector<double>& times,
                                  const std::vector<std::vector<Vec2>>& positions) {
  std::vector<Ring> batch;
  std::vector<Vec2> seen_from;
  std::vector<MappingUpdateSite> sites;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    collect(times.at(k), positions[k], batch, seen_from, sites);
  }
  if (batch.empty()) return;
  explored_.add_all(batch, seen_from);
  // The observer sees the batch's updates in order, each with the set after the batch: the
  // run is the same with or without an observer (ExploredSet::add_all rounds a batch's
  // unions differently from a sequence of add() calls).
  if (observer_) {
    for (const MappingUpdateSite& u : sites) observer_(MappingUpdate{u.t, u.robot, u.position, explored_});
  }
}

void ExplorationLoop::collect(double t, const std::vector<Vec2>& positions,
                              std::vector<Ring>& batch, std::vector<Vec2>& seen_from,
                              std::vector<MappingUpdateSite>& sites) {
  // A robot that has moved less than mapping_spacing/100 since it last sensed is not sensed
  // again: its new polygon would differ from the last one by slivers, and unions of nearly
  // identical polygons are the slowest case of the overlay (a converged coverage run spent
  // 90 % of its time there). Sensed points along a path are then ≤ 1.01·mapping_spacing apart.
  const double skip = 0.01 * config_.solver.mapping_spacing;
  if (team_.empty()) {  // the first call: the team is every robot
    for (std::size_t i = 0; i < positions.size(); ++i) team_.push_back(i);
    failed_at_.assign(positions.size(), std::nullopt);
  }
  if (last_sensed_.size() != positions.size()) last_sensed_.assign(positions.size(), std::nullopt);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec2 p = positions[i];
    if (last_sensed_[i] && distance(*last_sensed_[i], p) < skip) continue;
    Ring sensed = indices_.visibility().limited_visibility_polygon(p, config_.sensing_range,
                                                                   config_.sagitta);
    last_sensed_[i] = p;
    ++trace_.solver.mapping_updates;
    if (config_.record_mapping_log) pending_sensed_.push_back({robot_id(i), p});
    batch.push_back(std::move(sensed));
    seen_from.push_back(p);
    if (observer_) sites.push_back({t, robot_id(i), p});
  }
}

void ExplorationLoop::rebuild(double t, const std::vector<Vec2>& positions) {
  snapshot_.emplace(WorldSnapshot::from_explored_set(indices_, explored_, positions));
  const std::size_t n = positions.size();
  if (headings_.empty()) headings_.assign(n, 0.0);
  // Fallback/resume switches: shares are frozen between mapping updates, so a share can
  // only become empty or non-empty here.
  const bool first = share_empty_.empty();
  share_empty_.resize(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const bool empty = snapshot_->share(i).empty();
    if (!first && empty != share_empty_[i]) {
      trace_.events.push_back({t, empty ? "fallback" : "resume", static_cast<int>(robot_id(i)),
                               empty ? "frontier share became empty"
                                     : "frontier share became non-empty"});
      if (empty) ++trace_.solver.fallback_switches;
    } else if (first && empty) {
      trace_.events.push_back({t, "fallback", static_cast<int>(robot_id(i)),
                               "no frontier share at start"});
    }
    share_empty_[i] = empty;
  }
  fraction_ = explored_.explored_fraction();
  measured_ = fraction_;
  if (config_.measure_cell > 0.0) {
    if (!cells_) cells_.emplace(indices_, config_.measure_cell);
    measured_ = cells_->fraction(snapshot_->frontier(), snapshot_->explored_predicate());
    // The run ends on |S|/|Q| ≥ target: slivers of less than the 1e-6 left may still cross
    // a cell, which the grid would not resolve; the measure is complete from then on.
    if (explored()) measured_ = 1.0;
  }
  for (std::size_t k = 0; k < kMilestoneFractions.size(); ++k) {
    const double f = k + 1 == kMilestoneFractions.size() ? config_.target_fraction
                                                         : kMilestoneFractions[k];
    if (!trace_.milestones[k] && measured_ >= f) {
      trace_.milestones[k] = t;
      trace_.events.push_back({t, "milestone", -1, fraction_name(kMilestoneFractions[k])});
    }
  }
  // The orientation strategy follows its local maximum from the current heading
  // (Remark 4.17): the heading is part of the loop's state, updated at mapping updates.
  // With the unicycle the heading is the robot's δ_i, integrated with the positions.
  if (config_.strategy == StrategyType::kOrientation &&
      config_.dynamics != DynamicsKind::kUnicycle) {
    const WorldView view(*snapshot_, positions, headings_);
    for (std::size_t i = 0; i < n; ++i) headings_[i] = strategy_->command(view, i).heading;
  }
  // Stall watch: progress (area or motion) moves the checkpoint. New area counts when it is
  // at least what a sensor of range r sweeps along one mapping spacing (2·r·spacing): a
  // robot chattering around an equilibrium keeps adding slivers of ~1e-6 m² (the chords of
  // its sensed disks shift), which are no progress.
  const double area = explored_.explored_area();
  const double progress_area = 2.0 * config_.sensing_range * config_.solver.mapping_spacing;
  if (!escape_.robots.empty()) {
    // A stall escape ends with the first progress in area; a robot whose share emptied
    // leaves it (the strategy's fallback law takes over).
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      escape_.robots[i] = escape_.robots[i] && !share_empty_[i];
      any = any || escape_.robots[i];
    }
    if (!any || area >= escape_area_ + progress_area) {
      escape_.robots.clear();
      trace_.events.push_back({t, "stall_escape_end", -1,
                               any ? "new area sensed" : "no robot with frontier left"});
    }
  }
  bool progress = check_positions_.empty() || area >= check_area_ + progress_area;
  for (std::size_t i = 0; i < n && !progress; ++i) {
    progress = distance(positions[i], check_positions_[i]) > stall_radius();
  }
  if (progress) {
    check_t_ = t;
    check_area_ = area;
    check_positions_ = positions;
    check_perturbations_ = 0;
    stall_kicks_ = 0;
  }
  if (config_.record_mapping_log) {
    MappingLogEntry entry;
    entry.t = t;
    entry.positions = positions;
    entry.headings = headings_;
    entry.sensed = std::move(pending_sensed_);
    entry.jumps = std::move(pending_jumps_);
    for (std::size_t i = 0; i < escape_.robots.size(); ++i) {
      if (escape_.robots[i]) entry.escaping.push_back(i);
    }
    trace_.mapping_log.push_back(std::move(entry));
    pending_sensed_.clear();
    pending_jumps_.clear();
  }
  memo_.clear();  // a new snapshot, and the escape may have ended above
}

std::vector<std::size_t> ExplorationLoop::stall_kick(double t) {
  std::vector<std::size_t> robots;
  if (stall_kicks_ >= kStallKicks) return robots;
  for (std::size_t i = 0; i < snapshot_->robot_count(); ++i) {
    if (!snapshot_->share(i).empty()) robots.push_back(i);
  }
  if (robots.empty()) return robots;
  ++stall_kicks_;
  check_t_ = t;
  check_perturbations_ = 0;
  return robots;
}

double ExplorationLoop::stall_radius() const {
  const double dt = config_.time == TimeMode::kDiscrete ? 1.0 : config_.solver.cvode.max_step;
  return std::max(0.5 * config_.integration_range, 2.0 * control_.speed_bound() * dt);
}

double ExplorationLoop::stall_window() const {
  const double dt = config_.time == TimeMode::kDiscrete ? 1.0 : config_.solver.cvode.max_step;
  return std::max(10.0 * stall_radius() / control_.speed_bound(), 20.0 * dt);
}

bool ExplorationLoop::stalled(double t) const {
  // Static coverage (section 3.1) has no exploration goal: its equilibrium, a centroidal
  // Voronoi configuration, is the result, not a deadlock; such runs go on to t_max.
  if (is_coverage(config_.strategy) || explored() || snapshot_->frontier().empty()) return false;
  return t - check_t_ >= stall_window() || check_perturbations_ >= kStallPerturbations;
}

void ExplorationLoop::sample(double t, const std::vector<Vec2>& positions,
                             const std::vector<double>& unicycle_headings) {
  const bool physical = !unicycle_headings.empty();
  const WorldView view(*snapshot_, positions, physical ? unicycle_headings : headings_);
  TraceSample s;
  s.t = t;
  s.explored_fraction = measured_;
  int unemployed = 0;
  s.robots.resize(failed_at_.size());
  for (std::size_t robot = 0; robot < failed_at_.size(); ++robot) {
    if (!failed_at_[robot]) continue;
    RobotSample& r = s.robots[robot];  // stands where it failed; no command, no share
    r.position = *failed_at_[robot];
    r.target = r.position;
    r.failed = true;
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Command c = command(view, i);
    RobotSample& r = s.robots[robot_id(i)];
    r.position = positions[i];
    r.heading = physical ? unicycle_headings[i] : c.heading;
    r.mode = c.mode;
    r.target = c.target;
    r.gradient_norm = c.objective.gradient_norm;
    r.H = c.objective.H;
    r.frontier_length = c.frontier_length;
    s.H += c.objective.H;
    if (snapshot_->share(i).empty()) ++unemployed;
  }
  s.unemployment = explored() ? 0.0 : static_cast<double>(unemployed) / positions.size();
  trace_.samples.push_back(std::move(s));
}

bool ExplorationLoop::admissible(Vec2 from, Vec2 to) const {
  // [from, to] ⊂ Q by the exact segment test (SegmentVisibility); with `to` inside Q this
  // is the same decision as "to lies in the closed regularised visibility polygon of
  // from", without building that polygon (a CGAL visibility query per candidate step was
  // a quarter of a continuous centroidal run on the depot map).
  return in_q_epsilon(indices_, to, config_.epsilon) && indices_.geodesic().visible(from, to);
}

Vec2 ExplorationLoop::admissible_move(Vec2 p, Vec2 d) const {
  return dcv::admissible_move([this](Vec2 a, Vec2 b) { return admissible(a, b); }, p, d);
}

Vec2 ExplorationLoop::perturb(double t, std::size_t i, Vec2 p, const char* kind,
                              const std::string& note) {
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // portable uniform [0,1)
  const double a = 2.0 * std::numbers::pi * u;
  const double m = config_.separatrix.perturbation;
  const Vec2 q = perturbation_move([this](Vec2 from, Vec2 to) { return admissible(from, to); },
                                   p, Vec2{m * std::cos(a), m * std::sin(a)});
  trace_.events.push_back({t, kind, static_cast<int>(robot_id(i)),
                           "perturbed by " + std::to_string(distance(p, q)) + " m" +
                               (note.empty() ? "" : "; " + note)});
  ++trace_.solver.separatrix_perturbations;
  ++check_perturbations_;
  if (config_.record_mapping_log) pending_jumps_.push_back({robot_id(i), p, q});
  return q;
}

std::optional<Vec2> ExplorationLoop::separatrix_event(double t, std::size_t i,
                                                     const std::vector<Vec2>& positions) {
  const Vec2 p = positions.at(i);
  if (!hessian_) return perturb(t, i, p, "separatrix", "no Hessian (no position gradient)");
  const WorldView view(*snapshot_, positions, headings_);
  HessianReport h;
  try {
    h = hessian_->hessian(view, i);
  } catch (const std::invalid_argument& e) {
    // A neighbour p ± h·e_k the strategy refuses (a tangency at ∂Q_ε): the diagnosis is
    // missing, the run goes on with the thesis's rule.
    return perturb(t, i, p, "separatrix", std::string("no Hessian (") + e.what() + ")");
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s, Hessian eigenvalues %.6g, %.6g (tolerance %.3g)",
                to_string(h.kind), h.eigen.values[0], h.eigen.values[1], h.tolerance);
  const bool unstable =
      h.kind == CriticalPointClass::kMaximum || h.kind == CriticalPointClass::kSaddle;
  if (config_.separatrix.perturb == SeparatrixPerturb::kByClass && !unstable) {
    trace_.events.push_back({t, "separatrix", static_cast<int>(robot_id(i)),
                             std::string("not perturbed: ") + text + ", left to the law"});
    return std::nullopt;
  }
  return perturb(t, i, p, "separatrix", text);
}

ExplorationResult ExplorationLoop::finish(double t, RunStatus status, std::string message,
                                          const std::vector<Vec2>& positions) {
  if (status == RunStatus::kStalled || status == RunStatus::kSolverFailure) {
    trace_.events.push_back({t, to_string(status), -1, message});
  }
  trace_.status = status;
  trace_.status_message = std::move(message);
  trace_.final_time = t;
  return ExplorationResult{std::move(trace_), std::move(explored_), all_positions(positions)};
}

std::vector<Vec2> ExplorationLoop::all_positions(const std::vector<Vec2>& team_positions) const {
  std::vector<Vec2> all(failed_at_.size());
  for (std::size_t robot = 0; robot < all.size(); ++robot) {
    if (failed_at_[robot]) all[robot] = *failed_at_[robot];
  }
  for (std::size_t k = 0; k < team_positions.size(); ++k) all.at(robot_id(k)) = team_positions[k];
  return all;
}

double ExplorationLoop::next_failure_time() const {
  return failures_applied_ < failures_.size() ? failures_[failures_applied_].t
                                               : std::numeric_limits<double>::infinity();
}

std::vector<std::size_t> ExplorationLoop::apply_failures(double t,
                                                         const std::vector<Vec2>& team_positions) {
  if (team_.empty()) {  // before the first sensing: the team is every robot
    for (std::size_t i = 0; i < team_positions.size(); ++i) team_.push_back(i);
    failed_at_.assign(team_positions.size(), std::nullopt);
  }
  std::vector<std::size_t> removed;
  for (; failures_applied_ < failures_.size() && failures_[failures_applied_].t <= t;
       ++failures_applied_) {
    const auto robot = static_cast<std::size_t>(failures_[failures_applied_].robot);
    const auto k = static_cast<std::size_t>(
        std::find(team_.begin(), team_.end(), robot) - team_.begin());
    failed_at_.at(robot) = team_positions.at(k);
    trace_.events.push_back({t, "failure", static_cast<int>(robot),
                             "stops and leaves the partition (configured at t = " +
                                 fraction_name(failures_[failures_applied_].t) + ")"});
    removed.push_back(k);
  }
  std::sort(removed.begin(), removed.end(), std::greater<>());
  // The team's per-robot state loses the failed robots' entries.
  const auto erase_at = [&removed](auto& v) {
    for (const std::size_t k : removed) {
      if (k < v.size()) v.erase(v.begin() + static_cast<std::ptrdiff_t>(k));
    }
  };
  erase_at(team_);
  erase_at(headings_);
  erase_at(share_empty_);
  erase_at(last_sensed_);
  erase_at(escape_.robots);
  if (!removed.empty()) {
    // A new partition is progress: the stall watch starts over at the new team.
    check_positions_.clear();
    stall_kicks_ = 0;
    check_perturbations_ = 0;
    check_t_ = t;
    memo_.clear();
  }
  return removed;
}

}  // namespace dcv::detail
