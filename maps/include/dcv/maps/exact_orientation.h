#pragma once
/// \file
/// The exact orientation predicate on double input, shared by every file that decides
/// topology on map coordinates (include from .cpp files only: CGAL is expensive to compile).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "dcv/maps/vec2.h"

namespace dcv {

/// Exact sign of cross(b − a, c − a) on double input: CGAL::LEFT_TURN, RIGHT_TURN or
/// COLLINEAR (Epick's filtered predicate: interval arithmetic, exact fallback).
///
/// Two coinciding points, or three on one axis-parallel line, are collinear by an exact
/// comparison of their coordinates. These are the common degenerate inputs (a segment to
/// a wall vertex, a lattice point on an axis-parallel wall), where the floating-point
/// filters cannot decide and CGAL would compute the determinant exactly.
inline CGAL::Orientation exact_orientation(Vec2 a, Vec2 b, Vec2 c) {
  if (a == b || a == c || b == c || (a.x == b.x && b.x == c.x) || (a.y == b.y && b.y == c.y)) {
    return CGAL::COLLINEAR;
  }
  using P = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  return CGAL::orientation(P(a.x, a.y), P(b.x, b.y), P(c.x, c.y));
}

}  // namespace dcv
