#include "ring_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "dcv/maps/input_error.h"
#include "dcv/maps/exact_orientation.h"

namespace dcv::detail {
namespace {

// Epick: every predicate is exact on double input (interval filter, exact fallback).
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using IPoint = Epick::Point_2;

IPoint ip(Vec2 v) { return IPoint(v.x, v.y); }


bool lex_less(Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

/// p on the closed segment [a, b] (exact).
bool on_segment(Vec2 p, Vec2 a, Vec2 b) {
  return exact_orientation(a, b, p) == CGAL::COLLINEAR &&
         CGAL::collinear_are_ordered_along_line(ip(a), ip(p), ip(b));
}

/// How the closed segments [p0,p1] and [q0,q1] meet (exact predicates only).
enum class Meet { kNone, kProperCrossing, kOverlap, kVertexOnEdge, kSharedVertex };

Meet classify(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const auto o1 = exact_orientation(p0, p1, q0), o2 = exact_orientation(p0, p1, q1);
  const auto o3 = exact_orientation(q0, q1, p0), o4 = exact_orientation(q0, q1, p1);
  if (o1 == CGAL::COLLINEAR && o2 == CGAL::COLLINEAR) {
    // Collinear: compare the intervals in lexicographic order (monotone along the line).
    const Vec2 pmin = lex_less(p0, p1) ? p0 : p1, pmax = lex_less(p0, p1) ? p1 : p0;
    const Vec2 qmin = lex_less(q0, q1) ? q0 : q1, qmax = lex_less(q0, q1) ? q1 : q0;
    const Vec2 lo = lex_less(pmin, qmin) ? qmin : pmin;
    const Vec2 hi = lex_less(pmax, qmax) ? pmax : qmax;
    if (lex_less(lo, hi)) return Meet::kOverlap;
    if (lo == hi) return Meet::kSharedVertex;  // touching end to end
    return Meet::kNone;
  }
  if ((o1 != CGAL::COLLINEAR && o1 == o2) || (o3 != CGAL::COLLINEAR && o3 == o4)) return Meet::kNone;
  if (o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR || o3 == CGAL::COLLINEAR ||
      o4 == CGAL::COLLINEAR) {
    const bool shared = p0 == q0 || p0 == q1 || p1 == q0 || p1 == q1;
    return shared ? Meet::kSharedVertex : Meet::kVertexOnEdge;
  }
  return Meet::kProperCrossing;
}

std::string vertex_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// Strict counter-clockwise betweenness of direction v→x in the turn from v→from to v→to.
bool ccw_strictly_between(Vec2 v, Vec2 x, Vec2 from, Vec2 to) {
  const Epick::Direction_2 dx(ip(x) - ip(v)), d1(ip(from) - ip(v)), d2(ip(to) - ip(v));
  return dx.counterclockwise_in_between(d1, d2);
}

/// A ring passing twice through the same point must not cross itself there: the second
/// visit's two edges lie on the same side of the first visit's two edges.
void check_pinches(const CheckedRing& ring, const std::string& label, bool* pinched) {
  const Ring& r = ring.vertices;
  const std::size_t n = r.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return lex_less(r[a], r[b]) || (r[a] == r[b] && a < b);
  });
  for (std::size_t s = 0; s < n;) {
    std::size_t e = s + 1;
    while (e < n && r[order[e]] == r[order[s]]) ++e;
    for (std::size_t u = s; u < e; ++u) {
      for (std::size_t w = u + 1; w < e; ++w) {
        *pinched = true;
        const std::size_t i = order[u], j = order[w];
        const Vec2 v = r[i];
        const Vec2 a = r[(i + n - 1) % n], b = r[(i + 1) % n];
        const Vec2 c = r[(j + n - 1) % n], d = r[(j + 1) % n];
        if (ccw_strictly_between(v, c, b, a) != ccw_strictly_between(v, d, b, a)) {
          throw InputError(label, ring.path,
                           "self-intersecting ring: it crosses itself at vertex " +
                               std::to_string(ring.original_index[i]) + " (same point as vertex " +
                               std::to_string(ring.original_index[j]) + ")");
        }
      }
    }
    s = e;
  }
}

}  // namespace

std::string format_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string format_point(Vec2 p) {
  std::string s = "(";
  s.append(format_number(p.x)).append(", ").append(format_number(p.y)).append(")");
  return s;
}

bool within_coordinate_range(Vec2 p) {
  return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate;
}

std::string edge_name(const CheckedRing& ring, std::size_t edge) {
  const std::size_t n = ring.vertices.size();
  return std::to_string(ring.original_index[edge]) + "\u2013" +
         std::to_string(ring.original_index[(edge + 1) % n]);
}

CheckedRing check_ring(const Ring& raw, const std::string& path, const std::string& label,
                       std::vector<std::string>* notes) {
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!std::isfinite(raw[i].x) || !std::isfinite(raw[i].y)) {
      throw InputError(label, vertex_path(path, i), "coordinate is not a finite number");
    }
    if (!within_coordinate_range(raw[i])) {
      throw InputError(label, vertex_path(path, i), format_point(raw[i]) + " " + kOutOfRange);
    }
  }
  CheckedRing ring;
  ring.path = path;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!ring.vertices.empty() && ring.vertices.back() == raw[i]) {
      if (notes) notes->push_back(vertex_path(path, i) + ": repeated vertex dropped");
      continue;
    }
    ring.vertices.push_back(raw[i]);
    ring.original_index.push_back(i);
  }
  // The closing edge: a last vertex equal to the first (an explicitly closed ring).
  while (ring.vertices.size() > 1 && ring.vertices.back() == ring.vertices.front()) {
    if (notes) {
      notes->push_back(vertex_path(path, ring.original_index.back()) +
                       ": repeated vertex dropped (same as " + vertex_path(path, 0) +
                       "; rings close implicitly)");
    }
    ring.vertices.pop_back();
    ring.original_index.pop_back();
  }
  std::set<std::pair<double, double>> distinct;
  for (const Vec2& v : ring.vertices) distinct.insert({v.x, v.y});
  if (distinct.size() < 3) {
    throw InputError(label, path,
                     "fewer than 3 distinct vertices (" + std::to_string(distinct.size()) +
                         "); a ring needs at least 3");
  }
  const Ring& r = ring.vertices;
  const bool all_collinear = std::all_of(r.begin(), r.end(), [&](Vec2 v) {
    return exact_orientation(r[0], r[1], v) == CGAL::COLLINEAR;
  });
  if (all_collinear) throw InputError(label, path, "zero area: all vertices are collinear");
  return ring;
}

ContactReport find_contacts(const std::vector<CheckedRing>& rings, const std::string& label) {
  struct EdgeId {
    std::size_t ring, edge;
  };
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, EdgeId>;
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const Ring& r = rings[k].vertices;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % r.size()];
      boxes.emplace_back(CGAL::Bbox_2(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x),
                                      std::max(a.y, b.y)),
                         EdgeId{k, i});
    }
  }
  struct Hit {
    std::size_t ra, ea, rb, eb;
    Meet meet;
  };
  std::vector<Hit> hits;
  auto on_pair = [&](const Box& x, const Box& y) {
    EdgeId s = x.info(), t = y.info();
    if (std::tie(s.ring, s.edge) > std::tie(t.ring, t.edge)) std::swap(s, t);
    const Ring& rs = rings[s.ring].vertices;
    const Ring& rt = rings[t.ring].vertices;
    const Vec2 p0 = rs[s.edge], p1 = rs[(s.edge + 1) % rs.size()];
    const Vec2 q0 = rt[t.edge], q1 = rt[(t.edge + 1) % rt.size()];
    if (s.ring == t.ring) {
      const std::size_t n = rs.size();
      const bool next = (s.edge + 1) % n == t.edge, prev = (t.edge + 1) % n == s.edge;
      if (next || prev) {
        // Adjacent edges share one vertex; they may only meet elsewhere by folding back.
        const Vec2 shared = next ? p1 : p0, other_s = next ? p0 : p1, other_t = next ? q1 : q0;
        const bool fold = exact_orientation(other_s, shared, other_t) == CGAL::COLLINEAR &&
                          CGAL::angle(ip(other_s), ip(shared), ip(other_t)) == CGAL::ACUTE;
        if (fold) hits.push_back({s.ring, s.edge, t.ring, t.edge, Meet::kOverlap});
        return;
      }
    }
    const Meet m = classify(p0, p1, q0, q1);
    if (m != Meet::kNone) hits.push_back({s.ring, s.edge, t.ring, t.edge, m});
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), on_pair);
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) {
    return std::tie(x.ra, x.rb, x.ea, x.eb) < std::tie(y.ra, y.rb, y.ea, y.eb);
  });

  ContactReport report;
  report.pinched.assign(rings.size(), false);
  // Self-contacts first, in ring order: everything but a shared vertex is an error.
  for (const Hit& h : hits) {
    if (h.ra != h.rb || h.meet == Meet::kSharedVertex) continue;
    const CheckedRing& r = rings[h.ra];
    const std::string ea = "edge " + edge_name(r, h.ea), eb = "edge " + edge_name(r, h.eb);
    switch (h.meet) {
      case Meet::kProperCrossing:
        throw InputError(label, r.path, "self-intersecting ring: " + ea + " crosses " + eb);
      case Meet::kOverlap:
        throw InputError(label, r.path, "self-intersecting ring: " + ea + " overlaps " + eb);
      default: {
        // Name the vertex that lies inside the other edge.
        const Ring& v = r.vertices;
        const std::size_t n = v.size();
        std::size_t vertex = h.ea, edge = h.eb;
        for (std::size_t cand : {h.ea, (h.ea + 1) % n}) {
          if (on_segment(v[cand], v[h.eb], v[(h.eb + 1) % n])) vertex = cand, edge = h.eb;
        }
        for (std::size_t cand : {h.eb, (h.eb + 1) % n}) {
          if (on_segment(v[cand], v[h.ea], v[(h.ea + 1) % n])) vertex = cand, edge = h.ea;
        }
        throw InputError(label, r.path,
                         "self-intersecting ring: vertex " + std::to_string(r.original_index[vertex]) +
                             " touches edge " + edge_name(r, edge));
      }
    }
  }
  for (std::size_t k = 0; k < rings.size(); ++k) {
    bool pinched = false;
    check_pinches(rings[k], label, &pinched);
    report.pinched[k] = pinched;
  }
  for (const Hit& h : hits) {
    if (h.ra == h.rb) continue;
    if (report.contacts.empty() || report.contacts.back().a != h.ra ||
        report.contacts.back().b != h.rb) {
      RingContact c;
      c.a = h.ra, c.b = h.rb, c.edge_a = h.ea, c.edge_b = h.eb;
      c.kind = h.meet == Meet::kProperCrossing ? ContactKind::kProperCrossing
               : h.meet == Meet::kOverlap      ? ContactKind::kOverlap
               : h.meet == Meet::kVertexOnEdge ? ContactKind::kVertexOnEdge
                                               : ContactKind::kSharedVertex;
      report.contacts.push_back(c);
    }
    RingContact& c = report.contacts.back();
    if (h.meet == Meet::kProperCrossing && !c.any_crossing) {
      c.any_crossing = true, c.cross_a = h.ea, c.cross_b = h.eb;
    }
  }
  return report;
}

std::size_t edge_containing(Vec2 p, const Ring& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (on_segment(p, ring[i], ring[(i + 1) % n])) return i;
  }
  return n;
}

void drop_collinear_vertices(std::vector<Ring>& all) {
  std::map<std::pair<double, double>, int> uses;
  for (const Ring& r : all)
    for (const Vec2& v : r) ++uses[{v.x, v.y}];
  for (Ring& r : all) {
    bool changed = true;
    while (changed && r.size() > 3) {
      changed = false;
      for (std::size_t i = 0; i < r.size() && r.size() > 3; ++i) {
        const std::size_t n = r.size();
        const Vec2 a = r[(i + n - 1) % n], v = r[i], b = r[(i + 1) % n];
        if (uses[{v.x, v.y}] == 1 && exact_orientation(a, v, b) == CGAL::COLLINEAR &&
            CGAL::collinear_are_strictly_ordered_along_line(ip(a), ip(v), ip(b))) {
          r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
        }
      }
    }
  }
}

void rotate_to_canonical_start(Ring& ring) {
  const std::size_t n = ring.size();
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (lex_less(ring[i], ring[best]) ||
        (ring[i] == ring[best] && lex_less(ring[(i + 1) % n], ring[(best + 1) % n]))) {
      best = i;
    }
  }
  std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(best), ring.end());
}

}  // namespace dcv::detail
