#pragma once
/// \file
/// Orientation-based DisCoverage (section 4.3): each robot chooses the heading δ_i* that
/// maximises H_orient,i (4.39) — in nonconvex maps H*_orient,i (4.49) with q* = T_p(q) =
/// p + d_g(p, q)·e(p, q) (Def. 4.1) — and moves by the heading law (4.44) ṗ = v·u(δ*).

#include <string>
#include <vector>

#include "dcv/engine/strategies/strategy.h"

namespace dcv {

/// The heading objective of one robot at a fixed position, discretised on s̃_i.
///   H(δ) = ∫_{s̃_i} f(p, δ, q*) φ(q) dq,
///   f = exp(−α²/2θ²) · exp(−‖q* − p‖²/2σ²)                 (4.41)
///   α = ∠(q* − p) − δ wrapped to [−π, π]                     (4.40)
///   ∂H/∂δ = ∫ α/θ² · f · φ dq                                 (4.43)
/// with ∠(q* − p) = ∠e(p, q) and ‖q* − p‖ = d_g(p, q) (Euclidean in a convex map).
/// The nodes are a fixed 4-point Gauss–Legendre rule on pieces of s̃_i no longer than
/// `node_spacing`; d_g and e are computed once per node, so H(δ) and H'(δ) cost O(nodes).
class HeadingObjective {
 public:
  HeadingObjective(const WorldView& view, std::size_t i, const StrategyParameters& parameters);
  double value(double delta) const;
  double derivative(double delta) const;
  /// H'(δ) by the same sum as derivative() up to rounding, and H''(δ) into `*curvature`
  /// (if not null): one exponential per node for both. `*rounding` (if not null): a bound
  /// on the rounding error of the returned H' — below it, its sign says nothing.
  double slope(double delta, double* curvature, double* rounding = nullptr) const;
  std::size_t node_count() const { return weight_.size(); }

  /// Local maximum reached by going uphill from δ0 (Remark 4.17, Fig. 4.24): steps of
  /// min(θ/4, 0.1) rad in the direction of sign H'(δ0) until H decreases; then Newton's method
  /// on H' (4.43) with H'' to 1e-13 rad, or until |H'| is below the bound of its rounding
  /// error (its sign, and the root, are then decided as well as the sum can decide them),
  /// started at the vertex of the parabola through the last samples, in a window of ±step/4
  /// where H' changes sign from + to −; where it does not, golden-section search to 1e-3 rad
  /// and Newton in ±2e-3 rad (bisection on the sign of H' after a golden section to 1e-10
  /// where H' has no sign change near the golden estimate). Returns δ0 itself if H is flat
  /// (no frontier weight). `*slope_at_start` (if not null): H'(δ0), computed on the way.
  double local_maximum(double delta0, double* slope_at_start = nullptr) const;
  /// Global maximum: scan at steps ≤ min(θ/8, 2π/64), then golden-section refinement.
  double global_maximum() const;

 private:
  double theta_;
  std::vector<double> weight_;     ///< quadrature weight · φ(q) · exp(−d_g²/2σ²)
  std::vector<double> direction_;  ///< ∠e(p, q)
  /// H at the δ of the last slope() call (the same sum, term by term, as value() forms):
  /// value() at that δ — the maximiser Newton's method stopped at — returns it.
  mutable double slope_delta_ = 0.0, slope_value_ = 0.0;
  mutable bool slope_known_ = false;
};

/// Orientation-based DisCoverage. Command: heading = δ*, velocity_direction = step = u(δ*),
/// H = H_orient,i(δ*) by HeadingObjective's fixed Gauss–Legendre nodes on s̃_i (above),
/// gradient_norm = |∂H/∂δ| at the robot's current heading, target = p + ρ·u(δ*) with ρ the
/// r̄-limited free range along δ* in Q_ε. Empty share → fallback. φ = prior_density or 1
/// (Remark 4.15).
class OrientationDisCoverage final : public Strategy {
 public:
  explicit OrientationDisCoverage(StrategyParameters parameters);

 private:
  Command do_command(const WorldView& view, std::size_t i) const override;
  std::string do_name() const override { return "orientation"; }
  StrategyParameters parameters_;
};

}  // namespace dcv
