#pragma once
// Private: what the continuous and the discrete run share — the explored set, the frozen
// snapshot, mapping updates, fallback/resume switches, milestones, samples, the stall
// criterion and the seeded separatrix perturbation (docs/time-integration.md).

#include <cstddef>
#include <memory>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "dcv/engine/strategies/critical_point.h"
#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/control_settings.h"
#include "dcv/integrators/run_exploration.h"
#include "cell_measure.h"

namespace dcv::detail {

class ExplorationLoop {
 public:
  ExplorationLoop(const RunConfig& config, const MapIndices& indices,
                  MappingUpdateObserver observer = {});

  const RunConfig& config() const { return config_; }
  const MapIndices& indices() const { return indices_; }
  const Strategy& strategy() const { return *strategy_; }
  /// Robot i's command: the run's strategy, or MinDist while robot i escapes a stall.
  /// Commands are remembered for the current snapshot and the view's positions and headings
  /// (a discrete run samples the trace and then steps from the same state; see
  /// CommandMemo): a repeated request returns the same Command without recomputing it.
  Command command(const WorldView& view, std::size_t i) const;
  /// The robots escaping a stall, for the closed-loop model of the current snapshot.
  const EscapeCommands& escape_commands() const { return escape_; }
  const ControlSettings& control() const { return control_; }
  const WorldSnapshot& snapshot() const { return *snapshot_; }
  Trace& trace() { return trace_; }
  const std::vector<double>& headings() const { return headings_; }

  /// S ← S ∪ V*_r(p_i) for every robot (Def. 2.11, sagitta from the config) that has moved at
  /// least mapping_spacing/100 since it last sensed (or has never sensed), the polygons
  /// added as one batch (ExploredSet::add_all); the observer then sees each update, at time
  /// t, in robot order.
  void sense(double t, const std::vector<Vec2>& positions);
  /// sense(times[k], positions[k]) for k = 0, 1, … with the polygons of all the instants in
  /// one batch: a discrete step's points along the path, between which nothing reads the
  /// explored set (each tile meets the batch in one clip and one union).
  void sense_along(const std::vector<double>& times,
                   const std::vector<std::vector<Vec2>>& positions);
  /// New snapshot at `positions` (time t): records fallback/resume switches (a share
  /// becoming empty / non-empty), milestones, updates the stall watch and the headings.
  void rebuild(double t, const std::vector<Vec2>& positions);
  /// A trace sample at time t with the current snapshot. `unicycle_headings` (the δ_i of the
  /// unicycle's state, else empty) replace the loop's headings in the view and in the sample.
  void sample(double t, const std::vector<Vec2>& positions,
              const std::vector<double>& unicycle_headings = {});
  /// The unicycle's δ_i become the loop's headings (before rebuild; rebuild then keeps them).
  void set_headings(std::vector<double> headings) { headings_ = std::move(headings); }

  // Robot failures (config.failures; docs/run-config.md "Robot failures"). The runs work on
  // the team: the robots still working, in the order of their indices. Every vector of
  // positions, headings or state the loop is given or returns is the team's; the trace
  // (samples, events, final positions) speaks of the configured robots' indices, failed
  // robots standing where they failed.

  /// The configured index of the team's k-th robot.
  std::size_t robot_id(std::size_t k) const { return team_.at(k); }
  /// The earliest failure not yet applied (+∞ if none): a continuous run stops a segment
  /// there; a discrete one applies it at the first iteration k ≥ its time.
  double next_failure_time() const;
  /// Applies every failure due at time t (its time ≤ t): the robot leaves the team, stands
  /// at its position of `team_positions`, and each failure is an event. Returns the team
  /// indices removed, in descending order (erase them in this order from the caller's
  /// vectors), empty if none was due. The caller then rebuilds at the new team's positions.
  /// Called at t = 0 before the first sensing, failures at t = 0 leave the team before they
  /// sense anything: the run is then the run of the survivors alone.
  std::vector<std::size_t> apply_failures(double t, const std::vector<Vec2>& team_positions);

  bool explored() const { return fraction_ >= config_.target_fraction; }
  /// Stall criterion (docs/time-integration.md): frontier left, and since the last
  /// progress checkpoint either no robot moved farther than stall_radius() and the explored
  /// fraction grew by ≤ 1e-9 for stall_window() time, or kStallPerturbations separatrix
  /// perturbations were made.
  bool stalled(double t) const;
  double stall_radius() const;
  double stall_window() const;

  /// The seeded separatrix perturbation of robot i (Cor. 4.2/4.4): a random direction,
  /// magnitude config.separatrix.perturbation, moved by dcv::perturbation_move (slides and
  /// halvings until p' is in Q_ε and [p, p'] ⊂ Q; the opposite direction if none is).
  /// Returns p unchanged only if neither direction moves it. Records the event.
  /// `kind` names the event: "separatrix", or "stall_perturbation" for stall_kick(); `note`
  /// is appended to its detail.
  Vec2 perturb(double t, std::size_t i, Vec2 p, const char* kind = "separatrix",
               const std::string& note = "");

  /// A separatrix event of robot i at `positions` (Cor. 4.2/4.4): the Hessian (4.12) of H_i
  /// at the robot (critical_point.h; the current snapshot, the other robots fixed) classifies
  /// the point, and the event's detail records the class and the eigenvalues. The seeded
  /// perturbation follows, unless config.separatrix.perturb is by_class and the point is a
  /// minimum or degenerate: then the event is recorded "not perturbed" and nullopt returned
  /// (the law moves the robot). Strategies without a position gradient (orientation,
  /// MinDist) have no Hessian and are always perturbed.
  std::optional<Vec2> separatrix_event(double t, std::size_t i, const std::vector<Vec2>& positions);

  /// dcv::admissible_move with this run's admissible(): p + d, a slide along ∂Q_ε, or d
  /// halved (admissible_move.h).
  Vec2 admissible_move(Vec2 p, Vec2 d) const;

  /// Before a run is declared stalled: the robots with frontier left in their cells, to be
  /// moved by the seeded perturbation of §5.3 ("an arbitrarily small perturbation" that keeps
  /// robots off the boundary), and the stall window restarted. At most kStallKicks times
  /// without progress in between; then empty, and the run is stalled.
  std::vector<std::size_t> stall_kick(double t);
  /// Stall escape (config.separatrix.stall_escape, docs/time-integration.md): when the stall
  /// criterion still holds after the rounds of stall_kick(), every robot with frontier left
  /// follows MinDist (section 5.2.1) instead of the run's strategy until the explored area
  /// has grown by what counts as progress (rebuild()); then all return to the strategy.
  /// False (the run is stalled) when escapes are off, the strategy is MinDist itself, an
  /// escape is under way already, or no robot has frontier left.
  bool begin_escape(double t);
  /// `to` is in Q_ε and the segment [from, to] does not leave Q.
  bool admissible(Vec2 from, Vec2 to) const;

  ExplorationResult finish(double t, RunStatus status, std::string message,
                           const std::vector<Vec2>& positions);

  static constexpr int kStallPerturbations = 5;
  static constexpr int kStallKicks = 3;

 private:
  /// The commands at one state of one snapshot: `positions` and `headings` are the view's,
  /// `commands[i]` robot i's if computed. Cleared by rebuild() and begin_escape(), the
  /// only places where the snapshot or the law of a robot changes. The strategies are pure
  /// functions of (snapshot, view, i), so a remembered command is the one a new call would
  /// compute, bit for bit.
  struct CommandMemo {
    std::vector<Vec2> positions;
    std::vector<double> headings;
    std::vector<std::optional<Command>> commands;
    void clear() { positions.clear(), headings.clear(), commands.clear(); }
  };

  const RunConfig& config_;
  const MapIndices& indices_;
  MappingUpdateObserver observer_;
  std::unique_ptr<Strategy> strategy_;
  ControlSettings control_;
  std::unique_ptr<Strategy> escape_strategy_;  ///< MinDist, when stall escapes are on
  /// The Hessian of the separatrix events (strategies with a position gradient).
  std::optional<HessianProbe> hessian_;
  /// escape_.robots: per robot; empty: no escape under way.
  EscapeCommands escape_;
  double escape_area_ = 0.0;                   ///< explored area (m²) when the escape began
  ExploredSet explored_;
  std::optional<WorldSnapshot> snapshot_;
  std::vector<double> headings_;
  std::vector<bool> share_empty_;
  double fraction_ = 0.0;   ///< |S|/|Q|: when the run ends
  /// What the trace reports: fraction_, or the share of cells in S (config.measure_cell).
  double measured_ = 0.0;
  std::optional<CellMeasure> cells_;
  Trace trace_;
  std::mt19937_64 rng_;
  // Stall watch: the last progress checkpoint.
  double check_t_ = 0.0;
  double check_area_ = 0.0;  ///< explored area (m²) at the checkpoint
  /// Where and when one polygon of a batch was sensed, for the observer.
  struct MappingUpdateSite {
    double t = 0.0;
    std::size_t robot = 0;
    Vec2 position{};
  };
  /// The polygons of the robots that moved far enough (sense's rule) into `batch`, the
  /// points they were sensed from into `seen_from`, and with an observer their sites into
  /// `sites`.
  void collect(double t, const std::vector<Vec2>& positions, std::vector<Ring>& batch,
               std::vector<Vec2>& seen_from, std::vector<MappingUpdateSite>& sites);
  std::vector<std::optional<Vec2>> last_sensed_;  ///< per robot, where it last sensed
  std::vector<Vec2> check_positions_;
  int check_perturbations_ = 0;
  int stall_kicks_ = 0;  ///< stall_kick() calls since the last progress
  mutable CommandMemo memo_;
  /// The team (configured indices, ascending); the failed robots' last positions; the
  /// failures in time order and how many of them were applied.
  std::vector<std::size_t> team_;
  std::vector<std::optional<Vec2>> failed_at_;
  std::vector<RobotFailure> failures_;
  std::size_t failures_applied_ = 0;
  /// The trace's robot list at these team positions: failed robots inserted.
  std::vector<Vec2> all_positions(const std::vector<Vec2>& team_positions) const;
  /// What the next mapping-log entry records (config.record_mapping_log).
  std::vector<MappingLogSensing> pending_sensed_;
  std::vector<MappingLogJump> pending_jumps_;
};

}  // namespace dcv::detail
