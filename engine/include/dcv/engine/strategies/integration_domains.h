#pragma once
/// \file
/// The star-shaped integration domains of the centroidal strategies, restricted to the
/// robot's (geodesic) Voronoi cell at the current positions.

#include <limits>

#include "dcv/engine/domains/star_domain.h"
#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/engine/strategies/world_snapshot.h"

namespace dcv {

/// D ∩ V_i for a domain D star-shaped around p_i = voronoi.robots()[i] with D ⊆ Q and every
/// ray segment [p_i, p_i + ρ_D(θ)u] in Q (true for V*ε and the r̄-limited sets).
///
/// Only robots j with |p_i − p_j| < 2·reach are considered, where reach bounds ρ_D (pass
/// +∞ for all robots). Proof that the others cannot cut D: for q ∈ D, [p_i, q] ⊂ Q so
/// d_g(p_i, q) = |p_i − q| ≤ reach, while |p_j − q| ≥ |p_j − p_i| − |p_i − q| ≥ 2·reach −
/// reach = reach, and d_g(p_j, q) ≥ |p_j − q|; hence d_g(p_j, q) ≥ d_g(p_i, q) and q stays in
/// V_i (equality only on a null set, irrelevant for the integrals).
///
/// Convex maps (no reflex vertex): every anchor is p_j itself and visible, so D ∩ V_i =
/// clip(D, geodesic_bisector(p_j, 0)) for each such j (exact breakpoints).
/// Nonconvex maps: along each ray ρ = min(ρ_D, ρ_vor) with ρ_vor the visibility-filtered
/// anchor rule of GeodesicVoronoi::voronoi_radius. The active anchor is sampled on every
/// sector of D at angular steps ≤ `angular_step`; where it changes between two samples the
/// switch angle is bisected to 1e-12 rad (recursively, so several switches are all found);
/// each sub-interval is clipped by its active anchor's bisector (clip of star_domain_ops.h:
/// exact breakpoints). An anchor active only on an interval shorter than `angular_step` may
/// be missed. Coincident robots: the lower index keeps the cell (voronoi.h).
StarDomain restrict_to_voronoi_cell(const StarDomain& domain, const GeodesicVoronoi& voronoi,
                                    const GeodesicMap& map, int i, double reach,
                                    double angular_step);

/// V*ε (ContractedVisibility) ends a kDiskEntry sector where the ray becomes tangent to an
/// ε-disk (a window); there rounding makes radial_distance +∞ within ~1e-8 rad of the sector
/// end, which the quadrature refuses as "unbounded". This replaces each such rounding zone
/// (located by bisection to machine resolution) by a kCircle sector at the tangent distance
/// √(|c − p|² − ε²), the limit of ρ at the tangency: the change in area is below
/// ρ·|Δρ|·Δθ ~ 1e-11 m² per window.
StarDomain close_tangent_windows(const StarDomain& domain);

/// The centroidal DisCoverage domain of robot i: V_{i,r̄} (4.2) via limited_voronoi_cell in
/// a convex map (DomainModel kAuto/kVoronoi), else close_tangent_windows(V*ε_{i,r̄}) (4.21) ∩ V_i.
/// `range` = r̄ (or the coverage range r). +∞ gives the unlimited set V_i^{*ε} ∩ V_i (fallback,
/// §4.2.5) — in a convex map with kAuto that is the convex Voronoi cell (Algorithm A.1).
StarDomain centroidal_domain(const WorldView& view, std::size_t i, double range,
                             const StrategyParameters& parameters);

}  // namespace dcv
