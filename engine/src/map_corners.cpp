// Vertex lookup with the neighbours on the ring (map_corners.h).
#include "dcv/engine/map_corners.h"

#include <algorithm>

namespace dcv {

MapCorners::MapCorners(const PolygonMap& map) {
  const auto add_ring = [&](const Ring& ring) {
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      corners_.push_back({ring[k], ring[(k + n - 1) % n], ring[(k + 1) % n]});
    }
  };
  add_ring(map.boundary);
  for (const Ring& obstacle : map.obstacles) add_ring(obstacle);
  std::sort(corners_.begin(), corners_.end(), [](const MapCorner& a, const MapCorner& b) {
    return a.vertex.x < b.vertex.x || (a.vertex.x == b.vertex.x && a.vertex.y < b.vertex.y);
  });
}

std::vector<MapCorner> MapCorners::near(Vec2 q, double tolerance) const {
  std::vector<MapCorner> found;
  const auto first = std::lower_bound(
      corners_.begin(), corners_.end(), q.x - tolerance,
      [](const MapCorner& c, double x) { return c.vertex.x < x; });
  for (auto it = first; it != corners_.end() && it->vertex.x <= q.x + tolerance; ++it) {
    if (distance(it->vertex, q) > tolerance) continue;
    if (!found.empty() && found.front().vertex != it->vertex) return {};  // ambiguous
    found.push_back(*it);
  }
  return found;
}

}  // namespace dcv
