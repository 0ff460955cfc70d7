#pragma once
/// \file
/// The r̄-limited visibility set inside the ε-contraction, V*ε_{i,r̄} (eq. 4.21,
/// Fig. 4.10/4.11), as a star-shaped domain around the robot (see docs/visibility.md).
///
/// Q_ε = {q ∈ Q : dist(q, ∂Q) ≥ ε}. Seen from p ∈ Q_ε, a ray p + t·u(θ) stays in Q_ε until
/// it enters the ε-capsule (segment ⊕ disk of radius ε) of some boundary segment, so
///   ρ(θ) = min(r̄, min over segments of the first t at which the ray enters its capsule).
/// A capsule's boundary seen from outside is its near offset line (RadialBound::line) and
/// its two endpoint disks (RadialBound::disk_entry); at concave corners of Q_ε the disks
/// give the circular arcs of radius ε of Cor. 2.1. With ε = 0 the pieces are the walls
/// themselves (kLine) and the circle r̄ (kCircle): the r̄-limited visibility set.
///
/// Exact vs numerical: which candidate pieces exist is decided from the map data; the
/// breakpoints between pieces are closed-form intersections of the two curves (line/line,
/// line/circle, circle/circle) in double precision, accurate to ~1e-15 rad away from
/// tangencies (≤ 1e-12 rad in the tests); ρ evaluated from the returned sectors with
/// `radial_distance` matches a brute-force ray/capsule intersection to 1e-9 (tests).

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "dcv/maps/side.h"
#include "dcv/engine/domains/star_domain.h"
#include "dcv/maps/polygon_map.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// The robot position is not in Q_ε: outside Q or on its boundary (`side`, exact), or
/// closer than ε to a wall (`side` = kInside, `boundary_distance` < ε).
class ContractedVisibilityError : public std::invalid_argument {
 public:
  ContractedVisibilityError(Vec2 p, Side side, double boundary_distance, const std::string& what)
      : std::invalid_argument(what), p_(p), side_(side), distance_(boundary_distance) {}
  Vec2 point() const { return p_; }
  Side side() const { return side_; }
  /// dist(p, ∂Q) when p is inside Q (NaN otherwise).
  double boundary_distance() const { return distance_; }

 private:
  Vec2 p_;
  Side side_;
  double distance_;
};

/// Per-map precomputation (boundary segments in a bucket grid) for V*ε_{i,r̄} queries.
/// Immutable after construction: queries are const and thread-safe.
class ContractedVisibility {
 public:
  explicit ContractedVisibility(const PolygonMap& map);
  ~ContractedVisibility();
  ContractedVisibility(ContractedVisibility&&) noexcept;
  ContractedVisibility& operator=(ContractedVisibility&&) noexcept;
  ContractedVisibility(const ContractedVisibility&) = delete;
  ContractedVisibility& operator=(const ContractedVisibility&) = delete;

  /// V*ε_{i,r̄} around p (eq. 4.21) as sectors with exact breakpoints: every sector's bound
  /// is kCircle (radius r̄), kLine (a wall offset by ε towards p) or kDiskEntry (the ε-disk
  /// of a boundary vertex). Sectors are sorted and lie in [−π, π]; directions without a
  /// sector have ρ = 0 (only when p is on ∂Q_ε up to rounding: the capsule through p blocks
  /// the open half-plane of directions into it).
  /// \param rbar  integration range r̄ > 0; +∞ gives the unlimited set V_i^{*ε} of the
  ///              fallback (§4.2.5).
  /// \param epsilon  ε ≥ 0.
  /// \pre p in Q_ε: locate(p) == kInside and dist(p, ∂Q) ≥ ε·(1 − 1e-12) (the relative
  ///      slack absorbs rounding of a position projected onto ∂Q_ε).
  /// \throws ContractedVisibilityError otherwise; std::invalid_argument for r̄ ≤ 0 or ε < 0.
  StarDomain domain(Vec2 p, double rbar, double epsilon) const;

  /// The unlimited variant V_i^{*ε} (r̄ = ∞): `domain(p, ∞, epsilon)`.
  StarDomain unlimited_domain(Vec2 p, double epsilon) const;

  /// Exact classification of p against Q.
  Side locate(Vec2 p) const;

  /// dist(p, ∂Q) in double precision (relative error ~1e-16): |p − nearest_boundary_point(p)|.
  double boundary_distance(Vec2 p) const;

  /// The point of ∂Q nearest to p (nearest_on_segment; the first edge in ring order,
  /// boundary then obstacles, among equally near ones). Growing box queries of the edge
  /// grid: the edges within a few cells of p, not all of them. The one nearest-wall query
  /// of the engine: robot dynamics take their wall normal from it.
  Vec2 nearest_boundary_point(Vec2 p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcv
