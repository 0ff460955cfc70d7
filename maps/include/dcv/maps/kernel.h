#pragma once
/// \file
/// The one CGAL kernel alias of the project (include from .cpp files only, never from a
/// public header of another module: CGAL is expensive to compile).
///
/// Epeck: exact predicates and exact constructions. Every input coordinate is a double and
/// converts exactly, so decisions on map data (inside/outside, on a wall, collinear) are exact.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "dcv/maps/vec2.h"

namespace dcv {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

inline Point to_point(Vec2 v) { return Point(v.x, v.y); }
inline Vec2 to_vec2(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

}  // namespace dcv
