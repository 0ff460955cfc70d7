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

GridPaths::GridPaths(const MapIndices& indices, double cell, double epsilon)
    : indices_(&indices), grid_(GridExtent::of(indices.map(), cell, "GridPaths")) {
  const std::size_t n = grid_.size();
  free_.assign(n, 0);
  moves_.assign(n, 0);
  for (long r = grid_.row0; r < grid_.row0 + grid_.rows; ++r) {
    for (long c = grid_.column0; c < grid_.column0 + grid_.columns; ++c) {
      const Vec2 centre = grid_.centre(r, c);
      free_[grid_.index(r, c)] = indices.contracted().locate(centre) == Side::kInside &&
                                 (epsilon == 0.0 || indices.contracted().boundary_distance(centre) >= epsilon);
    }
  }
  for (long r = grid_.row0; r < grid_.row0 + grid_.rows; ++r) {
    for (long c = grid_.column0; c < grid_.column0 + grid_.columns; ++c) {
      if (!free_[grid_.index(r, c)]) continue;
      for (std::size_t k = 0; k < kNeighbours.size(); ++k) {
        const long nr = r + kNeighbours[k].first, nc = c + kNeighbours[k].second;
        if (!grid_.contains(nr, nc) || !free_[grid_.index(nr, nc)]) continue;
        if (k >= 4 && !(free_[grid_.index(nr, c)] && free_[grid_.index(r, nc)])) continue;  // no corner cutting
        if (!indices.geodesic().visible(grid_.centre(r, c), grid_.centre(nr, nc))) continue;
        moves_[grid_.index(r, c)] |= static_cast<unsigned char>(1u << k);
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
    if (grid_.contains(f.row, f.column) && free_[grid_.index(f.row, f.column)]) {
      target_at[grid_.index(f.row, f.column)].push_back({t, 0.0});
      continue;
    }
    for (const auto& [dr, dc] : kNeighbours) {
      const long r = f.row + dr, c = f.column + dc;
      if (!grid_.contains(r, c) || !free_[grid_.index(r, c)]) continue;
      if (!indices_->geodesic().visible(grid_.centre(r, c), f.point)) continue;
      target_at[grid_.index(r, c)].push_back({t, distance(grid_.centre(r, c), f.point)});
    }
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  using Item = std::tuple<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const long pr = static_cast<long>(std::floor(p.y / grid_.cell));
  const long pc = static_cast<long>(std::floor(p.x / grid_.cell));
  // The robot's own cell if free (a grid planner's start), else the free cells around it.
  const bool own = grid_.contains(pr, pc) && free_[grid_.index(pr, pc)] &&
                   indices_->geodesic().visible(p, grid_.centre(pr, pc));
  for (long r = pr - 1; r <= pr + 1; ++r) {
    for (long c = pc - 1; c <= pc + 1; ++c) {
      if (own && (r != pr || c != pc)) continue;
      if (!grid_.contains(r, c) || !free_[grid_.index(r, c)]) continue;
      if (!indices_->geodesic().visible(p, grid_.centre(r, c))) continue;
      const std::size_t i = grid_.index(r, c);
      const double d = distance(p, grid_.centre(r, c));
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
    const long r = grid_.row0 + static_cast<long>(i / static_cast<std::size_t>(grid_.columns));
    const long c = grid_.column0 + static_cast<long>(i % static_cast<std::size_t>(grid_.columns));
    for (std::size_t k = 0; k < kNeighbours.size(); ++k) {
      if (!(moves_[i] & (1u << k))) continue;
      const std::size_t j = grid_.index(r + kNeighbours[k].first, c + kNeighbours[k].second);
      const double step = k < 4 ? grid_.cell : grid_.cell * std::sqrt(2.0);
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
    const long r = grid_.row0 + static_cast<long>(second / static_cast<std::size_t>(grid_.columns));
    const long c = grid_.column0 + static_cast<long>(second % static_cast<std::size_t>(grid_.columns));
    best.heading_point = grid_.centre(r, c);
  }
  return best;
}

}  // namespace dcv
