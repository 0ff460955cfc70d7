#pragma once
/// \file
/// Geometry of the map alone (issue "Foundation" §4): sizes, vertex classes, angles.

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// Measures of an allowable environment Q computed from its rings alone.
struct MapMetrics {
  double area = 0.0;           ///< |Q| = |B| − Σ|o_k|, m²
  double perimeter = 0.0;      ///< length of ∂Q (boundary and all obstacle rings), m
  int vertices = 0;            ///< vertex count over all rings
  int holes = 0;               ///< number of obstacle rings
  int reflex_vertices = 0;     ///< vertices whose interior angle (measured in Q) exceeds π
  bool convex = false;         ///< no holes and no reflex vertex
  /// Smallest interior angle α of Q over all vertices (Thm 4.2 / eq. 4.10), radians,
  /// obstacle corners measured from free space.
  double smallest_interior_angle = 0.0;
};

MapMetrics measure_map(const PolygonMap& map);

}  // namespace dcv
