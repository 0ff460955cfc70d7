/// \file
/// Exact point location in Q and exact cutting of segments at the walls (explored set).

#include "explored/explored_set_free_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "dcv/maps/kernel.h"

namespace dcv::explored {
namespace {

struct ExactEdge {
  Point a;
  Point b;
  double xmin, xmax, ymin, ymax;  // exact: the endpoints are input doubles
};

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return CGAL::do_intersect(Segment(to_point(a), to_point(b)), Segment(to_point(c), to_point(d)));
}

}  // namespace

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

struct ExactFreeSpace::Impl {
  std::vector<WallEdge> edges;
  std::vector<ExactEdge> exact;
  double origin_y = 0.0;
  double row_height = 1.0;
  std::vector<std::vector<int>> rows;  // edges whose y-range meets the (padded) row

  std::size_t row_of(double y) const {
    const double r = std::floor((y - origin_y) / row_height);
    if (!(r > 0.0)) return 0;
    return std::min(rows.size() - 1, static_cast<std::size_t>(r));
  }

  /// As side(Point) for a double point: Epick's predicates are exact on double input and
  /// much cheaper than lazy exact numbers.
  Side side(Vec2 q) const {
    const Epick::Point_2 p(q.x, q.y);
    bool inside = false;
    for (int index : rows[row_of(q.y)]) {
      const WallEdge& e = edges[static_cast<std::size_t>(index)];
      const ExactEdge& x = exact[static_cast<std::size_t>(index)];
      if (x.ymax < q.y || x.ymin > q.y || x.xmax < q.x) continue;
      const CGAL::Orientation o =
          CGAL::orientation(Epick::Point_2(e.a.x, e.a.y), Epick::Point_2(e.b.x, e.b.y), p);
      if (o == CGAL::COLLINEAR && q.x >= x.xmin && q.x <= x.xmax) return Side::kOnBoundary;
      const bool a_above = e.a.y > q.y, b_above = e.b.y > q.y;
      if (a_above == b_above) continue;
      const CGAL::Orientation upward = b_above ? o : CGAL::Orientation(-static_cast<int>(o));
      if (upward == CGAL::LEFT_TURN) inside = !inside;
    }
    return inside ? Side::kInside : Side::kOutside;
  }

  /// Crossing number on the ray from p towards +x (half-open in y), exact.
  Side side(const Point& p) const {
    const std::pair<double, double> px = CGAL::to_interval(p.x());
    const std::pair<double, double> py = CGAL::to_interval(p.y());
    bool inside = false;
    for (int index : rows[row_of(0.5 * (py.first + py.second))]) {
      const ExactEdge& e = exact[static_cast<std::size_t>(index)];
      if (e.ymax < py.first || e.ymin > py.second) continue;  // strictly above or below
      if (e.xmax < px.first) continue;                          // strictly left of p
      const CGAL::Orientation o = CGAL::orientation(e.a, e.b, p);
      if (o == CGAL::COLLINEAR && CGAL::compare(p.x(), e.xmin) != CGAL::SMALLER &&
          CGAL::compare(p.x(), e.xmax) != CGAL::LARGER &&
          CGAL::compare(p.y(), e.ymin) != CGAL::SMALLER &&
          CGAL::compare(p.y(), e.ymax) != CGAL::LARGER) {
        return Side::kOnBoundary;
      }
      // "endpoint above p": decided on p's interval when it can be, exactly otherwise.
      auto above = [&](const Point& v, double vy) {
        if (vy > py.second) return true;
        if (vy < py.first) return false;
        return CGAL::compare(v.y(), p.y()) == CGAL::LARGER;
      };
      const bool a_above = above(e.a, edges[static_cast<std::size_t>(index)].a.y);
      const bool b_above = above(e.b, edges[static_cast<std::size_t>(index)].b.y);
      if (a_above == b_above) continue;
      // The edge crosses the horizontal line through p; it crosses the ray iff p is on the
      // left of the edge directed upwards.
      const CGAL::Orientation upward = b_above ? o : CGAL::Orientation(-static_cast<int>(o));
      if (upward == CGAL::LEFT_TURN) inside = !inside;
    }
    return inside ? Side::kInside : Side::kOutside;
  }
};

ExactFreeSpace::ExactFreeSpace(const PolygonMap& map, double origin_y, double row_height)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i];
      const Vec2 b = ring[(i + 1) % ring.size()];
      m.edges.push_back({a, b});
      m.exact.push_back({to_point(a), to_point(b), std::min(a.x, b.x), std::max(a.x, b.x),
                         std::min(a.y, b.y), std::max(a.y, b.y)});
    }
  };
  add_ring(map.boundary);
  for (const Ring& obstacle : map.obstacles) add_ring(obstacle);

  double ymax = origin_y;
  for (const WallEdge& e : m.edges) ymax = std::max({ymax, e.a.y, e.b.y});
  m.origin_y = origin_y;
  m.row_height = row_height;
  const auto row_count =
      static_cast<std::size_t>(std::max(1.0, std::ceil((ymax - origin_y) / row_height) + 1.0));
  m.rows.assign(row_count, {});
  const double pad = 1e-6 * row_height;  // absorbs the rounding of row_of()
  for (std::size_t i = 0; i < m.exact.size(); ++i) {
    const ExactEdge& e = m.exact[i];
    const std::size_t first = m.row_of(e.ymin - pad);
    const std::size_t last = m.row_of(e.ymax + pad);
    for (std::size_t r = first; r <= last; ++r) m.rows[r].push_back(static_cast<int>(i));
  }
}

ExactFreeSpace::~ExactFreeSpace() = default;

const std::vector<WallEdge>& ExactFreeSpace::edges() const { return impl_->edges; }

Side ExactFreeSpace::side(Vec2 q) const { return impl_->side(q); }

void ExactFreeSpace::interior_pieces(Vec2 a, Vec2 b, const std::vector<int>& candidate_walls,
                                     std::vector<std::pair<Vec2, Vec2>>& out) const {
  if (a == b) return;
  const Impl& m = *impl_;
  const Point pa = to_point(a);
  const Point pb = to_point(b);
  const Segment s(pa, pb);
  const double sxmin = std::min(a.x, b.x), sxmax = std::max(a.x, b.x);
  const double symin = std::min(a.y, b.y), symax = std::max(a.y, b.y);

  std::vector<Point> cuts;
  for (int index : candidate_walls) {
    const ExactEdge& e = m.exact[static_cast<std::size_t>(index)];
    // Bounding boxes of double segments are exact: disjoint boxes cannot meet.
    if (e.xmax < sxmin || e.xmin > sxmax || e.ymax < symin || e.ymin > symax) continue;
    const Segment w(e.a, e.b);
    if (!CGAL::do_intersect(s, w)) continue;
    const auto hit = CGAL::intersection(s, w);
    if (!hit) continue;
    if (const Point* p = boost::get<Point>(&*hit)) {
      cuts.push_back(*p);
    } else if (const Segment* overlap = boost::get<Segment>(&*hit)) {
      cuts.push_back(overlap->source());
      cuts.push_back(overlap->target());
    }
  }
  std::sort(cuts.begin(), cuts.end(), [&](const Point& p, const Point& q) {
    return CGAL::compare_distance_to_point(pa, p, q) == CGAL::SMALLER;
  });
  std::vector<Point> stations;
  stations.reserve(cuts.size() + 2);
  stations.push_back(pa);
  for (const Point& c : cuts) {
    if (c != stations.back() && c != pb) stations.push_back(c);
  }
  stations.push_back(pb);

  if (stations.size() == 2) {
    // No wall meets the open segment: its side is that of an endpoint not on a wall.
    Side status = m.side(a);
    if (status == Side::kOnBoundary) status = m.side(b);
    if (status == Side::kOnBoundary) status = m.side(CGAL::midpoint(pa, pb));
    if (status == Side::kInside) out.emplace_back(a, b);
    return;
  }
  // A piece is reported only if its rounded endpoints still bound a segment whose midpoint
  // is in int(Q) (exact test): pieces shorter than the double resolution are dropped.
  auto representable = [&](Vec2 u, Vec2 v) { return !(u == v) && m.side(0.5 * (u + v)) == Side::kInside; };
  bool open = false;  // the last emitted piece ends at the current station
  for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
    const Point mid = CGAL::midpoint(stations[i], stations[i + 1]);
    if (m.side(mid) != Side::kInside) {
      open = false;
      continue;
    }
    const Vec2 end = to_vec2(stations[i + 1]);
    if (open) {
      out.back().second = end;  // a touch without crossing: keep one piece
    } else {
      const Vec2 start = to_vec2(stations[i]);
      if (!representable(start, end)) continue;
      out.emplace_back(start, end);
      open = true;
    }
  }
}

std::vector<WallEdge> merged_walls(const PolygonMap& map) {
  std::vector<WallEdge> out;
  auto add_ring = [&](const Ring& ring) {
    const std::size_t n = ring.size();
    if (n < 3) return;
    // A vertex is kept if its two edges are not collinear and equally directed.
    auto straight = [&](std::size_t i) {
      const Vec2 p = ring[(i + n - 1) % n], v = ring[i], q = ring[(i + 1) % n];
      return CGAL::orientation(to_point(p), to_point(v), to_point(q)) == CGAL::COLLINEAR &&
             dot(v - p, q - v) > 0.0;
    };
    std::size_t start = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!straight(i)) {
        start = i;
        break;
      }
    }
    if (start == n) return;  // degenerate ring (all collinear): not a valid map
    std::size_t i = start;
    do {
      std::size_t j = (i + 1) % n;
      while (straight(j)) j = (j + 1) % n;
      out.push_back({ring[i], ring[j]});
      i = j;
    } while (i != start);
  };
  add_ring(map.boundary);
  for (const Ring& obstacle : map.obstacles) add_ring(obstacle);
  return out;
}

double thinnest_feature(const PolygonMap& map) {
  std::vector<WallEdge> edges;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) edges.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add_ring(map.boundary);
  for (const Ring& obstacle : map.obstacles) add_ring(obstacle);
  std::sort(edges.begin(), edges.end(), [](const WallEdge& e, const WallEdge& f) {
    return std::min(e.a.x, e.b.x) < std::min(f.a.x, f.b.x);
  });
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const WallEdge& e = edges[i];
    const double exmax = std::max(e.a.x, e.b.x);
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const WallEdge& f = edges[j];
      if (std::min(f.a.x, f.b.x) > exmax + best) break;
      if (std::min(f.a.y, f.b.y) > std::max(e.a.y, e.b.y) + best ||
          std::min(e.a.y, e.b.y) > std::max(f.a.y, f.b.y) + best) {
        continue;
      }
      if (e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b) continue;  // adjacent
      double d = std::min({point_segment_distance(e.a, f.a, f.b), point_segment_distance(e.b, f.a, f.b),
                           point_segment_distance(f.a, e.a, e.b), point_segment_distance(f.b, e.a, e.b)});
      if (d > 0.0 && segments_cross(e.a, e.b, f.a, f.b)) d = 0.0;
      best = std::min(best, d);
    }
  }
  return best;
}

}  // namespace dcv::explored
