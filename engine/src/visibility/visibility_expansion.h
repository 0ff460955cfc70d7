#pragma once
/// \file
/// Internal (engine/src only): the visibility polygon of a point by triangular expansion on a
/// constrained triangulation of Q, with exact predicates on the double input and the new
/// vertices constructed in double, cut off beyond a range (docs/visibility.md).
///
/// CGAL's Triangular_expansion_visibility_2 on Epeck computes every vertex exactly and builds
/// an arrangement per query; the r-limited visibility set only needs the polygon rounded to
/// double and only within r of the query point. Here every decision — which triangle edge
/// the view passes through, which wall it ends on, whether a cone is empty — is an
/// orientation of the query point and two map vertices (Epick's filtered predicate, exact), so
/// the polygon's combinatorics are the exact ones; only the points where a cone's boundary
/// ray meets a wall are computed in double (a few ulps from the exact point, which CGAL
/// rounds to the nearest double).

#include <memory>
#include <vector>

#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/ring.h"
#include "dcv/maps/vec2.h"
#include "visibility/map_segments.h"

namespace dcv::detail {

class TriangularExpansion {
 public:
  /// Triangulates the segments (free space on the left of each) with the segments as
  /// constraints and labels every triangle free or blocked.
  /// \throws std::runtime_error if the segments cross (the triangulation would need
  /// constructed points) or a triangle's side cannot be decided from the segments'
  /// directions — the caller then keeps the exact CGAL path.
  explicit TriangularExpansion(const std::vector<BoundarySegment>& segments);
  ~TriangularExpansion();
  TriangularExpansion(TriangularExpansion&&) noexcept;
  TriangularExpansion& operator=(TriangularExpansion&&) noexcept;

  /// The regularised visibility polygon of q (counter-clockwise, no needles), except that
  /// the view is not followed past a triangle edge entirely farther than `range` from q:
  /// such an edge ends the polygon like a wall, outside the disk of radius `range`, so the
  /// polygon ∩ disk(q, range) is V(q) ∩ disk(q, range). `kinds[i]` is kWall for an edge on a
  /// wall (or on such a far edge) and kOcclusion for an edge along a ray from q.
  /// \pre q is in the interior of Q (VisibilityIndex checks it); range > 0.
  LimitedVisibility star_polygon(Vec2 q, double range) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcv::detail
