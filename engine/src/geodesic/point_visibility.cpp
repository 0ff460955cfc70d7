#include "geodesic/point_visibility.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>
#include <type_traits>
#include <utility>

#include "dcv/maps/exact_orientation.h"

namespace dcv {
namespace {

/// Up to this many boundary edges visible() tests them all instead of walking its grid.
constexpr std::size_t kScanAllEdges = 64;

/// Exact sign of cross(b − a, c − a): +1 left turn, −1 right turn, 0 collinear.
int orient(Vec2 a, Vec2 b, Vec2 c) { return static_cast<int>(exact_orientation(a, b, c)); }

// For collinear points the order along their line is that of the x-coordinates, or of
// the y-coordinates on a vertical line: comparisons of the input doubles, exact (CGAL's
// collinear_are_(strictly_)ordered_along_line compare the same way, behind a
// rounding-mode switch that cost more than the comparisons).

/// x lies strictly between a and b, given that a, x, b are collinear.
bool strictly_between(Vec2 a, Vec2 x, Vec2 b) {
  if (a.x < x.x) return x.x < b.x;
  if (x.x < a.x) return b.x < x.x;
  if (a.y < x.y) return x.y < b.y;
  if (x.y < a.y) return b.y < x.y;
  return false;  // x == a
}
/// x lies on the closed segment [a, b], given that a, x, b are collinear.
bool between(Vec2 a, Vec2 x, Vec2 b) {
  if (a.x < x.x) return !(b.x < x.x);
  if (x.x < a.x) return !(x.x < b.x);
  if (a.y < x.y) return !(b.y < x.y);
  if (x.y < a.y) return !(x.y < b.y);
  return true;  // x == a
}

}  // namespace

SegmentVisibility::SegmentVisibility(const PolygonMap& map) {
  static std::atomic<std::uint64_t> next_id{0};
  id_ = ++next_id;
  std::vector<const Ring*> rings{&map.boundary};
  for (const Ring& o : map.obstacles) rings.push_back(&o);
  for (const Ring* ring : rings) {
    const int base = static_cast<int>(vertices_.size());
    const int n = static_cast<int>(ring->size());
    for (int k = 0; k < n; ++k) {
      VertexOccurrence v;
      v.p = (*ring)[k];
      v.prev = base + (k + n - 1) % n;
      v.next = base + (k + 1) % n;
      vertices_.push_back(v);
    }
  }
  // Reflex test and coincidence groups (exact: coordinates compared as doubles, which is
  // exact equality of the input points).
  std::map<std::pair<double, double>, int> group_of;
  for (auto& v : vertices_) {
    v.reflex = orient(vertices_[v.prev].p, v.p, vertices_[v.next].p) < 0;
    auto [it, fresh] = group_of.try_emplace({v.p.x, v.p.y}, static_cast<int>(groups_.size()));
    if (fresh) groups_.emplace_back();
    v.group = it->second;
  }
  for (int k = 0; k < static_cast<int>(vertices_.size()); ++k) groups_[vertices_[k].group].push_back(k);

  // Grid: about four cells per edge over the bounding box.
  double x1 = -INFINITY, y1 = -INFINITY;
  x0_ = y0_ = INFINITY;
  for (const auto& v : vertices_) {
    x0_ = std::min(x0_, v.p.x), y0_ = std::min(y0_, v.p.y);
    x1 = std::max(x1, v.p.x), y1 = std::max(y1, v.p.y);
  }
  const double w = std::max(x1 - x0_, 1e-9), h = std::max(y1 - y0_, 1e-9);
  const double cells_wanted = 4.0 * static_cast<double>(vertices_.size());
  cell_ = std::sqrt(w * h / cells_wanted);
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_)));
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(nx_) * ny_);
  for (int e = 0; e < static_cast<int>(vertices_.size()); ++e) {
    for_cells_along(vertices_[e].p, vertices_[vertices_[e].next].p, 1,
                    [&](int cell) { bins[cell].push_back(e); });
  }
  cell_start_.assign(bins.size() + 1, 0);
  for (std::size_t c = 0; c < bins.size(); ++c) {
    cell_start_[c + 1] = cell_start_[c] + static_cast<int>(bins[c].size());
  }
  cell_edges_.reserve(cell_start_.back());
  for (const auto& b : bins) cell_edges_.insert(cell_edges_.end(), b.begin(), b.end());
  edge_boxes_.reserve(vertices_.size());
  for (const VertexOccurrence& v : vertices_) {
    const Vec2 a = v.p, b = vertices_[v.next].p;
    edge_boxes_.push_back({{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}});
  }
}

template <class Visit>
void SegmentVisibility::for_cells_along(Vec2 a, Vec2 b, int margin, Visit&& visit) const {
  // Row by row, the x-range of the segment inside the row, widened by `margin` cells.
  // The floating-point cell arithmetic is only a filter: insertion uses margin 1, so a
  // rounding error of less than a cell never hides an edge from a query.
  auto clampi = [](int v, int lo, int hi) { return std::max(lo, std::min(hi, v)); };
  const double ylo = std::min(a.y, b.y), yhi = std::max(a.y, b.y);
  const int r0 = clampi(static_cast<int>(std::floor((ylo - y0_) / cell_)) - margin, 0, ny_ - 1);
  const int r1 = clampi(static_cast<int>(std::floor((yhi - y0_) / cell_)) + margin, 0, ny_ - 1);
  const double dy = b.y - a.y;
  for (int r = r0; r <= r1; ++r) {
    const double ry0 = std::max(ylo, y0_ + r * cell_), ry1 = std::min(yhi, y0_ + (r + 1) * cell_);
    double xa, xb;
    if (dy == 0.0 || ry0 > ry1) {
      xa = std::min(a.x, b.x), xb = std::max(a.x, b.x);
    } else {
      const double ta = std::clamp((ry0 - a.y) / dy, 0.0, 1.0);
      const double tb = std::clamp((ry1 - a.y) / dy, 0.0, 1.0);
      xa = a.x + ta * (b.x - a.x), xb = a.x + tb * (b.x - a.x);
      if (xa > xb) std::swap(xa, xb);
    }
    const int c0 = clampi(static_cast<int>(std::floor((xa - x0_) / cell_)) - margin, 0, nx_ - 1);
    const int c1 = clampi(static_cast<int>(std::floor((xb - x0_) / cell_)) + margin, 0, nx_ - 1);
    for (int c = c0; c <= c1; ++c) {
      if constexpr (std::is_same_v<decltype(visit(0)), bool>) {
        if (visit(r * nx_ + c)) return;  // the visitor asked to stop
      } else {
        visit(r * nx_ + c);
      }
    }
  }
}

bool SegmentVisibility::cone_contains(int k, Vec2 x) const {
  const VertexOccurrence& v = vertices_[k];
  const Vec2 u = vertices_[v.prev].p, w = vertices_[v.next].p;
  const int turn = orient(u, v.p, w);
  const bool left_of_in = orient(u, v.p, x) >= 0;   // free side of the incoming edge
  const bool left_of_out = orient(v.p, w, x) >= 0;  // free side of the outgoing edge
  if (turn > 0) return left_of_in && left_of_out;   // convex corner: intersection
  if (turn < 0) return left_of_in || left_of_out;   // reflex corner: union
  return left_of_out;                               // straight: a half-plane
}

bool SegmentVisibility::vertex_passable(int k, Vec2 p, Vec2 q) const {
  const Vec2 v = vertices_[k].p;
  for (int o : groups_[vertices_[k].group]) {
    const bool ok_p = (v == p) || cone_contains(o, p);
    const bool ok_q = (v == q) || cone_contains(o, q);
    if (ok_p && ok_q) return true;
  }
  return false;
}

bool SegmentVisibility::tangent_at(int k, Vec2 x) const {
  const VertexOccurrence& v = vertices_[k];
  const int s1 = orient(x, v.p, vertices_[v.prev].p);
  const int s2 = orient(x, v.p, vertices_[v.next].p);
  return s1 * s2 >= 0;
}

bool SegmentVisibility::visible(Vec2 p, Vec2 q) const {
  if (p == q) return true;
  // An edge binned in several cells along [p, q] is tested once: a per-thread stamp per
  // edge marks the edges seen in this query (collecting, sorting and deduplicating the
  // candidates instead was 40 % of a run on a 3000-vertex map; testing repeats was 15 %
  // slower on the four-room map, whose long walls lie in many cells).
  thread_local std::vector<std::uint32_t> stamp;
  thread_local std::uint32_t generation = 0;
  if (stamp.size() < vertices_.size()) stamp.resize(vertices_.size(), 0);
  if (++generation == 0) {  // wrapped around: forget every old mark
    std::fill(stamp.begin(), stamp.end(), 0);
    generation = 1;
  }
  const Vec2 box_lo{std::min(p.x, q.x), std::min(p.y, q.y)};
  const Vec2 box_hi{std::max(p.x, q.x), std::max(p.y, q.y)};
  // Disjoint bounding boxes: the closed segments cannot meet (comparisons of the input
  // coordinates, exact). Most edges near [p, q] are rejected here.
  const auto apart = [&](int e) {
    const EdgeBox& b = edge_boxes_[e];
    return b.hi.x < box_lo.x || b.lo.x > box_hi.x || b.hi.y < box_lo.y || b.lo.y > box_hi.y;
  };
  const auto blocks = [&](int e) {
    if (stamp[e] == generation) return false;  // tested already in this query
    stamp[e] = generation;
    if (apart(e)) return false;
    const Vec2 a = vertices_[e].p, b = vertices_[vertices_[e].next].p;
    const int o1 = orient(p, q, a), o2 = orient(p, q, b);
    if (o1 == o2 && o1 != 0) return false;  // edge strictly on one side of the line pq
    const int o3 = orient(a, b, p), o4 = orient(a, b, q);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
    // The segment meets vertex a (its own edge e represents it): it must pass through
    // a free cone there. Vertex b is handled by the edge that starts at b.
    if (o1 == 0 && between(p, a, q) && !vertex_passable(e, p, q)) return true;
    // An endpoint inside the edge: the other endpoint must lie on the free (left) side.
    if (o3 == 0 && strictly_between(a, p, b) && o4 < 0) return true;
    if (o4 == 0 && strictly_between(a, q, b) && o3 < 0) return true;
    return false;
  };
  // The edge that blocked this thread's last hidden query of this map is tried first: the
  // hidden candidates of one distance query (and of the next, nearby, query) are mostly
  // behind the same wall. blocks(e) is the walk's own exact test, and an edge it accepts
  // meets [p, q], so the answer is the walk's. The hint is keyed by the map's id, not its
  // address: a map destroyed and another built at its address must not read the first
  // one's edge index.
  thread_local std::uint64_t last_map = 0;
  thread_local int last_blocker = -1;
  if (last_map == id_ && blocks(last_blocker)) return false;
  bool blocked = false;
  int blocker = -1;
  if (vertices_.size() <= kScanAllEdges) {
    // A small map: every edge, each rejected by its bounding box in a few comparisons,
    // costs less than walking the grid.
    for (int e = 0; !blocked && e < static_cast<int>(vertices_.size()); ++e) {
      if (apart(e)) continue;
      blocked = blocks(e);
      if (blocked) blocker = e;
    }
    if (blocked) last_map = id_, last_blocker = blocker;
    return !blocked;
  }
  for_cells_along(p, q, 0, [&](int cell) {
    for (int k = cell_start_[cell]; !blocked && k < cell_start_[cell + 1]; ++k) {
      blocked = blocks(cell_edges_[k]);
      if (blocked) blocker = cell_edges_[k];
    }
    return blocked;
  });
  if (blocked) last_map = id_, last_blocker = blocker;
  return !blocked;
}

}  // namespace dcv
