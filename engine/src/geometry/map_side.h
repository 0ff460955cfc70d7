#pragma once
/// \file
/// Exact point-in-Q test on double input (private to dcv::engine).

#include "dcv/engine/geometry/side.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::detail {

/// Where `q` lies relative to the closed ring's interior (even–odd rule, so weakly simple
/// rings are fine). Exact: only orientation predicates on the input doubles.
Side side_of_ring(const Ring& ring, Vec2 q);

/// Where `q` lies relative to Q = B \ ∪ o_k (exact, as side_of_ring).
Side side_of_map(const PolygonMap& map, Vec2 q);

}  // namespace dcv::detail
