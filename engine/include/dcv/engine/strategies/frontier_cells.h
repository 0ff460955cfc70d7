#pragma once
/// \file
/// The frontier as a grid simulator sees it (results/chapter5/README.md, "MinDist on a
/// grid"): a finite set of frontier cells of an axis-aligned grid of cell size h anchored
/// at the origin, each cell the frontier crosses represented by one point. The thesis's
/// simulator (§5.3) keeps its frontier as such a set of 0.2 m cells and explains MinDist's
/// zig-zag trajectories by it (§5.4): the distances from the robot to distinct cells differ
/// by the grid's quantisation, so the nearest cell sits at preferred directions.

#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// A frontier cell: its grid coordinates (row = ⌊y/h⌋, column = ⌊x/h⌋) and its point.
struct FrontierCell {
  long row = 0;
  long column = 0;
  Vec2 point{};
};

/// One point per grid cell of size `cell` (> 0) that a piece of `share` passes through: the
/// point of the share inside the cell nearest to the cell's centre (so every point lies on
/// the exact frontier, in the closure of Q, within cell·√2/2 of its cell's centre). Cells are
/// found by sampling each segment at cell/8 (a segment crossing a cell's corner over less
/// than that may miss the cell); the points are ordered by cell (row, then column).
std::vector<FrontierCell> frontier_cells(const FrontierShare& share, double cell);

}  // namespace dcv
