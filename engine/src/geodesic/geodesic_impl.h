#pragma once
/// \file
/// Private state of dcv::GeodesicMap, shared by the geodesic and Voronoi translation units.

#include <utility>
#include <vector>

#include "dcv/engine/geodesic/geodesic.h"
#include "dcv/maps/point_location.h"
#include "geodesic/point_visibility.h"

namespace dcv {

struct GeodesicMap::Impl {
  explicit Impl(const PolygonMap& map);

  SegmentVisibility vis;
  BandedRings rings;  ///< Q's rings, for the exact side of a query point
  std::vector<int> node_occurrence;  ///< reflex node → vertex occurrence
  std::vector<Vec2> nodes;           ///< reflex node positions
  int n = 0;
  std::size_t edge_count = 0;
  /// All-pairs shortest paths over the tangent visibility graph: dist[s*n+v], and
  /// pred[s*n+v] = predecessor of v on the path from s (−1 at s or if unreachable).
  std::vector<double> dist;
  std::vector<int> pred;
  /// The transpose, dist_to[w*n+v] = dist[v*n+w] (the same doubles; Dijkstra's sums from v
  /// and from w may differ in the last bit): a column of dist read as a contiguous row.
  std::vector<double> dist_to;

  double d(int s, int v) const { return dist[static_cast<std::size_t>(s) * n + v]; }
  /// d(v, w) for every v, contiguous: row w of dist_to.
  const double* d_to(int w) const { return dist_to.data() + static_cast<std::size_t>(w) * n; }
  /// The line x–node is tangent to ∂Q at the node (a path may bend there).
  bool tangent(int node, Vec2 x) const { return vis.tangent_at(node_occurrence[node], x); }
  /// Reflex nodes v visible from x with the segment x–v tangent at v, with |x − v|.
  std::vector<std::pair<int, double>> visible_nodes(Vec2 x) const;
  /// Node sequence s, …, v of the shortest graph path (inclusive).
  std::vector<int> node_path(int s, int v) const;

  /// Shortest route p → q: direct, or p → nodes[first] ⇝ nodes[last] → q.
  struct Route {
    double length;
    bool direct;
    int first;
    int last;
  };
  Route route(Vec2 p, Vec2 q) const;
  /// Graph distances from p through the reflex nodes p sees: reach[w] = min over visible u of
  /// |p − u| + d(u, w), first[w] the u attaining it (−1: unreachable).
  void reach_from(Vec2 p, std::vector<double>& reach, std::vector<int>& first) const;
  /// The route to q (not visible from the source) given reach_from(source): last nodes w
  /// tangent towards q, cheapest first (ties by index); the first one q sees ends the
  /// search, every later candidate being at least as long. length +∞ if none.
  Route route_via(const std::vector<double>& reach, const std::vector<int>& first, Vec2 q) const;
  /// The same route, given also the reachable nodes ordered by (reach, index): candidates
  /// are generated in that order and only while they can still be the cheapest, so a
  /// query near the source touches the few nodes with small reach, not all n.
  Route route_via_ordered(const std::vector<double>& reach, const std::vector<int>& first,
                          const std::vector<int>& by_reach, Vec2 q) const;
};

}  // namespace dcv
