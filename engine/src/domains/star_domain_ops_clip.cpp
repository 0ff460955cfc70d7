/// \file
/// clip(): pointwise minimum of a star domain's ρ with another radial bound, with exact
/// breakpoints (see star_domain_ops.h for the method and its accuracy).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "dcv/engine/domains/star_domain_ops.h"

namespace dcv {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRootTolerance = 1e-13;  // rad, Brent refinement of disk-entry crossings

/// A radial bound in a form that makes crossings algebraic.
/// kConic: 1/ρ = A cos θ + B sin θ + C where positive, ρ = +∞ elsewhere (circle, line,
///         geodesic bisector: all conics with a focus at p).
/// kDisk:  ρ = b − sqrt(b² − k), b = w·u(θ), k = |w|² − r² > 0, finite where b ≥ sqrt(k).
struct Polar {
  enum class Shape { kZero, kInfinite, kConic, kDisk } shape = Shape::kInfinite;
  double A = 0, B = 0, C = 0;
  Vec2 w{};
  double k = 0;
};

Polar polar_form(const RadialBound& b, Vec2 p) {
  Polar f;
  using K = RadialBound::Kind;
  switch (b.kind) {
    case K::kCircle:
      if (!(b.r > 0.0)) f.shape = Polar::Shape::kZero;
      else if (std::isinf(b.r)) f.shape = Polar::Shape::kInfinite;
      else { f.shape = Polar::Shape::kConic; f.C = 1.0 / b.r; }
      break;
    case K::kLine: {
      const double h = dot(b.n, b.c - p);
      if (h == 0.0) { f.shape = Polar::Shape::kZero; break; }
      f.shape = Polar::Shape::kConic;
      f.A = b.n.x / h;
      f.B = b.n.y / h;
      break;
    }
    case K::kGeodesicBisector: {
      const Vec2 w = b.c - p;
      const double kk = dot(w, w) - b.r * b.r;
      if (!(kk > 0.0)) { f.shape = Polar::Shape::kInfinite; break; }
      f.shape = Polar::Shape::kConic;
      f.A = 2.0 * w.x / kk;
      f.B = 2.0 * w.y / kk;
      f.C = -2.0 * b.r / kk;
      break;
    }
    case K::kDiskEntry: {
      f.w = b.c - p;
      f.k = dot(f.w, f.w) - b.r * b.r;
      f.shape = (f.k > 0.0) ? Polar::Shape::kDisk : Polar::Shape::kZero;
      break;
    }
  }
  return f;
}

/// Adds θ + 2πm for every m with θ + 2πm in (lo, hi).
void add_periodic(double theta, double lo, double hi, std::vector<double>& out) {
  double t = theta + kTwoPi * std::ceil((lo - theta) / kTwoPi);
  if (t <= lo) t += kTwoPi;
  for (; t < hi; t += kTwoPi) out.push_back(t);
}

/// Roots of a cos θ + b sin θ + c = 0 in (lo, hi): closed form, one Newton polish.
void linear_trig_roots(double a, double b, double c, double lo, double hi,
                       std::vector<double>& out) {
  const double R = std::hypot(a, b);
  if (R == 0.0) return;
  const double q = -c / R;
  if (std::abs(q) > 1.0) return;
  const double phi = std::atan2(b, a);
  const double delta = std::acos(q);
  for (double theta : {phi - delta, phi + delta}) {
    const double g = a * std::cos(theta) + b * std::sin(theta) + c;
    const double dg = -a * std::sin(theta) + b * std::cos(theta);
    if (dg != 0.0 && std::abs(g / dg) < 1e-6) theta -= g / dg;
    add_periodic(theta, lo, hi, out);
    if (delta == 0.0) break;
  }
}

/// F(θ) = c0 + c1 cos θ + s1 sin θ + c2 cos 2θ + s2 sin 2θ.
struct TrigPoly2 {
  double c0 = 0, c1 = 0, s1 = 0, c2 = 0, s2 = 0;
  double operator()(double t) const {
    return c0 + c1 * std::cos(t) + s1 * std::sin(t) + c2 * std::cos(2 * t) + s2 * std::sin(2 * t);
  }
  /// Exact coefficients from 8 equispaced samples (no aliasing below degree 6).
  template <class F>
  static TrigPoly2 from_samples(const F& f) {
    TrigPoly2 p;
    for (int j = 0; j < 8; ++j) {
      const double t = kTwoPi * j / 8.0, v = f(t);
      p.c0 += v / 8.0;
      p.c1 += v * std::cos(t) / 4.0;
      p.s1 += v * std::sin(t) / 4.0;
      p.c2 += v * std::cos(2 * t) / 4.0;
      p.s2 += v * std::sin(2 * t) / 4.0;
    }
    return p;
  }
};

/// Brent's method on a bracket [a, b] with f(a)·f(b) < 0, to `tol` in the argument.
template <class F>
double brent_root(const F& f, double a, double b, double fa, double fb, double tol) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int iter = 0; iter < 200; ++iter) {
    if ((fb > 0) == (fc > 0)) { c = a; fc = fa; d = e = b - a; }
    if (std::abs(fc) < std::abs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
    const double tol1 = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * tol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol1 || fb == 0.0) return b;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      double s = fb / fa, pp, qq;
      if (a == c) {
        pp = 2.0 * m * s;
        qq = 1.0 - s;
      } else {
        const double q0 = fa / fc, r = fb / fc;
        pp = s * (2.0 * m * q0 * (q0 - r) - (b - a) * (r - 1.0));
        qq = (q0 - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (pp > 0) qq = -qq; else pp = -pp;
      if (2.0 * pp < std::min(3.0 * m * qq - std::abs(tol1 * qq), std::abs(e * qq))) {
        e = d;
        d = pp / qq;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += (std::abs(d) > tol1) ? d : (m > 0 ? tol1 : -tol1);
    fb = f(b);
  }
  return b;
}

/// All roots of F in (lo, hi): certified subdivision — an interval whose end values share a
/// sign and exceed the curvature bound L2·h²/8 (plus rounding) has no root — then Brent on
/// every sign change. Intervals that cannot be certified down to 1e-13 rad (double roots)
/// contribute their midpoint, which is a harmless extra breakpoint.
void trig_poly2_roots(const TrigPoly2& F, double lo, double hi, std::vector<double>& out) {
  const double a1 = std::hypot(F.c1, F.s1), a2 = std::hypot(F.c2, F.s2);
  const double curvature = a1 + 4.0 * a2;
  const double noise = 64.0 * std::numeric_limits<double>::epsilon() * (std::abs(F.c0) + a1 + a2);
  struct Piece { double a, b, fa, fb; };
  std::vector<Piece> stack;
  const int initial = std::max(1, static_cast<int>(std::ceil((hi - lo) / (std::numbers::pi / 4))));
  double prev = lo, fprev = F(lo);
  for (int i = 1; i <= initial; ++i) {
    const double x = (i == initial) ? hi : lo + (hi - lo) * i / initial;
    const double fx = F(x);
    stack.push_back({prev, x, fprev, fx});
    prev = x;
    fprev = fx;
  }
  while (!stack.empty()) {
    const Piece s = stack.back();
    stack.pop_back();
    if (s.fa == 0.0) out.push_back(s.a);
    if (s.fb == 0.0) out.push_back(s.b);
    if (s.fa != 0.0 && s.fb != 0.0 && (s.fa > 0) != (s.fb > 0)) {
      out.push_back(brent_root(F, s.a, s.b, s.fa, s.fb, kRootTolerance));
      continue;
    }
    const double h = s.b - s.a;
    if (std::min(std::abs(s.fa), std::abs(s.fb)) > curvature * h * h / 8.0 + noise) continue;
    const double m = 0.5 * (s.a + s.b);
    if (h < kRootTolerance) { out.push_back(m); continue; }
    const double fm = F(m);
    stack.push_back({s.a, m, s.fa, fm});
    stack.push_back({m, s.b, fm, s.fb});
  }
}

/// Angles in (lo, hi) where the bound switches between finite and +∞.
void transitions(const Polar& f, double lo, double hi, std::vector<double>& out) {
  if (f.shape == Polar::Shape::kConic) linear_trig_roots(f.A, f.B, f.C, lo, hi, out);
  if (f.shape == Polar::Shape::kDisk) linear_trig_roots(f.w.x, f.w.y, -std::sqrt(f.k), lo, hi, out);
}

/// Angles in (lo, hi) where the two (finite) formulas may cross (a superset of the crossings).
void crossings(const Polar& f, const Polar& g, double lo, double hi, std::vector<double>& out) {
  using S = Polar::Shape;
  if (f.shape == S::kConic && g.shape == S::kConic) {
    linear_trig_roots(f.A - g.A, f.B - g.B, f.C - g.C, lo, hi, out);
    return;
  }
  if (f.shape == S::kDisk && g.shape == S::kDisk) {
    const Vec2 dw = g.w - f.w;
    const double dk = g.k - f.k;
    if (dk == 0.0) {  // equal power of p: crossings where (w_g − w_f)·u = 0
      linear_trig_roots(dw.x, dw.y, 0.0, lo, hi, out);
      return;
    }
    // On the radical axis t = Δk / (2Δb); substituted into t² − 2 t b_f + k_f = 0.
    const auto F = TrigPoly2::from_samples([&](double t) {
      const Vec2 u{std::cos(t), std::sin(t)};
      const double db = dot(dw, u), bf = dot(f.w, u);
      return dk * dk - 4.0 * dk * db * bf + 4.0 * f.k * db * db;
    });
    trig_poly2_roots(F, lo, hi, out);
    return;
  }
  const Polar* disk = (f.shape == S::kDisk) ? &f : &g;
  const Polar* conic = (f.shape == S::kDisk) ? &g : &f;
  if (disk->shape != S::kDisk || conic->shape != S::kConic) return;  // zero / infinite
  // t = 1/s on the ε-circle: t² − 2 t b + k = 0  ⇔  1 − 2 b s + k s² = 0.
  const auto F = TrigPoly2::from_samples([&](double t) {
    const Vec2 u{std::cos(t), std::sin(t)};
    const double s = conic->A * u.x + conic->B * u.y + conic->C, b = dot(disk->w, u);
    return 1.0 - 2.0 * b * s + disk->k * s * s;
  });
  trig_poly2_roots(F, lo, hi, out);
}

bool same_bound(const RadialBound& a, const RadialBound& b) {
  return a.kind == b.kind && a.c == b.c && a.n == b.n && a.r == b.r;
}

void append_merged(std::vector<StarSector>& out, const StarSector& s) {
  if (!out.empty() && out.back().theta_end == s.theta_begin &&
      same_bound(out.back().bound, s.bound)) {
    out.back().theta_end = s.theta_end;
  } else {
    out.push_back(s);
  }
}

}  // namespace

StarDomain clip(const StarDomain& domain, const RadialBound& b) {
  const Vec2 p = domain.center;
  const Polar pb = polar_form(b, p);
  StarDomain result{p, {}};
  std::vector<double> cuts;
  for (const auto& sector : domain.sectors) {
    const double lo = sector.theta_begin, hi = sector.theta_end;
    if (!(hi > lo)) continue;
    const Polar ps = polar_form(sector.bound, p);
    cuts.assign({lo, hi});
    transitions(ps, lo, hi, cuts);
    transitions(pb, lo, hi, cuts);
    crossings(ps, pb, lo, hi, cuts);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
      const double a = cuts[j], e = cuts[j + 1];
      if (!(a >= lo && e <= hi && e > a)) continue;
      const double mid = 0.5 * (a + e);
      const bool take_b = radial_distance(b, p, mid) < radial_distance(sector.bound, p, mid);
      const Polar& chosen = take_b ? pb : ps;
      if (chosen.shape == Polar::Shape::kZero) continue;  // ρ ≡ 0: no sector
      append_merged(result.sectors, {a, e, take_b ? b : sector.bound});
    }
  }
  return result;
}

}  // namespace dcv
