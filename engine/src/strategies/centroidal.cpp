// Centroidal search-based DisCoverage (4.1)/(4.7), (4.22)/(4.23) and the fallback of
// sections 4.2.5 / 5.2.2.
#include "dcv/engine/strategies/centroidal.h"

#include <cmath>
#include <limits>

#include "dcv/engine/strategies/integration_domains.h"

namespace dcv {

Command centroid_command(const StarDomain& domain, const Density& density,
                         const QuadratureTolerance& tolerance, double heading) {
  const Vec2 p = domain.center;
  Command c;
  c.target = p;
  c.heading = heading;
  if (domain.sectors.empty()) return c;
  const WeightedMoments m = weighted_moments(domain, density, tolerance);
  c.objective.mass = m.mass;
  c.objective.H = m.polar_moment;
  c.objective.mass_error = m.error_estimate;
  c.objective.H_error = m.error_estimate * m.radius_scale * m.radius_scale;
  if (!(m.mass != 0.0) || !std::isfinite(m.mass)) return c;
  // ∂H/∂p = 2A_φ(p − m_φ) = 2(A_φ p − ∫ q φ): well defined for any sign of A_φ.
  c.objective.gradient = 2.0 * (m.mass * p - m.first_moment);
  c.objective.gradient_norm = norm(c.objective.gradient);
  c.step = (-1.0 / (2.0 * std::abs(m.mass))) * c.objective.gradient;
  c.target = p + c.step;
  const double len = norm(c.step);
  if (len > 0) {
    c.velocity_direction = (1.0 / len) * c.step;
    c.heading = std::atan2(c.step.y, c.step.x);
  }
  return c;
}

bool has_reachable_share(const WorldView& view, std::size_t i) {
  const WorldSnapshot& snapshot = view.snapshot();
  return !snapshot.share(i).empty() &&
         std::isfinite(snapshot.share_field(i).distance(view.position(i)));
}

Command fallback_command(const WorldView& view, std::size_t i,
                         const StrategyParameters& parameters) {
  const StarDomain domain =
      centroidal_domain(view, i, std::numeric_limits<double>::infinity(), parameters);
  Command c = centroid_command(domain, ConstantDensity(1.0), parameters.quadrature,
                               view.heading(i));
  c.mode = RobotMode::kFallback;
  c.frontier_length = 0.0;
  return c;
}

FallbackStrategy::FallbackStrategy(StrategyParameters parameters)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
}

Command FallbackStrategy::do_command(const WorldView& view, std::size_t i) const {
  return fallback_command(view, i, parameters_);
}

CentroidalDisCoverage::CentroidalDisCoverage(StrategyParameters parameters)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
}

Command CentroidalDisCoverage::do_command(const WorldView& view, std::size_t i) const {
  const WorldSnapshot& snapshot = view.snapshot();
  if (snapshot.share(i).empty()) return fallback_command(view, i, parameters_);
  // Every point of the integration domain is within r̄ of the robot: the distance queries
  // of the density scan only the frontier segments that can be nearest there.
  // The wall-free disk around the robot spares visibility tests: dist(p, ∂Q) in double has
  // a relative error ~1e-16, far inside the margin of 1e-9.
  const double clear = (1.0 - 1e-9) * view.indices().contracted().boundary_distance(view.position(i));
  const std::shared_ptr<const SegmentDistanceField::Near> field =
      snapshot.share_near(i, view.position(i), parameters_.integration_range, clear);
  // has_reachable_share, by the same distance (the Near's answer is the field's).
  if (!std::isfinite(field->distance(view.position(i)))) {
    return fallback_command(view, i, parameters_);
  }
  const DistanceFunction distance = [&field](Vec2 q) { return field->distance(q); };
  const StarDomain domain = centroidal_domain(view, i, parameters_.integration_range, parameters_);
  Command c;
  if (parameters_.density == FrontierDensityKind::kGaussian) {
    // A density point inside the wall-free disk lies in the interior of Q: "q ∈ S" skips
    // the exact point-in-Q test there (the same answer).
    const Vec2 p = view.position(i);
    const ExploredPredicate& anywhere = snapshot.explored_predicate();
    const ExploredPredicate& interior = snapshot.interior_explored_predicate();
    const double clear2 = clear * clear;
    const ExploredPredicate is_explored = [&anywhere, &interior, p, clear2](Vec2 q) {
      const Vec2 d = q - p;
      return dot(d, d) < clear2 ? interior(q) : anywhere(q);
    };
    const FrontierDensity density(distance, is_explored, parameters_.sigma);
    c = centroid_command(domain, density, parameters_.quadrature, view.heading(i));
  } else {
    const NegativeDistanceDensity density(distance);
    c = centroid_command(domain, density, parameters_.quadrature, view.heading(i));
  }
  c.mode = RobotMode::kExplore;
  c.frontier_length = snapshot.share(i).length;
  return c;
}

}  // namespace dcv
