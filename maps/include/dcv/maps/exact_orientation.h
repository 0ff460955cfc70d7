#pragma once
/// \file
/// The exact orientation predicate on double input, shared by every file that decides
/// topology on map coordinates (include from .cpp files only: CGAL is expensive to compile).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "dcv/maps/vec2.h"

namespace dcv {

/// Exact sign of cross(b − a, c − a) on double input: CGAL::LEFT_TURN, RIGHT_TURN or
/// COLLINEAR (Epick's filtered predicate: interval arithmetic, exact fallback).
inline CGAL::Orientation exact_orientation(Vec2 a, Vec2 b, Vec2 c) {
  using P = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  return CGAL::orientation(P(a.x, a.y), P(b.x, b.y), P(c.x, c.y));
}

}  // namespace dcv
