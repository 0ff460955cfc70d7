// The objective of the theorem in question at one state (team_objective.h).
#include "dcv/analysis/team_objective.h"

#include <cmath>
#include <limits>
#include <span>

#include "dcv/engine/domains/density.h"
#include "dcv/engine/domains/quadrature.h"
#include "dcv/engine/strategies/integration_domains.h"
#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/control_settings.h"
#include "dcv/integrators/ode_state.h"

namespace dcv {
namespace {

/// Which r²·A_φ(V_i \ D) term the full objective adds to J_φ(D, p_i) for an exploring robot.
enum class OuterTerm {
  kNone,      ///< (4.22), (3.14), (3.18), MinDist, orientation: H_i is the command's own H
  kFrontier,  ///< (4.1): r̄²·A_φ(V_i \ V_{i,r̄}) with the frontier density (4.5)/(4.6)
  kCoverage,  ///< (3.21): r²·A_φ(V_i \ V_{i,r}) with the coverage density
};

}  // namespace

struct TeamObjective::Impl {
  const RunConfig& config;
  const MapIndices& indices;
  StrategyParameters parameters;
  std::unique_ptr<Strategy> strategy;
  std::unique_ptr<Strategy> escape_strategy;
  ControlSettings control;
  OuterTerm outer = OuterTerm::kNone;

  Impl(const RunConfig& c, const MapIndices& i)
      : config(c),
        indices(i),
        parameters(strategy_parameters(c)),
        strategy(make_strategy(c.strategy, parameters)),
        escape_strategy(make_strategy(StrategyType::kMinDist, parameters)),
        control(control_settings(c)) {
    const bool voronoi_cells = indices.convex() && parameters.domain != DomainModel::kVisibility;
    if (c.strategy == StrategyType::kCentroidal && voronoi_cells) outer = OuterTerm::kFrontier;
    if (c.strategy == StrategyType::kCoverageLimited) outer = OuterTerm::kCoverage;
  }

  /// r²·A_φ(C_i \ D) = r²·(A_φ(C_i) − A_φ(D)) with C_i the whole (visible) cell
  /// (centroidal_domain with an unlimited range: the convex Voronoi cell on a convex map),
  /// and the bound of its error.
  std::pair<double, double> outer_term(const WorldView& view, std::size_t i,
                                       const Command& c) const {
    const double r = parameters.integration_range;
    const StarDomain cell =
        centroidal_domain(view, i, std::numeric_limits<double>::infinity(), parameters);
    if (cell.sectors.empty()) return {0.0, 0.0};
    WeightedMoments m;
    if (outer == OuterTerm::kCoverage) {
      const ConstantDensity uniform(1.0);
      const Density& density = parameters.coverage_density ? *parameters.coverage_density : uniform;
      m = weighted_moments(cell, density, parameters.quadrature);
    } else {
      const WorldSnapshot& snapshot = view.snapshot();
      const SegmentDistanceField& field = snapshot.share_field(i);
      const DistanceFunction distance = [&field](Vec2 q) { return field.distance(q); };
      if (parameters.density == FrontierDensityKind::kGaussian) {
        m = weighted_moments(cell, FrontierDensity(distance, snapshot.explored_predicate(),
                                                   parameters.sigma),
                             parameters.quadrature);
      } else {
        m = weighted_moments(cell, NegativeDistanceDensity(distance), parameters.quadrature);
      }
    }
    return {r * r * (m.mass - c.objective.mass),
            r * r * (m.error_estimate + c.objective.mass_error)};
  }
};

TeamObjective::TeamObjective(const RunConfig& config, const MapIndices& indices)
    : impl_(std::make_unique<Impl>(config, indices)) {
  switch (config.strategy) {
    case StrategyType::kCentroidal:
      objective_name_ = impl_->outer == OuterTerm::kFrontier
                            ? "H_discover (4.1): J_phi(V_i,rbar) + rbar^2 A_phi(V_i \\ V_i,rbar)"
                            : "H*_discover (4.22): J_phi(V*eps_i,rbar ∩ V_i)";
      break;
    case StrategyType::kMinDist: objective_name_ = "sum of d_g(p_i, q*_i) (MinDist, Def. 4.1)"; break;
    case StrategyType::kOrientation:
      objective_name_ = "H_orient (4.39)/(4.49) at delta* (a function of the heading)";
      break;
    case StrategyType::kCoverageCover: objective_name_ = "H_cover (3.14)"; break;
    case StrategyType::kCoverageArea: objective_name_ = "H_area (3.18)"; break;
    case StrategyType::kCoverageLimited:
      objective_name_ = "H_lim (3.21): J_phi(V_i,r) + r^2 A_phi(V_i \\ V_i,r)";
      break;
    case StrategyType::kFallback: objective_name_ = "H_cover (3.14), phi = 1"; break;
  }
  objective_name_ += "; robots in fallback contribute J_1 over their visible cell (section 4.2.5)";
  if (config.strategy == StrategyType::kOrientation) {
    rate_name_ = "none: the orientation law ascends H_orient in the heading, not a p-gradient";
  } else if (config.time == TimeMode::kDiscrete) {
    rate_name_ = "first order: sum_i dH_i/dp_i(p(t_j)) . (p_i(t_j+1-) - p_i(t_j))";
  } else if (config.dynamics == DynamicsKind::kSingleIntegrator) {
    rate_name_ = "(4.14)/(4.33): -sum_i 2 A_phi,i k |p_i - m_i|^2 (unsaturated), trapezoid in t";
  } else if (config.dynamics == DynamicsKind::kNormalised) {
    rate_name_ = "normalised law (section 5.2): -sum_i 2 |A_phi,i| v |p_i - m_i| (explore), "
                 "dH_i/dp_i . pdot_i in general, trapezoid in t";
  } else {
    rate_name_ = "none: the velocities of this dynamics are state, not in the mapping log";
  }
}

TeamObjective::~TeamObjective() = default;

TeamEvaluation TeamObjective::evaluate(const WorldSnapshot& snapshot,
                                       const std::vector<Vec2>& positions,
                                       const std::vector<double>& headings,
                                       const std::vector<std::size_t>& escaping) const {
  const Impl& m = *impl_;
  const std::size_t n = positions.size();
  EscapeCommands escape;
  if (!escaping.empty()) {
    escape.strategy = m.escape_strategy.get();
    escape.robots.assign(n, false);
    for (const std::size_t i : escaping) escape.robots.at(i) = true;
    escape.control = m.control;
    if (m.config.time == TimeMode::kContinuous) escape.control.wall_slide_distance = m.config.integration_range;
  }
  TeamEvaluation e;
  const std::vector<double> x = initial_state(m.config.dynamics, positions, headings);
  const bool first_order = m.config.dynamics == DynamicsKind::kNormalised ||
                           m.config.dynamics == DynamicsKind::kSingleIntegrator;
  // The closed-loop model of the snapshot gives the commands and, for first-order dynamics,
  // the velocities of the law as the run integrated it (wall sliding included).
  const ClosedLoopModel model(snapshot, *m.strategy, m.control, headings, -1.0, escape);
  const WorldView view(snapshot, positions, headings);
  e.commands = model.commands(x);
  if (first_order && m.config.time == TimeMode::kContinuous) {
    std::vector<double> dxdt(x.size());
    model.rhs(0.0, x, dxdt);
    for (std::size_t i = 0; i < n; ++i) e.velocities.push_back({dxdt[2 * i], dxdt[2 * i + 1]});
  }
  e.H.resize(n);
  e.H_error.resize(n);
  e.outer.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Command& c = e.commands[i];
    double H = c.objective.H;
    double error = c.objective.H_error;
    const bool escaping_robot = escape.escaping(i);
    if (m.outer != OuterTerm::kNone && c.mode == RobotMode::kExplore && !escaping_robot) {
      const auto [term, term_error] = m.outer_term(view, i, c);
      H += term;
      error += term_error;
      e.outer[i] = term;
      e.total_outer += term;
    }
    const bool limited = c.mode == RobotMode::kExplore && !escaping_robot &&
                         (m.config.strategy == StrategyType::kCentroidal ||
                          m.config.strategy == StrategyType::kCoverageLimited);
    const double r2 = m.parameters.integration_range * m.parameters.integration_range;
    e.total_reduced += limited ? c.objective.H - r2 * c.objective.mass : c.objective.H;
    e.total_reduced_error += c.objective.H_error + (limited ? r2 * c.objective.mass_error : 0.0);
    e.H[i] = H;
    e.H_error[i] = error;
    e.total_H += H;
    e.total_error += error;
  }
  if (e.velocities.empty() || m.config.strategy == StrategyType::kOrientation) {
    e.H_dot = std::numeric_limits<double>::quiet_NaN();
  } else {
    e.H_dot = 0.0;
    for (std::size_t i = 0; i < n; ++i) e.H_dot += dot(e.commands[i].objective.gradient, e.velocities[i]);
  }
  return e;
}

}  // namespace dcv
