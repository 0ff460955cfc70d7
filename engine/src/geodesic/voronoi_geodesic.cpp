// Geodesic Voronoi membership (Def. 2.12) and the radial Voronoi restriction ρ_vor.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "dcv/engine/geodesic/voronoi.h"
#include "geodesic/geodesic_impl.h"

namespace dcv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Owner search with the Euclidean shortcut: d_g(p_j, q) ≥ |p_j − q|, so once the next
/// robot in Euclidean order is farther than the best geodesic distance found (or equally
/// far with a higher index), no later robot can win. Ties go to the lowest index.
template <class GeodesicDistance>
int owner_search(Vec2 q, const std::vector<Vec2>& robots, GeodesicDistance&& dg) {
  const int n = static_cast<int>(robots.size());
  std::vector<double> euclid(n);
  std::vector<int> order(n);
  for (int j = 0; j < n; ++j) euclid[j] = distance(robots[j], q), order[j] = j;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return euclid[a] < euclid[b] || (euclid[a] == euclid[b] && a < b);
  });
  double best = kInf;
  int best_j = -1;
  for (int j : order) {
    if (euclid[j] > best) break;
    if (euclid[j] == best && j > best_j) continue;  // can at most tie, and loses the tie
    const double d = dg(j);
    if (d < best || (d == best && j < best_j)) best = d, best_j = j;
  }
  return best_j;
}

}  // namespace

int owner(const GeodesicMap& map, Vec2 q, const std::vector<Vec2>& robots) {
  return owner_search(q, robots, [&](int j) { return map.distance(robots[j], q); });
}

GeodesicVoronoi::GeodesicVoronoi(const GeodesicMap& map, std::vector<Vec2> robots)
    : map_(&map),
      robots_(std::move(robots)),
      fields_(robots_.size()),
      built_(std::make_unique<std::once_flag[]>(robots_.size())) {}

const SegmentDistanceField& GeodesicVoronoi::field(int j) const {
  const auto k = static_cast<std::size_t>(j);
  std::call_once(built_[k], [&] {
    fields_[k].emplace(*map_, std::vector<Segment2>{{robots_[k], robots_[k]}});
  });
  return *fields_[k];
}

double GeodesicVoronoi::distance(int j, Vec2 q) const {
  const Vec2 r = robots_.at(static_cast<std::size_t>(j));
  if (q == r) return 0.0;
  // The fast path of SegmentDistanceField::query for the point source {r}, with the same
  // arithmetic (so the same double): q sees r.
  if (map_->impl().vis.visible(q, r)) {
    const double dx = q.x - r.x, dy = q.y - r.y;
    return std::sqrt(dx * dx + dy * dy);
  }
  return field(j).distance(q);
}

int GeodesicVoronoi::owner(Vec2 q) const {
  return owner_search(q, robots_, [&](int j) { return distance(j, q); });
}

std::vector<VoronoiAnchor> GeodesicVoronoi::anchors(int i) const {
  const GeodesicMap::Impl& m = map_->impl();
  const Vec2 pi = robots_.at(static_cast<std::size_t>(i));
  std::vector<VoronoiAnchor> out;
  for (int j = 0; j < static_cast<int>(robots_.size()); ++j) {
    if (j == i) continue;
    const Vec2 pj = robots_[j];
    if (pj == pi) continue;  // coincident robots: handled by the tie rule, no bisector
    out.push_back({j, pj, 0.0});
    for (int v = 0; v < m.n; ++v) {
      if (m.nodes[v] == pj) continue;
      const double offset = distance(j, m.nodes[v]);
      if (offset < dcv::distance(m.nodes[v], pi)) out.push_back({j, m.nodes[v], offset});
    }
  }
  return out;
}

double GeodesicVoronoi::voronoi_radius(int i, const std::vector<VoronoiAnchor>& anchors,
                                       double theta, double t_max, int* active) const {
  const GeodesicMap::Impl& m = map_->impl();
  const Vec2 pi = robots_.at(static_cast<std::size_t>(i));
  const Vec2 u{std::cos(theta), std::sin(theta)};
  std::vector<std::pair<double, int>> roots;
  for (int k = 0; k < static_cast<int>(anchors.size()); ++k) {
    const double t = radial_distance(anchors[k].bound(), pi, u);
    if (t <= t_max) roots.push_back({t, k});
  }
  std::sort(roots.begin(), roots.end());
  for (auto [t, k] : roots) {
    if (m.vis.visible(pi + t * u, anchors[k].anchor)) {
      if (active) *active = k;
      return t;
    }
  }
  if (active) *active = -1;
  return t_max;
}

double GeodesicVoronoi::voronoi_radius_by_bisection(int i, double theta, double t_max,
                                                   double tolerance) const {
  const Vec2 pi = robots_.at(static_cast<std::size_t>(i));
  const Vec2 u{std::cos(theta), std::sin(theta)};
  // f(t) = t − min_{j≠i} d_g(p_j, p_i + t u) is nondecreasing (d_g 1-Lipschitz, the ray is
  // visible from p_i so d_g(p_i, ·) = t on it); V_i on the ray is {f ≤ 0}.
  auto inside = [&](double t) {
    const Vec2 q = pi + t * u;
    for (int j = 0; j < static_cast<int>(robots_.size()); ++j) {
      if (j == i) continue;
      const double dj = distance(j, q);
      if (dj < t || (dj == t && j < i)) return false;
    }
    return true;
  };
  if (inside(t_max)) return t_max;
  double lo = 0, hi = t_max;
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace dcv
