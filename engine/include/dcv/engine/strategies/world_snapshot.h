#pragma once
/// \file
/// What a strategy sees: the map's precomputed indices (`MapIndices`, built once per map),
/// the explored set and frontier frozen between two mapping updates (`WorldSnapshot`, built
/// once per mapping update), and the robots' current positions and headings (`WorldView`,
/// built once per right-hand-side evaluation). See docs/strategies.md.
///
/// Frozen frontier shares (our reading of Assumption 4.1, quasi-stationary density): between
/// two mapping updates the explored set S and the frontier s̃ do not change, and neither does
/// each robot's share s̃_i = s̃ ∩ V_i nor its distance field d_g(·, s̃_i): the shares are split
/// once, with the geodesic Voronoi owner at the positions the snapshot was taken at. The
/// Voronoi cells that restrict the integration domains, on the other hand, are those of the
/// current positions (`WorldView`), so the right-hand side is a continuous function of the
/// positions between updates. As the mapping spacing goes to zero both readings coincide.

#include <memory>
#include <vector>

#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/engine/domains/density.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/geodesic/geodesic.h"
#include "dcv/engine/geometry/map_corners.h"
#include "dcv/engine/visibility/visibility.h"
#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/maps/polygon_map.h"

namespace dcv {

/// The per-map indices every strategy needs, built once per map and immutable afterwards
/// (queries are const; VisibilityIndex serialises its own queries).
class MapIndices {
 public:
  /// \pre `map` satisfies the PolygonMap invariants. Copies the map.
  explicit MapIndices(PolygonMap map);
  MapIndices(const MapIndices&) = delete;
  MapIndices& operator=(const MapIndices&) = delete;

  const PolygonMap& map() const { return map_; }
  const VisibilityIndex& visibility() const { return visibility_; }
  const ContractedVisibility& contracted() const { return contracted_; }
  const GeodesicMap& geodesic() const { return geodesic_; }
  /// The walls at each vertex of Q (which way the ring's edges leave it).
  const MapCorners& corners() const { return corners_; }
  /// Q is convex (a convex boundary and no obstacles), decided exactly: Q has no reflex
  /// vertex (GeodesicMap's exact classification). Selects eq. (4.1) over (4.22) by default.
  bool convex() const { return convex_; }

 private:
  PolygonMap map_;
  VisibilityIndex visibility_;
  ContractedVisibility contracted_;
  GeodesicMap geodesic_;
  MapCorners corners_;
  bool convex_;
};

struct SnapshotOptions {
  /// Bisection tolerance (m, along a segment) of the change points between two shares.
  double split_tolerance = 1e-9;
  /// Sample spacing (m) of the split (see split_frontier: a cell crossing a frontier
  /// segment over less than this may be missed).
  double split_spacing = 0.05;
};

/// The explored set and frontier between two mapping updates, with each robot's frozen
/// frontier share and its distance field. Immutable; keeps a reference to `indices`, which
/// must outlive it.
class WorldSnapshot {
 public:
  /// \param frontier     s̃ as polylines (ExploredSet::frontier()).
  /// \param is_explored  q ∈ S (the frontier density (4.5) is 1 outside S).
  /// \param positions    robot positions at which the shares are split (Def. 2.12 owner).
  /// \throws std::invalid_argument on an empty position list, a non-finite position, an
  ///         empty predicate, or non-positive options.
  WorldSnapshot(const MapIndices& indices, std::vector<Polyline> frontier,
                ExploredPredicate is_explored, std::vector<Vec2> positions,
                SnapshotOptions options = {});

  /// Takes a copy of `explored` (so the snapshot stays valid when the caller's set grows):
  /// frontier = explored.frontier(), is_explored(q) = explored.locate(q) != kOutside.
  static WorldSnapshot from_explored_set(const MapIndices& indices, const ExploredSet& explored,
                                         std::vector<Vec2> positions,
                                         SnapshotOptions options = {});

  const MapIndices& indices() const { return *indices_; }
  std::size_t robot_count() const { return positions_.size(); }
  /// Positions the shares were split at.
  const std::vector<Vec2>& split_positions() const { return positions_; }
  const std::vector<Polyline>& frontier() const { return frontier_; }
  bool is_explored(Vec2 q) const { return is_explored_(q); }
  const ExploredPredicate& explored_predicate() const { return is_explored_; }
  /// The same predicate for a q known to lie in the interior of Q: from_explored_set's
  /// skips the exact point-in-Q test (ExploredSet::locate_interior); otherwise it is
  /// explored_predicate().
  const ExploredPredicate& interior_explored_predicate() const {
    return is_explored_interior_ ? is_explored_interior_ : is_explored_;
  }
  /// s̃_i (frozen, see the file comment).
  const FrontierShare& share(std::size_t i) const { return shares_.at(i); }
  /// d_g(·, s̃_i), its nearest point and first waypoint (Remark 4.1); +∞ for an empty share.
  /// Built on first use, once per robot (std::call_once, so thread-safe; copies of the
  /// snapshot share the fields): strategies that never ask (orientation) never pay for it.
  const SegmentDistanceField& share_field(std::size_t i) const;
  /// share_field(i).near(center, radius + kNearReuse, clear), kept for the next call: a
  /// later call for a centre within kNearReuse of the kept one (the next stages of an
  /// integration step, the robot having moved a little) with the same radius gets the kept
  /// Near, whose answers are the same (a Near answers exactly for every query within its
  /// radius; `clear` is the caller's for `center`, and the kept one's for its own centre).
  std::shared_ptr<const SegmentDistanceField::Near> share_near(std::size_t i, Vec2 center,
                                                               double radius, double clear) const;
  static constexpr double kNearReuse = 0.05;  ///< m

 private:
  const MapIndices* indices_;
  std::vector<Polyline> frontier_;
  ExploredPredicate is_explored_;
  ExploredPredicate is_explored_interior_;  ///< empty: is_explored_
  std::vector<Vec2> positions_;
  std::vector<FrontierShare> shares_;
  struct LazyFields;
  std::shared_ptr<LazyFields> fields_;
};

/// The segments of a set of polylines (zero-length pieces dropped).
std::vector<Segment2> polyline_segments(const std::vector<Polyline>& polylines);

/// A snapshot plus the robots' current state: what Strategy::command reads. Holds the
/// geodesic Voronoi partition of the current positions. Immutable; keeps a reference to the
/// snapshot, which must outlive it.
class WorldView {
 public:
  /// \param headings  δ_i (rad); empty means all 0.
  /// \throws std::invalid_argument if the sizes disagree with the snapshot or a value is
  ///         not finite.
  WorldView(const WorldSnapshot& snapshot, std::vector<Vec2> positions,
            std::vector<double> headings = {});

  const WorldSnapshot& snapshot() const { return *snapshot_; }
  const MapIndices& indices() const { return snapshot_->indices(); }
  std::size_t robot_count() const { return positions_.size(); }
  const std::vector<Vec2>& positions() const { return positions_; }
  Vec2 position(std::size_t i) const { return positions_.at(i); }
  double heading(std::size_t i) const { return headings_.at(i); }
  const std::vector<double>& headings() const { return headings_; }
  const GeodesicVoronoi& voronoi() const { return voronoi_; }

 private:
  const WorldSnapshot* snapshot_;
  std::vector<Vec2> positions_;
  std::vector<double> headings_;
  GeodesicVoronoi voronoi_;
};

}  // namespace dcv
