#pragma once
/// \file
/// The closed loop of Fig. 4.8 run in time: the closed-loop model ẋ = F(x; S) with the
/// explored set frozen between mapping updates (Assumption 4.1), the continuous-time run
/// (CVODE, stop-and-reinitialise at every mapping update, root functions for the separatrix
/// of Cor. 4.2/4.4), the discrete-time iteration of section 5.2, and the start positions.
/// See docs/time-integration.md ("Exploration runs") and docs/run-config.md.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/ode_system.h"
#include "dcv/integrators/robot_dynamics.h"
#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"

namespace dcv {

/// The engine's strategy parameters for a run config (r̄, ε, σ, θ, density, heading search,
/// quadrature; the integration domain is chosen automatically, eq. 4.1 vs 4.22).
StrategyParameters strategy_parameters(const RunConfig& config);

/// How a Command becomes ṗ_i (the dynamics block of Fig. 4.8).
struct ControlSettings {
  DynamicsKind dynamics = DynamicsKind::kNormalised;
  double speed = 0.2;      ///< v (normalised law of section 5.2)
  double gain = 1.0;       ///< k of u = −k ∂H/∂p (3.13), folded convention
  double max_speed = 0.2;  ///< u_max of the saturation (3.13)
  UnicycleGains unicycle{};                    ///< kUnicycle: k_ω, ω_max
  DoubleIntegratorGains double_integrator{};   ///< kDoubleIntegrator: k_d, a_max
  double epsilon = 0.0;    ///< ε of Q_ε, for the wall terms of robot_dynamics.h
  /// Orientation in continuous time: the heading law (4.44) ṗ = v·u(δ*) would drive a robot
  /// heading at a wall out of Q. Within wall_slide_distance (r̄) of ∂Q_ε its velocity slides
  /// along the nearest wall (wall_sliding_velocity, robot_dynamics.h): the approach speed is
  /// limited, the tangential part kept, so the robot never reaches ∂Q_ε and never stops
  /// against a wall it meets at an angle. MinDist in continuous time slides the same way
  /// (its heading points into the wall at a corner waypoint). 0: off.
  double wall_slide_distance = 0.0;
  /// Upper bound of ‖ṗ_i‖ (u_max for the single integrator, else v): bounds the path
  /// travelled in a step.
  double speed_bound() const;
};
ControlSettings control_settings(const RunConfig& config);

/// The reference velocity of robot i at p: control_velocity for the normalised and
/// single-integrator laws, normalised_velocity for the state-carrying dynamics, sliding along
/// the nearest wall (ControlSettings::wall_slide_distance) in explore mode. `wall`:
/// wall_clearance(walls, p, ε) if the caller has it already (one edge scan instead of two).
Vec2 reference_velocity(const Command& command, Vec2 p, const ControlSettings& control,
                        const ContractedVisibility& walls, const WallClearance* wall = nullptr);

/// ṗ_i for one command: normalised_velocity (kNormalised: constant speed v toward the
/// target, fallback law of section 5.2.2) or single_integrator_velocity (kSingleIntegrator).
/// \throws std::invalid_argument for the dynamics that have state of their own (unicycle,
///         double integrator): only ClosedLoopModel integrates them (continuous time).
Vec2 control_velocity(const Command& command, const ControlSettings& control);

/// Numbers of ODE state per robot: 2 (p_x, p_y) for normalised and single integrator,
/// 3 (p_x, p_y, δ) for the unicycle, 4 (p_x, p_y, ṗ_x, ṗ_y) for the double integrator.
/// Robot i's block starts at stride·i.
std::size_t state_stride(DynamicsKind dynamics);
/// The state at rest: positions, δ_i = headings[i] (unicycle), ṗ_i = 0 (double integrator).
std::vector<double> initial_state(DynamicsKind dynamics, const std::vector<Vec2>& positions,
                                  const std::vector<double>& headings);
std::vector<Vec2> state_positions(DynamicsKind dynamics, std::span<const double> x);
/// Overwrites the positions of x (the other components are kept).
void set_state_positions(DynamicsKind dynamics, const std::vector<Vec2>& positions,
                         std::vector<double>& x);
/// The unicycle's δ_i wrapped into (−π, π]; empty for the other dynamics.
std::vector<double> state_headings(DynamicsKind dynamics, std::span<const double> x);

/// Robots that follow the stall escape's law instead of the run's strategy
/// (docs/time-integration.md, "Stall escape"): their commands come from `strategy`
/// (MinDist, section 5.2.1) and their velocities from `control` (which slides along walls in
/// continuous time). Empty `robots`: no escape.
struct EscapeCommands {
  const Strategy* strategy = nullptr;
  std::vector<bool> robots;
  ControlSettings control;
  bool escaping(std::size_t i) const { return strategy && i < robots.size() && robots[i]; }
};

/// The closed-loop model for one frozen snapshot: state x = (p_1x, p_1y, …, p_Nx, p_Ny),
/// ẋ_i = control_velocity(strategy.command(WorldView(snapshot, p), i)) for normalised and
/// single integrator; for the unicycle x_i = (p_ix, p_iy, δ_i) with (4.38) and
/// unicycle_input, the view's headings being the δ_i (the `headings` argument is then
/// ignored); for the double integrator x_i = (p_i, ṗ_i) with p̈_i =
/// double_integrator_acceleration (robot_dynamics.h); the reference velocity of both is
/// normalised_velocity(command, v). One event per robot,
/// "separatrix[i]", g_i = equilibrium_measure (strategy.h) − threshold (falling), armed only while the robot's
/// (frozen) share s̃_i is non-empty (g_i ≡ 1 otherwise). A state outside Q (a trial state of
/// the solver) makes rhs throw RecoverableRhsError, and disarms the events.
/// Immutable; keeps references to the snapshot and the strategy.
class ClosedLoopModel final : public OdeSystem {
 public:
  ClosedLoopModel(const WorldSnapshot& snapshot, const Strategy& strategy,
                  ControlSettings control, std::vector<double> headings,
                  double gradient_threshold, EscapeCommands escape = {});
  int dimension() const override;
  /// Every robot of the state x is in Q_ε (the loop's state space); rhs throws
  /// RecoverableRhsError for any other x, and only for it.
  bool admissible(std::span<const double> x) const;
  void rhs(double t, std::span<const double> x, std::span<double> dxdt) const override;
  std::vector<EventSpec> events() const override;
  void event_values(double t, std::span<const double> x, std::span<double> g) const override;

  /// Every robot's command at state x (one WorldView). \throws what Strategy::command throws.
  std::vector<Command> commands(std::span<const double> x) const;
  /// rhs and event_values from one evaluation of the commands at x (the explicit steps of
  /// the continuous run's sliding-mode fallback). \throws what Strategy::command throws.
  void evaluate(std::span<const double> x, std::span<double> dxdt, std::span<double> g) const;

 private:
  void derivative(std::span<const double> x, const std::vector<Command>& commands,
                  std::span<double> dxdt) const;
  /// ẋ of the unicycle / double integrator from the commands at x.
  void state_rhs(std::span<const double> x, const std::vector<Command>& commands,
                 std::span<double> dxdt) const;

  const ControlSettings& control_of(std::size_t robot) const {
    return escape_.escaping(robot) ? escape_.control : control_;
  }

  const WorldSnapshot* snapshot_;
  const Strategy* strategy_;
  ControlSettings control_;
  std::vector<double> headings_;
  double threshold_;
  EscapeCommands escape_;
};

/// Packs the positions into the ODE state (x, y per robot).
std::vector<double> pack_positions(const std::vector<Vec2>& positions);

/// Is p in Q_ε: strictly inside Q (exact locate) and dist(p, ∂Q) ≥ ε?
bool in_q_epsilon(const MapIndices& indices, Vec2 p, double epsilon);

/// N positions uniform in Q_ε: rejection sampling in the bounding box of Q with a
/// std::mt19937_64 seeded by `seed` and a portable uniform mapping ((bits >> 11)·2⁻⁵³),
/// so the same seed gives the same starts on every platform.
/// \throws std::runtime_error if 10⁶ draws per robot find no point (Q_ε nearly empty).
std::vector<Vec2> random_starts(const MapIndices& indices, int robots, double epsilon,
                                std::uint64_t seed);

/// The starts of a run: random (config.robots set, no config.start), else config.start,
/// else the map's start points. \throws InputError(where, "start[i]", …) for a start
/// outside Q_ε, or "start" when the map has none and no robots/start are configured.
std::vector<Vec2> start_positions(const RunConfig& config, const MapIndices& indices,
                                  const std::string& where);

/// Everything a run produces: the trace and the final explored set (for the picture).
struct ExplorationResult {
  Trace trace;
  ExploredSet explored;
  std::vector<Vec2> final_positions;
};

/// One mapping update S ← S ∪ V*_r(p_i) (Def. 2.11), seen right after it was made: the time,
/// the robot, the position it sensed from (a point of the robot's path, in Q_ε) and the
/// explored set after the update. Valid only during the observer's call.
struct MappingUpdate {
  double t = 0.0;
  std::size_t robot = 0;
  Vec2 position{};
  const ExploredSet& explored;
};
/// Called after every mapping update of a run, in the order they are made (for invariant
/// checks in stress tests, and for logs of the updates). An exception it throws ends the run
/// and propagates out of run_exploration.
using MappingUpdateObserver = std::function<void(const MappingUpdate&)>;

/// Runs the closed loop in config.time mode from `starts` (docs/time-integration.md).
/// Never throws for an outcome of the algorithm: a solver or model failure ends the run
/// with RunStatus::kSolverFailure and the trace so far. \pre validate(config) passed.
ExplorationResult run_exploration(const RunConfig& config, const MapIndices& indices,
                                  const std::vector<Vec2>& starts,
                                  const MappingUpdateObserver& observer = {});
ExplorationResult run_continuous(const RunConfig& config, const MapIndices& indices,
                                 const std::vector<Vec2>& starts,
                                 const MappingUpdateObserver& observer = {});
ExplorationResult run_discrete(const RunConfig& config, const MapIndices& indices,
                               const std::vector<Vec2>& starts,
                               const MappingUpdateObserver& observer = {});

}  // namespace dcv
