// Orientation-based DisCoverage (4.39)–(4.44), nonconvex form (4.49) with T_p (Def. 4.1).
#include "dcv/engine/strategies/orientation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "strategies/corner_heading.h"
#include "dcv/engine/domains/star_domain_ops.h"
#include "dcv/engine/strategies/centroidal.h"
#include "dcv/maps/angles.h"

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGoldenTolerance = 1e-10;

/// d_g(p, q) and ∠e(p, q) (Def. 4.1, the transform q* = T_p(q)) from the robot's position
/// p = source.source(); false if q == p or no path exists. `source` is null in a convex map.
/// With ε > 0 (documented reading, docs/strategies.md) the direction of a node q behind a
/// corner w (the path in Q bends there) is that of the first leg of the path in Q_ε: the
/// tangent to the circle of radius ε about w, on the side away from the walls at w
/// (corner_heading.h), as for MinDist. The direction of e(p, w) itself points into ∂Q_ε once
/// the robot is near the corner, and a heading along a wall's normal leaves the wall slide
/// no motion (the depot in continuous time, docs/real-maps.md). d stays d_g in Q.
class NodeTransform {
 public:
  NodeTransform(const GeodesicSource* source, Vec2 p, double epsilon, const MapCorners& corners)
      : source_(source), p_(p), epsilon_(epsilon), corners_(corners) {}

  /// operator() for a q the source is known to see (GeodesicSource::sees_all_of): the
  /// answer of path_start's visible case, without its visibility test.
  bool seen(Vec2 q, double& d, double& angle) const {
    const Vec2 e = q - p_;
    d = norm(e);  // = distance(p, q), bit for bit
    if (!(d > 0)) return false;
    angle = std::atan2(e.y, e.x);
    return true;
  }

  bool operator()(Vec2 q, double& d, double& angle) {
    if (!source_) {
      const Vec2 v = q - p_;
      d = norm(v);
      if (!(d > 0)) return false;
      angle = std::atan2(v.y, v.x);
      return true;
    }
    const GeodesicSource::Start s = source_->path_start(q);
    if (!std::isfinite(s.length) || !(s.length > 0)) return false;
    Vec2 e = s.first - p_;
    if (!(norm(e) > 0)) return false;
    if (epsilon_ > 0.0 && s.first != q) {
      // The walls' side depends on the corner alone: nodes behind the same corner follow
      // one another along the share, so the last corner's answer is kept.
      if (!(has_corner_ && corner_ == s.first)) {
        corner_ = s.first, has_corner_ = true;
        corner_walls_ = corner_heading::walls_side(p_, corner_, corners_);
      }
      const int side = corner_heading::pass_side(corner_walls_, p_, s.first, q);
      e = corner_heading::leg_past_corner(p_, s.first, side, epsilon_);
    }
    d = s.length;
    angle = std::atan2(e.y, e.x);
    return true;
  }

 private:
  const GeodesicSource* source_;
  Vec2 p_;
  double epsilon_;
  const MapCorners& corners_;
  bool has_corner_ = false;
  Vec2 corner_{};
  int corner_walls_ = 0;
};

template <class F>
double golden_section_max(const F& h, double a, double b, double tolerance = kGoldenTolerance) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double hc = h(c), hd = h(d);
  while (b - a > tolerance) {
    if (hc >= hd) {
      b = d, d = c, hd = hc;
      c = b - g * (b - a), hc = h(c);
    } else {
      a = c, c = d, hc = hd;
      d = a + g * (b - a), hd = h(d);
    }
  }
  return 0.5 * (a + b);
}

/// Polishes a maximiser x found by golden section (accurate only to ~√ε relative, H being
/// flat at its maximum): bisection on the sign of H' (4.43) in [x − w, x + w] when H'
/// changes from + to − there, to 1e-13 rad.
template <class D>
double polish(const D& dh, double x, double w) {
  double a = x - w, b = x + w;
  if (!(dh(a) > 0 && dh(b) < 0)) return x;
  while (b - a > 1e-13) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    (dh(m) > 0 ? a : b) = m;
  }
  return 0.5 * (a + b);
}

/// The root of H' in [lo, hi] with H'(lo) > 0 > H'(hi), to 1e-13 rad: Newton's steps on
/// H' with H'' (quadratic convergence, ~4 steps from a bracket of 4e-3 rad), a bisection
/// wherever a step would leave the bracket or H'' ≥ 0. `slope(δ, &curvature, &rounding)`
/// returns H'. It stops at an x where |H'| is within its rounding bound: there the sign of
/// the computed H' is noise, and bisecting on it to 1e-13 rad (up to ~20 more sums when H
/// is tiny, at the start of a run) would only follow the noise.
template <class S>
double newton_on_slope(const S& slope, double lo, double hi) {
  double x = 0.5 * (lo + hi);
  for (int k = 0; k < 200 && hi - lo > 1e-13; ++k) {
    double curvature = 0.0, rounding = 0.0;
    const double g = slope(x, &curvature, &rounding);
    if (std::abs(g) <= rounding) return x;
    if (g > 0) {
      lo = x;
    } else if (g < 0) {
      hi = x;
    } else {
      return x;
    }
    double next = x - g / curvature;
    if (!(curvature < 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-14) return next;
    x = next;
  }
  return 0.5 * (lo + hi);
}

/// A local maximiser of H in [a, b] (H unimodal there): golden section to 1e-3 rad, then
/// Newton on H' in a window of ±2e-3 rad around it when H' changes sign from + to − there —
/// the same root as golden section to 1e-10 polished by bisection on H' (the earlier
/// method; still the path when the window has no such sign change), in a third of the
/// evaluations of H.
template <class F, class D, class S>
double maximise(const F& h, const D& dh, const S& slope, double a, double b) {
  constexpr double kCoarse = 1e-3, kWindow = 2e-3;
  const double x = golden_section_max(h, a, b, kCoarse);
  if (dh(x - kWindow) > 0 && dh(x + kWindow) < 0) {
    return newton_on_slope(slope, x - kWindow, x + kWindow);
  }
  return polish(dh, golden_section_max(h, a, b), 1e-6);
}

/// The maximiser of the parabola through (x0, h0), (x1, h1), (x2, h2), three distinct
/// abscissae; NaN unless the parabola is concave.
double parabola_vertex(double x0, double h0, double x1, double h1, double x2, double h2) {
  // Concave: the second divided difference is negative. The vertex, with
  // p = (x1−x0)(h1−h2) and q = (x1−x2)(h1−h0): x1 − ½·((x1−x0)·p − (x1−x2)·q)/(p − q).
  const double second = ((h2 - h1) / (x2 - x1) - (h1 - h0) / (x1 - x0)) / (x2 - x0);
  const double p = (x1 - x0) * (h1 - h2), q = (x1 - x2) * (h1 - h0);
  if (!(second < 0.0) || p == q) return std::numeric_limits<double>::quiet_NaN();
  return x1 - 0.5 * ((x1 - x0) * p - (x1 - x2) * q) / (p - q);
}

}  // namespace

HeadingObjective::HeadingObjective(const WorldView& view, std::size_t i,
                                   const StrategyParameters& parameters)
    : theta_(parameters.theta) {
  static constexpr std::array<double, 4> kNodes = {-0.861136311594052575, -0.339981043584856265,
                                                   0.339981043584856265, 0.861136311594052575};
  static constexpr std::array<double, 4> kWeights = {0.347854845137453857, 0.652145154862546143,
                                                     0.652145154862546143, 0.347854845137453857};
  const Vec2 p = view.position(i);
  const MapIndices& indices = view.indices();
  const double inv_two_sigma_sq = 1.0 / (2.0 * parameters.sigma * parameters.sigma);
  std::optional<GeodesicSource> source;
  if (!indices.convex()) source.emplace(indices.geodesic(), p);
  NodeTransform transform(source ? &*source : nullptr, p, parameters.epsilon, indices.corners());
  for (const Segment2& s : polyline_segments(view.snapshot().share(i).pieces)) {
    const double len = distance(s.a, s.b);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / parameters.orientation_node_spacing)));
    const double h = len / pieces;
    // A segment the robot sees whole (an exact certificate: a few tests instead of one per
    // node) has its nodes' paths straight.
    const bool seen = source && source->sees_all_of(s.a, s.b);
    for (int k = 0; k < pieces; ++k) {
      for (std::size_t n = 0; n < kNodes.size(); ++n) {
        const double t = (k + 0.5 * (1.0 + kNodes[n])) / pieces;
        const Vec2 q = s.a + t * (s.b - s.a);
        double d = 0, angle = 0;
        if (!(seen ? transform.seen(q, d, angle) : transform(q, d, angle))) continue;
        const double phi = parameters.prior_density ? parameters.prior_density->value(q) : 1.0;
        weight_.push_back(0.5 * h * kWeights[n] * phi * std::exp(-d * d * inv_two_sigma_sq));
        direction_.push_back(angle);
      }
    }
  }
}

double HeadingObjective::value(double delta) const {
  if (slope_known_ && delta == slope_delta_) return slope_value_;
  const double inv = 1.0 / (2.0 * theta_ * theta_);
  double sum = 0;
  for (std::size_t k = 0; k < weight_.size(); ++k) {
    const double a = wrap_angle(direction_[k] - delta);
    sum += weight_[k] * std::exp(-a * a * inv);
  }
  return sum;
}

double HeadingObjective::derivative(double delta) const {
  const double inv = 1.0 / (2.0 * theta_ * theta_);
  double sum = 0;
  for (std::size_t k = 0; k < weight_.size(); ++k) {
    const double a = wrap_angle(direction_[k] - delta);
    sum += weight_[k] * a / (theta_ * theta_) * std::exp(-a * a * inv);
  }
  return sum;
}

double HeadingObjective::slope(double delta, double* curvature, double* rounding) const {
  const double inv_theta_sq = 1.0 / (theta_ * theta_);
  const double inv = 0.5 * inv_theta_sq;
  // inv = 1/(2θ²) bit for bit (a halving is exact), so e is value()'s term.
  double first = 0, second = 0, sum_ea = 0, sum_e = 0;
  for (std::size_t k = 0; k < weight_.size(); ++k) {
    const double a = wrap_angle(direction_[k] - delta);
    const double e = weight_[k] * std::exp(-a * a * inv);
    first += e * a * inv_theta_sq;
    second += e * (a * a * inv_theta_sq - 1.0) * inv_theta_sq;
    sum_ea += e * std::abs(a);
    sum_e += e;
  }
  if (curvature) *curvature = second;
  slope_delta_ = delta, slope_value_ = sum_e, slope_known_ = true;
  if (rounding) {
    // The error of H' = Σ t_k, t_k = e_k·a_k/θ², against the exact sum of the same weights
    // and directions (ε the unit roundoff): a = wrap(φ − δ) is off by ≤ 4πε; that moves
    // e = w·exp(−a²/2θ²) by ≤ |a|·4πε/θ² · e, and t by ≤ e·4πε/θ²; exp and the products add
    // ≤ 8ε relative; summing n terms adds ≤ n·ε·Σ|t_k|. Together
    // |δH'| ≤ ε/θ² · ((8 + n + 4π²/θ²)·Σ e|a| + 4π·Σ e).
    const double eps = std::numeric_limits<double>::epsilon();
    const double n = static_cast<double>(weight_.size());
    *rounding = eps * inv_theta_sq *
                ((8.0 + n + 4.0 * kPi * kPi * inv_theta_sq) * sum_ea + 4.0 * kPi * sum_e);
  }
  return first;
}

double HeadingObjective::local_maximum(double delta0, double* slope_at_start) const {
  const auto h = [this](double d) { return value(d); };
  const auto dh = [this](double d) { return derivative(d); };
  const auto sl = [this](double d, double* c, double* r) { return slope(d, c, r); };
  const double step = std::min(theta_ / 4.0, 0.1);
  const double g0 = derivative(delta0);
  if (slope_at_start) *slope_at_start = g0;
  double prev = delta0, h_prev = h(delta0);
  double s = g0 > 0 ? 1.0 : -1.0;
  if (g0 == 0.0) {  // flat, a critical point, or symmetric: probe both sides
    const double up = h(delta0 + step), down = h(delta0 - step);
    if (up <= h_prev && down <= h_prev) return wrap_angle(delta0);
    s = up >= down ? 1.0 : -1.0;
  }
  double before = prev, h_before = h_prev;  // the sample before prev (none yet)
  const int max_steps = static_cast<int>(std::ceil(2 * kPi / step)) + 1;
  for (int k = 0; k < max_steps; ++k) {
    const double next = prev + s * step;
    const double h_next = h(next);
    if (h_next < h_prev) {
      const double a = std::min(prev - s * step, next), b = std::max(prev - s * step, next);
      // The first estimate from the samples already taken: the parabola through the last
      // three, or, after the first step, the one with slope g0 at δ0 through both values.
      double x = std::numeric_limits<double>::quiet_NaN();
      if (k > 0) {
        x = parabola_vertex(before, h_before, prev, h_prev, next, h_next);
      } else if (g0 != 0.0) {
        const double d = next - prev, c = (h_next - h_prev - g0 * d) / (d * d);
        if (c < 0.0) x = prev - g0 / (2.0 * c);
      }
      // Newton on H' in a window of ±step/4 around it when H' changes sign from + to −
      // there (the window inside [a, b]): the same root as golden section first, without its
      // dozen evaluations of H. Otherwise the golden-section path (maximise).
      if (x > a && x < b) {
        const double lo = std::max(a, x - 0.25 * step), hi = std::min(b, x + 0.25 * step);
        if (dh(lo) > 0 && dh(hi) < 0) return wrap_angle(newton_on_slope(sl, lo, hi));
      }
      return wrap_angle(maximise(h, dh, sl, a, b));
    }
    before = prev, h_before = h_prev;
    prev = next, h_prev = h_next;
  }
  return wrap_angle(delta0);  // H constant along the whole circle
}

double HeadingObjective::global_maximum() const {
  const int n = std::max(64, static_cast<int>(std::ceil(2 * kPi / (theta_ / 8.0))));
  const double step = 2 * kPi / n;
  double best = -kPi, h_best = value(-kPi);
  for (int k = 1; k < n; ++k) {
    const double d = -kPi + k * step;
    const double v = value(d);
    if (v > h_best) best = d, h_best = v;
  }
  const auto h = [this](double d) { return value(d); };
  const auto dh = [this](double d) { return derivative(d); };
  const auto sl = [this](double d, double* c, double* r) { return slope(d, c, r); };
  return wrap_angle(maximise(h, dh, sl, best - step, best + step));
}

OrientationDisCoverage::OrientationDisCoverage(StrategyParameters parameters)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
}

Command OrientationDisCoverage::do_command(const WorldView& view, std::size_t i) const {
  const WorldSnapshot& snapshot = view.snapshot();
  const FrontierShare& share = snapshot.share(i);
  // Fallback (section 4.2.5) when s̃_i is empty or no path reaches it: the same test as
  // has_reachable_share, read off the objective's own geodesic queries (a frontier node
  // with a path) instead of the share's distance field, which orientation never needs.
  if (share.empty()) return fallback_command(view, i, parameters_);
  const Vec2 p = view.position(i);
  const HeadingObjective objective(view, i, parameters_);
  if (objective.node_count() == 0) return fallback_command(view, i, parameters_);
  const double delta0 = view.heading(i);
  const bool local = parameters_.heading_search == HeadingSearchMode::kLocal;
  double slope_at_start = 0.0;  // H'(δ0): the local search computes it on its way
  const double best =
      local ? objective.local_maximum(delta0, &slope_at_start) : objective.global_maximum();
  Command c;
  c.mode = RobotMode::kExplore;
  c.frontier_length = share.length;
  c.heading = best;
  const Vec2 u{std::cos(best), std::sin(best)};
  c.step = u;
  c.velocity_direction = u;
  c.objective.gradient_norm = std::abs(local ? slope_at_start : objective.derivative(delta0));

  // H_orient,i(δ*) (4.39)/(4.49) by the same composite Gauss–Legendre sum that the heading
  // search maximises: H is then exactly the maximised value, and a right-hand-side
  // evaluation costs half of what an extra adaptive line integral over s̃_i did.
  c.objective.H = objective.value(best);

  const MapIndices& indices = view.indices();
  const StarDomain free =
      indices.contracted().domain(p, parameters_.integration_range, parameters_.epsilon);
  const double ahead = rho(free, best);  // +∞ only exactly along a tangent window
  c.target = p + (std::isfinite(ahead) ? ahead : 0.0) * u;
  return c;
}

}  // namespace dcv
