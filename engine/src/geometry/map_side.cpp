#include "geometry/map_side.h"

#include <algorithm>

#include "dcv/maps/exact_orientation.h"

namespace dcv::detail {

Side side_of_ring(const Ring& ring, Vec2 q) {
  // Crossing number of the horizontal ray to the right of q, with the half-open rule
  // (an edge counts when exactly one endpoint lies strictly above q.y).
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i];
    const Vec2 b = ring[(i + 1) % n];
    const CGAL::Orientation o = exact_orientation(a, b, q);
    if (o == CGAL::COLLINEAR && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y)) {
      return Side::kOnBoundary;
    }
    const bool a_above = a.y > q.y;
    const bool b_above = b.y > q.y;
    if (a_above == b_above) continue;
    // The edge crosses the line y = q.y; it crosses to the right of q iff q is on the
    // left of the upward-directed edge.
    const CGAL::Orientation upward = b_above ? o : CGAL::Orientation(-o);
    if (upward == CGAL::LEFT_TURN) inside = !inside;
  }
  return inside ? Side::kInside : Side::kOutside;
}

Side side_of_map(const PolygonMap& map, Vec2 q) {
  const Side outer = side_of_ring(map.boundary, q);
  if (outer != Side::kInside) return outer;
  for (const Ring& obstacle : map.obstacles) {
    const Side s = side_of_ring(obstacle, q);
    if (s == Side::kOnBoundary) return Side::kOnBoundary;
    if (s == Side::kInside) return Side::kOutside;
  }
  return Side::kInside;
}

}  // namespace dcv::detail
