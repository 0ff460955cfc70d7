// Static coverage (section 3.1): H_cover (3.14)/(3.16), H_area (3.18)/(3.19),
// H_lim (3.21)/(3.22), continuous-time Lloyd (3.13).
#include "dcv/engine/strategies/coverage.h"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "dcv/engine/strategies/centroidal.h"
#include "dcv/engine/strategies/integration_domains.h"
#include "domains/quadrature_gauss_kronrod.h"

namespace dcv {
namespace {

/// ∫ over the circle sectors (radius r) of the domain of u(θ) φ(p + r u(θ)) r dθ: the
/// outward-normal integral of (3.19) with the sign that makes it −∂H_area/∂p.
Vec2 arc_normal_integral(const StarDomain& domain, double r, const Density& density,
                         const QuadratureTolerance& tolerance) {
  const Vec2 p = domain.center;
  Vec2 sum{};
  const std::optional<double> c = density.constant_value();
  for (const StarSector& s : domain.sectors) {
    if (s.bound.kind != RadialBound::Kind::kCircle || s.bound.r != r) continue;
    const double a = s.theta_begin, b = s.theta_end;
    if (!(b > a)) continue;
    if (c) {
      sum = sum + (*c * r) * Vec2{std::sin(b) - std::sin(a), std::cos(a) - std::cos(b)};
      continue;
    }
    const auto f = [&](double t) {
      const Vec2 u{std::cos(t), std::sin(t)};
      const double w = density(p + r * u) * r;
      return std::array<double, 3>{w, w * u.x, w * u.y};
    };
    const auto res = detail::gk15_adaptive<3>(f, {a, b}, {1.0, 1.0, 1.0}, tolerance.absolute,
                                              tolerance.relative, tolerance.max_evaluations);
    sum = sum + Vec2{res.value[1], res.value[2]};
  }
  return sum;
}

}  // namespace

CoverageStrategy::CoverageStrategy(CoverageObjective objective, StrategyParameters parameters)
    : objective_(objective), parameters_(std::move(parameters)) {
  validate(parameters_);
}

std::string CoverageStrategy::do_name() const {
  switch (objective_) {
    case CoverageObjective::kCover: return "coverage-cover";
    case CoverageObjective::kArea: return "coverage-area";
    case CoverageObjective::kLimited: return "coverage-limited";
  }
  return "coverage";
}

Command CoverageStrategy::do_command(const WorldView& view, std::size_t i) const {
  const ConstantDensity uniform(1.0);
  const Density& density =
      parameters_.coverage_density ? *parameters_.coverage_density : uniform;
  const double r = parameters_.integration_range;
  if (objective_ == CoverageObjective::kCover) {
    const StarDomain domain =
        centroidal_domain(view, i, std::numeric_limits<double>::infinity(), parameters_);
    return centroid_command(domain, density, parameters_.quadrature, view.heading(i));
  }
  const StarDomain domain = centroidal_domain(view, i, r, parameters_);
  if (objective_ == CoverageObjective::kLimited) {
    return centroid_command(domain, density, parameters_.quadrature, view.heading(i));
  }
  // kArea (3.18)/(3.19).
  const Vec2 p = view.position(i);
  Command c;
  c.heading = view.heading(i);
  c.target = p;
  if (domain.sectors.empty()) return c;
  const WeightedMoments m = weighted_moments(domain, density, parameters_.quadrature);
  c.objective.mass = m.mass;
  c.objective.H = -m.mass;
  c.objective.mass_error = m.error_estimate;
  c.objective.H_error = m.error_estimate;
  const Vec2 descent = arc_normal_integral(domain, r, density, parameters_.quadrature);
  c.objective.gradient = -1.0 * descent;
  c.objective.gradient_norm = norm(descent);
  c.step = descent;
  c.target = p + descent;
  if (c.objective.gradient_norm > 0) {
    c.velocity_direction = (1.0 / c.objective.gradient_norm) * descent;
    c.heading = std::atan2(descent.y, descent.x);
  }
  return c;
}

}  // namespace dcv
