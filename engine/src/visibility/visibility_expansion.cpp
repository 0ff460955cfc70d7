/// \file
/// Triangular expansion (Bungiu, Hemmer, Hershberger, Huang, Kröller, 2014) on a constrained
/// triangulation of Q, exact in its decisions, range-limited (visibility_expansion.h).

#include "visibility/visibility_expansion.h"

#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

namespace dcv::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using FbInfo = CGAL::Triangulation_face_base_with_info_2<char, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, FbInfo>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Constraints that cross would need a constructed intersection point: the tag makes the
// triangulation throw instead (a valid map's segments meet only at shared vertices).
using CT = CGAL::Constrained_triangulation_2<
    K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Face = CT::Face_handle;
using Vertex = CT::Vertex_handle;

// Triangle labels (face info); kVisiting: in the component being labelled, side not yet known.
constexpr char kUnknown = 0, kFree = 1, kBlocked = 2, kVisiting = 3;

Vec2 vec(const Point& p) { return {p.x(), p.y()}; }

/// Exact sign of the turn q → a → b (> 0: b is counter-clockwise of a as seen from q).
int turn(const Point& q, const Point& a, const Point& b) {
  return static_cast<int>(CGAL::orientation(q, a, b));
}

/// Where the ray from q through the map vertex d meets the segment [a, b] that it crosses
/// (the caller's cone guarantees it). Exact when the ray passes through a or b (decided
/// exactly); else the point is constructed in double from the nearer end.
Vec2 ray_hit(const Point& q, const Point& d, const Point& a, const Point& b) {
  if (d == a || turn(q, d, a) == 0) return vec(a);
  if (d == b || turn(q, d, b) == 0) return vec(b);
  const Vec2 qv = vec(q), dir = vec(d) - qv, av = vec(a), bv = vec(b);
  const Vec2 ab = bv - av;
  const double t = std::clamp(-cross(dir, av - qv) / cross(dir, ab), 0.0, 1.0);
  return t <= 0.5 ? av + t * ab : bv + (1.0 - t) * (av - bv);
}

}  // namespace

struct TriangularExpansion::Impl {
  CT ct;
};

TriangularExpansion::TriangularExpansion(const std::vector<BoundarySegment>& segments)
    : impl_(std::make_unique<Impl>()) {
  CT& ct = impl_->ct;
  // Directed ring edges (free space on the left), by their triangulation vertices.
  std::set<std::pair<Vertex, Vertex>> directed;
  try {
    for (const BoundarySegment& s : segments) {
      const Vertex a = ct.insert(Point(s.a.x, s.a.y));
      const Vertex b = ct.insert(Point(s.b.x, s.b.y));
      if (a == b) continue;
      ct.insert_constraint(a, b);
      directed.insert({a, b});
    }
  } catch (const CGAL::Failure_exception&) {
    throw std::runtime_error("TriangularExpansion: the map's segments cross");
  } catch (const std::exception&) {
    throw std::runtime_error("TriangularExpansion: the map's segments cannot be triangulated");
  }
  // Triangles connected through unconstrained edges lie on one side of ∂Q: label each such
  // component from a constrained edge of it that is a ring edge (a triangle is on the left
  // of its edge vertex(ccw(i)) → vertex(cw(i))). An edge traversed both ways (a slit) has
  // free space on both sides.
  for (auto f = ct.all_faces_begin(); f != ct.all_faces_end(); ++f) f->info() = kUnknown;
  for (auto start = ct.all_faces_begin(); start != ct.all_faces_end(); ++start) {
    if (start->info() != kUnknown) continue;
    std::vector<Face> component{start}, stack{start};
    start->info() = kVisiting;
    char side = kUnknown;
    while (!stack.empty()) {
      const Face f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        if (!f->is_constrained(i)) {
          const Face g = f->neighbor(i);
          if (g->info() == kUnknown) {
            g->info() = kVisiting;
            component.push_back(g);
            stack.push_back(g);
          }
          continue;
        }
        if (ct.is_infinite(f)) continue;
        const Vertex a = f->vertex(CT::ccw(i)), b = f->vertex(CT::cw(i));
        const bool left = directed.count({a, b}) != 0, right = directed.count({b, a}) != 0;
        if (!left && !right) continue;  // a piece of a split constraint: no evidence
        const char here = left ? kFree : kBlocked;
        if (side != kUnknown && side != here) {
          throw std::runtime_error("TriangularExpansion: a triangle is on both sides of the map");
        }
        side = here;
      }
    }
    bool infinite = false;
    for (const Face f : component) infinite = infinite || ct.is_infinite(f);
    if (infinite) {
      if (side == kFree) throw std::runtime_error("TriangularExpansion: free space is unbounded");
      side = kBlocked;
    }
    if (side == kUnknown) throw std::runtime_error("TriangularExpansion: a triangle's side is undecided");
    for (const Face f : component) f->info() = side;
  }
}

TriangularExpansion::~TriangularExpansion() = default;
TriangularExpansion::TriangularExpansion(TriangularExpansion&&) noexcept = default;
TriangularExpansion& TriangularExpansion::operator=(TriangularExpansion&&) noexcept = default;

LimitedVisibility TriangularExpansion::star_polygon(Vec2 qv, double range) const {
  const CT& ct = impl_->ct;
  const Point q(qv.x, qv.y);
  // Prune only edges clearly beyond the range: the polygon's parts there are cut off by the
  // disk, whatever the rounding of this test.
  const double prune = range * (1.0 + 5e-7);

  // Edge i of triangle f seen from q (on f's side of it) through the open cone from the ray
  // q→right counter-clockwise to the ray q→left (both through map vertices, < π wide). The
  // edge runs from vertex(ccw(i)) to vertex(cw(i)) counter-clockwise around q: f lies on
  // its left, and so does q.
  struct Task {
    Face f;
    int i;
    Point right, left;
  };
  struct Piece {
    Vec2 from, to;
  };
  std::vector<Piece> pieces;
  std::vector<Task> stack;

  CT::Locate_type lt;
  int li = 0;
  const Face start = ct.locate(q, lt, li);
  if (!(lt == CT::FACE || (lt == CT::EDGE && !start->is_constrained(li)))) {
    throw std::logic_error("TriangularExpansion: the query point is not inside Q");
  }
  // The start triangle's edges counter-clockwise around q; q on an (unconstrained) edge
  // sees the two other edges of each triangle beside it, this one's then the other's.
  std::vector<Task> starts;
  const auto add_edges = [&](Face f, int first, int count) {
    if (ct.is_infinite(f) || f->info() != kFree) {
      throw std::logic_error("TriangularExpansion: the query point is not in free space");
    }
    for (int k = 0, i = first; k < count; ++k, i = CT::ccw(i)) {
      starts.push_back({f, i, f->vertex(CT::ccw(i))->point(), f->vertex(CT::cw(i))->point()});
    }
  };
  if (lt == CT::FACE) {
    add_edges(start, 0, 3);
  } else {
    const Face other = start->neighbor(li);
    add_edges(start, CT::ccw(li), 2);
    add_edges(other, CT::ccw(other->index(start)), 2);
  }
  for (auto s = starts.rbegin(); s != starts.rend(); ++s) stack.push_back(*s);

  while (!stack.empty()) {
    const Task t = stack.back();
    stack.pop_back();
    const Point& a = t.f->vertex(CT::ccw(t.i))->point();
    const Point& b = t.f->vertex(CT::cw(t.i))->point();
    if (turn(q, a, b) <= 0) continue;  // q on the edge's line: seen edge-on
    const Point& r = turn(q, t.right, a) > 0 ? a : t.right;
    const Point& l = turn(q, b, t.left) > 0 ? b : t.left;
    if (turn(q, r, l) <= 0) continue;  // empty, or zero-width: regularised away
    if (t.f->is_constrained(t.i) || point_segment_distance(qv, vec(a), vec(b)) > prune) {
      pieces.push_back({ray_hit(q, r, a, b), ray_hit(q, l, a, b)});
      continue;
    }
    // The triangle g behind the edge, entered through its edge j: its far edges are edge
    // ccw(j) (from vertex(cw(j)) to the apex, on the right) and edge cw(j) (from the apex to
    // vertex(ccw(j))). The right one is expanded completely first, so it goes on top.
    const Face g = t.f->neighbor(t.i);
    const int j = g->index(t.f);
    stack.push_back({g, CT::cw(j), r, l});
    stack.push_back({g, CT::ccw(j), r, l});
  }

  // The pieces in counter-clockwise order; consecutive pieces meet on a ray from q, where
  // an end that is not the next start makes an occlusion edge.
  LimitedVisibility out;
  for (const Piece& p : pieces) {
    if (out.ring.empty() || out.ring.back() != p.from) {
      out.ring.push_back(p.from);
      out.kinds.push_back(EdgeKind::kWall);
    } else {
      out.kinds.back() = EdgeKind::kWall;
    }
    if (p.to != p.from) {
      out.ring.push_back(p.to);
      out.kinds.push_back(EdgeKind::kOcclusion);
    }
  }
  if (out.ring.size() > 1 && out.ring.back() == out.ring.front()) {
    out.ring.pop_back();
    out.kinds.pop_back();
  }
  if (out.ring.size() < 3) {
    throw std::logic_error("TriangularExpansion: the visibility polygon has fewer than 3 vertices");
  }
  return out;
}

}  // namespace dcv::detail
