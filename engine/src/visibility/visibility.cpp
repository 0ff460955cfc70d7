// Visibility polygon (Def. 2.9) by CGAL's triangular expansion on the map's arrangement
// (Epeck: the inexact kernel throws on axis-aligned walls, see ARCHITECTURE.md), and the
// r-limited visibility set (Def. 2.11) by cutting its edges with the sensing circle.

#include "dcv/engine/visibility/visibility.h"

#include <CGAL/Arr_landmarks_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include <cmath>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "dcv/maps/kernel.h"
#include "visibility/map_segments.h"
#include "visibility/visibility_expansion.h"

namespace dcv {
namespace {

using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using TevVisibility = CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;
using PointLocation = CGAL::Arr_landmarks_point_location<Arrangement>;

std::string describe(Vec2 q, Side side) {
  std::ostringstream s;
  s.precision(17);
  s << "visibility query point (" << q.x << ", " << q.y << ") is "
    << (side == Side::kOnBoundary ? "on a wall or vertex of the map"
                                  : "outside the free space of the map")
    << "; visibility is defined only for points in the interior of Q";
  return s.str();
}

}  // namespace

struct VisibilityIndex::Impl {
  explicit Impl(const PolygonMap& map) : segments(map) {
    std::vector<Traits::X_monotone_curve_2> curves;
    curves.reserve(segments.segments().size());
    for (const auto& s : segments.segments()) curves.emplace_back(to_point(s.a), to_point(s.b));
    CGAL::insert(arrangement, curves.begin(), curves.end());
    label_free_faces();
    locator.attach(arrangement);
    tev.attach(arrangement);
    try {
      expansion.emplace(segments.segments());
    } catch (const std::runtime_error&) {
      // Segments that cross, or a triangle whose side is undecided: limited_visibility
      // then uses the exact CGAL polygon, as visibility_polygon does.
    }
  }

  /// A bounded face is free space iff a halfedge of its outer boundary (the face lies to
  /// its left) runs in the direction of the ring edge that contains it: PolygonMap keeps
  /// free space on the left of every directed ring edge. Decided with exact predicates.
  void label_free_faces() {
    for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f) {
      if (f->is_unbounded() || !f->has_outer_ccb()) continue;
      const auto h = f->outer_ccb();
      const Point& s = h->source()->point();
      const Point& t = h->target()->point();
      for (const auto& seg : segments.segments()) {
        const Point a = to_point(seg.a), b = to_point(seg.b);
        if (!CGAL::collinear(a, b, s) || !CGAL::collinear(a, b, t)) continue;
        if (!CGAL::collinear_are_ordered_along_line(a, s, b) ||
            !CGAL::collinear_are_ordered_along_line(a, t, b))
          continue;
        if ((b - a) * (t - s) > 0) free_faces.insert(&*f);
        break;
      }
    }
  }

  /// The free face containing q (exact), or throws.
  Arrangement::Face_const_handle free_face_of(Vec2 q) const {
    const auto where = locator.locate(to_point(q));
    if (const auto* f = boost::get<Arrangement::Face_const_handle>(&where)) {
      if (free_faces.count(&**f) != 0) return *f;
      throw VisibilityQueryError(q, Side::kOutside, describe(q, Side::kOutside));
    }
    throw VisibilityQueryError(q, Side::kOnBoundary, describe(q, Side::kOnBoundary));
  }

  Side locate(Vec2 q) const {
    const auto where = locator.locate(to_point(q));
    if (const auto* f = boost::get<Arrangement::Face_const_handle>(&where))
      return free_faces.count(&**f) != 0 ? Side::kInside : Side::kOutside;
    return Side::kOnBoundary;
  }

  /// The exact regularised visibility polygon of q, CCW.
  std::vector<Point> exact_visibility(Vec2 q) const {
    const auto face = free_face_of(q);
    Arrangement out;
    {
      // CGAL's query mutates internal buffers (`needles`) despite being const.
      const std::lock_guard<std::mutex> lock(tev_mutex);
      tev.compute_visibility(to_point(q), face, out);
    }
    std::vector<Point> ring;
    for (auto f = out.faces_begin(); f != out.faces_end(); ++f) {
      if (f->is_unbounded() || !f->has_outer_ccb()) continue;
      auto h = f->outer_ccb();
      const auto first = h;
      do {
        ring.push_back(h->source()->point());
      } while (++h != first);
      break;  // regularised output of a point in a face interior: exactly one bounded face
    }
    return ring;
  }

  /// Provenance of the edge (u, v) of the visibility polygon of q (rounded vertices).
  /// Every edge of the regularised polygon is a wall piece or an occlusion ray (collinear
  /// with q). An edge that is not collinear with q up to rounding (relative 1e-9) is a wall
  /// piece for certain; a collinear one is an occlusion ray unless it runs along a boundary
  /// segment within the same tolerance (a wall seen exactly edge-on). Decided in double on
  /// purpose: an exact test on constructed vertices costs an exact evaluation per edge
  /// (~20 µs each); the kind is provenance, the frontier itself is decided against ∂Q.
  EdgeKind edge_kind(Vec2 q, Vec2 u, Vec2 v) const {
    constexpr double kTol = 1e-9;
    const Vec2 du = u - q, dv = v - q;
    if (std::abs(cross(du, dv)) > kTol * norm(du) * norm(dv)) return EdgeKind::kWall;
    const Vec2 mid = 0.5 * (u + v);
    const double len = distance(u, v);
    std::vector<std::size_t> near;
    segments.query_box(mid, mid, near);
    for (std::size_t i : near) {
      const auto& s = segments.segments()[i];
      const Vec2 d = s.b - s.a;
      const double ld = norm(d);
      if (std::abs(cross(d, u - s.a)) <= kTol * ld * (ld + len) &&
          std::abs(cross(d, v - s.a)) <= kTol * ld * (ld + len))
        return EdgeKind::kWall;
    }
    return EdgeKind::kOcclusion;
  }

  detail::MapSegments segments;
  Arrangement arrangement;
  std::set<const Arrangement::Face*> free_faces;
  PointLocation locator;
  mutable std::mutex tev_mutex;
  mutable TevVisibility tev;
  std::optional<detail::TriangularExpansion> expansion;  ///< for limited_visibility
};

VisibilityIndex::VisibilityIndex(const PolygonMap& map) : impl_(std::make_unique<Impl>(map)) {}
VisibilityIndex::~VisibilityIndex() = default;
VisibilityIndex::VisibilityIndex(VisibilityIndex&&) noexcept = default;
VisibilityIndex& VisibilityIndex::operator=(VisibilityIndex&&) noexcept = default;

Side VisibilityIndex::locate(Vec2 q) const { return impl_->locate(q); }

std::size_t VisibilityIndex::segment_count() const { return impl_->segments.segments().size(); }

Ring VisibilityIndex::visibility_polygon(Vec2 q) const {
  const std::vector<Point> exact = impl_->exact_visibility(q);
  Ring ring;
  ring.reserve(exact.size());
  for (const Point& p : exact) ring.push_back(to_vec2(p));
  return ring;
}

Side VisibilityIndex::visibility_side(Vec2 q, Vec2 x) const {
  const std::vector<Point> exact = impl_->exact_visibility(q);
  switch (CGAL::bounded_side_2(exact.begin(), exact.end(), to_point(x), Kernel())) {
    case CGAL::ON_BOUNDED_SIDE:
      return Side::kInside;
    case CGAL::ON_BOUNDARY:
      return Side::kOnBoundary;
    case CGAL::ON_UNBOUNDED_SIDE:
      break;
  }
  return Side::kOutside;
}

LimitedVisibility VisibilityIndex::limited_visibility(Vec2 q, double r, double sagitta) const {
  if (!(r > 0.0) || !(sagitta > 0.0))
    throw std::invalid_argument("limited_visibility: r and sagitta must be positive");
  if (impl_->expansion) {
    // The range-limited triangular expansion: the same combinatorics as the exact polygon
    // within r, its new vertices constructed in double (visibility_expansion.h).
    if (const Side side = impl_->segments.locate(q); side != Side::kInside) {
      throw VisibilityQueryError(q, side, describe(q, side));
    }
    const LimitedVisibility star = impl_->expansion->star_polygon(q, r);
    return clip_star_polygon_to_disk(star.ring, star.kinds, q, r, sagitta);
  }
  const std::vector<Point> exact = impl_->exact_visibility(q);
  Ring ring;
  ring.reserve(exact.size());
  for (const Point& p : exact) ring.push_back(to_vec2(p));
  std::vector<EdgeKind> kinds;
  kinds.reserve(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i)
    kinds.push_back(impl_->edge_kind(q, ring[i], ring[(i + 1) % ring.size()]));
  return clip_star_polygon_to_disk(ring, kinds, q, r, sagitta);
}

Ring VisibilityIndex::limited_visibility_polygon(Vec2 q, double r, double sagitta) const {
  return limited_visibility(q, r, sagitta).ring;
}

}  // namespace dcv
