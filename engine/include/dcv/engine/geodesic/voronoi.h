#pragma once
/// \file
/// Voronoi partitions (Def. 2.12, 2.13; Algorithm A.1; section 4.1). See docs/voronoi.md.
///
/// Ties: a point at equal distance from several robots is owned by the lowest index
/// (Def. 2.12 assigns bisector points to both cells; the engine needs one owner). Robots at
/// identical positions: the lower index owns everything, the higher one gets an empty cell.

#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "dcv/engine/geodesic/geodesic.h"
#include "dcv/engine/domains/star_domain.h"
#include "dcv/maps/polygon_map.h"

namespace dcv {

// ---------------------------------------------------------------- convex maps

/// Voronoi cell of robot `i` in the convex CCW polygon `region` (Algorithm A.1): start from
/// the region and clip by the bisector half-plane of every other robot. Returns a CCW ring
/// (empty if the cell is empty). Double arithmetic: vertices are accurate to ~1e-15
/// relative; the ring is convex by construction.
Ring convex_voronoi_cell(const Ring& region, const std::vector<Vec2>& robots, int i);

/// The r̄-limited Voronoi cell V_i ∩ B̄(p_i, r̄) (Def. 2.13, eq. 4.2) in a convex map, as a
/// star domain around p_i: sectors bounded by kCircle (radius r̄), kLine (walls of `region`)
/// and kGeodesicBisector with offset 0 (anchor p_j: the perpendicular bisector against
/// robot j). Breakpoints are closed-form (vertex angles and circle–line crossings).
StarDomain limited_voronoi_cell(const Ring& region, const std::vector<Vec2>& robots, int i,
                                double r_bar);

// ---------------------------------------------------------------- any map

/// Geodesic Voronoi membership (Def. 2.12): the index of the robot with the smallest
/// d_g(p_j, q), ties to the lowest index; −1 if `robots` is empty. Robots are examined in
/// order of Euclidean distance |p_j − q| and the search stops once |p_j − q| exceeds the best
/// geodesic distance found (d_g ≥ Euclidean), so usually one geodesic query is made.
int owner(const GeodesicMap& map, Vec2 q, const std::vector<Vec2>& robots);

/// Anchor of a geodesic bisector against robot j: points q reached from p_j via `anchor`
/// satisfy d_g(p_j, q) = offset + |anchor − q|.
struct VoronoiAnchor {
  int robot = -1;
  Vec2 anchor{};
  double offset = 0;  ///< d_g(p_j, anchor)
  RadialBound bound() const { return RadialBound::geodesic_bisector(anchor, offset); }
};

/// Geodesic Voronoi partition of a fixed robot configuration over a `GeodesicMap` (which
/// must outlive it). `distance(j, q)` is |p_j − q| when q sees p_j (one visibility test);
/// otherwise it uses robot j's point-source distance field, built on first need (once,
/// thread-safely): most configurations never need one, and building it costs a visibility
/// test per reflex vertex. Logically immutable and thread-safe.
class GeodesicVoronoi {
 public:
  GeodesicVoronoi(const GeodesicMap& map, std::vector<Vec2> robots);

  const std::vector<Vec2>& robots() const { return robots_; }
  /// d_g(p_j, q).
  double distance(int j, Vec2 q) const;
  /// Same contract as the free function `owner`.
  int owner(Vec2 q) const;

  /// Anchors of the geodesic bisectors of robot i (section 4.1, ρ_vor of ARCHITECTURE.md):
  /// for every j ≠ i, a = p_j (offset 0) and every reflex vertex v with offset
  /// D = d_g(p_j, v) < |v − p_i| (otherwise the bisector branch does not exist). Along a ray
  /// p_i + t·u in Q, ρ_vor(θ) = min over the anchors a that are VISIBLE from the point
  /// p_i + ρ_a(θ)·u of ρ_a(θ): every such value is ≥ ρ_vor (d_g(p_j,·) ≤ D + |a − ·| where
  /// a is visible, and t − d_g(p_j, p_i + t·u) is nondecreasing), and the last vertex of the
  /// shortest path to the bisector point attains it. The minimum over ALL anchors without the
  /// visibility filter may cut a ray too early (an anchor hidden behind a wall).
  std::vector<VoronoiAnchor> anchors(int i) const;

  /// ρ_vor(θ) of robot i from `anchors` (the rule above), capped at t_max; `active` receives
  /// the index of the anchor that attains it (−1 if t_max). Exact in structure: one
  /// closed-form root per anchor, exact visibility tests in increasing order of root.
  /// Precondition: the segment from p_i to p_i + t_max·u lies in Q (t_max = ρ_vis(θ)).
  double voronoi_radius(int i, const std::vector<VoronoiAnchor>& anchors, double theta,
                        double t_max, int* active = nullptr) const;

  /// Reference for ρ_vor(θ): bisection to `tolerance` metres on the nondecreasing function
  /// t − min_j d_g(p_j, p_i + t·u) (d_g is 1-Lipschitz along a visible ray). Same
  /// precondition on t_max.
  double voronoi_radius_by_bisection(int i, double theta, double t_max,
                                     double tolerance = 1e-9) const;

  /// Each robot's geodesic cell as polygon rings, to tolerance h: Q is triangulated with
  /// edges no longer than h (CGAL conforming Delaunay mesh), each mesh vertex is labelled
  /// exactly with `owner`, and triangles with mixed labels are split at the points where the
  /// distance difference changes sign on their edges (bisection to 1e-9 of the edge).
  /// Guarantee: a point given to the wrong cell lies in a mesh triangle crossed by a true
  /// cell boundary, hence within h of it, and |d_g(p_i,q) − d_g(p_j,q)| ≤ 2h there.
  /// Result: cells[i] = rings of cell i (outer rings CCW, holes CW; may be several).
  std::vector<std::vector<Ring>> cells(double h) const;

  /// Voronoi neighbours (section 4.1: who must talk to whom): pairs i < j whose cells share a
  /// boundary piece, detected on the same mesh as `cells` (a shared piece shorter than ~h
  /// may be missed; cells touching at a point may be reported when a triangle holds three
  /// labels).
  std::vector<std::pair<int, int>> neighbours(double h) const;

 private:
  const GeodesicMap* map_;
  std::vector<Vec2> robots_;
  const SegmentDistanceField& field(int j) const;
  mutable std::vector<std::optional<SegmentDistanceField>> fields_;  ///< built on first use
  std::unique_ptr<std::once_flag[]> built_;                          ///< one per robot
};

}  // namespace dcv
