#pragma once
/// \file
/// Internal (engine/src only): the boundary segments of a map with a uniform bucket grid,
/// and the exact classification of a point against Q on double input. No CGAL here.

#include <cstddef>
#include <vector>

#include "dcv/maps/point_location.h"
#include "dcv/maps/side.h"
#include "dcv/maps/polygon_map.h"
#include "dcv/maps/vec2.h"

namespace dcv::detail {

/// A boundary segment a→b with free space on its left (PolygonMap orientation);
/// `ia`, `ib` index the map's vertex list.
struct BoundarySegment {
  Vec2 a, b;
  std::size_t ia = 0, ib = 0;
};

/// All boundary segments of Q (every ring edge, closing edges included) and their
/// vertices, bucketed in a uniform grid of square cells. A segment is registered in every
/// cell its bounding box (grown by a rounding margin) overlaps, so a box query returns a
/// superset of the segments that meet the box.
class MapSegments {
 public:
  explicit MapSegments(const PolygonMap& map);

  const std::vector<BoundarySegment>& segments() const { return segments_; }
  const std::vector<Vec2>& vertices() const { return vertices_; }

  /// Appends to `out` (sorted, without duplicates) the indices of all segments whose
  /// bounding box meets [lo, hi]; a superset of the segments meeting the box.
  void query_box(Vec2 lo, Vec2 hi, std::vector<std::size_t>& out) const;

  /// Side of the grid's square cells (m).
  double cell_size() const { return cell_; }

  /// Exact classification of q against Q (BandedRings: the answer of dcv::locate).
  Side locate(Vec2 q) const;

 private:
  std::size_t cell_index(long ix, long iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }
  long clamp_x(double x) const;
  long clamp_y(double y) const;

  std::vector<BoundarySegment> segments_;
  BandedRings locator_;      ///< boundary and obstacles, for locate
  std::vector<Vec2> vertices_;
  Vec2 origin_{};
  double cell_ = 1.0;
  long nx_ = 1, ny_ = 1;
  std::vector<std::size_t> cell_start_;   // CSR layout: cell c holds
  std::vector<std::size_t> cell_items_;   // cell_items_[cell_start_[c] .. cell_start_[c+1])
};

}  // namespace dcv::detail
