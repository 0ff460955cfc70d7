#pragma once
/// \file
/// Exact decisions against Q for the explored set (private to dcv::engine): point location
/// and "which parts of a segment lie in int(Q)", with CGAL Epeck predicates on Q's input
/// doubles. No CGAL type appears here, so the Boost.Geometry files need not include CGAL.

#include <memory>
#include <utility>
#include <vector>

#include "dcv/maps/side.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::explored {

/// A boundary segment of Q, directed with the free space on its left (boundary rings are
/// counter-clockwise, obstacle rings clockwise).
struct WallEdge {
  Vec2 a;
  Vec2 b;
};

/// The walls of Q with a row index for exact point location (crossing number on a
/// horizontal ray, half-open rule, exact orientation predicates).
class ExactFreeSpace {
 public:
  /// Rows of height `row_height` from `origin_y` cover the map's bounding box.
  ExactFreeSpace(const PolygonMap& map, double origin_y, double row_height);
  ~ExactFreeSpace();
  ExactFreeSpace(const ExactFreeSpace&) = delete;
  ExactFreeSpace& operator=(const ExactFreeSpace&) = delete;

  /// Exact side of q with respect to the closed set Q.
  Side side(Vec2 q) const;

  /// Appends to `out` the maximal pieces of the segment [a, b] that lie in int(Q), in order
  /// from a to b. Exact: the segment is cut at its exact intersections with the walls listed
  /// in `candidate_walls` (indices into edges(); they must include every wall that meets
  /// [a, b]) and each piece is classified by the exact side of its exact midpoint. Piece
  /// endpoints are the exact points rounded to double.
  void interior_pieces(Vec2 a, Vec2 b, const std::vector<int>& candidate_walls,
                       std::vector<std::pair<Vec2, Vec2>>& out) const;

  const std::vector<WallEdge>& edges() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The walls of Q with consecutive collinear segments of a ring merged into one (exact
/// collinearity), directed with the free space on the left.
std::vector<WallEdge> merged_walls(const PolygonMap& map);

/// The smallest distance between two boundary segments of Q that share no endpoint (wall
/// thickness, corridor width, gap between obstacles), m; +inf for a map with < 4 segments.
double thinnest_feature(const PolygonMap& map);

}  // namespace dcv::explored
