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
  /// Vertices whose interior angle (measured in Q) exceeds π, decided exactly (orientation
  /// predicate on the input doubles); obstacle corners are reflex unless the obstacle itself
  /// is concave there. A ring passing twice through a vertex counts it twice.
  int reflex_vertices = 0;
  bool convex = false;         ///< no holes and no reflex vertex (collinear vertices allowed)
  /// Smallest interior angle α of Q over all vertices (Thm 4.2 / eq. 4.10), radians,
  /// obstacle corners measured from free space (2π − the obstacle's own angle).
  /// Double precision (atan2), error ≈ 1e-15 rad.
  double smallest_interior_angle = 0.0;
};

/// Area and perimeter are double-precision sums over the input coordinates (shoelace).
/// Precondition: a normalised map (polygon_map.h invariants).
MapMetrics measure_map(const PolygonMap& map);

}  // namespace dcv
