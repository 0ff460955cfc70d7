// Vertex lookup with the neighbours on the ring (map_corners.h).
#include "dcv/engine/geometry/map_corners.h"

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
  std::stable_sort(corners_.begin(), corners_.end(), [](const MapCorner& a, const MapCorner& b) {
    return a.vertex.x < b.vertex.x || (a.vertex.x == b.vertex.x && a.vertex.y < b.vertex.y);
  });
}

std::span<const MapCorner> MapCorners::near(Vec2 q, double tolerance) const {
  // Equal vertices are adjacent in the sorted array: the answer is one block of it.
  const MapCorner* const begin = corners_.data();
  const MapCorner* const end = begin + corners_.size();
  const MapCorner* const first = std::lower_bound(
      begin, end, q.x - tolerance, [](const MapCorner& c, double x) { return c.vertex.x < x; });
  const MapCorner* block = nullptr;
  const MapCorner* block_end = nullptr;
  for (const MapCorner* it = first; it != end && it->vertex.x <= q.x + tolerance; ++it) {
    if (distance(it->vertex, q) > tolerance) continue;
    if (block == nullptr) {
      block = it;
      block_end = it + 1;
    } else if (it->vertex == block->vertex) {
      block_end = it + 1;
    } else {
      return {};  // two different vertices within the tolerance: ambiguous
    }
  }
  if (block == nullptr) return {};
  return {block, block_end};
}

}  // namespace dcv
