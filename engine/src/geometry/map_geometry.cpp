/// measure_map: sizes, vertex classes and angles of Q (issue "Foundation" §4).

#include "dcv/engine/geometry/map_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "dcv/maps/ring.h"

namespace dcv {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

Epick::Point_2 point(Vec2 v) { return {v.x, v.y}; }

/// Interior angle of Q at `v` between the edges prev→v and v→next, free space on the left
/// of both (boundary CCW, obstacles CW): π minus the signed turning angle, in (0, 2π).
double interior_angle(Vec2 prev, Vec2 v, Vec2 next) {
  const Vec2 d_in = v - prev, d_out = next - v;
  return std::numbers::pi - std::atan2(cross(d_in, d_out), dot(d_in, d_out));
}

void measure_ring(const Ring& ring, MapMetrics& m) {
  const std::size_t n = ring.size();
  m.vertices += static_cast<int>(n);
  m.perimeter += ring_perimeter(ring);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 prev = ring[(i + n - 1) % n], v = ring[i], next = ring[(i + 1) % n];
    // Reflex (interior angle > π) ⇔ a right turn with free space on the left: exact.
    if (CGAL::orientation(point(prev), point(v), point(next)) == CGAL::RIGHT_TURN) {
      ++m.reflex_vertices;
    }
    m.smallest_interior_angle = std::min(m.smallest_interior_angle, interior_angle(prev, v, next));
  }
}

}  // namespace

MapMetrics measure_map(const PolygonMap& map) {
  MapMetrics m;
  m.area = free_area(map);
  m.holes = static_cast<int>(map.obstacles.size());
  m.smallest_interior_angle = 2.0 * std::numbers::pi;
  measure_ring(map.boundary, m);
  for (const Ring& o : map.obstacles) measure_ring(o, m);
  m.convex = m.holes == 0 && m.reflex_vertices == 0;
  return m;
}

}  // namespace dcv
