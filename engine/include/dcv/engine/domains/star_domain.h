#pragma once
/// \file
/// Star-shaped integration domains in polar form around their robot.
///
/// Every integration domain of the engine (the r̄-limited Voronoi cell in a convex map,
/// eq. 4.2; the r̄-limited visibility set in the ε-contraction, eq. 4.21; the unlimited
/// visibility set of the fallback, §4.2.5; and their intersections with the geodesic
/// Voronoi cell) is star-shaped with respect to the robot position p. It is described by
/// its radial function ρ(θ): the domain is {p + t·u(θ) : 0 ≤ t ≤ ρ(θ)}, u(θ) = (cos θ, sin θ).
/// ρ is piecewise given by closed-form "radial bounds" on angular sectors whose
/// breakpoints are exact (computed in closed form or by root finding to 1e-12 rad).

#include <vector>

#include "dcv/maps/vec2.h"

namespace dcv {

/// A closed-form radial function: the distance t ≥ 0 from p along u(θ) to a curve.
struct RadialBound {
  enum class Kind {
    kCircle,             ///< circle of radius `r` centred at p: ρ = r (the range r̄ or r)
    kLine,               ///< line through `c` with unit normal `n`: ρ = n·(c − p) / n·u
    kDiskEntry,          ///< first entry into the disk of radius `r` centred at `c`
                         ///< (ε-disk around a boundary vertex, Cor. 2.1)
    kGeodesicBisector,   ///< {q : |q − p| = D + |c − q|}, D = `r` ≥ 0: the Voronoi bisector
                         ///< against a robot reached via anchor `c` at geodesic offset D;
                         ///< ρ = (|w|² − D²) / (2(w·u − D)), w = c − p (D = 0: ordinary bisector)
  };
  Kind kind = Kind::kCircle;
  Vec2 c{};     ///< line point / disk centre / anchor
  Vec2 n{};     ///< unit normal (kLine only)
  double r = 0; ///< radius (kCircle, kDiskEntry) or geodesic offset D (kGeodesicBisector)

  static RadialBound circle(double radius) { return {Kind::kCircle, {}, {}, radius}; }
  static RadialBound line(Vec2 point, Vec2 unit_normal) {
    return {Kind::kLine, point, unit_normal, 0.0};
  }
  static RadialBound disk_entry(Vec2 centre, double radius) {
    return {Kind::kDiskEntry, centre, {}, radius};
  }
  static RadialBound geodesic_bisector(Vec2 anchor, double offset) {
    return {Kind::kGeodesicBisector, anchor, {}, offset};
  }
};

/// An angular sector [theta_begin, theta_end] on which ρ is given by one bound.
struct StarSector {
  double theta_begin = 0.0;
  double theta_end = 0.0;
  RadialBound bound;
};

/// A star-shaped domain around `center`. Sectors are sorted by angle, disjoint, and lie in
/// [θ₀, θ₀ + 2π] for some θ₀; directions covered by no sector have ρ = 0 (e.g. a robot
/// standing on a wall sees only a half-plane).
struct StarDomain {
  Vec2 center{};
  std::vector<StarSector> sectors;
};

/// ρ of one bound along direction θ from p; +∞ where the ray never meets the curve.
double radial_distance(const RadialBound& bound, Vec2 p, double theta);

/// The same along the unit direction u = (cos θ, sin θ), for callers that evaluate many bounds
/// along one ray (GeodesicVoronoi::voronoi_radius): the same doubles, one sincos per ray.
double radial_distance(const RadialBound& bound, Vec2 p, Vec2 u);

/// ρ of a sector's bound at θ, for integrating over the sector. A kDiskEntry sector of V*ε may
/// stop where the ray becomes tangent to the ε-disk; near that end (and, for a sector only
/// ~1e-5 rad wide next to the tangency, inside it) rounding can make the ray miss the disk
/// (ρ = +∞): there the tangent distance √(|c − p|² − ε²), the limit of the entry distance, is
/// used. Otherwise radial_distance.
double sector_radius(const StarSector& sector, Vec2 p, double theta);

}  // namespace dcv
