#pragma once
/// \file
/// Closed-form measures of a single ring (shoelace formulas), in double precision.

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// Signed area (positive for counter-clockwise rings), shoelace formula.
double signed_area(const Ring& ring);
/// Length of the closed ring.
double ring_perimeter(const Ring& ring);
/// Area centroid of the ring's interior (closed form); undefined for zero area.
Vec2 ring_centroid(const Ring& ring);
/// Free-space area |Q| = |B| − Σ|o_k| of a normalised map.
double free_area(const PolygonMap& map);

}  // namespace dcv
