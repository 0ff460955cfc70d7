#pragma once
/// \file
/// Integration over star-shaped domains (star_domain.h) and along frontier segments.
///
/// Weighted moments of a domain D = {p + t·u(θ) : 0 ≤ t ≤ ρ(θ)} under a density φ:
///   mass          A_φ(D)    = ∫_D φ(q) dq
///   first moment            = ∫_D q φ(q) dq,    centroid m_φ(D) = first moment / mass
///   polar moment  J_φ(D, p) = ∫_D ‖q − p‖² φ(q) dq                       (eq. 3.14)
/// all in one pass over the same nodes, in polar form ∫∫ φ(p + t·u(θ)) t dt dθ, so every
/// curved piece of ∂D (the circle of radius r̄, the ε-arcs, the bisector hyperbolas) is
/// integrated exactly as a boundary, never polygonised.
///
/// Method: each sector is mapped to the rectangle (θ, s) ∈ [θ_b, θ_e] × [0, 1] with
/// t = s·ρ(θ) (Jacobian s·ρ(θ)²), and integrated by a globally adaptive cubature with the
/// Genz–Malik rule (17 nodes, degree 7, embedded degree-5 rule for the error estimate; the cell
/// with the largest error is bisected along the axis with the largest fourth difference).
/// Breakpoints of ρ are sector boundaries, so the integrand is smooth on every cell wherever φ
/// is smooth; kinks of φ (medial axis of the distance to the frontier) are resolved by
/// adaptivity.

#include <functional>
#include <vector>

#include "dcv/engine/domains/density.h"
#include "dcv/engine/domains/quadrature_tolerance.h"
#include "dcv/engine/domains/star_domain.h"
#include "dcv/maps/vec2.h"

namespace dcv {

struct WeightedMoments {
  double mass = 0.0;          ///< A_φ(D)
  Vec2 first_moment{};        ///< ∫_D q φ dq, world coordinates
  double polar_moment = 0.0;  ///< J_φ(D, p) about p = D.center (eq. 3.14)
  /// Estimated bound of the error of `mass`; the error of each component of `first_moment − p·mass`
  /// is bounded by error_estimate·R and that of `polar_moment` by error_estimate·R², with
  /// R = radius_scale. So the centroid is accurate to about 2·error_estimate·R/|mass|.
  /// Closed-form results carry an estimate of rounding level.
  double error_estimate = 0.0;
  double radius_scale = 0.0;  ///< R: the largest ρ sampled on the domain's sectors
  int evaluations = 0;  ///< calls of the density
  bool converged = true;
  /// m_φ(D) = first_moment / mass (NaN for zero mass).
  Vec2 centroid() const { return (1.0 / mass) * first_moment; }
};

/// A_φ, first moment and J_φ of `domain` under `density`, adaptive to `tolerance`.
/// A constant density (Density::constant_value) takes the closed-form path of
/// constant_density_moments and makes no calls. Throws std::invalid_argument if ρ is +∞
/// somewhere in the domain.
WeightedMoments weighted_moments(const StarDomain& domain, const Density& density,
                                 const QuadratureTolerance& tolerance = {});

/// Moments for φ ≡ c. Closed form per sector for kCircle (circular sector) and kLine
/// (triangle p, q_b, q_e); for kDiskEntry and kGeodesicBisector sectors the t-integral is closed
/// form (ρ²/2, ρ³/3, ρ⁴/4) and θ is integrated by adaptive Gauss–Kronrod to 1e-14 relative.
WeightedMoments constant_density_moments(const StarDomain& domain, double c);

/// The same cubature on a fixed uniform grid: every sector split into `angular_splits` ×
/// `radial_splits` cells, one Genz–Malik rule each (no adaptivity). For convergence studies:
/// for a smooth φ the error falls like h⁸ when both splits double.
WeightedMoments weighted_moments_fixed(const StarDomain& domain, const Density& density,
                                       int angular_splits, int radial_splits);

/// A straight piece of a frontier polyline.
struct LineSegment {
  Vec2 a{};
  Vec2 b{};
};

struct LineIntegralResult {
  double value = 0.0;
  double error_estimate = 0.0;  ///< Σ |K15 − G7| over the final intervals (pessimistic)
  int evaluations = 0;
  bool converged = true;
};

/// ∫_{∪ segments} f(q) ds, e.g. the orientation objective H_orient,i = ∫_{s̃_i} f(p_i, δ_i, q)
/// φ(q) dq of eq. 4.39 with f·φ as the integrand. Globally adaptive Gauss–Kronrod (G7/K15) over
/// the concatenated arclength; zero-length segments contribute nothing.
LineIntegralResult line_integral(const std::vector<LineSegment>& segments,
                                 const std::function<double(Vec2)>& f,
                                 const QuadratureTolerance& tolerance = {});

/// Degree of star-shapedness J* = |V*_i| / |V_i| (eq. 4.35, Remark 4.11): `visible_part` is the
/// unlimited visibility set V*_i as a star domain around p_i, `cell_area` = |V_i| > 0 (else
/// std::invalid_argument). Exact up to rounding for kCircle/kLine sectors (see area()).
double degree_of_star_shapedness(const StarDomain& visible_part, double cell_area);

}  // namespace dcv
