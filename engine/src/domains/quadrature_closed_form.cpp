/// \file
/// Constant-density moments in closed form (circular sectors, triangles), the degree of
/// star-shapedness J* (eq. 4.35), and helpers shared by the quadrature units.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dcv/engine/domains/quadrature.h"
#include "dcv/engine/domains/star_domain_ops.h"
#include "domains/quadrature_gauss_kronrod.h"
#include "domains/quadrature_internal.h"

namespace dcv {
namespace detail {

double radius_scale(const StarDomain& domain, const char* where) {
  double radius = 0.0;
  for (const auto& s : domain.sectors) {
    if (!(s.theta_end > s.theta_begin)) continue;
    for (int j = 0; j <= 4; ++j) {
      // The sector's own end angles exactly: a sector closed at a tangency of an ε-disk
      // (close_tangent_windows) is finite up to its end but not one ulp beyond, where
      // begin + (end − begin)·4/4 may round to.
      const double th = j == 4 ? s.theta_end
                               : std::min(s.theta_end,
                                          s.theta_begin + (s.theta_end - s.theta_begin) * j / 4.0);
      const double r = sector_radius(s, domain.center, th);
      if (std::isinf(r)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << where << ": domain is unbounded: sector [" << s.theta_begin << ", "
            << s.theta_end << "], bound kind " << static_cast<int>(s.bound.kind) << " (c = ("
            << s.bound.c.x << ", " << s.bound.c.y << "), r = " << s.bound.r << "), theta " << th
            << ", centre (" << domain.center.x << ", " << domain.center.y << ")";
        throw std::invalid_argument(msg.str());
      }
      radius = std::max(radius, r);
    }
  }
  return radius;
}

WeightedMoments to_moments(const std::array<double, 4>& about_p, Vec2 p, double error,
                           double radius, int evaluations, bool converged) {
  WeightedMoments m;
  m.mass = about_p[0];
  m.first_moment = Vec2{about_p[1], about_p[2]} + about_p[0] * p;
  m.polar_moment = about_p[3];
  m.error_estimate = error;
  m.radius_scale = radius;
  m.evaluations = evaluations;
  m.converged = converged;
  return m;
}

}  // namespace detail

WeightedMoments constant_density_moments(const StarDomain& domain, double c) {
  const Vec2 p = domain.center;
  const double radius = detail::radius_scale(domain, "constant_density_moments");
  const std::array<double, 4> scale = {1.0, 1.0 / std::max(radius, 1e-300), 1.0 / std::max(radius, 1e-300),
                                       1.0 / std::max(radius * radius, 1e-300)};
  std::array<double, 4> sum{};
  double error = 0.0;
  for (const auto& s : domain.sectors) {
    const double a = s.theta_begin, e = s.theta_end, width = e - a;
    if (!(width > 0.0)) continue;
    switch (s.bound.kind) {
      case RadialBound::Kind::kCircle: {
        // Circular sector: ∫∫ t·(1, t u, t²) dt dθ with t ∈ [0, r].
        const double r = s.bound.r, mid = 0.5 * (a + e), half = std::sin(0.5 * width);
        sum[0] += 0.5 * r * r * width;
        sum[1] += r * r * r / 3.0 * 2.0 * std::cos(mid) * half;  // sin e − sin a
        sum[2] += r * r * r / 3.0 * 2.0 * std::sin(mid) * half;  // cos a − cos e
        sum[3] += 0.25 * r * r * r * r * width;
        break;
      }
      case RadialBound::Kind::kLine: {
        // Triangle (p, qa, qe): area ½ qa×qe, centroid (qa+qe)/3, J = A/6 (qa² + qa·qe + qe²).
        const double ra = radial_distance(s.bound, p, a), re = radial_distance(s.bound, p, e);
        const Vec2 qa{ra * std::cos(a), ra * std::sin(a)}, qe{re * std::cos(e), re * std::sin(e)};
        const double A = 0.5 * ra * re * std::sin(width);
        sum[0] += A;
        sum[1] += A * (qa.x + qe.x) / 3.0;
        sum[2] += A * (qa.y + qe.y) / 3.0;
        sum[3] += A / 6.0 * (dot(qa, qa) + dot(qa, qe) + dot(qe, qe));
        break;
      }
      default: {
        // t-integral in closed form, θ by adaptive Gauss–Kronrod.
        auto f = [&](double th) {
          const double r = sector_radius(s, p, th);
          const double r2 = r * r, r3 = r2 * r;
          return std::array<double, 4>{0.5 * r2, r3 / 3.0 * std::cos(th), r3 / 3.0 * std::sin(th),
                                       0.25 * r2 * r2};
        };
        const auto res = detail::gk15_adaptive<4>(f, {a, e}, scale, 0.0, 1e-14, 100000);
        for (int i = 0; i < 4; ++i) sum[i] += res.value[i];
        error += res.error;
      }
    }
  }
  for (double& v : sum) v *= c;
  error = std::abs(c) * error + 8.0 * std::numeric_limits<double>::epsilon() * std::abs(sum[0]);
  return detail::to_moments(sum, p, error, radius, 0, true);
}

// Eq. 4.35.
double degree_of_star_shapedness(const StarDomain& visible_part, double cell_area) {
  if (!(cell_area > 0.0) || std::isinf(cell_area)) {
    throw std::invalid_argument("degree_of_star_shapedness: cell area must be finite and > 0");
  }
  return area(visible_part) / cell_area;
}

}  // namespace dcv
