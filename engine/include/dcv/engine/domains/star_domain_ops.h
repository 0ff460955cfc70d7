#pragma once
/// \file
/// Operations on star-shaped domains (see star_domain.h): evaluation of ρ(θ), the disk,
/// conversion of a polygon that is star-shaped w.r.t. a point, clipping by another radial
/// bound (pointwise min of ρ with exact breakpoints), and the area ∫ ρ²/2 dθ.
///
/// Serves the polar description ρ(θ) = min(r̄, ρ_vis(θ), ρ_vor(θ)) of every integration
/// domain (r̄-limited Voronoi cell, eq. 4.2; r̄-limited visibility in Q_ε, eq. 4.21).

#include "dcv/engine/domains/star_domain.h"
#include "dcv/maps/polygon_map.h"

namespace dcv {

/// ρ(θ) of the domain: θ is taken modulo 2π; directions covered by no sector give 0.
/// At a breakpoint shared by two sectors the later sector's bound is used.
/// Cost: O(log #sectors) plus one radial_distance.
double rho(const StarDomain& domain, double theta);

/// The disk of radius r ≥ 0 around p: one kCircle sector on [−π, π] (exact, not a polygon).
StarDomain make_disk(Vec2 p, double r);

/// Pointwise minimum of ρ_domain and the bound b (seen from domain.center), as a new domain.
///
/// Breakpoints are inserted where the two formulas cross and where either switches between
/// finite and +∞ on the sector:
/// - circle, line and geodesic bisector are all "polar conics with focus p"
///   (1/ρ = A cos θ + B sin θ + C where positive, ρ = +∞ elsewhere), so any crossing of two of
///   them and every finite/+∞ switch is a root of a first-degree trigonometric polynomial:
///   closed form (atan2/acos), one Newton polish;
/// - crossings involving a disk-entry bound are roots of a second-degree trigonometric
///   polynomial (the points where the other curve meets the ε-circle): isolated by certified
///   subdivision (curvature bound of the polynomial, so several crossings inside one sector are
///   all found) and refined by Brent's method to 1e-13 rad.
/// Each piece between consecutive breakpoints takes the bound that is smaller at its midpoint
/// (ties keep the domain's own bound); adjacent pieces with the same bound are merged, and
/// pieces where ρ ≡ 0 (p inside the disk, p on the line) are dropped.
/// Accuracy: ρ of the result equals min(ρ_domain, ρ_b) except within ~1e-13 rad of a
/// breakpoint (where the two agree to within that angular error times |dρ/dθ|).
StarDomain clip(const StarDomain& domain, const RadialBound& b);

/// A polygon given CCW or CW, star-shaped w.r.t. p with p strictly inside its kernel (e.g. a
/// convex Voronoi cell, Algorithm A.1, or a visibility polygon), as kLine sectors around p.
/// Edges collinear with p (the radial "window" edges of a visibility polygon) give no sector.
/// The orientation of each edge w.r.t. p is decided with a certified floating-point filter:
/// a certainly negative turn (p not in the kernel), p on the boundary, or a winding number
/// ≠ 1 throws std::invalid_argument; an undecidable (rounding-level) turn is treated as a
/// radial edge.
StarDomain polygon_to_star_domain(const Ring& polygon, Vec2 p);

/// Area |D| = ∫ ρ(θ)²/2 dθ. Closed form for kCircle (r²Δθ/2) and kLine (the triangle
/// p, q(θ_b), q(θ_e)) sectors; adaptive Gauss–Kronrod in θ to 1e-14 relative for the others.
/// +∞ if ρ is +∞ on a set of positive measure.
double area(const StarDomain& domain);

}  // namespace dcv
