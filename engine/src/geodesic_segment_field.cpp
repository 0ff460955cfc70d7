// The modified distance transform of Remark 4.1: geodesic distance to a set of segments.
#include <algorithm>
#include <cmath>
#include <limits>

#include "geodesic_impl.h"

namespace dcv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 nearest_on_segment(const Segment2& s, Vec2 q) {
  const Vec2 ab = s.b - s.a;
  const double len2 = dot(ab, ab);
  if (len2 == 0.0) return s.a;
  const double t = std::clamp(dot(q - s.a, ab) / len2, 0.0, 1.0);
  if (t == 0.0) return s.a;
  if (t == 1.0) return s.b;
  return s.a + t * ab;
}

/// A candidate end of the last path segment, cheapest first. `node` ≥ 0: via that reflex
/// vertex; otherwise straight to `point` on segment `segment` (`nearest` marks the
/// segment's nearest point, whose failure brings in the two endpoints).
struct Candidate {
  double length;
  Vec2 point;
  int segment;
  int node;
  bool nearest;
};
struct Later {
  bool operator()(const Candidate& a, const Candidate& b) const { return a.length > b.length; }
};

/// Shortest straight connection from x to the segments, among the candidates visible from
/// x (and, if `bend_node` ≥ 0, tangent at that node), plus the node candidates already in
/// `heap`. Returns the winning candidate, or one with length +∞.
template <class Accept>
Candidate cheapest_visible(std::vector<Candidate>& heap, const std::vector<Segment2>& segs,
                           Vec2 x, Accept&& accept) {
  std::make_heap(heap.begin(), heap.end(), Later{});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), Later{});
    const Candidate c = heap.back();
    heap.pop_back();
    if (accept(c)) return c;
    if (c.nearest) {
      // The nearest point is hidden or unusable: the endpoints are the remaining straight
      // candidates of this segment (an occlusion point is reached via a reflex vertex).
      for (Vec2 e : {segs[c.segment].a, segs[c.segment].b}) {
        if (e == c.point) continue;
        heap.push_back({dcv::distance(x, e), e, c.segment, -1, false});
        std::push_heap(heap.begin(), heap.end(), Later{});
      }
    }
  }
  return {kInf, {}, -1, -1, false};
}

}  // namespace

SegmentDistanceField::SegmentDistanceField(const GeodesicMap& map, std::vector<Segment2> segments)
    : map_(&map), segments_(std::move(segments)) {
  const GeodesicMap::Impl& m = map.impl();
  // Straight part: for every reflex vertex w, the shortest visible straight connection to a
  // segment that leaves w tangentially (a path that bends at w does so).
  std::vector<double> init(m.n, kInf);
  std::vector<Vec2> init_target(m.n);
  std::vector<int> init_segment(m.n, -1);
  std::vector<Candidate> heap;
  for (int w = 0; w < m.n; ++w) {
    const Vec2 x = m.nodes[w];
    heap.clear();
    for (int s = 0; s < static_cast<int>(segments_.size()); ++s) {
      const Vec2 y = nearest_on_segment(segments_[s], x);
      heap.push_back({dcv::distance(x, y), y, s, -1, true});
    }
    const Candidate c = cheapest_visible(heap, segments_, x, [&](const Candidate& c) {
      return m.tangent(w, c.point) && m.vis.visible(x, c.point);
    });
    init[w] = c.length, init_target[w] = c.point, init_segment[w] = c.segment;
  }
  // Multi-source step over the reflex graph (its all-pairs table): D(v) = min_w d(v,w)+init(w).
  node_distance_.assign(m.n, kInf);
  node_target_.assign(m.n, Vec2{});
  node_segment_.assign(m.n, -1);
  for (int v = 0; v < m.n; ++v) {
    for (int w = 0; w < m.n; ++w) {
      const double l = m.d(v, w) + init[w];
      if (l < node_distance_[v]) {
        node_distance_[v] = l, node_target_[v] = init_target[w], node_segment_[v] = init_segment[w];
      }
    }
  }
}

SegmentDistance SegmentDistanceField::query(Vec2 q) const {
  const GeodesicMap::Impl& m = map_->impl();
  std::vector<Candidate> heap;
  heap.reserve(segments_.size() + m.n + 8);
  for (int s = 0; s < static_cast<int>(segments_.size()); ++s) {
    const Vec2 y = nearest_on_segment(segments_[s], q);
    heap.push_back({dcv::distance(q, y), y, s, -1, true});
  }
  for (int v = 0; v < m.n; ++v) {
    if (node_distance_[v] < kInf) {
      heap.push_back({node_distance_[v] + dcv::distance(q, m.nodes[v]), m.nodes[v], -1, v, false});
    }
  }
  const Candidate c = cheapest_visible(heap, segments_, q, [&](const Candidate& c) {
    if (c.node >= 0) return m.tangent(c.node, q) && m.vis.visible(q, c.point);
    return m.vis.visible(q, c.point);
  });
  if (c.length == kInf) return {kInf, {}, {}, -1};
  if (c.node >= 0) return {c.length, node_target_[c.node], c.point, node_segment_[c.node]};
  return {c.length, c.point, c.point, c.segment};
}

}  // namespace dcv
