// Shortest paths on the simulator's grid (grid_paths.h).
#include "dcv/engine/strategies/grid_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace dcv {
namespace {

/// The 8 neighbours (row, column offsets); the first four are orthogonal.
constexpr std::array<std::pair<int, int>, 8> kNeighbours{{
    {0, 1}, {1, 0}, {0, -1}, {-1, 0}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};

}  // namespace

GridPaths::GridPaths(const MapIndices& indices, double cell) : indices_(&indices), cell_(cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) {
    throw std::invalid_argument("GridPaths: cell must be > 0");
  }
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec2 v : indices.map().boundary) {
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  }
  row0_ = static_cast<long>(std::floor(y0 / cell));
  column0_ = static_cast<long>(std::floor(x0 / cell));
  rows_ = static_cast<long>(std::floor(y1 / cell)) - row0_ + 1;
  columns_ = static_cast<long>(std::floor(x1 / cell)) - column0_ + 1;
  if (static_cast<double>(rows_) * static_cast<double>(columns_) > 4e6) {
    throw std::invalid_argument("GridPaths: more than 4e6 cells (use a larger cell)");
  }
  const std::size_t n = static_cast<std::size_t>(rows_ * columns_);
  free_.assign(n, 0);
  moves_.assign(n, 0);
  for (long r = row0_; r < row0_ + rows_; ++r) {
    for (long c = column0_; c < column0_ + columns_; ++c) {
      free_[index(r, c)] = indices.contracted().locate(centre(r, c)) == Side::kInside;
    }
  }
  for (long r = row0_; r < row0_ + rows_; ++r) {
    for (long c = column0_; c < column0_ + columns_; ++c) {
      if (!free_[index(r, c)]) continue;
      for (std::size_t k = 0; k < kNeighbours.size(); ++k) {
        const long nr = r + kNeighbours[k].first, nc = c + kNeighbours[k].second;
        if (!in_grid(nr, nc) || !free_[index(nr, nc)]) continue;
        if (k >= 4 && !(free_[index(nr, c)] && free_[index(r, nc)])) continue;  // no corner cutting
        if (!indices.geodesic().visible(centre(r, c), centre(nr, nc))) continue;
        moves_[index(r, c)] |= static_cast<unsigned char>(1u << k);
      }
    }
  }
}

std::size_t GridPaths::free_cells() const {
  return static_cast<std::size_t>(std::count(free_.begin(), free_.end(), 1));
}

GridPaths::Path GridPaths::nearest(Vec2 p, const std::vector<FrontierCell>& targets) const {
  Path best;
  if (targets.empty()) return best;
  const std::size_t n = free_.size();
  // Each frontier cell is a target of its own cell if free, else of its free neighbours
  // (which see its point), at the extra cost of reaching the point.
  std::vector<std::vector<std::pair<std::size_t, double>>> target_at(n);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const FrontierCell& f = targets[t];
    if (in_grid(f.row, f.column) && free_[index(f.row, f.column)]) {
      target_at[index(f.row, f.column)].push_back({t, 0.0});
      continue;
    }
    for (const auto& [dr, dc] : kNeighbours) {
      const long r = f.row + dr, c = f.column + dc;
      if (!in_grid(r, c) || !free_[index(r, c)]) continue;
      if (!indices_->geodesic().visible(centre(r, c), f.point)) continue;
      target_at[index(r, c)].push_back({t, distance(centre(r, c), f.point)});
    }
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  using Item = std::tuple<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const long pr = static_cast<long>(std::floor(p.y / cell_));
  const long pc = static_cast<long>(std::floor(p.x / cell_));
  // The robot's own cell if free (a grid planner's start), else the free cells around it.
  const bool own = in_grid(pr, pc) && free_[index(pr, pc)] &&
                   indices_->geodesic().visible(p, centre(pr, pc));
  for (long r = pr - 1; r <= pr + 1; ++r) {
    for (long c = pc - 1; c <= pc + 1; ++c) {
      if (own && (r != pr || c != pc)) continue;
      if (!in_grid(r, c) || !free_[index(r, c)]) continue;
      if (!indices_->geodesic().visible(p, centre(r, c))) continue;
      const std::size_t i = index(r, c);
      const double d = distance(p, centre(r, c));
      if (d < dist[i]) dist[i] = d, heap.push({d, i});
    }
  }
  std::size_t reached = n;
  while (!heap.empty()) {
    const auto [d, i] = heap.top();
    heap.pop();
    if (d > dist[i]) continue;
    if (d >= best.length) break;
    for (const auto& [t, extra] : target_at[i]) {
      if (d + extra < best.length) best.length = d + extra, best.target = t, reached = i;
    }
    const long r = row0_ + static_cast<long>(i / static_cast<std::size_t>(columns_));
    const long c = column0_ + static_cast<long>(i % static_cast<std::size_t>(columns_));
    for (std::size_t k = 0; k < kNeighbours.size(); ++k) {
      if (!(moves_[i] & (1u << k))) continue;
      const std::size_t j = index(r + kNeighbours[k].first, c + kNeighbours[k].second);
      const double step = k < 4 ? cell_ : cell_ * std::sqrt(2.0);
      if (d + step < dist[j]) dist[j] = d + step, parent[j] = i, heap.push({d + step, j});
    }
  }
  if (reached == n) return best;
  // Back from the target's cell to the path's first cell; head for the second.
  std::size_t second = n, at = reached;
  while (parent[at] != n) second = at, at = parent[at];
  if (second == n) {
    best.heading_point = targets[best.target].point;
  } else {
    const long r = row0_ + static_cast<long>(second / static_cast<std::size_t>(columns_));
    const long c = column0_ + static_cast<long>(second % static_cast<std::size_t>(columns_));
    best.heading_point = centre(r, c);
  }
  return best;
}

}  // namespace dcv
