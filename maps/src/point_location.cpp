// Exact point location by crossing parity (point_location.h).
#include "dcv/maps/point_location.h"

#include <algorithm>

#include "dcv/maps/exact_orientation.h"

namespace dcv {
namespace {

/// The crossing parity of `ring`'s edges seen from q, toggled into `inside`; true if q lies
/// on one of them.
bool cross_ring(Vec2 q, const Ring& ring, bool& inside) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n];
    // Edges left of q, or wholly above or below it, neither contain q nor cross the ray.
    if (std::max(a.x, b.x) < q.x) continue;
    if (std::min(a.y, b.y) > q.y || std::max(a.y, b.y) < q.y) continue;
    const CGAL::Orientation o = exact_orientation(a, b, q);
    if (o == CGAL::COLLINEAR && std::min(a.x, b.x) <= q.x) return true;  // q on [a, b]
    const bool a_above = a.y > q.y, b_above = b.y > q.y;
    if (a_above == b_above) continue;
    // Oriented upwards (lower → upper), q strictly left ⇔ the ray crosses the edge.
    const CGAL::Orientation upward = b_above ? o : CGAL::Orientation(-static_cast<int>(o));
    if (upward == CGAL::LEFT_TURN) inside = !inside;
  }
  return false;
}

}  // namespace

Side locate(Vec2 q, const Ring& ring) {
  bool inside = false;
  if (cross_ring(q, ring, inside)) return Side::kOnBoundary;
  return inside ? Side::kInside : Side::kOutside;
}

Side locate(Vec2 q, std::span<const Ring> rings) {
  bool inside = false;
  for (const Ring& ring : rings) {
    if (cross_ring(q, ring, inside)) return Side::kOnBoundary;
  }
  return inside ? Side::kInside : Side::kOutside;
}

Side locate(Vec2 q, const PolygonMap& map) {
  bool inside = false;
  if (cross_ring(q, map.boundary, inside)) return Side::kOnBoundary;
  for (const Ring& obstacle : map.obstacles) {
    if (cross_ring(q, obstacle, inside)) return Side::kOnBoundary;
  }
  return inside ? Side::kInside : Side::kOutside;
}

}  // namespace dcv
