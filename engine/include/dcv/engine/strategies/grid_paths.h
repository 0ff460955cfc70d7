#pragma once
/// \file
/// Shortest paths on the grid of the thesis's simulator (results/chapter5/README.md,
/// "MinDist on a grid"): the free cells of an axis-aligned grid of cell size h anchored at
/// the origin (a cell is free when its centre lies in Q_ε: strictly inside Q, at least ε from
/// every wall — the robots' state space), 8-connected —
/// neighbours whose centres see each other (the segment stays in Q), diagonal moves only
/// between cells whose two orthogonal neighbours are free too — with step costs h and h·√2
/// (the octile metric a grid planner's wavefront computes). Built once per map and cell
/// size; queries are const.

#include <cstddef>
#include <limits>
#include <vector>

#include "dcv/engine/strategies/frontier_cells.h"
#include "dcv/engine/strategies/grid_extent.h"
#include "dcv/engine/strategies/world_snapshot.h"

namespace dcv {

class GridPaths {
 public:
  /// \throws std::invalid_argument for cell ≤ 0 or a grid of more than 4·10⁶ cells.
  GridPaths(const MapIndices& indices, double cell, double epsilon = 0.0);

  struct Path {
    double length = std::numeric_limits<double>::infinity();  ///< +∞: no frontier cell reached
    std::size_t target = 0;  ///< index into the frontier cells of the query
    /// Where the robot heads: the centre of the second cell of the path, or the target's
    /// point when the path has one cell.
    Vec2 heading_point{};
  };
  /// The grid-nearest of `targets` from p: Dijkstra from p's cell (initial cost |p − centre|;
  /// if that cell is not free or p does not see its centre, from the free cells of the 3 × 3
  /// block around it whose centres p sees), to the first target
  /// cell settled (ties: the lower cell index). Frontier cells that are not free are
  /// reached through a free neighbour (cost + the distance to the point).
  Path nearest(Vec2 p, const std::vector<FrontierCell>& targets) const;

  double cell() const { return grid_.cell; }
  std::size_t free_cells() const;

 private:
  const MapIndices* indices_;
  GridExtent grid_;
  std::vector<char> free_;
  /// Per cell, bit k: the move to neighbour k (of kNeighbours in grid_paths.cpp) is allowed.
  std::vector<unsigned char> moves_;
};

}  // namespace dcv
