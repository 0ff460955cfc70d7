#pragma once
/// \file
/// The explored set S ⊆ Q and its frontier s̃ = ∂S \ ∂Q (section 4.1; the "mapping" block
/// of Algorithms 1 and 2: S ← S ∪ V*_r(p_i)), and each robot's share s̃_i = s̃ ∩ V_i.
///
/// Representation (see docs/explored-set.md for the reasoning and the measured figures):
///  - U = ∪ sensed polygons, each first *pushed* across the walls it lies on: every edge of a
///    sensed polygon that lies on a wall of Q is moved outward, into the obstacle, by a margin
///    η far below the map's thinnest feature. ∂U therefore never runs along a wall.
///  - S = U ∩ Q, with Q kept in its exact input coordinates. The frontier is ∂U ∩ int(Q),
///    cut at the walls and classified with exact predicates (CGAL Epeck) against Q's input
///    doubles: an edge of S that lies on a wall is never frontier, and S ⊆ Q by construction.
///  - U is stored per square tile as polygons on an integer lattice of spacing 2^-k m
///    (≈ 1.9e-9 m for 3 m tiles), combined by Clipper's integer set operations, which are
///    robust by construction (a valid result for any input). Each tile holds U ∩ (tile grown
///    by a small overlap), so an update only touches the tiles the new polygon overlaps: its
///    cost does not grow with the number of updates already made.
///
/// Tolerances: vertices of U are lattice points (sensed vertices and new intersection
/// vertices rounded by ≤ √2/2 · lattice_unit()); near walls S may exceed the sensed polygons
/// by at most η (default ≤ 1e-7 m) where a wall edge meets an acute obstacle corner. Sensed edges are recognised as wall
/// pieces when both endpoints lie within η/16 of one wall segment (this absorbs the rounding
/// of the visibility code's vertices; it is a statement about the input, not about S).

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dcv/maps/side.h"
#include "dcv/maps/polygon_map.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// An open polyline (consecutive vertices joined by segments). A closed loop repeats its
/// first vertex at the end.
using Polyline = std::vector<Vec2>;

/// Length of a polyline (sum of its segment lengths), m.
double polyline_length(const Polyline& polyline);

/// One connected polygon of S: counter-clockwise outer ring, clockwise holes.
struct ExploredPolygon {
  Ring outer;
  std::vector<Ring> holes;
};

struct ExploredSetOptions {
  /// Side of the square tiles, m. An update touches the tiles its polygon's bounding box
  /// overlaps; 2–4 m suits a sensing range of 1–2 m (see docs/explored-set.md). Raised to
  /// (map extent)/kMaxTilesPerSide on maps larger than 512 tiles a side.
  double tile_size = 3.0;
  /// η, m: how far wall edges of sensed polygons are pushed into the obstacle. 0 selects
  /// min(1e-7 m, 1e-3 · thinnest feature of Q) (thinnest feature = the smallest distance
  /// between two boundary segments that share no vertex: wall thickness, corridor width).
  double wall_margin = 0.0;
};

/// Tiles along a side of the map at most: a larger map gets larger tiles.
inline constexpr double kMaxTilesPerSide = 512.0;

/// Why `map` cannot be represented by an ExploredSet (its coordinates, relative to its
/// thinnest feature, exceed the lattice's exact range), or "" if it can. Run commands check
/// this before a run so that such a map is bad input, not an internal error.
std::string explored_set_limit_violation(const PolygonMap& map, ExploredSetOptions options = {});

/// The explored set S of one map (section 4.1). A value type: copying takes a snapshot.
class ExploredSet {
 public:
  /// \pre `map` satisfies the PolygonMap invariants. \throws std::invalid_argument on a
  /// non-positive tile size or a negative wall margin.
  explicit ExploredSet(const PolygonMap& map, ExploredSetOptions options = {});
  ~ExploredSet();
  ExploredSet(const ExploredSet& other);
  ExploredSet& operator=(const ExploredSet& other);
  ExploredSet(ExploredSet&&) noexcept;
  ExploredSet& operator=(ExploredSet&&) noexcept;

  /// S ← S ∪ sensed (the mapping update). `sensed` is a counter-clockwise ring with vertices
  /// in Q (up to rounding), e.g. an r-limited visibility polygon (Def. 2.11); a ring that
  /// crosses itself (rounding at a needle) contributes its non-zero winding region.
  /// Cost: proportional to the tiles it overlaps, independent of earlier updates.
  /// \throws std::invalid_argument if `sensed` has < 3 vertices, a non-finite coordinate,
  /// or non-positive signed area.
  void add(const Ring& sensed);
  /// S ← S ∪ (the union of the rings), each ring checked as by add() before the set changes.
  /// Each tile the rings overlap meets them once: their pieces in it are clipped to it in
  /// one Clipper pass and united with its U in one more, and its derived data (area,
  /// frontier, point location) are recomputed once. The same set as the sequence of add()
  /// calls up to the rounding of new vertices to the lattice (≤ √2/2 unit each, at other
  /// places than the sequence's), and much cheaper when the rings overlap the same tiles
  /// (the robots' sensing at one instant, the points along a path).
  void add_all(const std::vector<Ring>& sensed);
  /// add_all(sensed) for rings star-shaped around the points `seen_from` (one per ring: the
  /// r-limited visibility polygons of Def. 2.11 and the robots' positions). The wall push of
  /// a ring (docs/explored-set.md) then skips its overlay when the pushed ring winds once
  /// around its point without turning back, checked exactly: the same set up to slivers of
  /// a lattice unit. \throws std::invalid_argument also if the sizes differ.
  void add_all(const std::vector<Ring>& sensed, const std::vector<Vec2>& seen_from);

  /// |S|, m² (numerical: double-precision polygon areas, relative error ~1e-12).
  double explored_area() const;
  /// |Q| as represented (sum over tiles of |Q ∩ tile|; equals free_area(map) to ~1e-12).
  double free_area() const;
  /// |S| / |Q| ∈ [0, 1].
  double explored_fraction() const;

  /// The frontier s̃ = ∂S \ ∂Q as polylines (section 4.1). Every segment lies in int(Q)
  /// (decided exactly); pieces of ∂S on walls are never included. Polylines break at tile
  /// seams (consecutive pieces meet there to within rounding, ~1e-15 m).
  std::vector<Polyline> frontier() const;
  /// Total length of the frontier, m.
  double frontier_length() const;

  /// Exact classification of q against S (the density (4.5) is 1 outside S): kOutside if q
  /// is outside Q or not in U; kOnBoundary on the frontier or on an explored wall.
  Side locate(Vec2 q) const;
  /// locate(q) for a q known to lie in the interior of Q (e.g. inside a wall-free disk
  /// about a point of Q): the same answer without the exact point-in-Q test.
  Side locate_interior(Vec2 q) const;

  /// The polygons of S = U ∩ Q with holes (for pictures; computed on demand, O(|S|)).
  std::vector<ExploredPolygon> polygons() const;

  /// Internal consistency: every tile's polygon set is valid, S ⊆ Q per tile, areas are
  /// within [0, |Q ∩ tile|], frontier vertices lie in Q. Returns "" when valid, otherwise a
  /// description of the first violation.
  std::string validity_diagnostic() const;
  bool is_valid() const { return validity_diagnostic().empty(); }

  /// η actually used, m.
  double wall_margin() const;
  /// Spacing of the integer lattice U is stored on, m (a power of two ≤ η/16; vertices of U
  /// are lattice points, new intersection vertices are rounded to the nearest one).
  double lattice_unit() const;
  /// Number of successful add() calls.
  std::size_t update_count() const;
  /// Number of tiles (for diagnostics and benchmarks).
  std::size_t tile_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Robot i's share s̃_i = s̃ ∩ V_i of the frontier (section 4.1); empty pieces mean robot i
/// is unemployed (chapter 5).
struct FrontierShare {
  std::vector<Polyline> pieces;
  double length = 0.0;  ///< m
  bool empty() const { return pieces.empty(); }
};

/// Which robot owns a point (e.g. geodesic Voronoi membership, Def. 2.12), or kNoOwner for a
/// point that has none (outside Q: a frontier vertex cut exactly at a wall and rounded to
/// double may lie a few ulps beyond it).
using OwnerFunction = std::function<std::size_t(Vec2)>;
inline constexpr std::size_t kNoOwner = static_cast<std::size_t>(-1);

/// Splits the frontier among `robot_count` robots by `owner`. Each segment is sampled at
/// spacing ≤ `sample_spacing` (and at its endpoints); wherever two consecutive samples have
/// different owners the change point is located by bisection to within `tolerance` (m,
/// along the segment), recursively, so several changes between two samples that differ are
/// all found. Changes between two samples with the same owner are not detected: choose the
/// spacing below the smallest Voronoi-cell feature of interest. A sample with no owner
/// (kNoOwner) takes the owner of the nearest point towards the segment's other end that has
/// one (the segment's interior lies in int(Q); only its rounded ends, or a rounded midpoint
/// of a segment grazing a wall, can fall outside).
/// \throws std::invalid_argument on tolerance ≤ 0 or sample_spacing ≤ 0;
/// std::out_of_range if `owner` returns an index ≥ robot_count other than kNoOwner;
/// std::logic_error if no point of a segment has an owner.
std::vector<FrontierShare> split_frontier(const std::vector<Polyline>& frontier,
                                          std::size_t robot_count, const OwnerFunction& owner,
                                          double tolerance, double sample_spacing = 0.05);

}  // namespace dcv
