#pragma once
/// \file
/// Where a point lies relative to a ring, a set of rings or Q: the one exact point location
/// of the engine (STYLE.md §3). Crossing parity of the ray q + t·(1, 0), t > 0, with the
/// half-open rule (an edge counts when exactly one end lies strictly above q.y and q lies
/// strictly left of it, oriented upwards); q on an edge is kOnBoundary. Every decision is a
/// comparison of input doubles or an exact orientation predicate on them, so the answer is
/// exact for any double input. Weakly simple rings (pinches) are fine.

#include <span>
#include <utility>
#include <vector>

#include "dcv/maps/polygon_map.h"
#include "dcv/maps/side.h"

namespace dcv {

/// q against the region of one closed ring (either orientation).
Side locate(Vec2 q, const Ring& ring);

/// q against the even–odd region of a set of rings: inside when the ray crosses their edges
/// an odd number of times. For a boundary and the obstacles inside it, that region is Q.
Side locate(Vec2 q, std::span<const Ring> rings);

/// q against Q = boundary \ ∪ obstacles (a valid map: obstacles disjoint, inside the
/// boundary).
Side locate(Vec2 q, const PolygonMap& map);

/// locate(q, rings) for many q: the rings' edges in horizontal bands, so that a query tests
/// only the edges of q's band. The same answer as locate(q, rings) for every q: an edge's
/// part in the parity and the on-edge test do not depend on the others, and every edge
/// whose y-range holds q.y is in q's band. Build O(edges + band crossings).
class BandedRings {
 public:
  BandedRings() = default;
  explicit BandedRings(std::span<const Ring> rings);
  Side locate(Vec2 q) const;
  bool empty() const { return edges_.empty(); }

 private:
  int band_of(double y) const;
  std::vector<std::pair<Vec2, Vec2>> edges_;
  double y0_ = 0.0, inverse_height_ = 0.0;
  int bands_ = 0;
  std::vector<int> start_;  ///< band k holds items_[start_[k] .. start_[k + 1])
  std::vector<int> items_;
};

}  // namespace dcv
