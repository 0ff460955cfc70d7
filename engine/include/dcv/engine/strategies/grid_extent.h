#pragma once
/// \file
/// The axis-aligned grid of cell size h anchored at the origin that covers a map's bounding
/// box: the frame of the grid-simulator options (grid_paths.h, and the explored-fraction
/// measure of the integrators' cell_measure). Cell (row, column) is
/// [column·h, (column+1)·h) × [row·h, (row+1)·h).

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "dcv/maps/polygon_map.h"

namespace dcv {

struct GridExtent {
  double cell = 0.0;
  long row0 = 0, column0 = 0, rows = 0, columns = 0;

  /// The grid of `map`'s bounding box. \throws std::invalid_argument for cell ≤ 0 or more
  /// than 4·10⁶ cells (`what` names the caller and the option).
  static GridExtent of(const PolygonMap& map, double cell, const std::string& what) {
    if (!(cell > 0.0) || !std::isfinite(cell)) throw std::invalid_argument(what + ": cell must be > 0");
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Vec2 v : map.boundary) {
      x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    }
    GridExtent g;
    g.cell = cell;
    g.row0 = static_cast<long>(std::floor(y0 / cell));
    g.column0 = static_cast<long>(std::floor(x0 / cell));
    g.rows = static_cast<long>(std::floor(y1 / cell)) - g.row0 + 1;
    g.columns = static_cast<long>(std::floor(x1 / cell)) - g.column0 + 1;
    if (static_cast<double>(g.rows) * static_cast<double>(g.columns) > 4e6) {
      throw std::invalid_argument(what + ": more than 4e6 cells (use a larger cell)");
    }
    return g;
  }
  std::size_t size() const { return static_cast<std::size_t>(rows * columns); }
  std::size_t index(long row, long column) const {
    return static_cast<std::size_t>((row - row0) * columns + (column - column0));
  }
  bool contains(long row, long column) const {
    return row >= row0 && row < row0 + rows && column >= column0 && column < column0 + columns;
  }
  Vec2 centre(long row, long column) const {
    return {(static_cast<double>(column) + 0.5) * cell, (static_cast<double>(row) + 0.5) * cell};
  }
  long row_of(double y) const { return static_cast<long>(std::floor(y / cell)); }
  long column_of(double x) const { return static_cast<long>(std::floor(x / cell)); }
  /// Calls f(row, column) for every cell of the grid that the bounding box of [a, b] meets.
  template <class F>
  void for_each_in_box(Vec2 a, Vec2 b, F&& f) const {
    const long r0 = std::max(row0, row_of(std::min(a.y, b.y)));
    const long r1 = std::min(row0 + rows - 1, row_of(std::max(a.y, b.y)));
    const long c0 = std::max(column0, column_of(std::min(a.x, b.x)));
    const long c1 = std::min(column0 + columns - 1, column_of(std::max(a.x, b.x)));
    for (long r = r0; r <= r1; ++r) {
      for (long c = c0; c <= c1; ++c) f(r, c);
    }
  }
};

}  // namespace dcv
