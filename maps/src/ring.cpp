#include "dcv/maps/ring.h"

#include <cmath>

namespace dcv {

double signed_area(const Ring& ring) {
  const std::size_t n = ring.size();
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    twice += cross(ring[i], ring[(i + 1) % n]);
  }
  return 0.5 * twice;
}

double ring_perimeter(const Ring& ring) {
  const std::size_t n = ring.size();
  double length = 0.0;
  for (std::size_t i = 0; i < n; ++i) length += distance(ring[i], ring[(i + 1) % n]);
  return length;
}

Vec2 ring_centroid(const Ring& ring) {
  const std::size_t n = ring.size();
  double twice_area = 0.0, cx = 0.0, cy = 0.0;
  // Shift to the first vertex to limit cancellation for maps far from the origin.
  const Vec2 o = n ? ring[0] : Vec2{};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i] - o, b = ring[(i + 1) % n] - o;
    const double w = cross(a, b);
    twice_area += w;
    cx += (a.x + b.x) * w;
    cy += (a.y + b.y) * w;
  }
  return {o.x + cx / (3.0 * twice_area), o.y + cy / (3.0 * twice_area)};
}

double free_area(const PolygonMap& map) {
  double area = std::abs(signed_area(map.boundary));
  for (const Ring& o : map.obstacles) area -= std::abs(signed_area(o));
  return area;
}

}  // namespace dcv
