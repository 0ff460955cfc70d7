// The frontier as a set of grid cells (frontier_cells.h).
#include "dcv/engine/strategies/frontier_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace dcv {

std::vector<FrontierCell> frontier_cells(const FrontierShare& share, double cell) {
  struct Best {
    Vec2 point;
    double distance = std::numeric_limits<double>::infinity();
  };
  // Keyed by (row, column): a deterministic order, whatever the order of the pieces.
  std::map<std::pair<long, long>, Best> cells;
  const auto key_of = [cell](Vec2 p) {
    return std::pair<long, long>{static_cast<long>(std::floor(p.y / cell)),
                                 static_cast<long>(std::floor(p.x / cell))};
  };
  for (const Polyline& piece : share.pieces) {
    for (std::size_t k = 0; k + 1 < piece.size(); ++k) {
      const Vec2 a = piece[k];
      const Vec2 b = piece[k + 1];
      const double length = distance(a, b);
      const int samples = std::max(1, static_cast<int>(std::ceil(8.0 * length / cell)));
      // The sample parameters seen in each cell bound the segment's stretch inside it; the
      // cell's point is the projection of its centre clamped to that stretch.
      std::map<std::pair<long, long>, std::pair<double, double>> stretch;
      for (int s = 0; s <= samples; ++s) {
        const double t = static_cast<double>(s) / samples;
        const auto key = key_of(a + t * (b - a));
        auto [it, fresh] = stretch.try_emplace(key, t, t);
        if (!fresh) it->second = {std::min(it->second.first, t), std::max(it->second.second, t)};
      }
      for (const auto& [key, range] : stretch) {
        const Vec2 centre{(static_cast<double>(key.second) + 0.5) * cell,
                          (static_cast<double>(key.first) + 0.5) * cell};
        const Vec2 d = b - a;
        const double dd = dot(d, d);
        const double t = dd > 0 ? std::clamp(dot(centre - a, d) / dd, range.first, range.second)
                                : 0.0;
        const Vec2 q = a + t * d;
        Best& best = cells[key];
        if (const double r = distance(q, centre); r < best.distance) best = {q, r};
      }
    }
  }
  std::vector<FrontierCell> out;
  out.reserve(cells.size());
  for (const auto& [key, best] : cells) out.push_back({key.first, key.second, best.point});
  return out;
}

}  // namespace dcv
