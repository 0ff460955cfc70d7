// Geodesic distance over the tangent visibility graph of reflex vertices (Def. 2.5, Def. 4.1).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>

#include "dcv/maps/exact_orientation.h"
#include "geodesic/geodesic_impl.h"

namespace dcv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

GeodesicMap::Impl::Impl(const PolygonMap& map) : vis(map) {
  std::vector<Ring> all{map.boundary};
  all.insert(all.end(), map.obstacles.begin(), map.obstacles.end());
  rings = BandedRings(all);
  const auto& occ = vis.vertices();
  for (int k = 0; k < static_cast<int>(occ.size()); ++k) {
    if (occ[k].reflex) {
      node_occurrence.push_back(k);
      nodes.push_back(occ[k].p);
    }
  }
  n = static_cast<int>(nodes.size());
  // Tangent visibility graph: u–v is kept iff tangent at both ends (cheap, exact) and
  // visible (exact). Only such edges can be interior pieces of a shortest path.
  std::vector<std::vector<std::pair<int, double>>> adj(n);
  for (int u = 0; u < n; ++u) {
    for (int v = u + 1; v < n; ++v) {
      if (!tangent(u, nodes[v]) || !tangent(v, nodes[u])) continue;
      if (!vis.visible(nodes[u], nodes[v])) continue;
      const double len = dcv::distance(nodes[u], nodes[v]);
      adj[u].push_back({v, len});
      adj[v].push_back({u, len});
      ++edge_count;
    }
  }
  // All-pairs shortest paths: one Dijkstra per source.
  dist.assign(static_cast<std::size_t>(n) * n, kInf);
  pred.assign(static_cast<std::size_t>(n) * n, -1);
  using Item = std::pair<double, int>;
  for (int s = 0; s < n; ++s) {
    double* ds = dist.data() + static_cast<std::size_t>(s) * n;
    int* ps = pred.data() + static_cast<std::size_t>(s) * n;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    ds[s] = 0;
    heap.push({0.0, s});
    while (!heap.empty()) {
      auto [du, u] = heap.top();
      heap.pop();
      if (du > ds[u]) continue;
      for (auto [v, len] : adj[u]) {
        if (du + len < ds[v]) {
          ds[v] = du + len;
          ps[v] = u;
          heap.push({ds[v], v});
        }
      }
    }
  }
  dist_to.resize(dist.size());
  for (int s = 0; s < n; ++s) {
    for (int v = 0; v < n; ++v) dist_to[static_cast<std::size_t>(v) * n + s] = d(s, v);
  }
}

std::vector<std::pair<int, double>> GeodesicMap::Impl::visible_nodes(Vec2 x) const {
  std::vector<std::pair<int, double>> out;
  for (int v = 0; v < n; ++v) {
    if (tangent(v, x) && vis.visible(x, nodes[v])) out.push_back({v, dcv::distance(x, nodes[v])});
  }
  return out;
}

std::vector<int> GeodesicMap::Impl::node_path(int s, int v) const {
  std::vector<int> path;
  for (int w = v; w != -1; w = (w == s) ? -1 : pred[static_cast<std::size_t>(s) * n + w]) {
    path.push_back(w);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

GeodesicMap::Impl::Route GeodesicMap::Impl::route(Vec2 p, Vec2 q) const {
  if (vis.visible(p, q)) return {dcv::distance(p, q), true, -1, -1};
  std::vector<double> reach;
  std::vector<int> first;
  reach_from(p, reach, first);
  return route_via(reach, first, q);
}

void GeodesicMap::Impl::reach_from(Vec2 p, std::vector<double>& reach,
                                   std::vector<int>& first) const {
  reach.assign(n, kInf);
  first.assign(n, -1);
  for (auto [u, du] : visible_nodes(p)) {
    for (int w = 0; w < n; ++w) {
      const double l = du + d(u, w);
      if (l < reach[w]) reach[w] = l, first[w] = u;
    }
  }
}

GeodesicMap::Impl::Route GeodesicMap::Impl::route_via(const std::vector<double>& reach,
                                                      const std::vector<int>& first,
                                                      Vec2 q) const {
  // Candidates come off a min-heap in the order (length, index), the order a full sort
  // would give; the tangent and visibility tests run only on the candidates popped before
  // the answer (a handful), not on all n reflex vertices (sorting and testing all of them
  // was a third of a continuous orientation run on the depot map).
  thread_local std::vector<std::pair<double, int>> cands;
  cands.clear();
  for (int w = 0; w < n; ++w) {
    if (first[w] >= 0) cands.push_back({reach[w] + dcv::distance(nodes[w], q), w});
  }
  std::make_heap(cands.begin(), cands.end(), std::greater<>{});
  while (!cands.empty()) {
    std::pop_heap(cands.begin(), cands.end(), std::greater<>{});
    const auto [length, w] = cands.back();
    cands.pop_back();
    if (tangent(w, q) && vis.visible(q, nodes[w])) return {length, false, first[w], w};
  }
  return {kInf, false, -1, -1};
}

GeodesicMap::Impl::Route GeodesicMap::Impl::route_via_ordered(const std::vector<double>& reach,
                                                              const std::vector<int>& first,
                                                              const std::vector<int>& by_reach,
                                                              Vec2 q) const {
  // Lazy merge: a candidate w has length reach[w] + |w − q| ≥ reach[w], so the heap's top is
  // the cheapest of all once every node not yet pushed has reach[w] > top's length (strict:
  // they are then strictly longer, and the (length, index) order is the one of route_via).
  thread_local std::vector<std::pair<double, int>> heap;
  heap.clear();
  std::size_t next = 0;
  for (;;) {
    while (next < by_reach.size() && (heap.empty() || !(reach[by_reach[next]] > heap.front().first))) {
      const int w = by_reach[next++];
      heap.push_back({reach[w] + dcv::distance(nodes[w], q), w});
      std::push_heap(heap.begin(), heap.end(), std::greater<>{});
    }
    if (heap.empty()) return {kInf, false, -1, -1};
    std::pop_heap(heap.begin(), heap.end(), std::greater<>{});
    const auto [length, w] = heap.back();
    heap.pop_back();
    if (tangent(w, q) && vis.visible(q, nodes[w])) return {length, false, first[w], w};
  }
}

GeodesicMap::GeodesicMap(const PolygonMap& map) : impl_(std::make_unique<Impl>(map)) {}
GeodesicMap::~GeodesicMap() = default;
GeodesicMap::GeodesicMap(GeodesicMap&&) noexcept = default;
GeodesicMap& GeodesicMap::operator=(GeodesicMap&&) noexcept = default;

double GeodesicMap::distance(Vec2 p, Vec2 q) const {
  if (p == q) return 0.0;
  return impl_->route(p, q).length;
}

bool GeodesicMap::visible(Vec2 p, Vec2 q) const { return impl_->vis.visible(p, q); }

GeodesicSource::GeodesicSource(const GeodesicMap& map, Vec2 p) : map_(&map), p_(p) {
  map.impl().reach_from(p, reach_, first_);
  for (int w = 0; w < static_cast<int>(first_.size()); ++w) {
    if (first_[w] >= 0) by_reach_.push_back(w);
  }
  std::sort(by_reach_.begin(), by_reach_.end(), [this](int a, int b) {
    return reach_[a] < reach_[b] || (reach_[a] == reach_[b] && a < b);
  });
}

GeodesicSource::Start GeodesicSource::path_start(Vec2 q) const {
  const GeodesicMap::Impl& m = map_->impl();
  if (q == p_ || m.vis.visible(p_, q)) return {dcv::distance(p_, q), q};
  const GeodesicMap::Impl::Route r = m.route_via_ordered(reach_, first_, by_reach_, q);
  if (r.first < 0) return {kInf, {}};
  return {r.length, m.nodes[r.first]};
}

bool GeodesicSource::sees(Vec2 q) const {
  if (seen_known_ && seen_point_ == q) return seen_visible_;
  seen_visible_ = map_->impl().vis.visible(p_, q);
  seen_point_ = q;
  seen_known_ = true;
  return seen_visible_;
}

bool GeodesicSource::sees_all_of(Vec2 a, Vec2 b) const {
  const SegmentVisibility& vis = map_->impl().vis;
  constexpr std::size_t kMaxVertices = 64;  // the vertex scan below is linear
  if (vis.vertices().size() > kMaxVertices) return false;
  const Vec2 p = p_;
  const CGAL::Orientation turn = exact_orientation(p, a, b);
  if (turn == CGAL::COLLINEAR) return false;
  const CGAL::Orientation outer = CGAL::opposite(turn);
  if (!sees(a) || !sees(b) || !vis.visible(a, b)) return false;
  // A boundary edge meeting the triangle's interior would cross one of its sides properly
  // (none is blocked) or end inside the closed triangle: no vertex may lie there.
  const Vec2 lo{std::min({p.x, a.x, b.x}), std::min({p.y, a.y, b.y})};
  const Vec2 hi{std::max({p.x, a.x, b.x}), std::max({p.y, a.y, b.y})};
  for (const VertexOccurrence& v : vis.vertices()) {
    const Vec2 x = v.p;
    if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y) continue;
    if (x == p || x == a || x == b) continue;
    // Inside or on the closed triangle: on no side's outer side.
    if (exact_orientation(p, a, x) != outer && exact_orientation(a, b, x) != outer &&
        exact_orientation(b, p, x) != outer) {
      return false;
    }
  }
  return true;
}

std::vector<Vec2> GeodesicMap::shortest_path(Vec2 p, Vec2 q) const {
  if (p == q) return {p};
  const auto r = impl_->route(p, q);
  if (r.direct) return {p, q};
  if (r.first < 0) return {};
  std::vector<Vec2> path{p};
  for (int v : impl_->node_path(r.first, r.last)) path.push_back(impl_->nodes[v]);
  path.push_back(q);
  return path;
}

Vec2 GeodesicMap::first_direction(Vec2 p, Vec2 q) const {
  const auto path = shortest_path(p, q);
  if (path.size() < 2) return {0, 0};
  const Vec2 d = path[1] - path[0];
  const double len = norm(d);
  return len > 0 ? (1.0 / len) * d : Vec2{0, 0};
}

double GeodesicMap::diameter() const {
  const Impl& m = *impl_;
  // Distinct vertex positions of Q.
  std::vector<Vec2> verts;
  {
    std::map<std::pair<double, double>, bool> seen;
    for (const auto& v : m.vis.vertices()) {
      if (seen.try_emplace({v.p.x, v.p.y}, true).second) verts.push_back(v.p);
    }
  }
  const int nv = static_cast<int>(verts.size());
  std::vector<std::vector<std::pair<int, double>>> sees(nv);
  for (int a = 0; a < nv; ++a) sees[a] = m.visible_nodes(verts[a]);
  double best = 0;
  std::vector<double> reach(m.n);
  for (int a = 0; a < nv; ++a) {
    // reach[w] = shortest length from verts[a] to node w through the graph.
    std::fill(reach.begin(), reach.end(), kInf);
    for (auto [u, du] : sees[a]) {
      for (int w = 0; w < m.n; ++w) reach[w] = std::min(reach[w], du + m.d(u, w));
    }
    for (int b = a + 1; b < nv; ++b) {
      double via = kInf;  // an upper bound on d_g, exact unless a sees b directly
      for (auto [w, dw] : sees[b]) via = std::min(via, reach[w] + dw);
      if (via <= best) continue;  // d_g ≤ via ≤ best: cannot improve
      const double dg = m.vis.visible(verts[a], verts[b]) ? dcv::distance(verts[a], verts[b]) : via;
      if (dg < kInf) best = std::max(best, dg);
    }
  }
  return best;
}

const std::vector<Vec2>& GeodesicMap::reflex_vertices() const { return impl_->nodes; }
std::size_t GeodesicMap::graph_edge_count() const { return impl_->edge_count; }

}  // namespace dcv
