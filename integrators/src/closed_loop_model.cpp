// The closed-loop model ẋ = F(x; S) of Fig. 4.8 for a frozen snapshot (Assumption 4.1).
#include <cmath>
#include <stdexcept>
#include <string>

#include "dcv/engine/strategies/control_law.h"
#include "dcv/integrators/exploration.h"

namespace dcv {

StrategyType strategy_type(StrategyKind kind) {
  switch (kind) {
    case StrategyKind::kCentroidal: return StrategyType::kCentroidal;
    case StrategyKind::kOrientation: return StrategyType::kOrientation;
    case StrategyKind::kMinDist: return StrategyType::kMinDist;
    case StrategyKind::kCoverageCover: return StrategyType::kCoverageCover;
    case StrategyKind::kCoverageArea: return StrategyType::kCoverageArea;
    case StrategyKind::kCoverageLimited: return StrategyType::kCoverageLimited;
  }
  throw std::invalid_argument("unknown strategy kind");
}

StrategyParameters strategy_parameters(const RunConfig& c) {
  StrategyParameters p;
  p.integration_range = c.integration_range;
  p.epsilon = c.epsilon;
  p.quadrature.relative = c.quadrature.relative_tolerance;
  p.quadrature.absolute = c.quadrature.absolute_tolerance;
  p.quadrature.max_evaluations = c.quadrature.max_evaluations;
  p.sigma = c.sigma;
  p.theta = c.theta;
  p.density = c.density == DensityKind::kGaussian ? FrontierDensityKind::kGaussian
                                                   : FrontierDensityKind::kNegativeDistance;
  p.heading_search = c.heading_search == HeadingSearch::kLocal ? HeadingSearchMode::kLocal
                                                               : HeadingSearchMode::kGlobal;
  return p;
}

double ControlSettings::speed_bound() const {
  return dynamics == DynamicsKind::kSingleIntegrator ? max_speed : speed;
}

ControlSettings control_settings(const RunConfig& c) {
  return ControlSettings{c.dynamics, c.speed, c.gain, c.max_speed};
}

Vec2 control_velocity(const Command& command, const ControlSettings& control) {
  switch (control.dynamics) {
    case DynamicsKind::kNormalised: return normalised_velocity(command, control.speed);
    case DynamicsKind::kSingleIntegrator:
      return single_integrator_velocity(command, control.gain, control.max_speed);
    case DynamicsKind::kUnicycle:
    case DynamicsKind::kDoubleIntegrator: break;
  }
  throw std::invalid_argument(std::string("dynamics ") + to_string(control.dynamics) +
                              " not implemented yet");
}

std::vector<double> pack_positions(const std::vector<Vec2>& positions) {
  std::vector<double> x;
  x.reserve(2 * positions.size());
  for (const Vec2& p : positions) {
    x.push_back(p.x);
    x.push_back(p.y);
  }
  return x;
}

std::vector<Vec2> unpack_positions(std::span<const double> x) {
  std::vector<Vec2> p(x.size() / 2);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = Vec2{x[2 * i], x[2 * i + 1]};
  return p;
}

ClosedLoopModel::ClosedLoopModel(const WorldSnapshot& snapshot, const Strategy& strategy,
                                 ControlSettings control, std::vector<double> headings,
                                 double gradient_threshold)
    : snapshot_(&snapshot),
      strategy_(&strategy),
      control_(control),
      headings_(std::move(headings)),
      threshold_(gradient_threshold) {
  if (headings_.size() != snapshot.robot_count()) {
    throw std::invalid_argument("ClosedLoopModel: one heading per robot expected");
  }
}

int ClosedLoopModel::dimension() const { return static_cast<int>(2 * snapshot_->robot_count()); }

std::vector<Command> ClosedLoopModel::commands(std::span<const double> x) const {
  const WorldView view(*snapshot_, unpack_positions(x), headings_);
  std::vector<Command> out;
  out.reserve(view.robot_count());
  for (std::size_t i = 0; i < view.robot_count(); ++i) out.push_back(strategy_->command(view, i));
  return out;
}

void ClosedLoopModel::rhs(double /*t*/, std::span<const double> x, std::span<double> dxdt) const {
  std::vector<Command> cmds;
  try {
    cmds = commands(x);
  } catch (const std::invalid_argument& e) {
    // A trial state outside Q (or Q_ε): CVODE retries with a smaller step.
    throw RecoverableRhsError(e.what());
  }
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const Vec2 v = control_velocity(cmds[i], control_);
    dxdt[2 * i] = v.x;
    dxdt[2 * i + 1] = v.y;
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
  std::vector<Command> cmds;
  try {
    cmds = commands(x);
  } catch (const std::invalid_argument&) {
    for (double& gi : g) gi = 1.0;  // not a state of the loop: no event here
    return;
  }
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    g[i] = snapshot_->share(i).empty() ? 1.0 : equilibrium_measure(cmds[i]) - threshold_;
  }
}

}  // namespace dcv
