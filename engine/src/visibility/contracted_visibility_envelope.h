#pragma once
/// \file
/// Internal: the lower envelope of closed-form radial functions around a point p, each
/// valid on an angular interval — the core of V*ε_{i,r̄} (eq. 4.21). No CGAL here.

#include <vector>

#include "dcv/engine/domains/star_domain.h"
#include "dcv/maps/vec2.h"

namespace dcv::detail {

/// One candidate piece of ρ around p, in the local frame x = q − p.
struct RadialPiece {
  enum class Type {
    kLine,     ///< n·x = d with unit n, d > 0: ρ = d / (n·u)
    kDisk,     ///< first entry into the disk |x − w| ≤ e, |w| > e
    kCircle,   ///< |x| = e (the range r̄): ρ = e
    kBlocked,  ///< ρ = 0 (p on the boundary of a capsule, directions into it)
  };
  Type type = Type::kCircle;
  Vec2 n{};        ///< kLine: unit normal pointing from p to the line
  double d = 0.0;  ///< kLine: distance from p to the line
  Vec2 w{};        ///< kDisk: centre relative to p
  double e = 0.0;  ///< kDisk, kCircle: radius
  double lo = 0.0, hi = 0.0;  ///< angular interval, −π ≤ lo < hi ≤ π
  RadialBound bound;          ///< the same piece in absolute coordinates (output)
};

/// Adds `piece` on the CCW interval [lo, lo + width] (width in (0, 2π]), splitting it
/// at ±π so every stored interval lies in [−π, π].
void add_piece_on_interval(RadialPiece piece, double lo, double width,
                           std::vector<RadialPiece>& pieces);

/// The lower envelope of `pieces` on [−π, π] as sectors (kBlocked pieces and directions
/// covered by no piece produce no sector). Breakpoints are closed-form curve intersections.
std::vector<StarSector> lower_envelope(const std::vector<RadialPiece>& pieces);

}  // namespace dcv::detail
