#pragma once
/// \file
/// Geodesic distance in an allowable environment Q (Def. 2.5), exact path structure.
///
/// Shortest paths in a polygonal domain bend only at reflex vertices of Q (interior angle
/// in Q > π). `GeodesicMap` precomputes, once per map, the tangent visibility graph of the
/// reflex vertices (an edge u–v exists iff the segment is visible and the line uv is
/// tangent to ∂Q at both u and v — only such edges can carry a shortest path) and all-pairs
/// shortest paths over it. Visibility and tangency are decided with exact predicates on the
/// double input; lengths are sums of √(dx² + dy²) in double (`distance`, vec2.h;
/// relative error ~1e-15 per segment). See docs/geodesic-distance.md.
///
/// Points are expected in the closure of Q. A point outside Q gets no guarantee; if no path
/// is found, distances are +∞.

#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "dcv/engine/geodesic/arc_runs.h"
#include "dcv/engine/geodesic/segment2.h"
#include "dcv/maps/polygon_map.h"

namespace dcv {

class GeodesicMap {
 public:
  /// Builds the reflex-vertex visibility graph and its all-pairs shortest paths:
  /// O(n²) memory and O(n² log n) time in the number n of reflex vertices (n = 1024:
  /// ~12 MB). The map must satisfy the PolygonMap invariants.
  explicit GeodesicMap(const PolygonMap& map);
  ~GeodesicMap();
  GeodesicMap(GeodesicMap&&) noexcept;
  GeodesicMap& operator=(GeodesicMap&&) noexcept;
  GeodesicMap(const GeodesicMap&) = delete;
  GeodesicMap& operator=(const GeodesicMap&) = delete;

  /// d_g(p, q), the length of the shortest path from p to q in the closure of Q (Def. 2.5).
  double distance(Vec2 p, Vec2 q) const;
  /// The shortest path p, v_1, …, v_k, q (v_i reflex vertices); {p} if p == q; empty if
  /// no path exists.
  std::vector<Vec2> shortest_path(Vec2 p, Vec2 q) const;
  /// e(p, q) of Def. 4.1: unit vector along the first segment of the shortest path from p
  /// to q; the zero vector if p == q or no path exists.
  Vec2 first_direction(Vec2 p, Vec2 q) const;
  /// max over all pairs of vertices of Q of d_g. For a simple polygon (no obstacles) this is
  /// the geodesic diameter diam Q of Def. 2.5 (attained at two vertices); with obstacles the
  /// diameter may be attained at interior points, and this value is a lower bound.
  /// Computed on each call (no cache): O(V·k·n) for V vertices, k visible reflex vertices.
  double diameter() const;

  /// Exact visibility: the closed segment [p, q] lies in the closure of Q. Grazing a
  /// vertex and running along a wall count as visible.
  bool visible(Vec2 p, Vec2 q) const;

  /// The reflex vertices (one entry per ring occurrence with a reflex local angle).
  const std::vector<Vec2>& reflex_vertices() const;
  /// Number of edges of the tangent visibility graph.
  std::size_t graph_edge_count() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Shortest paths from one fixed source p to many targets q (the frontier nodes of the
/// orientation objective (4.49), all seen from the same robot): the reflex vertices visible
/// from p and the graph distances through them are computed once, so a query costs one
/// visibility test when q is visible from p and otherwise the tangent candidates at q,
/// cheapest first, until one is visible — the same answer as GeodesicMap::shortest_path.
/// Keeps a pointer to `map`, which must outlive it.
class GeodesicSource {
 public:
  GeodesicSource(const GeodesicMap& map, Vec2 p);

  struct Start {
    double length = 0.0;  ///< d_g(p, q); +∞ if no path
    Vec2 first{};         ///< the first point after p on the path: q itself, or a reflex vertex
  };
  /// d_g(p, q) and the end of the first path segment (Def. 4.1: e(p, q) points at it).
  Start path_start(Vec2 q) const;
  Vec2 source() const { return p_; }
  /// A sufficient, exact test that the source sees every point of the segment [a, b] (a
  /// and b in the closure of Q): it sees a and b, a sees b, and no vertex of ∂Q lies in the
  /// closed triangle (source, a, b) other than its corners, so the triangle lies in the
  /// closure of Q. false means "not shown" (tested on maps of at most 64 vertices only;
  /// larger maps always answer false). It remembers whether the source sees the last b it
  /// tested: the segments of a polyline, tested in order, share their ends.
  bool sees_all_of(Vec2 a, Vec2 b) const;

 private:
  /// Whether the source sees q, by one visibility test or by the remembered answer for q.
  bool sees(Vec2 q) const;

  const GeodesicMap* map_;
  Vec2 p_;
  mutable Vec2 seen_point_{};       ///< the last end tested by sees_all_of
  mutable bool seen_known_ = false;
  mutable bool seen_visible_ = false;
  std::vector<double> reach_;  ///< per reflex node w: min over u visible from p of |p−u| + d(u, w)
  std::vector<int> first_;     ///< the u attaining it (−1 if unreachable)
  std::vector<int> by_reach_;  ///< the reachable nodes ordered by (reach_, index)
};

/// Result of a distance query to a set of segments.
struct SegmentDistance {
  double distance = 0;  ///< d_g(q, segments); +∞ if there are no segments or no path
  Vec2 nearest{};       ///< a point of the segments at geodesic distance `distance` from q
  Vec2 first_waypoint{};///< first point after q on the shortest path (nearest, or a reflex vertex)
  int segment = -1;     ///< index of the segment holding `nearest`; −1 if none
};

/// The "modified distance transform" of Remark 4.1: d_g(q, s) for a fixed set of segments s
/// (a frontier snapshot). Construction runs the multi-source shortest-path step once over the
/// reflex graph, D(v) = d_g(v, s) along paths that bend at v; a query is then
///   d_g(q, s) = min( min_σ |q − x_σ| over x_σ ∈ {nearest point of σ, endpoints of σ} visible
///                    from q,  min_v D(v) + |q − v| over reflex v visible from q ),
/// evaluated nearest candidate first so that usually one visibility test decides; the
/// segments are reached through a bounding-box hierarchy in order of their boxes' distance,
/// so a query touches O(log |s|) segments when the nearest one is visible. Exact in
/// structure; the nearest interior point of a segment is a rounded construction, so the
/// returned distance has an absolute error of a few ulp of the coordinates.
/// Keeps a pointer to `map`, which must outlive the field. Immutable and thread-safe.
class SegmentDistanceField {
 public:
  SegmentDistanceField(const GeodesicMap& map, std::vector<Segment2> segments);

  /// d_g(q, segments), the nearest point and the first waypoint.
  SegmentDistance query(Vec2 q) const;
  double distance(Vec2 q) const { return query(q).distance; }

  const std::vector<Segment2>& segments() const { return segments_; }

  /// d_g(q, segments) for many q near one point (the density evaluations of one centroid,
  /// all within r̄ of the robot): the segments that can be Euclidean-nearest to a q within
  /// `radius` of `center` are found once (those within D + 2·radius of `center`, D its
  /// Euclidean distance to the segments), and each query scans only them before the
  /// visibility test of query(). The same distance as distance(q) (an exact tie between two
  /// different nearest points aside); a q farther than `radius` from `center` is answered
  /// by distance(q). Keeps a pointer to the field.
  class Near {
   public:
    double distance(Vec2 q) const;
    std::size_t candidate_count() const { return arcs_.candidate_count(); }
    /// Candidates grouped into arcs of one circle (the rest are scanned one by one).
    std::size_t chords_in_arcs() const { return arcs_.chords_in_runs(); }

   private:
    friend class SegmentDistanceField;
    const SegmentDistanceField* field_ = nullptr;
    Vec2 center_{};
    double radius_ = 0.0;
    /// The candidates (the segments within D + 2·radius of center_), chords of one circle
    /// or line grouped by angle, each with its distance to center_ less a margin.
    ArcRuns arcs_;
    double clear_ = 0.0;           ///< the open disk B(center_, clear_) holds no wall
    /// Every segment not among the candidates is farther than this from center_.
    double outside_ = 0.0;
    /// d_g(q, segments) when q does not see its Euclidean-nearest point: the search of
    /// `query` over the candidates and the reflex vertices, which hands over to `query`
    /// only if the answer could lie beyond the candidates.
    double hidden_distance(Vec2 q, double delta) const;
  };
  /// `clear`: a radius such that the open disk B(center, clear) contains no point of ∂Q
  /// (e.g. ContractedVisibility::boundary_distance(center) shrunk by its rounding margin;
  /// 0 if unknown). A query point and a nearest segment point both inside that disk see
  /// each other (the disk is convex and free), which spares the exact visibility test.
  Near near(Vec2 center, double radius, double clear = 0.0) const;

  /// Node of the static bounding-box hierarchy over the segments that lets a query visit
  /// the segments nearest first instead of scanning them all (leaf: `left` < 0, segments
  /// order_[first, first + count)).
  struct BoxNode {
    Vec2 lo, hi;
    int first = 0, count = 0, left = -1, right = -1;
  };

 private:
  struct Straight {
    double length;
    Vec2 point;
    int segment;
  };
  Straight nearest_straight(Vec2 x) const;
  /// d_g(q, segments) once the Euclidean-nearest segment point is known (query's tail).
  SegmentDistance from_nearest(Vec2 q, const Straight& nearest) const;
  template <class Accept>
  SegmentDistance nearest_accepted(Vec2 x, bool with_nodes, Accept&& accept,
                                   double cutoff = std::numeric_limits<double>::infinity()) const;

  const GeodesicMap* map_;
  std::vector<Segment2> segments_;
  std::vector<BoxNode> boxes_;         ///< boxes_[0] is the root (empty if no segments)
  std::vector<int> order_;             ///< segment indices in leaf order
  /// The same kind of hierarchy over the reflex vertices with finite D(v) (leaf vertices
  /// node_order_[first, first + count)), with the least D(v) of each box: min D + |x − box|
  /// bounds every via-vertex candidate in the box from below, so a query opens only the
  /// boxes that can hold its answer.
  /// They are built on the first query that needs them (ensure_via).
  mutable std::vector<BoxNode> node_boxes_;        ///< node_boxes_[0] is the root (empty if none)
  mutable std::vector<double> node_box_distance_;  ///< per node box: the least D(v) inside
  mutable std::vector<int> node_order_;    ///< reflex vertices with finite D(v), in leaf order
  mutable std::vector<double> node_distance_;  ///< D(v) per reflex vertex
  mutable std::vector<Vec2> node_target_;      ///< nearest segment point reached from v
  mutable std::vector<int> node_segment_;      ///< its segment index
  std::unique_ptr<std::once_flag> via_built_;
  void ensure_via() const;
  void build_via() const;
};

}  // namespace dcv
