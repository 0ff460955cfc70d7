/// Q_δ as polygons (Def. 2.7, Cor. 2.1): Q minus the δ-neighbourhood of ∂Q, built with
/// CGAL's exact Boolean operations (Epeck) from pieces that cover {q ∈ Q : dist(q, ∂Q) < δ}.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "dcv/engine/geometry/contraction.h"
#include "dcv/maps/kernel.h"
#include "dcv/maps/point_location.h"

namespace dcv {
namespace {

using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

Vec2 left_normal(Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len = norm(d);
  return {-d.y / len, d.x / len};
}

/// The strip {a + s(b − a) + t n : s ∈ [0,1], t ∈ [0, δ]} on the free (left) side of edge a→b.
/// Every q ∈ Q whose nearest boundary point lies inside this edge and with dist < δ is in it.
Polygon edge_strip(Vec2 a, Vec2 b, double delta) {
  const Vec2 n = delta * left_normal(a, b);
  Polygon strip;
  strip.push_back(to_point(a));
  strip.push_back(to_point(b));
  strip.push_back(to_point(b + n));
  strip.push_back(to_point(a + n));
  return strip;
}

/// The circular sector of radius δ at a reflex vertex v between the normals of its incoming
/// edge (from `prev`) and outgoing edge (to `next`): the points of Q whose nearest boundary
/// point is v (Cor. 2.1). The arc is replaced by chords with sagitta ≤ `sagitta`, its vertices
/// on the circle, so the polygon lies inside the true sector. Empty if the sector is thinner
/// than double rounding.
std::vector<Polygon> reflex_sector(Vec2 prev, Vec2 v, Vec2 next, double delta, double sagitta) {
  const Vec2 n_in = left_normal(prev, v);
  const Vec2 n_out = left_normal(v, next);
  const double from = std::atan2(n_in.y, n_in.x);
  double sweep = std::atan2(n_out.y, n_out.x) - from;  // clockwise from n_in to n_out
  if (sweep > 0.0) sweep -= 2.0 * std::numbers::pi;
  sweep = -sweep;
  // A chord subtending angle θ has sagitta δ(1 − cos(θ/2)).
  const double half_step = std::acos(std::max(-1.0, 1.0 - std::min(sagitta / delta, 2.0)));
  const int chords = std::max(1, static_cast<int>(std::ceil(sweep / (2.0 * half_step))));
  Polygon sector;
  sector.push_back(to_point(v));
  // Points in counter-clockwise order: from n_out (angle from − sweep) up to n_in.
  sector.push_back(to_point(v + delta * n_out));
  for (int k = 1; k < chords; ++k) {
    const double angle = from - sweep + sweep * k / chords;
    sector.push_back(to_point(v + Vec2{delta * std::cos(angle), delta * std::sin(angle)}));
  }
  sector.push_back(to_point(v + delta * n_in));
  if (sector.is_simple() && sector.orientation() == CGAL::COUNTERCLOCKWISE) return {sector};
  Polygon triangle;  // rounding broke the fan (tiny sweep or tiny chords): fall back
  triangle.push_back(to_point(v));
  triangle.push_back(to_point(v + delta * n_out));
  triangle.push_back(to_point(v + delta * n_in));
  if (triangle.orientation() == CGAL::COUNTERCLOCKWISE) return {triangle};
  return {};
}

/// Pieces covering {q ∈ Q : dist(q, ∂Q) < δ} and lying within distance δ of ∂Q: the nearest
/// boundary point of such q is inside an edge (strip) or a reflex vertex (sector).
std::vector<Polygon> near_boundary_pieces(const PolygonMap& map, double delta, double sagitta) {
  std::vector<Polygon> pieces;
  auto add_ring = [&](const Ring& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 prev = ring[(i + n - 1) % n], v = ring[i], next = ring[(i + 1) % n];
      pieces.push_back(edge_strip(v, next, delta));
      if (CGAL::orientation(to_point(prev), to_point(v), to_point(next)) == CGAL::RIGHT_TURN) {
        for (Polygon& p : reflex_sector(prev, v, next, delta, sagitta)) pieces.push_back(p);
      }
    }
  };
  add_ring(map.boundary);
  for (const Ring& o : map.obstacles) add_ring(o);
  return pieces;
}

Ring to_ring(const Polygon& polygon) {
  Ring ring;
  ring.reserve(polygon.size());
  for (const Point& p : polygon.vertices()) ring.push_back(to_vec2(p));
  return ring;
}

}  // namespace

std::vector<ContractedRegion> contract(const PolygonMap& map, double delta, double sagitta) {
  if (!(delta > 0.0) || !std::isfinite(delta)) {
    throw std::invalid_argument("contract: delta must be positive and finite");
  }
  if (!(sagitta > 0.0)) throw std::invalid_argument("contract: sagitta must be positive");

  // A box strictly containing B.
  double x0 = map.boundary.front().x, x1 = x0, y0 = map.boundary.front().y, y1 = y0;
  for (const Vec2& p : map.boundary) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  Polygon box;
  box.push_back(Point(x0 - 1.0, y0 - 1.0));
  box.push_back(Point(x1 + 1.0, y0 - 1.0));
  box.push_back(Point(x1 + 1.0, y1 + 1.0));
  box.push_back(Point(x0 - 1.0, y1 + 1.0));

  const std::vector<Polygon> pieces = near_boundary_pieces(map, delta, sagitta);
  PolygonSet near;
  near.join(pieces.begin(), pieces.end());
  PolygonSet rest(box);
  rest.difference(near);

  // Each component of box \ near has no point of ∂Q inside (∂Q ⊂ near), so it lies entirely
  // in Q or entirely outside; its outer vertices are ≈ δ away from ∂Q, so the exact test on
  // one of them decides.
  std::vector<PolygonWithHoles> components;
  rest.polygons_with_holes(std::back_inserter(components));
  std::vector<ContractedRegion> regions;
  for (const PolygonWithHoles& pwh : components) {
    if (pwh.is_unbounded()) continue;
    const Vec2 probe = to_vec2(*pwh.outer_boundary().vertices_begin());
    if (locate(probe, map) != Side::kInside) continue;
    ContractedRegion region;
    region.outer = to_ring(pwh.outer_boundary());
    Kernel::FT area = pwh.outer_boundary().area();
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) {
      region.holes.push_back(to_ring(*h));
      area += h->area();  // holes are clockwise: negative area
    }
    region.area = CGAL::to_double(area);
    regions.push_back(std::move(region));
  }
  std::sort(regions.begin(), regions.end(),
            [](const ContractedRegion& a, const ContractedRegion& b) { return a.area > b.area; });
  return regions;
}

}  // namespace dcv
