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

namespace {

/// all_free[bj·columns + bi] = the k × k block with lower-left cell (bi, bj) has only free
/// cells (a summed-area table of the non-free cells).
std::vector<char> all_free_blocks(const OccupancyGrid& grid, int k, int& columns, int& rows) {
  const int w = grid.width, h = grid.height;
  columns = std::max(0, w - k + 1);
  rows = std::max(0, h - k + 1);
  // s(i, j) = number of non-free cells in [0, i) × [0, j).
  std::vector<long> s(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  const auto at = [w, &s](int i, int j) -> long& {
    return s[static_cast<std::size_t>(j) * (w + 1) + i];
  };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      at(i + 1, j + 1) = at(i, j + 1) + at(i + 1, j) - at(i, j) +
                         (grid.at(i, j) == GridCell::kFree ? 0 : 1);
    }
  }
  std::vector<char> free(static_cast<std::size_t>(columns) * rows, 0);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      free[static_cast<std::size_t>(j) * columns + i] =
          at(i + k, j + k) - at(i, j + k) - at(i + k, j) + at(i, j) == 0;
    }
  }
  return free;
}

/// Marks the cells covered by the selected blocks of [bi0, bi1] × [bj0, bj1] (a 2-D
/// difference table, then its prefix sum) and calls visit(i, j) for each covered cell.
template <class Selected, class Visit>
void for_covered_cells(int k, int bi0, int bi1, int bj0, int bj1, Selected selected,
                       Visit visit) {
  const int w = bi1 - bi0 + k, h = bj1 - bj0 + k;  // covered cells: [bi0, bi1+k) × [bj0, bj1+k)
  std::vector<long> mark(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  const auto at = [w, &mark](int i, int j) -> long& {
    return mark[static_cast<std::size_t>(j) * (w + 1) + i];
  };
  for (int bj = bj0; bj <= bj1; ++bj) {
    for (int bi = bi0; bi <= bi1; ++bi) {
      if (!selected(bi, bj)) continue;
      const int i = bi - bi0, j = bj - bj0;
      ++at(i, j);
      --at(i + k, j);
      --at(i, j + k);
      ++at(i + k, j + k);
    }
  }
  std::vector<long> column(static_cast<std::size_t>(w + 1), 0);  // column sums so far
  for (int j = 0; j < h; ++j) {
    long covered = 0;
    for (int i = 0; i < w; ++i) {
      column[i] += at(i, j);
      covered += column[i];
      if (covered != 0) visit(bi0 + i, bj0 + j);
    }
  }
}

/// Free cells that no selected block (of the columns × rows block positions) covers become
/// occupied; returns how many.
template <class Selected>
long occupy_uncovered(OccupancyGrid& grid, int k, int columns, int rows, Selected selected) {
  std::vector<char> covered(grid.cells.size(), 0);
  if (columns > 0 && rows > 0) {
    for_covered_cells(k, 0, columns - 1, 0, rows - 1, selected, [&](int i, int j) {
      covered[static_cast<std::size_t>(j) * grid.width + i] = 1;
    });
  }
  long removed = 0;
  for (std::size_t c = 0; c < grid.cells.size(); ++c) {
    if (grid.cells[c] == GridCell::kFree && !covered[c]) {
      grid.cells[c] = GridCell::kOccupied;
      ++removed;
    }
  }
  return removed;
}

}  // namespace

long open_free_cells(OccupancyGrid& grid, int k) {
  if (k <= 1) return 0;
  int columns = 0, rows = 0;
  const std::vector<char> free = all_free_blocks(grid, k, columns, rows);
  return occupy_uncovered(grid, k, columns, rows, [&](int bi, int bj) {
    return free[static_cast<std::size_t>(bj) * columns + bi] != 0;
  });
}

BlockParts block_parts(const OccupancyGrid& grid, int k) {
  BlockParts out;
  out.k = std::max(1, k);
  const std::vector<char> free = all_free_blocks(grid, out.k, out.columns, out.rows);
  const int columns = out.columns, rows = out.rows;
  out.part.assign(free.size(), -1);
  // Label 4-adjacent all-free block positions (depth-first), and keep each part's bounding box.
  struct Box {
    int bi0, bi1, bj0, bj1;
  };
  std::vector<Box> boxes;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < free.size(); ++start) {
    if (!free[start] || out.part[start] >= 0) continue;
    const int id = static_cast<int>(boxes.size());
    const int si = static_cast<int>(start % columns), sj = static_cast<int>(start / columns);
    boxes.push_back({si, si, sj, sj});
    out.part[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t b = stack.back();
      stack.pop_back();
      const int bi = static_cast<int>(b % columns), bj = static_cast<int>(b / columns);
      Box& box = boxes.back();
      box.bi0 = std::min(box.bi0, bi);
      box.bi1 = std::max(box.bi1, bi);
      box.bj0 = std::min(box.bj0, bj);
      box.bj1 = std::max(box.bj1, bj);
      const int ni[4] = {bi + 1, bi - 1, bi, bi}, nj[4] = {bj, bj, bj + 1, bj - 1};
      for (int d = 0; d < 4; ++d) {
        if (ni[d] < 0 || nj[d] < 0 || ni[d] >= columns || nj[d] >= rows) continue;
        const std::size_t n = static_cast<std::size_t>(nj[d]) * columns + ni[d];
        if (free[n] && out.part[n] < 0) {
          out.part[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  out.cells.assign(boxes.size(), 0);
  for (std::size_t id = 0; id < boxes.size(); ++id) {
    const Box& b = boxes[id];
    for_covered_cells(
        out.k, b.bi0, b.bi1, b.bj0, b.bj1,
        [&](int bi, int bj) {
          return out.part[static_cast<std::size_t>(bj) * columns + bi] == static_cast<int>(id);
        },
        [&](int, int) { ++out.cells[id]; });
  }
  return out;
}

int part_covering(const BlockParts& parts, int i, int j) {
  int best = -1;
  // Blocks covering (i, j) have lower-left cells in [i−k+1, i] × [j−k+1, j].
  for (int bj = std::max(0, j - parts.k + 1); bj <= j && bj < parts.rows; ++bj) {
    for (int bi = std::max(0, i - parts.k + 1); bi <= i && bi < parts.columns; ++bi) {
      const int id = parts.part[static_cast<std::size_t>(bj) * parts.columns + bi];
      if (id >= 0 && (best < 0 || parts.cells[id] > parts.cells[best] ||
                      (parts.cells[id] == parts.cells[best] && id < best))) {
        best = id;
      }
    }
  }
  return best;
}

long keep_block_part(OccupancyGrid& grid, const BlockParts& parts, int part) {
  return occupy_uncovered(grid, parts.k, parts.columns, parts.rows, [&](int bi, int bj) {
    return parts.part[static_cast<std::size_t>(bj) * parts.columns + bi] == part;
  });
}

}  // namespace dcv
