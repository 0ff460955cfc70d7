/// \file
/// Adaptive Genz–Malik cubature of the weighted moments over a star domain in polar form
/// (see quadrature.h). Serves A_φ, m_φ (the centroid of eq. 4.3/4.7) and J_φ (eq. 3.14).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <vector>

#include "dcv/engine/domains/quadrature.h"
#include "domains/quadrature_internal.h"

namespace dcv {
namespace {

using Vec4 = std::array<double, 4>;

// Genz–Malik (1980) degree-7 rule with embedded degree-5 rule, 2 dimensions, on [−1, 1]²
// (weights normalised to the cell volume).
const double kL2 = std::sqrt(9.0 / 70.0);
const double kL3 = std::sqrt(9.0 / 10.0);
const double kL4 = std::sqrt(9.0 / 10.0);
const double kL5 = std::sqrt(9.0 / 19.0);
constexpr double kW1 = (12824.0 - 9120.0 * 2 + 400.0 * 4) / 19683.0;
constexpr double kW2 = 980.0 / 6561.0;
constexpr double kW3 = (1820.0 - 400.0 * 2) / 19683.0;
constexpr double kW4 = 200.0 / 19683.0;
constexpr double kW5 = 6859.0 / 19683.0 / 4.0;
constexpr double kE1 = (729.0 - 950.0 * 2 + 50.0 * 4) / 729.0;
constexpr double kE2 = 245.0 / 486.0;
constexpr double kE3 = (265.0 - 100.0 * 2) / 1458.0;
constexpr double kE4 = 25.0 / 729.0;
constexpr double kRatio = (9.0 / 70.0) / (9.0 / 10.0);  // λ2²/λ3²
constexpr int kNodesPerCell = 17;

struct Cell {
  int sector;
  double ta, tb, sa, sb;
  Vec4 value;
  double error;
  int split_axis;  // 0: θ, 1: s
  friend bool operator<(const Cell& l, const Cell& r) { return l.error < r.error; }
};

/// Integrand of the four moments about p in (θ, s) coordinates, t = s·ρ(θ).
class PolarIntegrand {
 public:
  PolarIntegrand(const StarDomain& d, const Density& phi) : d_(d), phi_(phi) {}
  Vec4 operator()(int sector, double theta, double s) const {
    const auto& sec = d_.sectors[static_cast<std::size_t>(sector)];
    const double r = sector_radius(sec, d_.center, theta);
    if (std::isinf(r)) throw std::invalid_argument("weighted_moments: domain is unbounded");
    const Vec2 u{std::cos(theta), std::sin(theta)};
    const double t = s * r;
    const double w = phi_.value(d_.center + t * u) * s * r * r;
    return {w, w * t * u.x, w * t * u.y, w * t * t};
  }

 private:
  const StarDomain& d_;
  const Density& phi_;
};

double error_norm(const Vec4& diff, const Vec4& scale) {
  double e = 0.0;
  for (int i = 0; i < 4; ++i) e = std::max(e, scale[i] * std::abs(diff[i]));
  return e;
}

Cell genz_malik(const PolarIntegrand& f, int sector, double ta, double tb, double sa, double sb,
                const Vec4& scale) {
  const double ct = 0.5 * (ta + tb), ht = 0.5 * (tb - ta);
  const double cs = 0.5 * (sa + sb), hs = 0.5 * (sb - sa);
  auto g = [&](double x, double y) { return f(sector, ct + ht * x, cs + hs * y); };
  const Vec4 f0 = g(0, 0);
  const Vec4 x2p = g(kL2, 0), x2m = g(-kL2, 0), y2p = g(0, kL2), y2m = g(0, -kL2);
  const Vec4 x3p = g(kL3, 0), x3m = g(-kL3, 0), y3p = g(0, kL3), y3m = g(0, -kL3);
  const Vec4 d4[4] = {g(kL4, kL4), g(kL4, -kL4), g(-kL4, kL4), g(-kL4, -kL4)};
  const Vec4 d5[4] = {g(kL5, kL5), g(kL5, -kL5), g(-kL5, kL5), g(-kL5, -kL5)};
  const double volume = 4.0 * ht * hs;
  Cell c{sector, ta, tb, sa, sb, {}, 0.0, 0};
  Vec4 diff{};
  double fourth_x = 0.0, fourth_y = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double s2 = x2p[i] + x2m[i] + y2p[i] + y2m[i];
    const double s3 = x3p[i] + x3m[i] + y3p[i] + y3m[i];
    const double s4 = d4[0][i] + d4[1][i] + d4[2][i] + d4[3][i];
    const double s5 = d5[0][i] + d5[1][i] + d5[2][i] + d5[3][i];
    const double i7 = kW1 * f0[i] + kW2 * s2 + kW3 * s3 + kW4 * s4 + kW5 * s5;
    const double i5 = kE1 * f0[i] + kE2 * s2 + kE3 * s3 + kE4 * s4;
    c.value[i] = volume * i7;
    diff[i] = volume * (i7 - i5);
    fourth_x = std::max(fourth_x, scale[i] * std::abs(x2p[i] + x2m[i] - 2 * f0[i] -
                                                      kRatio * (x3p[i] + x3m[i] - 2 * f0[i])));
    fourth_y = std::max(fourth_y, scale[i] * std::abs(y2p[i] + y2m[i] - 2 * f0[i] -
                                                      kRatio * (y3p[i] + y3m[i] - 2 * f0[i])));
  }
  c.error = error_norm(diff, scale);
  c.split_axis = (fourth_y > fourth_x) ? 1 : 0;
  return c;
}

Vec4 scale_for(double radius) {
  const double r = radius > 0.0 ? radius : 1.0;
  return {1.0, 1.0 / r, 1.0 / r, 1.0 / (r * r)};
}

}  // namespace

WeightedMoments weighted_moments(const StarDomain& domain, const Density& density,
                                 const QuadratureTolerance& tolerance) {
  if (const auto c = density.constant_value()) return constant_density_moments(domain, *c);
  const double radius = detail::radius_scale(domain, "weighted_moments");
  const Vec4 scale = scale_for(radius);
  const PolarIntegrand f(domain, density);
  std::priority_queue<Cell> queue;
  Vec4 total{};
  double total_error = 0.0;
  int evaluations = 0;
  auto push = [&](const Cell& c) {
    for (int i = 0; i < 4; ++i) total[i] += c.value[i];
    total_error += c.error;
    evaluations += kNodesPerCell;
    queue.push(c);
  };
  // Initial cells: sectors cut to at most π/2 wide.
  for (std::size_t k = 0; k < domain.sectors.size(); ++k) {
    const auto& s = domain.sectors[k];
    const double width = s.theta_end - s.theta_begin;
    if (!(width > 0.0)) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil(width / (std::numbers::pi / 2))));
    for (int j = 0; j < pieces; ++j) {
      const double a = s.theta_begin + width * j / pieces;
      const double b = (j + 1 == pieces) ? s.theta_end : s.theta_begin + width * (j + 1) / pieces;
      push(genz_malik(f, static_cast<int>(k), a, b, 0.0, 1.0, scale));
    }
  }
  bool converged = true;
  while (!queue.empty() &&
         total_error > std::max(tolerance.absolute, tolerance.relative * std::abs(total[0]))) {
    if (evaluations + 2 * kNodesPerCell > tolerance.max_evaluations) {
      converged = false;
      break;
    }
    const Cell worst = queue.top();
    const double mt = 0.5 * (worst.ta + worst.tb), ms = 0.5 * (worst.sa + worst.sb);
    const bool along_theta = worst.split_axis == 0;
    if ((along_theta && !(mt > worst.ta && mt < worst.tb)) ||
        (!along_theta && !(ms > worst.sa && ms < worst.sb))) {
      converged = false;  // cell at machine resolution
      break;
    }
    queue.pop();
    for (int i = 0; i < 4; ++i) total[i] -= worst.value[i];
    total_error -= worst.error;
    if (along_theta) {
      push(genz_malik(f, worst.sector, worst.ta, mt, worst.sa, worst.sb, scale));
      push(genz_malik(f, worst.sector, mt, worst.tb, worst.sa, worst.sb, scale));
    } else {
      push(genz_malik(f, worst.sector, worst.ta, worst.tb, worst.sa, ms, scale));
      push(genz_malik(f, worst.sector, worst.ta, worst.tb, ms, worst.sb, scale));
    }
  }
  // Re-sum from the cells (the running totals accumulate cancellation error).
  Vec4 sum{};
  double error = 0.0;
  while (!queue.empty()) {
    for (int i = 0; i < 4; ++i) sum[i] += queue.top().value[i];
    error += queue.top().error;
    queue.pop();
  }
  return detail::to_moments(sum, domain.center, error, radius, evaluations, converged);
}

WeightedMoments weighted_moments_fixed(const StarDomain& domain, const Density& density,
                                       int angular_splits, int radial_splits) {
  if (angular_splits < 1 || radial_splits < 1) {
    throw std::invalid_argument("weighted_moments_fixed: splits must be >= 1");
  }
  const double radius = detail::radius_scale(domain, "weighted_moments_fixed");
  const Vec4 scale = scale_for(radius);
  const PolarIntegrand f(domain, density);
  Vec4 sum{};
  double error = 0.0;
  int evaluations = 0;
  for (std::size_t k = 0; k < domain.sectors.size(); ++k) {
    const auto& s = domain.sectors[k];
    const double width = s.theta_end - s.theta_begin;
    if (!(width > 0.0)) continue;
    for (int j = 0; j < angular_splits; ++j) {
      const double a = s.theta_begin + width * j / angular_splits;
      const double b = s.theta_begin + width * (j + 1) / angular_splits;
      for (int m = 0; m < radial_splits; ++m) {
        const Cell c = genz_malik(f, static_cast<int>(k), a, b,
                                  static_cast<double>(m) / radial_splits,
                                  static_cast<double>(m + 1) / radial_splits, scale);
        for (int i = 0; i < 4; ++i) sum[i] += c.value[i];
        error += c.error;
        evaluations += kNodesPerCell;
      }
    }
  }
  return detail::to_moments(sum, domain.center, error, radius, evaluations, true);
}

}  // namespace dcv
