#pragma once
// Independent brute force for geodesic tests: a dense visibility graph over ALL vertices of
// Q with a plain double-precision visibility test (valid for maps in general position or
// axis-aligned walls, as used in the tests) and Dijkstra. No engine code.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dcv/maps/polygon_map.h"
#include "support/library_maps.h"

namespace dcv::testing_geodesic {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline PolygonMap four_rooms() { return test::library_map("four_rooms_15x10"); }

// ---------------------------------------------------------------- brute force

inline double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }
inline int sgn(double v) { return (v > 0) - (v < 0); }

struct Brute {
  std::vector<Vec2> verts;
  std::vector<std::pair<Vec2, Vec2>> edges;
  std::vector<std::vector<double>> vv;  // vertex–vertex visible lengths (kInf if hidden)

  explicit Brute(const PolygonMap& m, bool with_graph = true) {
    std::vector<const Ring*> rings{&m.boundary};
    for (const auto& o : m.obstacles) rings.push_back(&o);
    for (const Ring* r : rings) {
      for (std::size_t k = 0; k < r->size(); ++k) {
        verts.push_back((*r)[k]);
        edges.push_back({(*r)[k], (*r)[(k + 1) % r->size()]});
      }
    }
    if (!with_graph) return;
    const std::size_t n = verts.size();
    vv.assign(n, std::vector<double>(n, kInf));
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        if (visible(verts[a], verts[b])) vv[a][b] = vv[b][a] = distance(verts[a], verts[b]);
      }
    }
  }

  bool on_edge(Vec2 x) const {
    for (auto [a, b] : edges) {
      if (orient(a, b, x) == 0 && std::min(a.x, b.x) <= x.x && x.x <= std::max(a.x, b.x) &&
          std::min(a.y, b.y) <= x.y && x.y <= std::max(a.y, b.y)) {
        return true;
      }
    }
    return false;
  }
  bool inside(Vec2 x) const {  // crossing number over all rings (even-odd)
    bool in = false;
    for (auto [a, b] : edges) {
      if ((a.y > x.y) != (b.y > x.y) && x.x < a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
    return in;
  }
  bool is_edge(Vec2 p, Vec2 q) const {
    for (auto [a, b] : edges) {
      if ((a == p && b == q) || (a == q && b == p)) return true;
    }
    return false;
  }
  /// [p, q] ⊂ closure(Q): no proper crossing, and between consecutive boundary contacts
  /// the segment's midpoints are in Q or on a wall.
  bool visible(Vec2 p, Vec2 q) const {
    if (is_edge(p, q)) return true;
    std::vector<double> ts{0.0, 1.0};
    const Vec2 d = q - p;
    for (auto [a, b] : edges) {
      const int o1 = sgn(orient(p, q, a)), o2 = sgn(orient(p, q, b));
      const int o3 = sgn(orient(a, b, p)), o4 = sgn(orient(a, b, q));
      if (o1 * o2 < 0 && o3 * o4 < 0) return false;
      for (Vec2 v : {a, b}) {
        if (sgn(orient(p, q, v)) == 0) {
          const double t = dot(v - p, d) / dot(d, d);
          if (t > 0 && t < 1) ts.push_back(t);
        }
      }
    }
    std::sort(ts.begin(), ts.end());
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      if (ts[k + 1] == ts[k]) continue;
      const Vec2 mid = p + (0.5 * (ts[k] + ts[k + 1])) * d;
      if (!inside(mid) && !on_edge(mid)) return false;
    }
    return true;
  }

  /// Dijkstra over {p} ∪ vertices ∪ {q}.
  double distance_pq(Vec2 p, Vec2 q) const {
    if (visible(p, q)) return dcv::distance(p, q);
    const std::size_t n = verts.size();
    std::vector<double> dist(n, kInf), to_q(n, kInf);
    for (std::size_t v = 0; v < n; ++v) {
      if (visible(p, verts[v])) dist[v] = dcv::distance(p, verts[v]);
      if (visible(verts[v], q)) to_q[v] = dcv::distance(verts[v], q);
    }
    std::vector<bool> done(n, false);
    double best = kInf;
    for (std::size_t it = 0; it < n; ++it) {
      std::size_t u = n;
      for (std::size_t v = 0; v < n; ++v) {
        if (!done[v] && dist[v] < kInf && (u == n || dist[v] < dist[u])) u = v;
      }
      if (u == n) break;
      done[u] = true;
      best = std::min(best, dist[u] + to_q[u]);
      for (std::size_t v = 0; v < n; ++v) dist[v] = std::min(dist[v], dist[u] + vv[u][v]);
    }
    return best;
  }
};

inline std::vector<Vec2> random_points(const Brute& b, int count, std::uint64_t seed) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (Vec2 v : b.verts) x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::vector<Vec2> pts;
  while (static_cast<int>(pts.size()) < count) {
    const Vec2 p{ux(rng), uy(rng)};
    if (b.inside(p)) pts.push_back(p);
  }
  return pts;
}

}  // namespace dcv::testing_geodesic
