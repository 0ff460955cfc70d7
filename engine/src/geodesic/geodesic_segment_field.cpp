// The modified distance transform of Remark 4.1: geodesic distance to a set of segments.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <tuple>

#include "geodesic/geodesic_impl.h"

namespace dcv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLeafSize = 4;
/// Near's hidden search takes up to this many reflex vertices into its heap at once; with
/// more it leaves the query to query() and its vertex hierarchy.
constexpr std::size_t kDirectNodes = 32;

/// Euclidean length without hypot's overflow guard (map coordinates are metres, far from
/// overflow); this is the innermost operation of every density evaluation.
double length(Vec2 a, Vec2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// Distance from q to the axis-aligned box [lo, hi]: a lower bound of the distance to
/// anything inside it.
double box_distance(const SegmentDistanceField::BoxNode& b, Vec2 q) {
  const double dx = std::max({b.lo.x - q.x, 0.0, q.x - b.hi.x});
  const double dy = std::max({b.lo.y - q.y, 0.0, q.y - b.hi.y});
  return std::sqrt(dx * dx + dy * dy);
}

/// An entry of the best-first search, cheapest first: a box of the hierarchy (`box` ≥ 0,
/// `length` a lower bound), a reflex vertex (`node` ≥ 0, length D(v) + |x − v|), or a
/// straight connection to `point` on segment `segment` (`nearest` marks the segment's
/// nearest point, whose failure brings in the two endpoints).
struct Entry {
  double length;
  Vec2 point;
  int segment;
  int node;
  int box;
  bool nearest;
  int node_box = -1;  ///< ≥ 0: a box of the reflex-vertex hierarchy (`length` a lower bound)
};
/// Heap order: shortest first; at equal length the boxes first (so every candidate of that
/// length is in the heap before one is taken), then the candidates by (point, vertex,
/// segment), largest first: an exact tie (a robot on a symmetry axis of the map) has one
/// answer, whatever the heap's layout (the largest point is the one the all-vertices heap
/// of earlier versions gave on the four-room map's axis).
struct Later {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.length != b.length) return a.length > b.length;
    const bool a_box = a.box >= 0 || a.node_box >= 0;
    const bool b_box = b.box >= 0 || b.node_box >= 0;
    if (a_box != b_box) return b_box;
    if (a_box) return std::tie(a.box, a.node_box) > std::tie(b.box, b.node_box);
    return std::tie(a.point.x, a.point.y, a.node, a.segment) <
           std::tie(b.point.x, b.point.y, b.node, b.segment);
  }
};

/// Builds a hierarchy over the items `order[first, first + count)` by median splits along
/// the longer side of the box of their keys; returns the node index. `bounds(i, lo, hi)`
/// grows [lo, hi] by item i, `key(i)` is the point it is sorted by (a segment's a + b, a
/// vertex itself). Serves the segments and the reflex vertices alike.
template <class Bounds, class Key>
int build_boxes(std::vector<int>& order, int first, int count,
                std::vector<SegmentDistanceField::BoxNode>& boxes, const Bounds& bounds,
                const Key& key) {
  SegmentDistanceField::BoxNode node;
  node.lo = {kInf, kInf};
  node.hi = {-kInf, -kInf};
  Vec2 key_lo{kInf, kInf}, key_hi{-kInf, -kInf};
  for (int k = first; k < first + count; ++k) {
    bounds(order[k], node.lo, node.hi);
    const Vec2 m = key(order[k]);
    key_lo = {std::min(key_lo.x, m.x), std::min(key_lo.y, m.y)};
    key_hi = {std::max(key_hi.x, m.x), std::max(key_hi.y, m.y)};
  }
  node.first = first;
  node.count = count;
  const int index = static_cast<int>(boxes.size());
  boxes.push_back(node);
  if (count <= kLeafSize) return index;
  const bool split_x = key_hi.x - key_lo.x >= key_hi.y - key_lo.y;
  const int half = count / 2;
  // Ties broken by index so that the hierarchy (and every query result) is deterministic.
  std::nth_element(order.begin() + first, order.begin() + first + half,
                   order.begin() + first + count, [&](int a, int b) {
                     const double ka = split_x ? key(a).x : key(a).y;
                     const double kb = split_x ? key(b).x : key(b).y;
                     return ka < kb || (ka == kb && a < b);
                   });
  const int left = build_boxes(order, first, half, boxes, bounds, key);
  const int right = build_boxes(order, first + half, count - half, boxes, bounds, key);
  boxes[index].left = left;
  boxes[index].right = right;
  return index;
}

}  // namespace

/// Best-first search for the cheapest connection from x accepted by `accept`: straight to a
/// segment point, or (with_nodes) via a reflex vertex with its precomputed D(v). Entries come
/// off the heap in order of length; a box's length bounds everything inside it from below,
/// so the first accepted candidate is the cheapest accepted one — the same answer as
/// scanning every segment. Candidates longer than `cutoff` are not considered (the result
/// is then +∞).
template <class Accept>
SegmentDistance SegmentDistanceField::nearest_accepted(Vec2 x, bool with_nodes,
                                                       Accept&& accept, double cutoff) const {
  const GeodesicMap::Impl& m = map_->impl();
  std::vector<Entry> heap;
  heap.reserve(64);
  if (!boxes_.empty()) heap.push_back({box_distance(boxes_[0], x), {}, -1, -1, 0, false});
  // The reflex vertices come in through their hierarchy, box by box, cheapest bound first.
  const auto node_bound = [&](int b) {
    return node_box_distance_[b] + box_distance(node_boxes_[b], x);
  };
  if (with_nodes && !node_boxes_.empty()) {
    heap.push_back({node_bound(0), {}, -1, -1, -1, false, 0});
  }
  std::make_heap(heap.begin(), heap.end(), Later{});
  const auto push = [&heap](const Entry& e) {
    heap.push_back(e);
    std::push_heap(heap.begin(), heap.end(), Later{});
  };
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), Later{});
    const Entry e = heap.back();
    heap.pop_back();
    if (e.length > cutoff) break;  // every remaining entry is at least as long
    if (e.node_box >= 0) {
      const BoxNode& nb = node_boxes_[e.node_box];
      if (nb.left < 0) {
        for (int k = nb.first; k < nb.first + nb.count; ++k) {
          const int v = node_order_[k];
          push({node_distance_[v] + length(x, m.nodes[v]), m.nodes[v], -1, v, -1, false});
        }
      } else {
        push({node_bound(nb.left), {}, -1, -1, -1, false, nb.left});
        push({node_bound(nb.right), {}, -1, -1, -1, false, nb.right});
      }
      continue;
    }
    if (e.box >= 0) {
      const BoxNode& b = boxes_[e.box];
      if (b.left < 0) {
        for (int k = b.first; k < b.first + b.count; ++k) {
          const int s = order_[k];
          const Vec2 y = nearest_on_segment(x, segments_[s].a, segments_[s].b);
          push({length(x, y), y, s, -1, -1, true});
        }
      } else {
        push({box_distance(boxes_[b.left], x), {}, -1, -1, b.left, false});
        push({box_distance(boxes_[b.right], x), {}, -1, -1, b.right, false});
      }
      continue;
    }
    if (accept(e.point, e.node)) {
      if (e.node >= 0) {
        return {e.length, node_target_[e.node], e.point, node_segment_[e.node]};
      }
      return {e.length, e.point, e.point, e.segment};
    }
    if (e.nearest) {
      // The nearest point is hidden or unusable: the endpoints are the remaining straight
      // candidates of this segment (an occlusion point is reached via a reflex vertex).
      for (Vec2 end : {segments_[e.segment].a, segments_[e.segment].b}) {
        if (end == e.point) continue;
        push({length(x, end), end, e.segment, -1, -1, false});
      }
    }
  }
  return {kInf, {}, {}, -1};
}

SegmentDistanceField::SegmentDistanceField(const GeodesicMap& map, std::vector<Segment2> segments)
    : map_(&map), segments_(std::move(segments)), via_built_(std::make_unique<std::once_flag>()) {
  order_.resize(segments_.size());
  for (std::size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<int>(k);
  if (!segments_.empty()) {
    boxes_.reserve(2 * segments_.size() / kLeafSize + 2);
    build_boxes(
        order_, 0, static_cast<int>(segments_.size()), boxes_,
        [&](int i, Vec2& lo, Vec2& hi) {
          const Segment2& sg = segments_[i];
          lo = {std::min({lo.x, sg.a.x, sg.b.x}), std::min({lo.y, sg.a.y, sg.b.y})};
          hi = {std::max({hi.x, sg.a.x, sg.b.x}), std::max({hi.y, sg.a.y, sg.b.y})};
        },
        [&](int i) { return segments_[i].a + segments_[i].b; });
  }
}

void SegmentDistanceField::ensure_via() const {
  std::call_once(*via_built_, [this] { build_via(); });
}

/// D(v) and the hierarchy over the vertices with finite D(v): needed only by queries
/// whose Euclidean-nearest point is hidden, so built on the first of them (a share field
/// is rebuilt at every mapping update, and many are never asked such a query).
void SegmentDistanceField::build_via() const {
  const GeodesicMap::Impl& m = map_->impl();
  // D(v) = min_w d(v, w) + init(w) over the reflex vertices w, init(w) the shortest visible
  // straight connection from w to a segment that leaves w tangentially (a path that bends at
  // w does so). Most of the cost is init(w) (visibility tests of long segments), so it is
  // computed only where it can matter: with T(v) the minimum over the vertices done so far,
  // init(w) ≥ e(w) = |w − nearest segment point|, and T(w) < e(w) means that for every v
  //   d(v, w) + init(w) > d(v, w) + T(w) ≥ T(v)      (T(w) = d(w, u) + init(u), triangle
  // inequality of the shortest-path table), so w cannot change any D(v) and is skipped; the
  // others search only up to T(w). Vertices are taken nearest the segments first, which
  // gives small T early. Ties go to the smaller w, as a scan of every w in index order did.
  node_distance_.assign(m.n, kInf);
  node_target_.assign(m.n, Vec2{});
  node_segment_.assign(m.n, -1);
  std::vector<int> source(m.n, -1);
  std::vector<std::pair<double, int>> by_bound;
  by_bound.reserve(m.n);
  for (int w = 0; w < m.n; ++w) {
    const Straight e = nearest_straight(m.nodes[w]);
    if (e.segment >= 0) by_bound.push_back({e.length, w});
  }
  std::sort(by_bound.begin(), by_bound.end());
  for (const auto& [bound, w] : by_bound) {
    if (node_distance_[w] < bound) continue;
    const Vec2 x = m.nodes[w];
    const double cutoff = node_distance_[w];
    const SegmentDistance c = nearest_accepted(
        x, false, [&](Vec2 point, int) { return m.tangent(w, point) && m.vis.visible(x, point); },
        cutoff);
    if (!(c.distance < kInf)) continue;
    const double* d_to_w = m.d_to(w);
    for (int v = 0; v < m.n; ++v) {
      const double l = d_to_w[v] + c.distance;
      if (l < node_distance_[v] || (l == node_distance_[v] && w < source[v])) {
        node_distance_[v] = l, node_target_[v] = c.nearest, node_segment_[v] = c.segment;
        source[v] = w;
      }
    }
  }
  for (int v = 0; v < m.n; ++v) {
    if (node_distance_[v] < kInf) node_order_.push_back(v);
  }
  if (!node_order_.empty()) {
    node_boxes_.reserve(2 * node_order_.size() / kLeafSize + 2);
    build_boxes(
        node_order_, 0, static_cast<int>(node_order_.size()), node_boxes_,
        [&](int v, Vec2& lo, Vec2& hi) {
          lo = {std::min(lo.x, m.nodes[v].x), std::min(lo.y, m.nodes[v].y)};
          hi = {std::max(hi.x, m.nodes[v].x), std::max(hi.y, m.nodes[v].y)};
        },
        [&](int v) { return m.nodes[v]; });
    node_box_distance_.reserve(node_boxes_.size());
    for (const BoxNode& b : node_boxes_) {
      double least = kInf;
      for (int k = b.first; k < b.first + b.count; ++k) {
        least = std::min(least, node_distance_[node_order_[k]]);
      }
      node_box_distance_.push_back(least);
    }
  }
}

/// The Euclidean-nearest point of the segments to x (depth-first branch and bound over
/// the hierarchy, nearer child first); segment −1 if there are no segments.
SegmentDistanceField::Straight SegmentDistanceField::nearest_straight(Vec2 x) const {
  Straight best{kInf, {}, -1};
  if (boxes_.empty()) return best;
  struct Pending {
    int box;
    double bound;
  };
  Pending stack[64];  // depth of a median-split hierarchy: log2(|segments| / kLeafSize) + 1
  int top = 0;
  stack[top++] = {0, box_distance(boxes_[0], x)};
  while (top > 0) {
    const Pending p = stack[--top];
    if (p.bound >= best.length) continue;
    const BoxNode& b = boxes_[p.box];
    if (b.left < 0) {
      for (int k = b.first; k < b.first + b.count; ++k) {
        const int s = order_[k];
        const Vec2 y = nearest_on_segment(x, segments_[s].a, segments_[s].b);
        const double l = length(x, y);
        if (l < best.length || (l == best.length && s < best.segment)) best = {l, y, s};
      }
      continue;
    }
    const Pending l{b.left, box_distance(boxes_[b.left], x)};
    const Pending r{b.right, box_distance(boxes_[b.right], x)};
    // Push the farther child first so that the nearer one is visited next.
    if (l.bound <= r.bound) {
      if (r.bound < best.length) stack[top++] = r;
      stack[top++] = l;
    } else {
      if (l.bound < best.length) stack[top++] = l;
      stack[top++] = r;
    }
  }
  return best;
}

SegmentDistance SegmentDistanceField::query(Vec2 q) const { return from_nearest(q, nearest_straight(q)); }

SegmentDistance SegmentDistanceField::from_nearest(Vec2 q, const Straight& nearest) const {
  const GeodesicMap::Impl& m = map_->impl();
  // Fast path: every candidate (straight or via a reflex vertex v, D(v) + |q − v| ≥ the
  // Euclidean distance to the segments) is at least as long as the Euclidean-nearest
  // segment point, so when that point is visible it is the answer.
  if (nearest.segment < 0) return {kInf, {}, {}, -1};
  if (m.vis.visible(q, nearest.point)) {
    return {nearest.length, nearest.point, nearest.point, nearest.segment};
  }
  // A point outside Q has no finite geodesic distance; the search below would find that
  // only after testing every reflex vertex (a frontier sample rounded a few ulps outside a
  // wall, in the share split's owner queries). Decided exactly.
  if (m.rings.locate(q) == Side::kOutside) return {kInf, {}, {}, -1};
  ensure_via();
  return nearest_accepted(q, true, [&](Vec2 point, int node) {
    if (node >= 0) return m.tangent(node, q) && m.vis.visible(q, point);
    return m.vis.visible(q, point);
  });
}

SegmentDistanceField::Near SegmentDistanceField::near(Vec2 center, double radius,
                                                      double clear) const {
  Near n;
  n.field_ = this;
  n.center_ = center;
  n.radius_ = radius;
  n.clear_ = std::isfinite(clear) && clear > 0.0 ? clear : 0.0;
  const Straight nearest = nearest_straight(center);
  if (nearest.segment < 0 || !std::isfinite(radius) || !(radius >= 0.0)) return n;
  // For |q − c| ≤ R the nearest segment is within D + R of q, and a segment farther than
  // D + 2R from c is farther than D + R from q. The margin (far above the rounding of
  // coordinates ≤ 1e6 m) only adds candidates.
  constexpr double kMargin = 1e-6;
  const double bound = nearest.length + 2.0 * radius + kMargin;
  n.outside_ = bound;
  std::vector<std::pair<double, int>> by_distance;  // (|c − σ|, σ)
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BoxNode& b = boxes_[stack[--top]];
    if (box_distance(b, center) > bound) continue;
    if (b.left < 0) {
      for (int k = b.first; k < b.first + b.count; ++k) {
        const int seg = order_[k];
        const double l =
            length(center, nearest_on_segment(center, segments_[seg].a, segments_[seg].b));
        if (l <= bound) by_distance.push_back({l, seg});
      }
      continue;
    }
    stack[top++] = b.left;
    stack[top++] = b.right;
  }
  // A query at distance δ from the centre need not open a candidate σ with |c − σ| − δ above
  // the best distance found (|q − σ| ≥ |c − σ| − δ): ArcRuns orders them by that bound.
  std::vector<int> candidates;
  std::vector<double> lower;
  candidates.reserve(by_distance.size());
  lower.reserve(by_distance.size());
  for (const auto& [l, seg] : by_distance) {
    candidates.push_back(seg);
    lower.push_back(l - kMargin);
  }
  n.arcs_ = ArcRuns(segments_, candidates, lower);
  return n;
}

double SegmentDistanceField::Near::distance(Vec2 q) const {
  const double delta = length(q, center_);
  if (arcs_.candidate_count() == 0 || !(delta <= radius_)) return field_->distance(q);
  // The Euclidean-nearest candidate by squared length (√ is monotone: the same minimum).
  // A candidate's |c − σ| − margin bounds |q − σ| + δ from below, up to rounding far below
  // the margin (see near()), so candidates whose bound less δ is above √best are not
  // opened; the chords of one circle are searched by angle (arc_runs.h).
  const ArcRuns::Nearest nearest = arcs_.nearest(q, delta);
  const double best = nearest.squared;
  const Vec2 point = nearest.point;
  const int segment = nearest.segment;
  // Both ends in the wall-free disk: visible, the answer of from_nearest's fast path.
  if (segment >= 0 && delta < clear_ && length(point, center_) < clear_) return std::sqrt(best);
  if (segment < 0) return field_->from_nearest(q, Straight{std::sqrt(best), point, segment}).distance;
  const GeodesicMap::Impl& m = field_->map_->impl();
  if (m.vis.visible(q, point)) return std::sqrt(best);  // from_nearest's fast path
  return hidden_distance(q, delta);
}

double SegmentDistanceField::Near::hidden_distance(Vec2 q, double delta) const {
  // query()'s search, in two passes with the same answer: the cheapest accepted connection
  // via a reflex vertex (D(v) + |q − v|, v tangent and visible), then the straight
  // connections shorter than it — the candidates' nearest points and, where one is hidden,
  // the candidate's endpoints — cheapest first, the first visible one ending the search.
  // Every segment outside the candidate list is farther than outside_ − δ: an answer not
  // below that is left to query(), which searches every segment.
  const SegmentDistanceField& f = *field_;
  const GeodesicMap::Impl& m = f.map_->impl();
  f.ensure_via();
  // Many reflex vertices (an obstacle field): query()'s vertex hierarchy opens fewer.
  if (f.node_order_.size() > kDirectNodes) return f.distance(q);
  const double outside = outside_ - delta;
  thread_local std::vector<std::pair<double, int>> nodes;
  nodes.clear();
  for (const int v : f.node_order_) nodes.push_back({f.node_distance_[v] + length(q, m.nodes[v]), v});
  // Cheapest first, by selection (the first or second is nearly always accepted): the order
  // of a sort by (length, vertex).
  double best = kInf;
  for (std::size_t taken = 0; taken < nodes.size(); ++taken) {
    std::size_t k = taken;
    for (std::size_t j = taken + 1; j < nodes.size(); ++j) {
      if (nodes[j] < nodes[k]) k = j;
    }
    std::swap(nodes[taken], nodes[k]);
    const auto [l, v] = nodes[taken];
    if (!(l < outside)) break;
    if (m.tangent(v, q) && m.vis.visible(q, m.nodes[v])) {
      best = l;
      break;
    }
  }
  struct Straight {
    double length;
    Vec2 point;
    int segment;  ///< ≥ 0: a nearest point, whose failure brings in the segment's endpoints
  };
  const auto later = [](const Straight& a, const Straight& b) { return a.length > b.length; };
  thread_local std::vector<ArcRuns::Nearest> near_points;
  thread_local std::vector<Straight> heap;
  arcs_.within(q, delta, std::min(best, outside), near_points);
  heap.clear();
  for (const ArcRuns::Nearest& n : near_points) heap.push_back({std::sqrt(n.squared), n.point, n.segment});
  std::make_heap(heap.begin(), heap.end(), later);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const Straight it = heap.back();
    heap.pop_back();
    if (!(it.length < best)) break;
    if (m.vis.visible(q, it.point)) {
      best = it.length;
      break;
    }
    if (it.segment < 0) continue;
    for (const Vec2 end : {f.segments_[it.segment].a, f.segments_[it.segment].b}) {
      if (end == it.point) continue;
      const double l = length(q, end);
      if (l < best) {
        heap.push_back({l, end, -1});
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }
  return best < outside ? best : f.distance(q);
}

}  // namespace dcv
