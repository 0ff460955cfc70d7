#pragma once
/// \file
/// Exact point-to-point visibility in a polygonal domain Q (private to the engine).
///
/// `visible(p, q)` decides whether the closed segment [p, q] lies in the closure of Q,
/// for p, q in the closure of Q. Every decision is an exact orientation predicate on the
/// double input (CGAL Epick's filtered predicates are exact); a uniform grid over the
/// boundary edges only prunes which edges are tested. Conventions:
///  - a segment that grazes a vertex (touches it with both sides in free space) is visible;
///  - a segment that runs along a wall (collinear overlap) is visible;
///  - a segment that crosses a wall properly, or enters an obstacle at a vertex, is not;
///  - at a vertex through which a ring passes more than once (a pinch), each occurrence has
///    its own free cone; a segment passing through the vertex must stay inside one cone
///    (it may not squeeze through the pinch from one side to the other).

#include <cstdint>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// One occurrence of a vertex on a ring of Q (free space on the left of prev→this→next).
struct VertexOccurrence {
  Vec2 p;
  int prev = -1;   ///< occurrence index of the previous vertex on the ring
  int next = -1;   ///< occurrence index of the next vertex on the ring (edge this→next)
  int group = -1;  ///< occurrences with identical coordinates share a group
  bool reflex = false;  ///< interior angle in Q > π (exact: right turn prev→this→next)
};

class SegmentVisibility {
 public:
  explicit SegmentVisibility(const PolygonMap& map);

  /// True iff the closed segment [p, q] lies in the closure of Q (conventions above).
  /// Precondition: p and q lie in the closure of Q.
  bool visible(Vec2 p, Vec2 q) const;

  /// True iff the line through x and occurrence v does not separate v's two ring
  /// neighbours (non-strict: a neighbour on the line counts as tangent). A shortest path
  /// that bends at v has both of its segments at v tangent in this sense.
  bool tangent_at(int v, Vec2 x) const;

  const std::vector<VertexOccurrence>& vertices() const { return vertices_; }

 private:
  bool cone_contains(int occurrence, Vec2 x) const;
  bool vertex_passable(int occurrence, Vec2 p, Vec2 q) const;
  /// Visits the cells the segment [a, b] may meet (widened by `margin` cells), row by row;
  /// a visitor returning bool stops the walk by returning true.
  template <class Visit>
  void for_cells_along(Vec2 a, Vec2 b, int margin, Visit&& visit) const;

  /// Unique per constructed map (from 1): keys the per-thread blocking-edge hint of visible().
  std::uint64_t id_ = 0;
  std::vector<VertexOccurrence> vertices_;
  std::vector<std::vector<int>> groups_;  ///< group id → occurrences
  // Uniform grid: cell (ix, iy) holds the edges (by occurrence index) that may meet it.
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_;  ///< CSR offsets, size nx*ny + 1
  std::vector<int> cell_edges_;
  /// Bounding box of edge e (occurrence e to its next), for the first, exact rejection.
  struct EdgeBox {
    Vec2 lo, hi;
  };
  std::vector<EdgeBox> edge_boxes_;
};

}  // namespace dcv
