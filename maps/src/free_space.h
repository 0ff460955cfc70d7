#pragma once
/// \file
/// Internal: the exact boolean part of normalisation (CGAL Polygon_set_2 on Epeck).

#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv::detail {

/// One connected component of the free space Q = B \ ∪ o_k, already in the map's
/// representation: `boundary` CCW, `obstacles` CW, rings that touched at a vertex spliced
/// into one ring there (a pinch), coordinates rounded to the nearest double.
struct FreeComponent {
  Ring boundary;
  std::vector<Ring> obstacles;
  double area = 0.0;  ///< exact area, rounded once
};

struct FreeSpace {
  std::vector<FreeComponent> components;  ///< by decreasing area
  /// For each query point: index of the component whose interior holds it, or -1.
  std::vector<int> point_component;
  /// Some vertex is a new intersection point that is not a double and was rounded.
  bool rounded = false;
};

/// Exact free space of a boundary ring and obstacle rings (each weakly simple, any
/// orientation: the region of a ring is the set of points it winds around an odd number of
/// times). Obstacles are united (Boolean_set_operations_2), then subtracted from B.
FreeSpace compute_free_space(const Ring& boundary, const std::vector<Ring>& obstacles,
                             const std::vector<Vec2>& points);

/// Where the region of `obstacle` lies relative to the region of `boundary` (exact).
enum class Containment { kInside, kOutside, kPartlyOutside };
Containment obstacle_containment(const Ring& obstacle, const Ring& boundary);

/// Sign of the exact signed area (+1 counter-clockwise, −1 clockwise, 0 zero area).
int exact_area_sign(const Ring& ring);

}  // namespace dcv::detail
