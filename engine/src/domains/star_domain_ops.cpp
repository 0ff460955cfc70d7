#include "dcv/engine/domains/star_domain_ops.h"
#include "dcv/maps/angles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcv/maps/ring.h"
#include "domains/quadrature_gauss_kronrod.h"

namespace dcv {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Sign of the orientation of (p, a, b) with Shewchuk's first-stage error bound: +1 / −1 when
/// certain for the exact double inputs, 0 when rounding could flip it.
int certified_orientation(Vec2 p, Vec2 a, Vec2 b) {
  constexpr double kEps = std::numeric_limits<double>::epsilon() / 2.0;  // 2^-53
  constexpr double kBound = (3.0 + 16.0 * kEps) * kEps;
  const double left = (a.x - p.x) * (b.y - p.y);
  const double right = (a.y - p.y) * (b.x - p.x);
  const double det = left - right;
  const double bound = kBound * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return 0;
}

}  // namespace

double rho(const StarDomain& domain, double theta) {
  const auto& s = domain.sectors;
  if (s.empty()) return 0.0;
  const double theta0 = s.front().theta_begin;
  const double t = theta0 + angle_offset(theta, theta0);
  // Last sector with theta_begin ≤ t.
  auto it = std::upper_bound(s.begin(), s.end(), t, [](double value, const StarSector& sec) {
    return value < sec.theta_begin;
  });
  if (it == s.begin()) return 0.0;
  --it;
  if (t > it->theta_end) return 0.0;
  return radial_distance(it->bound, domain.center, t);
}

StarDomain make_disk(Vec2 p, double r) {
  if (!(r >= 0.0)) throw std::invalid_argument("make_disk: radius must be >= 0");
  StarDomain d{p, {}};
  if (r > 0.0) d.sectors.push_back({-std::numbers::pi, std::numbers::pi, RadialBound::circle(r)});
  return d;
}

StarDomain polygon_to_star_domain(const Ring& polygon_in, Vec2 p) {
  if (polygon_in.size() < 3) {
    throw std::invalid_argument("polygon_to_star_domain: polygon needs at least 3 vertices");
  }
  Ring poly = polygon_in;
  if (signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  const std::size_t n = poly.size();

  // Unwrapped vertex angles α_i (α_n belongs to v_0 after one turn), monotone.
  std::vector<double> alpha(n + 1);
  std::vector<int> turn(n);
  alpha[0] = std::atan2(poly[0].y - p.y, poly[0].x - p.x);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    if (a == p || b == p) {
      throw std::invalid_argument("polygon_to_star_domain: p is a vertex of the polygon");
    }
    turn[i] = certified_orientation(p, a, b);
    if (turn[i] < 0) {
      throw std::invalid_argument("polygon_to_star_domain: polygon is not star-shaped w.r.t. p "
                                  "(edge " + std::to_string(i) + " turns away from p)");
    }
    if (turn[i] == 0 && dot(a - p, b - p) <= 0.0) {
      throw std::invalid_argument("polygon_to_star_domain: p lies on edge " + std::to_string(i));
    }
    const double raw = std::atan2(b.y - p.y, b.x - p.x);
    // Lift raw into (α_i − π, α_i + π], then keep the sequence monotone.
    double lifted = alpha[i] + angle_offset(raw, alpha[i]);
    if (lifted - alpha[i] > std::numbers::pi) lifted -= kTwoPi;
    alpha[i + 1] = std::max(alpha[i], lifted);
  }
  const double winding = std::round((alpha[n] - alpha[0]) / kTwoPi);
  if (winding != 1.0) {
    throw std::invalid_argument("polygon_to_star_domain: p is not inside the polygon (winding " +
                                std::to_string(static_cast<long long>(winding)) + ")");
  }
  alpha[n] = alpha[0] + kTwoPi;
  for (std::size_t i = n; i-- > 1;) alpha[i] = std::min(alpha[i], alpha[i + 1]);

  StarDomain d{p, {}};
  for (std::size_t i = 0; i < n; ++i) {
    if (turn[i] == 0 || !(alpha[i + 1] > alpha[i])) continue;  // radial edge: no sector
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    const Vec2 e = b - a;
    const double len = norm(e);
    const Vec2 outward{e.y / len, -e.x / len};
    d.sectors.push_back({alpha[i], alpha[i + 1], RadialBound::line(a, outward)});
  }
  return d;
}

double area(const StarDomain& domain) {
  const Vec2 p = domain.center;
  double total = 0.0;
  for (const auto& s : domain.sectors) {
    const double width = s.theta_end - s.theta_begin;
    if (!(width > 0.0)) continue;
    switch (s.bound.kind) {
      case RadialBound::Kind::kCircle:
        total += 0.5 * s.bound.r * s.bound.r * width;
        break;
      case RadialBound::Kind::kLine: {
        // Triangle p, q(θ_b), q(θ_e): ½ ρ_b ρ_e sin Δθ.
        const double rb = radial_distance(s.bound, p, s.theta_begin);
        const double re = radial_distance(s.bound, p, s.theta_end);
        const double rm = radial_distance(s.bound, p, 0.5 * (s.theta_begin + s.theta_end));
        if (std::isinf(rb) || std::isinf(re) || std::isinf(rm)) return kInf;
        total += 0.5 * rb * re * std::sin(width);
        break;
      }
      default: {
        bool unbounded = false;
        auto f = [&](double th) {
          const double r = radial_distance(s.bound, p, th);
          if (std::isinf(r)) unbounded = true;
          return std::array<double, 1>{unbounded ? 0.0 : 0.5 * r * r};
        };
        const auto res = detail::gk15_adaptive<1>(f, {s.theta_begin, s.theta_end}, {1.0}, 0.0,
                                                  1e-14, 20000);
        if (unbounded) return kInf;
        total += res.value[0];
      }
    }
  }
  return total;
}

}  // namespace dcv
