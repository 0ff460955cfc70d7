// Exact point location by crossing parity (point_location.h).
#include "dcv/maps/point_location.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcv/maps/exact_orientation.h"

namespace dcv {
namespace {

/// Edge [a, b]'s part in the crossing parity seen from q, toggled into `inside`; true if q
/// lies on the edge.
bool cross_edge(Vec2 q, Vec2 a, Vec2 b, bool& inside) {
  // Edges left of q, or wholly above or below it, neither contain q nor cross the ray.
  if (std::max(a.x, b.x) < q.x) return false;
  if (std::min(a.y, b.y) > q.y || std::max(a.y, b.y) < q.y) return false;
  const CGAL::Orientation o = exact_orientation(a, b, q);
  if (o == CGAL::COLLINEAR && std::min(a.x, b.x) <= q.x) return true;  // q on [a, b]
  const bool a_above = a.y > q.y, b_above = b.y > q.y;
  if (a_above == b_above) return false;
  // Oriented upwards (lower → upper), q strictly left ⇔ the ray crosses the edge.
  const CGAL::Orientation upward = b_above ? o : CGAL::Orientation(-static_cast<int>(o));
  if (upward == CGAL::LEFT_TURN) inside = !inside;
  return false;
}

/// The crossing parity of `ring`'s edges seen from q, toggled into `inside`; true if q lies
/// on one of them.
bool cross_ring(Vec2 q, const Ring& ring, bool& inside) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (cross_edge(q, ring[i], ring[(i + 1) % n], inside)) return true;
  }
  return false;
}

}  // namespace

Side locate(Vec2 q, const Ring& ring) {
  bool inside = false;
  if (cross_ring(q, ring, inside)) return Side::kOnBoundary;
  return inside ? Side::kInside : Side::kOutside;
}

Side locate(Vec2 q, std::span<const Ring> rings) {
  bool inside = false;
  for (const Ring& ring : rings) {
    if (cross_ring(q, ring, inside)) return Side::kOnBoundary;
  }
  return inside ? Side::kInside : Side::kOutside;
}

BandedRings::BandedRings(std::span<const Ring> rings) {
  double y1 = -std::numeric_limits<double>::infinity();
  y0_ = std::numeric_limits<double>::infinity();
  for (const Ring& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      edges_.push_back({ring[i], ring[(i + 1) % ring.size()]});
      y0_ = std::min(y0_, ring[i].y);
      y1 = std::max(y1, ring[i].y);
    }
  }
  if (edges_.empty()) return;
  // About four edges a band; a band of zero height (all edges horizontal) is one band.
  bands_ = std::max(1, static_cast<int>(edges_.size() / 4));
  inverse_height_ = y1 > y0_ ? bands_ / (y1 - y0_) : 0.0;
  std::vector<int> count(static_cast<std::size_t>(bands_) + 1, 0);
  for (const auto& [a, b] : edges_) {
    for (int k = band_of(std::min(a.y, b.y)); k <= band_of(std::max(a.y, b.y)); ++k) ++count[k + 1];
  }
  start_.assign(count.size(), 0);
  for (std::size_t k = 1; k < count.size(); ++k) start_[k] = start_[k - 1] + count[k];
  items_.resize(static_cast<std::size_t>(start_.back()));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
    const auto& [a, b] = edges_[e];
    for (int k = band_of(std::min(a.y, b.y)); k <= band_of(std::max(a.y, b.y)); ++k) {
      items_[fill[k]++] = e;
    }
  }
}

int BandedRings::band_of(double y) const {
  if (inverse_height_ == 0.0) return 0;
  const double k = std::floor((y - y0_) * inverse_height_);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(bands_ - 1)));
}

Side BandedRings::locate(Vec2 q) const {
  bool inside = false;
  if (!(q.y == q.y)) {  // NaN: no band; every edge, as locate(q, rings) does
    for (const auto& [a, b] : edges_) {
      if (cross_edge(q, a, b, inside)) return Side::kOnBoundary;
    }
    return inside ? Side::kInside : Side::kOutside;
  }
  if (edges_.empty()) return Side::kOutside;
  const int k = band_of(q.y);
  for (int i = start_[k]; i < start_[k + 1]; ++i) {
    const auto& [a, b] = edges_[items_[i]];
    if (cross_edge(q, a, b, inside)) return Side::kOnBoundary;
  }
  return inside ? Side::kInside : Side::kOutside;
}

Side locate(Vec2 q, const PolygonMap& map) {
  bool inside = false;
  if (cross_ring(q, map.boundary, inside)) return Side::kOnBoundary;
  for (const Ring& obstacle : map.obstacles) {
    if (cross_ring(q, obstacle, inside)) return Side::kOnBoundary;
  }
  return inside ? Side::kInside : Side::kOutside;
}

}  // namespace dcv
