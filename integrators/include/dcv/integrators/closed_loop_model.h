#pragma once
/// \file
/// The closed-loop model ẋ = F(x; S) of Fig. 4.8 for one frozen snapshot (Assumption 4.1):
/// the right-hand side CVODE integrates between mapping updates, and the root functions of
/// the separatrix event (Cor. 4.2/4.4). docs/time-integration.md.
#include <span>
#include <vector>
#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/control_settings.h"
#include "dcv/integrators/ode_state.h"
#include "dcv/integrators/ode_system.h"

namespace dcv {

/// Robots that follow the stall escape's law instead of the run's strategy
/// (docs/time-integration.md, "Stall escape"): their commands come from `strategy`
/// (MinDist, section 5.2.1) and their velocities from `control` (which slides along walls in
/// continuous time). Empty `robots`: no escape.
struct EscapeCommands {
  const Strategy* strategy = nullptr;
  std::vector<bool> robots;
  ControlSettings control;
  bool escaping(std::size_t i) const { return strategy && i < robots.size() && robots[i]; }
  /// Robot i's command: the escape's while robot i escapes, else `run_strategy`'s.
  Command command(const Strategy& run_strategy, const WorldView& view, std::size_t i) const {
    return escaping(i) ? strategy->command(view, i) : run_strategy.command(view, i);
  }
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
/// Keeps references to the snapshot and the strategy. Logically immutable; rhs and
/// event_values share a one-entry cache of the commands at the last state (not
/// thread-safe: one model per solver).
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

  /// commands(x), reused while x is the last state asked for (bit for bit).
  const std::vector<Command>& cached_commands(std::span<const double> x) const;
  const ControlSettings& control_of(std::size_t robot) const {
    return escape_.escaping(robot) ? escape_.control : control_;
  }

  const WorldSnapshot* snapshot_;
  const Strategy* strategy_;
  ControlSettings control_;
  std::vector<double> headings_;
  double threshold_;
  EscapeCommands escape_;
  mutable bool cache_valid_ = false;
  mutable std::vector<double> cache_x_;
  mutable std::vector<Command> cache_commands_;
};

}  // namespace dcv
