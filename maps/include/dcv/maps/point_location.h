#pragma once
/// \file
/// Where a point lies relative to a ring, a set of rings or Q: the one exact point location
/// of the engine (STYLE.md §3). Crossing parity of the ray q + t·(1, 0), t > 0, with the
/// half-open rule (an edge counts when exactly one end lies strictly above q.y and q lies
/// strictly left of it, oriented upwards); q on an edge is kOnBoundary. Every decision is a
/// comparison of input doubles or an exact orientation predicate on them, so the answer is
/// exact for any double input. Weakly simple rings (pinches) are fine.

#include <span>

#include "dcv/maps/polygon_map.h"
#include "dcv/maps/side.h"

namespace dcv {

/// q against the region of one closed ring (either orientation).
Side locate(Vec2 q, const Ring& ring);

/// q against the even–odd region of a set of rings: inside when the ray crosses their edges
/// an odd number of times. For a boundary and the obstacles inside it, that region is Q.
Side locate(Vec2 q, std::span<const Ring> rings);

/// q against Q = boundary \ ∪ obstacles (a valid map: obstacles disjoint, inside the
/// boundary).
Side locate(Vec2 q, const PolygonMap& map);

}  // namespace dcv
