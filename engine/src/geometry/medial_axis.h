#pragma once
/// \file
/// Components of Q_δ as a function of δ, from the medial axis (private to dcv::engine).
///
/// Q_δ = {q ∈ Q : dist(q, ∂Q) ≥ δ} (Def. 2.7) deformation-retracts onto the part of the
/// Voronoi diagram of ∂Q (segments and vertices as sites) inside Q with clearance ≥ δ: every
/// point moves straight away from its nearest boundary point, clearance increasing, until it
/// meets the diagram. So both have the same connected components.

#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv::detail {

/// The number of components of Q_δ is piecewise constant in δ:
/// `count[j]` components for every δ in (level[j+1], level[j]], with level[size] := 0.
/// `level` is decreasing and positive; level[0] = δ_max (eq. 4.9).
///
/// The combinatorics (which Voronoi vertices and edges exist, which lie in Q, which edges are
/// plateaus of constant clearance or have zero length) is exact; the levels are double
/// clearances of the Voronoi vertices (relative error ~1e-15). Exactly equal levels that
/// rounding would separate — along a plateau edge between parallel walls, or at a degenerate
/// (co-circular) Voronoi vertex — are made equal combinatorially, so a corridor of constant
/// width is never broken into spurious components by rounding.
struct ComponentProfile {
  std::vector<double> level;
  std::vector<int> count;
};

/// Precondition: the map's rings meet only at shared vertices (polygon_map.h invariants).
ComponentProfile component_profile(const PolygonMap& map);

/// Components of Q_δ read off the profile (δ within one rounding of a level may read either
/// neighbouring interval).
int components_at(const ComponentProfile& profile, double delta);

}  // namespace dcv::detail
