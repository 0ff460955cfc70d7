#pragma once
/// \file
/// Where a point lies relative to a ring, a set of rings or Q: the one exact point location
/// of the engine (STYLE.md §3). Crossing parity of the ray q + t·(1, 0), t > 0, with the
/// half-open rule (an edge counts when exactly one end lies strictly above q.y and q lies
/// strictly left of it, oriented upwards); q on an edge is kOnBoundary. Every decision is a
/// comparison of input doubles or an exact orientation predicate on them, so the answer is
/// exact for any double input. Weakly simple rings (pinches) are fine.

#include <memory>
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
///
/// Rings of ≥ 8 edges also get a grid of at most 33 × 33 half-open square cells
/// [i·h, (i+1)·h) × [j·h, (j+1)·h), h a power of two, so that a point's cell is decided
/// exactly (and checked by comparisons). A cell that no edge's bounding box meets holds no
/// boundary point: every point of it lies on the side of its centre, which is located once,
/// on the first query in the cell, and remembered (relaxed atomics: queries may run in
/// parallel). Answers are unchanged; a query in such a cell costs one lookup.
class BandedRings {
 public:
  BandedRings() = default;
  explicit BandedRings(std::span<const Ring> rings);
  Side locate(Vec2 q) const;
  bool empty() const { return !data_ || data_->edges.empty(); }

 private:
  struct Data {
    std::vector<std::pair<Vec2, Vec2>> edges;
    double y0 = 0.0, inverse_height = 0.0;
    int bands = 0;
    std::vector<int> start;  ///< band k holds items[start[k] .. start[k + 1])
    std::vector<int> items;
    double cell = 1.0, inverse_cell = 1.0;  ///< h, a power of two, and 1/h
    long cell_x0 = 0, cell_y0 = 0, cells_x = 0, cells_y = 0;
    /// Per cell: kTouched, kUnknown, or the side of the cell (0 outside, 1 inside); written
    /// once per cell through std::atomic_ref.
    mutable std::vector<signed char> cells;

    int band_of(double y) const;
    Side locate_in_band(Vec2 q) const;
    /// The cell index of v along one axis: ⌊v / h⌋ − first, or −1 outside [0, count).
    long cell_of(double v, long first, long count) const;
    /// The grid over the rings' bounding box [x0, x1] × [y0, y1].
    void build_cells(double x0, double x1, double y0, double y1);
  };
  static constexpr signed char kTouched = 2, kUnknown = -1;
  /// Immutable once built (but for the cells' remembered sides): copies share it.
  std::shared_ptr<const Data> data_;
};

}  // namespace dcv
