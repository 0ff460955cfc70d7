#pragma once
/// \file
/// Internal: the size and extent limits of an occupancy grid (map_limits.h), shared by the
/// grid readers (grid_read.cpp) and grid_to_map (grid_trace.cpp).

#include <string>

#include "dcv/maps/vec2.h"

namespace dcv {

/// Throws InputError(label, where, fault) unless the grid has 1..kMaxGridSide cells per side
/// and at most kMaxGridCells in all, a positive finite resolution, and all four corners
/// within |x|, |y| ≤ kMaxCoordinate.
void check_grid_size(long width, long height, double resolution, Vec2 origin,
                     const std::string& label, const std::string& where);

}  // namespace dcv
