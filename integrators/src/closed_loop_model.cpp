// The closed-loop model ẋ = F(x; S) of Fig. 4.8 for a frozen snapshot (Assumption 4.1).
#include "dcv/integrators/closed_loop_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dcv/integrators/start_positions.h"

namespace dcv {

ClosedLoopModel::ClosedLoopModel(const WorldSnapshot& snapshot, const Strategy& strategy,
                                 ControlSettings control, std::vector<double> headings,
                                 double gradient_threshold, EscapeCommands escape)
    : snapshot_(&snapshot),
      strategy_(&strategy),
      control_(control),
      headings_(std::move(headings)),
      threshold_(gradient_threshold),
      escape_(std::move(escape)) {
  if (headings_.size() != snapshot.robot_count()) {
    throw std::invalid_argument("ClosedLoopModel: one heading per robot expected");
  }
}

int ClosedLoopModel::dimension() const {
  return static_cast<int>(state_stride(control_.dynamics) * snapshot_->robot_count());
}

const std::vector<Command>& ClosedLoopModel::cached_commands(std::span<const double> x) const {
  // CVODE evaluates the root functions and the right-hand side at the same state after
  // every re-initialisation (the segment's first point): one evaluation serves both. A
  // hit needs the same doubles, so the result is the one a fresh evaluation gives.
  if (!cache_valid_ || !std::equal(x.begin(), x.end(), cache_x_.begin(), cache_x_.end())) {
    cache_valid_ = false;
    cache_commands_ = commands(x);
    cache_x_.assign(x.begin(), x.end());
    cache_valid_ = true;
  }
  return cache_commands_;
}

std::vector<Command> ClosedLoopModel::commands(std::span<const double> x) const {
  const WorldView view(*snapshot_, state_positions(control_.dynamics, x),
                       control_.dynamics == DynamicsKind::kUnicycle
                           ? state_headings(control_.dynamics, x)
                           : headings_);
  std::vector<Command> out;
  out.reserve(view.robot_count());
  for (std::size_t i = 0; i < view.robot_count(); ++i) {
    out.push_back(escape_.command(*strategy_, view, i));
  }
  return out;
}

bool ClosedLoopModel::admissible(std::span<const double> x) const {
  for (const Vec2 p : state_positions(control_.dynamics, x)) {
    if (!in_q_epsilon(snapshot_->indices(), p, control_.epsilon)) return false;
  }
  return true;
}

void ClosedLoopModel::rhs(double /*t*/, std::span<const double> x, std::span<double> dxdt) const {
  // A trial state outside Q_ε is not a state of the loop: the one case CVODE retries with a
  // smaller step. Every other exception of the strategies is an error of the engine.
  if (!admissible(x)) throw RecoverableRhsError("trial state outside Q_eps");
  derivative(x, cached_commands(x), dxdt);
}

void ClosedLoopModel::evaluate(std::span<const double> x, std::span<double> dxdt,
                               std::span<double> g) const {
  const std::vector<Command> cmds = commands(x);
  derivative(x, cmds, dxdt);
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    g[i] = snapshot_->share(i).empty() ? 1.0 : equilibrium_measure(cmds[i]) - threshold_;
  }
}

void ClosedLoopModel::derivative(std::span<const double> x, const std::vector<Command>& cmds,
                                 std::span<double> dxdt) const {
  if (control_.dynamics == DynamicsKind::kUnicycle ||
      control_.dynamics == DynamicsKind::kDoubleIntegrator) {
    state_rhs(x, cmds, dxdt);
    return;
  }
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const Vec2 v = reference_velocity(cmds[i], {x[2 * i], x[2 * i + 1]}, control_of(i),
                                      snapshot_->indices().contracted());
    dxdt[2 * i] = v.x;
    dxdt[2 * i + 1] = v.y;
  }
}

void ClosedLoopModel::state_rhs(std::span<const double> x, const std::vector<Command>& cmds,
                                std::span<double> dxdt) const {
  const ContractedVisibility& walls = snapshot_->indices().contracted();
  const std::size_t stride = state_stride(control_.dynamics);
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const std::size_t k = stride * i;
    const Vec2 p{x[k], x[k + 1]};
    const WallClearance wall = wall_clearance(walls, p, control_.epsilon);
    const Vec2 w = reference_velocity(cmds[i], p, control_of(i), walls, &wall);
    if (control_.dynamics == DynamicsKind::kUnicycle) {
      // (4.38): ṗ = v(cos δ, sin δ), δ̇ = ω.
      const double delta = x[k + 2];
      const UnicycleInput u = unicycle_input(w, delta, wall, control_.unicycle);
      dxdt[k] = u.v * std::cos(delta);
      dxdt[k + 1] = u.v * std::sin(delta);
      dxdt[k + 2] = u.omega;
    } else {
      // Section 4.2.6: ṗ = velocity, p̈ = u.
      const Vec2 velocity{x[k + 2], x[k + 3]};
      const Vec2 a = double_integrator_acceleration(w, velocity, wall, control_.double_integrator);
      dxdt[k] = velocity.x;
      dxdt[k + 1] = velocity.y;
      dxdt[k + 2] = a.x;
      dxdt[k + 3] = a.y;
    }
  }
}

std::vector<EventSpec> ClosedLoopModel::events() const {
  std::vector<EventSpec> e;
  for (std::size_t i = 0; i < snapshot_->robot_count(); ++i) {
    e.push_back({"separatrix[" + std::to_string(i) + "]", Crossing::kFalling});
  }
  return e;
}

void ClosedLoopModel::event_values(double /*t*/, std::span<const double> x,
                                   std::span<double> g) const {
  if (!admissible(x)) {
    for (double& gi : g) gi = 1.0;  // not a state of the loop: no event here
    return;
  }
  const std::vector<Command>& cmds = cached_commands(x);
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    g[i] = snapshot_->share(i).empty() ? 1.0 : equilibrium_measure(cmds[i]) - threshold_;
  }
}

}  // namespace dcv
