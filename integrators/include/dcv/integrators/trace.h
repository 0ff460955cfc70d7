#pragma once
/// \file
/// What a run records (docs/trace-format.md): samples at a configured spacing, events,
/// milestone times, solver statistics and the final status. Serialised by the CLI; every
/// analysis reads it, whichever time mode produced it.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dcv/engine/strategies/strategy.h"
#include "dcv/integrators/cvode_integrator.h"
#include "dcv/maps/vec2.h"

namespace dcv {

// RobotMode (explore / fallback) is the engine's (dcv/engine/strategy.h).

/// Why a run ended (an outcome of the algorithm, not an error: STYLE.md §9).
enum class RunStatus {
  kExplored,       ///< |S|/|Q| ≥ target fraction
  kTMax,           ///< t_max reached with frontier left
  kStalled,        ///< every robot at a stable equilibrium with frontier left (Fig. 4.12a)
  kSolverFailure,  ///< CVODE or the model failed; the trace holds the run so far
};

const char* to_string(RobotMode);
const char* to_string(RunStatus);

struct RobotSample {
  Vec2 position;
  double heading = 0.0;          ///< rad; for first-order dynamics the direction of motion
  RobotMode mode = RobotMode::kExplore;
  Vec2 target;                   ///< centroid m_φ, or MinDist's q*, or p + heading
  double gradient_norm = 0.0;    ///< ‖∂H_i/∂p_i‖
  double H = 0.0;                ///< robot i's share of the objective
  double frontier_length = 0.0;  ///< |s̃_i|, m
  /// The robot has failed (config.failures): it stands at `position`, outside the team;
  /// written as mode "failed".
  bool failed = false;
};

struct TraceSample {
  double t = 0.0;
  double explored_fraction = 0.0;
  double unemployment = 0.0;     ///< share of robots with s̃_i = ∅ (section 5.4), 0 once explored
  double H = 0.0;                ///< Σ_i H_i
  std::vector<RobotSample> robots;
};

struct TraceEvent {
  double t = 0.0;
  std::string kind;              ///< "fallback", "resume", "separatrix", "milestone", ...
  int robot = -1;                ///< −1 when it concerns the team
  std::string detail;
};

/// A sensing point of the mapping log: robot `robot` sensed V*_r(position) (Def. 2.11).
struct MappingLogSensing {
  std::size_t robot = 0;
  Vec2 position{};
};

/// A discontinuous move made just before a rebuild (the seeded separatrix or stall
/// perturbation): the flow had brought the robot to `from`, the perturbation put it at `to`.
/// In discrete time a perturbed robot makes no step: `from` is its position at the
/// interval's start.
struct MappingLogJump {
  std::size_t robot = 0;
  Vec2 from{};
  Vec2 to{};
};

/// One entry of the mapping log (config record_mapping_log; docs/analysis.md): a rebuild of
/// the snapshot S_j at time t_j, which the flow then uses until the next entry. Replaying the
/// entries in order (add every `sensed` polygon, then build the snapshot at `positions`)
/// rebuilds each S_j exactly.
struct MappingLogEntry {
  double t = 0.0;
  std::vector<Vec2> positions;            ///< p(t_j): where the shares were split
  std::vector<double> headings;           ///< the loop's headings during [t_j, t_{j+1})
  std::vector<MappingLogSensing> sensed;  ///< added since the previous entry, in order
  std::vector<MappingLogJump> jumps;      ///< perturbations since the previous entry
  /// Robots following MinDist in a stall escape during the interval (ascending).
  std::vector<std::size_t> escaping;
};

/// The explored fractions whose first-passage times are recorded.
inline constexpr std::array<double, 4> kMilestoneFractions{0.9, 0.95, 0.98, 1.0};

/// The run's counters: CVODE's (SolverStatistics; in discrete time `steps` and
/// `rhs_evaluations` count iterations) and the loop's own.
struct SolverSummary : SolverStatistics {
  long mapping_updates = 0;      ///< sensed polygons added to the explored set
  long separatrix_perturbations = 0;
  long fallback_switches = 0;
  long euler_steps = 0;          ///< explicit steps of the sliding-mode fallback (continuous)
  long euler_evaluations = 0;    ///< right-hand-side evaluations of those steps
  long cvode_failures = 0;       ///< CVODE step failures handed to the explicit steps
  long stall_escapes = 0;        ///< stall escapes begun (docs/time-integration.md)
};

struct Trace {
  std::vector<TraceSample> samples;
  std::vector<TraceEvent> events;
  /// First time each fraction of kMilestoneFractions was reached ("1.0" means the
  /// configured target fraction), or empty.
  std::array<std::optional<double>, kMilestoneFractions.size()> milestones{};
  SolverSummary solver;
  /// One entry per rebuild of the snapshot, when config.record_mapping_log is set.
  std::vector<MappingLogEntry> mapping_log;
  RunStatus status = RunStatus::kTMax;
  std::string status_message;
  double final_time = 0.0;
  double wall_seconds = 0.0;     ///< not serialised into the deterministic trace body
};

}  // namespace dcv
