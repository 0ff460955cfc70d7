#pragma once
/// \file
/// Visibility in the allowable environment Q (Def. 2.9) and the r-limited visibility set
/// (Def. 2.11) that the mapping block adds to the explored set (see docs/visibility.md).
///
/// Exact: the classification of query points (`locate`), the visibility region itself
/// (CGAL triangular-expansion visibility on Epeck, `visibility_side` decides on the exact
/// region). Rounded: the returned rings are the exact vertices rounded to double; in the
/// r-limited set, the points where a ray through a map vertex meets a wall are constructed
/// in double (a few ulps from the exact point).
/// Approximated: the circular arcs of the r-limited set are replaced by inscribed chords
/// whose sagitta is at most the requested tolerance (so the returned polygon is a subset
/// of the true r-limited set, up to rounding of its vertices).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcv/maps/side.h"
#include "dcv/maps/polygon_map.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// A visibility query at a point that is not in the interior of Q: on a wall, on a
/// vertex, or outside. Visibility libraries are known to fail on such points (CGAL issues
/// #6995, #5694), so they are refused with this typed error instead.
class VisibilityQueryError : public std::invalid_argument {
 public:
  VisibilityQueryError(Vec2 q, Side side, const std::string& what)
      : std::invalid_argument(what), q_(q), side_(side) {}
  Vec2 point() const { return q_; }
  /// kOnBoundary or kOutside (of Q, decided exactly).
  Side side() const { return side_; }

 private:
  Vec2 q_;
  Side side_;
};

/// What an edge of an r-limited visibility polygon is made of (its provenance).
enum class EdgeKind {
  kWall,       ///< a piece of a boundary segment of Q (never frontier)
  kOcclusion,  ///< an occlusion ray: collinear with q, from a reflex vertex to a wall
  kArcChord,   ///< a chord inscribed in the sensing circle of radius r
};

/// The r-limited visibility polygon with the provenance of each edge:
/// `kinds[i]` describes the edge from `ring[i]` to `ring[(i + 1) % ring.size()]`.
struct LimitedVisibility {
  Ring ring;
  std::vector<EdgeKind> kinds;
};

/// Per-map visibility index: the map's arrangement, its triangulation for
/// triangular-expansion visibility and an exact point locator, built once per map.
///
/// Thread safety: CGAL's visibility object mutates internal buffers on every query
/// although its query is `const`. This class serialises those queries (visibility_polygon,
/// visibility_side, and limited_visibility on a map that keeps the exact path) with an
/// internal mutex, so sharing one index between threads is safe; limited_visibility by the
/// range-limited expansion only reads and runs in parallel.
class VisibilityIndex {
 public:
  /// \pre `map` satisfies the PolygonMap invariants (normalised, weakly simple rings).
  explicit VisibilityIndex(const PolygonMap& map);
  ~VisibilityIndex();
  VisibilityIndex(VisibilityIndex&&) noexcept;
  VisibilityIndex& operator=(VisibilityIndex&&) noexcept;
  VisibilityIndex(const VisibilityIndex&) = delete;
  VisibilityIndex& operator=(const VisibilityIndex&) = delete;

  /// Exact classification of q against the closed set Q (interior, on a wall or vertex,
  /// outside the boundary or inside an obstacle).
  Side locate(Vec2 q) const;

  /// The visibility polygon V(q) = {x ∈ Q : [q, x] ⊂ Q} (Def. 2.9), regularised (no
  /// needles), as a counter-clockwise ring of the exact vertices rounded to double.
  /// Vertices where the boundary turns at a reflex vertex and continues along an
  /// occlusion ray are kept. \throws VisibilityQueryError unless locate(q) == kInside.
  Ring visibility_polygon(Vec2 q) const;

  /// Exact: is x in the (closed, regularised) visibility polygon of q?
  /// \throws VisibilityQueryError unless locate(q) == kInside.
  Side visibility_side(Vec2 q, Vec2 x) const;

  /// The r-limited visibility set V(q) ∩ disk(q, r) (Def. 2.11), obtained by walking the
  /// edges of V(q) and cutting them with the circle. V(q) within r comes from a
  /// range-limited triangular expansion whose decisions are exact predicates on the map's
  /// vertices and whose new vertices are constructed in double (docs/visibility.md; the
  /// exact CGAL polygon if the map cannot be triangulated so). Each circular arc is replaced by
  /// chords inscribed in the circle, equal in angle, with sagitta r(1 − cos(α/2)) ≤
  /// `sagitta` (and α ≤ 2π/3), so the polygon is contained in the true set up to vertex
  /// rounding. Chord and cut vertices lie on the circle up to rounding (~1e-15 r).
  /// Consecutive duplicate vertices are removed. \pre r > 0, sagitta > 0.
  /// \throws VisibilityQueryError unless locate(q) == kInside; std::invalid_argument on
  /// r ≤ 0 or sagitta ≤ 0.
  LimitedVisibility limited_visibility(Vec2 q, double r, double sagitta = 1e-3) const;

  /// `limited_visibility(q, r, sagitta).ring`.
  Ring limited_visibility_polygon(Vec2 q, double r, double sagitta = 1e-3) const;

  /// Number of boundary segments of the map.
  std::size_t segment_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Cuts a star-shaped polygon (with respect to q, q in its interior) to the disk of radius r
/// around q by walking its edges (Def. 2.11); `kinds` gives the provenance of each input
/// edge (same indexing as LimitedVisibility). Exposed for the explored set and tests.
LimitedVisibility clip_star_polygon_to_disk(const Ring& star_polygon,
                                            const std::vector<EdgeKind>& kinds, Vec2 q,
                                            double r, double sagitta);

}  // namespace dcv
