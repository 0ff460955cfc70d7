#pragma once
/// \file
/// Synthetic maps for tests and benchmarks (deterministic for a given seed).

#include <cstdint>

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// A `width` × `height` rectangle with a `rows` × `cols` grid of convex `sides`-gon
/// obstacles, one per grid cell, with seeded random radius (30–40 % of the cell size),
/// rotation and centre jitter. Obstacles never touch each other or the boundary, and a
/// corridor of at least 20 % of the cell size separates neighbours, so the free space is
/// connected. Vertex count = 4 + rows·cols·sides. One start
/// /// near the bottom-left corner (5 % of a cell from both walls).
PolygonMap make_obstacle_field(double width, double height, int rows, int cols, int sides,
                               std::uint64_t seed);

}  // namespace dcv
