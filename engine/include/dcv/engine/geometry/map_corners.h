#pragma once
/// \file
/// The walls at each vertex of Q, found by the vertex's coordinates: which way the two edges
/// of its ring leave it. Strategies use it to tell on which side of a line through a corner
/// the obstacle lies (MinDist's heading past a corner, docs/strategies.md).

#include <span>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// One ring occurrence of a vertex of Q with its neighbours on the ring.
struct MapCorner {
  Vec2 vertex;
  Vec2 previous;
  Vec2 next;
};

/// Every ring occurrence of every vertex of Q (boundary and obstacles), sorted by
/// coordinates; built once per map (MapIndices).
class MapCorners {
 public:
  explicit MapCorners(const PolygonMap& map);

  /// The ring occurrences of the vertex of Q within `tolerance` (Euclidean distance, m) of
  /// q. Empty if no vertex is that close, or if two different vertices are (the lookup then
  /// names no corner). A vertex that a ring passes twice, or that two rings share (obstacles
  /// touching at a corner), gives one entry per occurrence, in ring order (boundary first,
  /// then the obstacles as listed). A view into this object: no allocation per lookup.
  std::span<const MapCorner> near(Vec2 q, double tolerance) const;

  std::size_t size() const { return corners_.size(); }

 private:
  std::vector<MapCorner> corners_;  ///< sorted by (vertex.x, vertex.y), stably
};

}  // namespace dcv
