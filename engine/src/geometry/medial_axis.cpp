/// The component profile of Q_δ (Def. 2.7, Cor. 2.2) from the Voronoi diagram of ∂Q, built
/// with CGAL's segment Delaunay graph (exact predicates on the input doubles).

#include "geometry/medial_axis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>

#include "dcv/maps/point_location.h"

namespace dcv::detail {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
// Ring edges meet only at shared endpoints, so the traits "without intersections" apply: their
// exact fallback (Simple_cartesian<Gmpq>, ring operations only) keeps every predicate exact at
// a few ms per library map. Constructing Voronoi vertices as CORE::Expr instead took 2–14 s on
// four_rooms_15x10 and passage_1.2 (sorting levels compares nested square roots), so the
// vertices are built in double and only the predicates are exact (docs/map-geometry.md).
using Traits =
    CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<Epick,
                                                                        CGAL::Field_with_sqrt_tag>;
using Sdg = CGAL::Segment_Delaunay_graph_2<Traits>;
using Site = Sdg::Site_2;
using EPoint = Epick::Point_2;

Vec2 vec(const EPoint& p) { return {p.x(), p.y()}; }

double distance_to_line(Vec2 a, Vec2 b, Vec2 q) {
  return std::abs(cross(b - a, q - a)) / distance(a, b);
}

/// Directed ring edges, so that a segment site knows which side is free space (its left).
class DirectedEdges {
 public:
  void add(Vec2 a, Vec2 b) { edges_.insert({a.x, a.y, b.x, b.y}); }
  bool is_forward(const EPoint& a, const EPoint& b) const {
    return edges_.count({a.x(), a.y(), b.x(), b.y()}) > 0;
  }

 private:
  std::set<std::array<double, 4>> edges_;
};

bool is_endpoint_of(const Site& point, const Site& segment) {
  const EPoint& p = point.point();
  return p == segment.segment().source() || p == segment.segment().target();
}

/// True when every site of face f is one point p or a segment ending at p: the Voronoi
/// vertex is then p itself (clearance 0), decided combinatorially.
bool is_boundary_vertex(const Sdg::Face_handle& f) {
  std::vector<EPoint> candidates;
  for (int k = 0; k < 3; ++k) {
    const Site& s = f->vertex(k)->site();
    if (s.is_point()) {
      candidates.push_back(s.point());
    } else {
      candidates.push_back(s.segment().source());
      candidates.push_back(s.segment().target());
    }
  }
  for (const EPoint& p : candidates) {
    bool all_touch = true;
    for (int k = 0; k < 3 && all_touch; ++k) {
      const Site& s = f->vertex(k)->site();
      all_touch = s.is_point() ? s.point() == p
                               : (s.segment().source() == p || s.segment().target() == p);
    }
    if (all_touch) return true;
  }
  return false;
}

struct Node {
  Vec2 position;
  double clearance = 0.0;  ///< dist(vertex, ∂Q)
};

/// The Voronoi vertex of face f if it lies inside Q. Its empty disk touches a site: if that
/// site is a segment, the disk lies on the free side (left of the directed ring edge) iff the
/// vertex is in Q (exact orientation predicate on the constructed point, right whenever the
/// clearance exceeds the construction error); otherwise the exact point-in-Q test decides.
std::optional<Node> inner_node(const Sdg& sdg, const Sdg::Face_handle& f,
                               const DirectedEdges& directed, const PolygonMap& map) {
  if (is_boundary_vertex(f)) return std::nullopt;
  const EPoint v = sdg.primal(f);
  std::optional<double> clearance;
  std::optional<bool> inside;
  for (int k = 0; k < 3; ++k) {
    const Site& s = f->vertex(k)->site();
    if (s.is_point()) {
      if (!clearance) clearance = distance(vec(s.point()), vec(v));
    } else if (!inside) {
      EPoint a = s.segment().source(), b = s.segment().target();
      if (!directed.is_forward(a, b)) std::swap(a, b);
      inside = CGAL::orientation(a, b, v) == CGAL::LEFT_TURN;
      if (!clearance) clearance = distance_to_line(vec(a), vec(b), vec(v));
    }
  }
  if (!inside) inside = locate(vec(v), map) == Side::kInside;
  if (!*inside || !(*clearance > 0.0)) return std::nullopt;
  return Node{vec(v), *clearance};
}

/// Minimum clearance along the Voronoi edge between sites a and b with endpoints u and v.
/// Along the bisector the clearance is the distance to a:
///  - point–point: distance to a point along a line, minimal at the midpoint of a and b;
///  - point–segment: a parabola with focus a, minimal at its apex above the foot of a
///    (if a is an endpoint of b the bisector is b's normal ray at a: monotone);
///  - segment–segment: |affine| along a line, minimal at an endpoint.
/// The interior minimum counts only if it lies strictly between the endpoints.
double edge_min_clearance(const Site& a, const Site& b, const Node& u, const Node& v) {
  const double at_ends = std::min(u.clearance, v.clearance);
  if (a.is_point() && b.is_point()) {
    const Vec2 pa = vec(a.point()), pb = vec(b.point());
    const Vec2 mid = 0.5 * (pa + pb);
    const Vec2 along{-(pb.y - pa.y), pb.x - pa.x};
    const double tu = dot(u.position - mid, along), tv = dot(v.position - mid, along);
    if ((tu < 0.0 && tv > 0.0) || (tu > 0.0 && tv < 0.0)) {
      return std::min(at_ends, 0.5 * distance(pa, pb));
    }
    return at_ends;
  }
  if (a.is_point() != b.is_point()) {
    const Site& point = a.is_point() ? a : b;
    const Site& segment = a.is_point() ? b : a;
    if (is_endpoint_of(point, segment)) return at_ends;
    const Vec2 s = vec(segment.segment().source()), e = vec(segment.segment().target());
    const Vec2 focus = vec(point.point());
    const Vec2 dir = e - s;
    const double apex = dot(focus - s, dir);
    const double tu = dot(u.position - s, dir), tv = dot(v.position - s, dir);
    if (std::min(tu, tv) < apex && apex < std::max(tu, tv)) {
      return std::min(at_ends, 0.5 * distance_to_line(s, e, focus));
    }
  }
  return at_ends;
}

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[a] = b;
    return true;
  }

 private:
  std::vector<std::size_t> parent_;
};

struct GraphEdge {
  std::size_t u = 0, v = 0;
  Site a, b;            ///< the two sites the edge bisects
  bool level = false;   ///< exactly constant clearance (zero length, or parallel walls)
  double min_clearance = 0.0;
};

/// A vertex or an edge entering {clearance ≥ δ} as δ falls below `level`.
struct Entry {
  double level = 0.0;
  bool is_vertex = true;
  std::size_t a = 0, b = 0;  ///< vertex index, or the edge's endpoints
};

}  // namespace

ComponentProfile component_profile(const PolygonMap& map) {
  std::vector<EPoint> points;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  DirectedEdges directed;
  auto add_ring = [&](const Ring& ring) {
    const std::size_t first = points.size(), n = ring.size();
    for (const Vec2& p : ring) points.emplace_back(p.x, p.y);
    for (std::size_t i = 0; i < n; ++i) {
      segments.emplace_back(first + i, first + (i + 1) % n);
      directed.add(ring[i], ring[(i + 1) % n]);
    }
  };
  add_ring(map.boundary);
  for (const Ring& o : map.obstacles) add_ring(o);

  Sdg sdg;
  sdg.insert_segments(points, segments.begin(), segments.end());

  std::vector<Node> nodes;
  std::unordered_map<const void*, std::size_t> node_of_face;
  for (auto f = sdg.finite_faces_begin(); f != sdg.finite_faces_end(); ++f) {
    if (std::optional<Node> node = inner_node(sdg, f, directed, map)) {
      node_of_face.emplace(&*f, nodes.size());
      nodes.push_back(*node);
    }
  }

  std::vector<GraphEdge> edges;
  for (auto e = sdg.finite_edges_begin(); e != sdg.finite_edges_end(); ++e) {
    const Sdg::Face_handle f = e->first;
    const int i = e->second;
    const auto fu = node_of_face.find(&*f);
    const auto gv = node_of_face.find(&*f->neighbor(i));
    if (fu == node_of_face.end() || gv == node_of_face.end()) continue;  // infinite or not in Q
    GraphEdge edge{fu->second, gv->second, f->vertex(Sdg::ccw(i))->site(),
                   f->vertex(Sdg::cw(i))->site()};
    // Exact: a zero-length Voronoi edge (co-circular sites), or the mid-line of two parallel
    // walls, along which the clearance is constant.
    const Sdg::Face_handle g = f->neighbor(i);
    const bool zero_length = sdg.geom_traits().is_degenerate_edge_2_object()(
        edge.a, edge.b, f->vertex(i)->site(), g->vertex(g->index(f))->site());
    edge.level = zero_length ||
                 (edge.a.is_segment() && edge.b.is_segment() &&
                  CGAL::parallel(edge.a.segment(), edge.b.segment()));
    edges.push_back(edge);
  }

  // Give every class of vertices joined by constant-clearance edges one common level, so
  // that rounding cannot order what is exactly equal.
  UnionFind level_class(nodes.size());
  for (const GraphEdge& e : edges) {
    if (e.level) level_class.unite(e.u, e.v);
  }
  std::vector<double> class_level(nodes.size(), 0.0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    double& c = class_level[level_class.find(i)];
    c = std::max(c, nodes[i].clearance);
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i].clearance = class_level[level_class.find(i)];
  }

  std::vector<Entry> entries;
  entries.reserve(nodes.size() + edges.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) entries.push_back({nodes[i].clearance, true, i, i});
  for (GraphEdge& e : edges) {
    e.min_clearance = e.level ? nodes[e.u].clearance
                              : edge_min_clearance(e.a, e.b, nodes[e.u], nodes[e.v]);
    entries.push_back({e.min_clearance, false, e.u, e.v});
  }
  // Decreasing level; at equal level vertices enter before the edges joining them.
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    if (x.level != y.level) return x.level > y.level;
    return x.is_vertex && !y.is_vertex;
  });

  // Union–find as δ decreases: after all entries of one level, `components` holds on the
  // interval from the next lower level up to this one.
  UnionFind sets(nodes.size());
  ComponentProfile profile;
  int components = 0;
  for (std::size_t k = 0; k < entries.size();) {
    const double level = entries[k].level;
    if (!(level > 0.0)) break;
    for (; k < entries.size() && entries[k].level == level; ++k) {
      const Entry& e = entries[k];
      if (e.is_vertex) {
        ++components;
      } else if (sets.unite(e.a, e.b)) {
        --components;
      }
    }
    profile.level.push_back(level);
    profile.count.push_back(components);
  }
  return profile;
}

int components_at(const ComponentProfile& profile, double delta) {
  // The last level ≥ delta: delta lies in (level[j+1], level[j]].
  int count = 0;
  for (std::size_t j = 0; j < profile.level.size() && profile.level[j] >= delta; ++j) {
    count = profile.count[j];
  }
  return count;
}

}  // namespace dcv::detail
