#pragma once
/// \file
/// The δ-contraction Q_δ = {q ∈ Q : dist(q, ∂Q) ≥ δ} (Def. 2.7, Cor. 2.1–2.2) and the
/// passage widths derived from it (Thm 4.6, eq. 4.9, 4.29, 4.30). See docs/map-geometry.md.

#include <optional>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// Topology of Q_δ as δ grows.
struct PassageAnalysis {
  /// Smallest δ at which Q_δ has more than one connected component (δ_split, Cor. 2.2,
  /// Thm 4.6): the infimum of {δ > 0 : Q_δ has ≥ 2 components}; at δ = δ_split itself Q_δ
  /// is still connected (it splits for every δ slightly above). Empty if Q_δ vanishes
  /// before it ever splits. 0 if the interior of Q is already disconnected at a pinch.
  std::optional<double> delta_split;
  /// Largest δ for which Q_δ is non-empty (δ_max, eq. 4.9): the radius of the
  /// largest disk inscribed in Q.
  double delta_max = 0.0;

  /// d_pass = 2 δ_split (Cor. 2.2), or empty when Q_δ never splits.
  std::optional<double> narrowest_passage() const {
    if (!delta_split) return std::nullopt;
    return 2.0 * *delta_split;
  }
};

/// δ_split and δ_max from the medial axis of Q (exact topology: CGAL segment Delaunay
/// graph with exact predicates). Both are accurate to about 1e-15 of the map's extent
/// (double-precision Voronoi vertices), far inside the required 1 mm.
/// Precondition: a normalised map (polygon_map.h invariants).
PassageAnalysis analyse_passages(const PolygonMap& map);

/// Number of connected components of Q_δ (δ > 0), from the same medial axis as
/// analyse_passages; 0 when δ > δ_max.
int count_contraction_components(const PolygonMap& map, double delta);

/// One connected component of Q_δ, with circular arcs replaced by chords.
struct ContractedRegion {
  Ring outer;               ///< counter-clockwise
  std::vector<Ring> holes;  ///< clockwise
  double area = 0.0;        ///< area of this polygonal approximation, m²
};

/// Q_δ (δ > 0) as polygons, one per connected component, largest area first. The arcs of
/// radius δ around reflex vertices (Cor. 2.1) are replaced by chords whose sagitta is at
/// most `sagitta` (metres); straight parts and convex corners are exact up to double
/// rounding. The chords lie inside the true arcs' disks, so the result contains Q_δ and
/// lies within Hausdorff distance `sagitta` of it (areas err upward by at most
/// sagitta × total arc length). Empty when δ > δ_max.
/// Throws std::invalid_argument unless delta > 0 and sagitta > 0.
std::vector<ContractedRegion> contract(const PolygonMap& map, double delta,
                                       double sagitta = 1e-3);

}  // namespace dcv
