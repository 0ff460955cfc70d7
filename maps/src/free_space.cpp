#include "free_space.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <map>
#include <utility>

#include "dcv/maps/kernel.h"

namespace dcv::detail {
namespace {

using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using PointRing = std::vector<Point>;

/// Splits a weakly simple ring at every point it visits twice into simple sub-rings.
template <class P, class Less>
std::vector<std::vector<P>> split_ring(const std::vector<P>& ring, Less less) {
  std::vector<std::vector<P>> pieces;
  std::vector<P> stack;
  std::map<P, std::size_t, Less> position(less);
  for (const P& v : ring) {
    const auto it = position.find(v);
    if (it != position.end()) {
      const std::size_t k = it->second;
      pieces.emplace_back(stack.begin() + static_cast<std::ptrdiff_t>(k), stack.end());
      for (std::size_t i = k + 1; i < stack.size(); ++i) position.erase(stack[i]);
      stack.resize(k + 1);
      continue;
    }
    position.emplace(v, stack.size());
    stack.push_back(v);
  }
  if (stack.size() >= 3) pieces.push_back(stack);
  return pieces;
}

std::vector<Ring> split_at_pinches(const Ring& ring) {
  return split_ring(ring, [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
}

std::vector<PointRing> split_at_pinches(const PointRing& ring) {
  return split_ring(ring, Kernel::Less_xy_2());
}

Polygon ccw_polygon(const Ring& ring) {
  Polygon p;
  for (const Vec2& v : ring) p.push_back(to_point(v));
  if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  return p;
}

/// The region of a weakly simple ring: the symmetric difference of its simple sub-rings
/// (a point is inside iff an odd number of sub-rings enclose it — the parity rule).
PolygonSet region(const Ring& ring) {
  PolygonSet set;
  for (const Ring& piece : split_at_pinches(ring)) set.symmetric_difference(ccw_polygon(piece));
  return set;
}

/// Exact crossing-parity point location; true iff p is strictly inside the ring's region.
/// (p is known not to lie on any edge: it was checked against the input rings.)
bool strictly_inside(const Point& p, const PointRing& ring) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % n];
    const bool a_above = CGAL::compare_y(a, p) == CGAL::LARGER;
    const bool b_above = CGAL::compare_y(b, p) == CGAL::LARGER;
    if (a_above == b_above) continue;
    const auto o = CGAL::orientation(a, b, p);
    if (b_above ? o == CGAL::LEFT_TURN : o == CGAL::RIGHT_TURN) inside = !inside;
  }
  return inside;
}

PointRing points_of(const Polygon& p) { return PointRing(p.vertices_begin(), p.vertices_end()); }

/// Splices rings that share a vertex into one ring passing through it twice. Every ring has
/// the free space on its left, so at a shared point v the only consistent splice of
/// (… a v b …) and (… c v d …) is (… a v d … c v b …).
void splice_touching_rings(std::vector<PointRing>& rings) {
  for (;;) {
    std::map<Point, std::pair<std::size_t, std::size_t>, Kernel::Less_xy_2> first_use;
    bool spliced = false;
    for (std::size_t r = 0; r < rings.size() && !spliced; ++r) {
      for (std::size_t i = 0; i < rings[r].size() && !spliced; ++i) {
        const auto [it, fresh] = first_use.try_emplace(rings[r][i], r, i);
        if (fresh || it->second.first == r) continue;
        const auto [target, at] = it->second;
        PointRing merged(rings[target].begin(), rings[target].begin() + static_cast<std::ptrdiff_t>(at) + 1);
        const PointRing& other = rings[r];
        for (std::size_t k = 1; k <= other.size(); ++k) merged.push_back(other[(i + k) % other.size()]);
        merged.insert(merged.end(), rings[target].begin() + static_cast<std::ptrdiff_t>(at) + 1,
                      rings[target].end());
        rings[target] = std::move(merged);
        rings.erase(rings.begin() + static_cast<std::ptrdiff_t>(r));
        spliced = true;
      }
    }
    if (!spliced) return;
  }
}

Ring rounded(const PointRing& ring, bool* any_rounded) {
  Ring out;
  out.reserve(ring.size());
  for (const Point& p : ring) {
    const Vec2 v = to_vec2(p);
    if (!*any_rounded && to_point(v) != p) *any_rounded = true;
    out.push_back(v);
  }
  return out;
}

}  // namespace

int exact_area_sign(const Ring& ring) {
  std::vector<Kernel::FT> terms;
  terms.reserve(ring.size());
  const Vec2 o = ring.front();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    // (a − o) × (b − o) with exact arithmetic on the double inputs.
    const Kernel::FT ax = Kernel::FT(a.x) - o.x, ay = Kernel::FT(a.y) - o.y;
    const Kernel::FT bx = Kernel::FT(b.x) - o.x, by = Kernel::FT(b.y) - o.y;
    terms.push_back(ax * by - ay * bx);
  }
  // Pairwise summation keeps the lazy-exact expression tree shallow.
  while (terms.size() > 1) {
    std::vector<Kernel::FT> next;
    for (std::size_t i = 0; i + 1 < terms.size(); i += 2) next.push_back(terms[i] + terms[i + 1]);
    if (terms.size() % 2) next.push_back(terms.back());
    terms = std::move(next);
  }
  return static_cast<int>(CGAL::sign(terms.front()));
}

Containment obstacle_containment(const Ring& obstacle, const Ring& boundary) {
  const PolygonSet o = region(obstacle), b = region(boundary);
  PolygonSet outside = o;
  outside.difference(b);
  if (outside.is_empty()) return Containment::kInside;
  PolygonSet inside = o;
  inside.intersection(b);
  return inside.is_empty() ? Containment::kOutside : Containment::kPartlyOutside;
}

FreeSpace compute_free_space(const Ring& boundary, const std::vector<Ring>& obstacles,
                             const std::vector<Vec2>& points) {
  PolygonSet blocked;
  std::vector<Polygon> simple;
  for (const Ring& o : obstacles) {
    const std::vector<Ring> pieces = split_at_pinches(o);
    if (pieces.size() == 1) {
      simple.push_back(ccw_polygon(pieces.front()));
    } else {
      blocked.join(region(o));
    }
  }
  if (!simple.empty()) {
    PolygonSet joined;
    joined.join(simple.begin(), simple.end());
    blocked.join(joined);
  }
  PolygonSet free = region(boundary);
  free.difference(blocked);
  std::vector<PolygonWithHoles> pieces;
  free.polygons_with_holes(std::back_inserter(pieces));

  struct Exact {
    std::vector<PointRing> rings;  // [0] outer (CCW), then holes (CW)
    Kernel::FT area;
  };
  auto ring_area = [](const PointRing& r) { return CGAL::polygon_area_2(r.begin(), r.end(), Kernel()); };
  std::vector<Exact> exact;
  for (const PolygonWithHoles& pwh : pieces) {
    // An outer boundary that passes twice through a point may enclose several lobes that
    // meet only there (separate components of the interior) and clockwise loops (holes
    // touching the boundary). Lobes become components; every hole goes to the smallest
    // lobe that contains the midpoint of its first edge.
    std::vector<PointRing> holes;
    const std::size_t first = exact.size();
    for (PointRing& piece : split_at_pinches(points_of(pwh.outer_boundary()))) {
      const Kernel::FT a = ring_area(piece);
      if (a > 0) {
        exact.push_back({{std::move(piece)}, a});
      } else {
        holes.push_back(std::move(piece));
      }
    }
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) holes.push_back(points_of(*h));
    for (PointRing& hole : holes) {
      const Point mid = CGAL::midpoint(hole[0], hole[1]);
      std::size_t owner = first;
      bool found = false;
      for (std::size_t k = first; k < exact.size(); ++k) {
        if (strictly_inside(mid, exact[k].rings[0]) && (!found || exact[k].area < exact[owner].area)) {
          owner = k, found = true;
        }
      }
      exact[owner].area += ring_area(hole);  // holes are clockwise: negative area
      exact[owner].rings.push_back(std::move(hole));
    }
  }
  std::stable_sort(exact.begin(), exact.end(),
                   [](const Exact& a, const Exact& b) { return a.area > b.area; });

  FreeSpace result;
  result.point_component.assign(points.size(), -1);
  for (std::size_t k = 0; k < exact.size(); ++k) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point p = to_point(points[i]);
      const auto& rings = exact[k].rings;
      bool in = strictly_inside(p, rings[0]);
      for (std::size_t h = 1; in && h < rings.size(); ++h) in = !strictly_inside(p, rings[h]);
      if (in) result.point_component[i] = static_cast<int>(k);
    }
  }
  for (Exact& e : exact) {
    splice_touching_rings(e.rings);
    FreeComponent c;
    c.boundary = rounded(e.rings[0], &result.rounded);
    for (std::size_t h = 1; h < e.rings.size(); ++h) {
      c.obstacles.push_back(rounded(e.rings[h], &result.rounded));
    }
    c.area = CGAL::to_double(e.area);
    result.components.push_back(std::move(c));
  }
  return result;
}

}  // namespace dcv::detail
