#pragma once
/// \file
/// The δ-contraction Q_δ = {q ∈ Q : dist(q, ∂Q) ≥ δ} (Def. 2.7, Cor. 2.1–2.2) and the
/// passage widths derived from it (Thm 4.6, eq. 4.9, 4.29, 4.30).

#include <optional>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// Topology of Q_δ as δ grows.
struct PassageAnalysis {
  /// Smallest δ at which Q_δ has more than one connected component (δ_split);
  /// empty if Q_δ vanishes before it ever splits.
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

PassageAnalysis analyse_passages(const PolygonMap& map);

/// One connected component of Q_δ, with circular arcs replaced by chords.
struct ContractedRegion {
  Ring outer;               ///< counter-clockwise
  std::vector<Ring> holes;  ///< clockwise
  double area = 0.0;        ///< area of this polygonal approximation, m²
};

/// Q_δ as polygons: arcs around concave vertices (Cor. 2.1) are approximated by
/// chords whose sagitta is at most `sagitta` (metres). Empty when δ > δ_max.
std::vector<ContractedRegion> contract(const PolygonMap& map, double delta,
                                       double sagitta = 1e-3);

}  // namespace dcv
