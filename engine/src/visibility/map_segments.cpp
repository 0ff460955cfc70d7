#include "visibility/map_segments.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcv/maps/exact_orientation.h"
#include "dcv/maps/point_location.h"

namespace dcv::detail {
MapSegments::MapSegments(const PolygonMap& map) {
  auto add_ring = [&](const Ring& ring) {
    const std::size_t first = vertices_.size();
    vertices_.insert(vertices_.end(), ring.begin(), ring.end());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const std::size_t j = (i + 1) % ring.size();
      if (ring[i] == ring[j]) continue;
      segments_.push_back({ring[i], ring[j], first + i, first + j});
    }
  };
  add_ring(map.boundary);
  for (const Ring& o : map.obstacles) add_ring(o);
  std::vector<Ring> rings{map.boundary};
  rings.insert(rings.end(), map.obstacles.begin(), map.obstacles.end());
  locator_ = BandedRings(rings);

  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-lo.x, -lo.y};
  for (const Vec2& v : vertices_) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  if (vertices_.empty()) lo = hi = {0.0, 0.0};
  const double w = std::max(hi.x - lo.x, 1e-300), h = std::max(hi.y - lo.y, 1e-300);
  // About two segments per cell on average.
  const double target_cells = std::max(1.0, static_cast<double>(segments_.size()) / 2.0);
  cell_ = std::max(std::sqrt(w * h / target_cells), 1e-9 * std::max(w, h));
  nx_ = std::max(1L, static_cast<long>(std::ceil(w / cell_)));
  ny_ = std::max(1L, static_cast<long>(std::ceil(h / cell_)));
  origin_ = lo;

  const double margin = 1e-9 * std::max({w, h, 1.0});
  std::vector<std::vector<std::size_t>> buckets(static_cast<std::size_t>(nx_ * ny_));
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const Vec2 a = segments_[s].a, b = segments_[s].b;
    const long x0 = clamp_x(std::min(a.x, b.x) - margin), x1 = clamp_x(std::max(a.x, b.x) + margin);
    const long y0 = clamp_y(std::min(a.y, b.y) - margin), y1 = clamp_y(std::max(a.y, b.y) + margin);
    for (long iy = y0; iy <= y1; ++iy)
      for (long ix = x0; ix <= x1; ++ix) buckets[cell_index(ix, iy)].push_back(s);
  }
  cell_start_.assign(buckets.size() + 1, 0);
  for (std::size_t c = 0; c < buckets.size(); ++c)
    cell_start_[c + 1] = cell_start_[c] + buckets[c].size();
  cell_items_.reserve(cell_start_.back());
  for (const auto& bucket : buckets) cell_items_.insert(cell_items_.end(), bucket.begin(), bucket.end());
}

long MapSegments::clamp_x(double x) const {
  const double f = std::floor((x - origin_.x) / cell_);
  return static_cast<long>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
}

long MapSegments::clamp_y(double y) const {
  const double f = std::floor((y - origin_.y) / cell_);
  return static_cast<long>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
}

void MapSegments::query_box(Vec2 lo, Vec2 hi, std::vector<std::size_t>& out) const {
  const std::size_t first = out.size();
  const long x0 = clamp_x(lo.x), x1 = clamp_x(hi.x), y0 = clamp_y(lo.y), y1 = clamp_y(hi.y);
  for (long iy = y0; iy <= y1; ++iy) {
    for (long ix = x0; ix <= x1; ++ix) {
      const std::size_t c = cell_index(ix, iy);
      out.insert(out.end(), cell_items_.begin() + static_cast<std::ptrdiff_t>(cell_start_[c]),
                 cell_items_.begin() + static_cast<std::ptrdiff_t>(cell_start_[c + 1]));
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

Side MapSegments::locate(Vec2 q) const { return locator_.locate(q); }

}  // namespace dcv::detail
