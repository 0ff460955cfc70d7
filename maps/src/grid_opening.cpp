// Morphological opening of the free cells of an occupancy grid (GridImportOptions::min_width).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"

namespace dcv {

int opening_cells(double min_width, double resolution) {
  if (!(min_width >= 0.0) || !std::isfinite(min_width)) {
    throw InputError("", "--min-width", "must be a finite width >= 0 m");
  }
  if (min_width == 0.0) return 0;
  // Whole cells, rounded up; a width within 1e-9 of a whole number of cells (0.1 m at
  // 0.05 m per cell is 2.0000000000000004 cells in doubles) counts as that number. This is
  // a reading of user input, not a decision about geometry.
  const double cells = min_width / resolution;
  const double nearest = std::round(cells);
  const double k = std::abs(cells - nearest) <= 1e-9 * std::max(1.0, nearest) ? nearest
                                                                              : std::ceil(cells);
  if (k > 4096) throw InputError("", "--min-width", "is more than 4096 cells of the grid");
  return static_cast<int>(k);
}

long open_free_cells(OccupancyGrid& grid, int k) {
  if (k <= 1) return 0;
  const int w = grid.width, h = grid.height;
  // s(i, j) = number of non-free cells in [0, i) × [0, j) (summed-area table).
  std::vector<long> s(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  const auto at = [w](std::vector<long>& t, int i, int j) -> long& {
    return t[static_cast<std::size_t>(j) * (w + 1) + i];
  };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      at(s, i + 1, j + 1) = at(s, i, j + 1) + at(s, i + 1, j) - at(s, i, j) +
                            (grid.at(i, j) == GridCell::kFree ? 0 : 1);
    }
  }
  // Every all-free k × k block marks its cells (a 2-D difference table, then its prefix sum):
  // a free cell stays free iff some all-free block covers it.
  std::vector<long> mark(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  for (int j = 0; j + k <= h; ++j) {
    for (int i = 0; i + k <= w; ++i) {
      const long blocked = at(s, i + k, j + k) - at(s, i, j + k) - at(s, i + k, j) + at(s, i, j);
      if (blocked != 0) continue;
      ++at(mark, i, j);
      --at(mark, i + k, j);
      --at(mark, i, j + k);
      ++at(mark, i + k, j + k);
    }
  }
  long removed = 0;
  std::vector<long> row(static_cast<std::size_t>(w + 1), 0);  // column sums of mark so far
  for (int j = 0; j < h; ++j) {
    long covered = 0;
    for (int i = 0; i < w; ++i) {
      row[i] += at(mark, i, j);
      covered += row[i];
      GridCell& c = grid.cells[static_cast<std::size_t>(j) * w + i];
      if (c == GridCell::kFree && covered == 0) {
        c = GridCell::kOccupied;
        ++removed;
      }
    }
  }
  return removed;
}

}  // namespace dcv
