#pragma once
// Private: the explored fraction as the thesis's 0.2 m grid simulator measures it
// (config measure_cell; results/chapter5/README.md, "Cells explored only when inside S"): the
// share of the grid cells lying in Q that lie entirely in the explored set S.

#include <vector>

#include "dcv/engine/strategies/grid_extent.h"
#include "dcv/engine/strategies/world_snapshot.h"

namespace dcv::detail {

class CellMeasure {
 public:
  /// The cells of size `cell` (> 0, anchored at the origin) whose closure lies in Q: the
  /// centre strictly inside Q and no wall edge through the open cell.
  CellMeasure(const MapIndices& indices, double cell);

  /// Cells in S / cells in Q, given S's frontier and point location. A cell lies in S when
  /// no frontier segment passes through its open interior and its centre is in S (a cell in
  /// Q that no frontier crosses is all explored or all unexplored). S only grows: a cell
  /// once in S is not tested again.
  double fraction(const std::vector<Polyline>& frontier, const ExploredPredicate& is_explored);

  std::size_t cells_in_q() const { return cells_.size(); }

 private:
  struct Cell {
    long row, column;
    bool explored = false;
  };
  /// Calls f(row, column) for every cell whose open interior [a, b] meets.
  template <class F>
  void for_each_cell_met(Vec2 a, Vec2 b, F&& f) const;
  GridExtent grid_;
  std::vector<Cell> cells_;          ///< the cells in Q
  std::vector<long> slot_;           ///< grid index → index into cells_, −1 if not in Q
  std::vector<unsigned> crossed_at_; ///< per cells_ entry: the call that last saw it crossed
  unsigned calls_ = 0;
  std::size_t explored_ = 0;
};

/// Does the segment [a, b] meet the open box (x0, x1) × (y0, y1)? Exact in the sense of
/// Liang–Barsky on doubles: the open parameter intervals of the two axes and [0, 1] overlap.
bool segment_meets_open_box(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1);

}  // namespace dcv::detail
