// Exact point location by crossing parity (point_location.h).
#include "dcv/maps/point_location.h"

#include <algorithm>
#include <atomic>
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
  auto data = std::make_shared<Data>();
  Data& d = *data;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double x0 = kInf, x1 = -kInf, y1 = -kInf;
  d.y0 = kInf;
  for (const Ring& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      d.edges.push_back({ring[i], ring[(i + 1) % ring.size()]});
      x0 = std::min(x0, ring[i].x), x1 = std::max(x1, ring[i].x);
      d.y0 = std::min(d.y0, ring[i].y);
      y1 = std::max(y1, ring[i].y);
    }
  }
  if (!d.edges.empty()) {
    // About four edges a band; a band of zero height (all edges horizontal) is one band.
    d.bands = std::max(1, static_cast<int>(d.edges.size() / 4));
    d.inverse_height = y1 > d.y0 ? d.bands / (y1 - d.y0) : 0.0;
    std::vector<int> count(static_cast<std::size_t>(d.bands) + 1, 0);
    for (const auto& [a, b] : d.edges) {
      for (int k = d.band_of(std::min(a.y, b.y)); k <= d.band_of(std::max(a.y, b.y)); ++k) ++count[k + 1];
    }
    d.start.assign(count.size(), 0);
    for (std::size_t k = 1; k < count.size(); ++k) d.start[k] = d.start[k - 1] + count[k];
    d.items.resize(static_cast<std::size_t>(d.start.back()));
    std::vector<int> fill(d.start.begin(), d.start.end() - 1);
    for (int e = 0; e < static_cast<int>(d.edges.size()); ++e) {
      const auto& [a, b] = d.edges[e];
      for (int k = d.band_of(std::min(a.y, b.y)); k <= d.band_of(std::max(a.y, b.y)); ++k) {
        d.items[fill[k]++] = e;
      }
    }
    d.build_cells(x0, x1, d.y0, y1);
  }
  data_ = std::move(data);
}

int BandedRings::Data::band_of(double y) const {
  if (inverse_height == 0.0) return 0;
  const double k = std::floor((y - y0) * inverse_height);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(bands - 1)));
}

long BandedRings::Data::cell_of(double v, long first, long count) const {
  const double f = std::floor(v * inverse_cell);
  if (!(f >= static_cast<double>(first) - 1.0 && f <= static_cast<double>(first + count))) return -1;
  auto i = static_cast<long>(f);
  // Scaling by a power of two is exact but for subnormal results: confirm
  // i·h ≤ v < (i + 1)·h by comparisons of exact doubles, one step either way at most.
  if (static_cast<double>(i) * cell > v) --i;
  if (static_cast<double>(i + 1) * cell <= v) ++i;
  i -= first;
  return i >= 0 && i < count ? i : -1;
}

void BandedRings::Data::build_cells(double x0, double x1, double ya, double yb) {
  if (edges.size() < 8) return;
  const double extent = std::max(x1 - x0, yb - ya);
  if (!(extent > 0.0) || !std::isfinite(extent)) return;
  int exponent = 0;
  std::frexp(extent / 32.0, &exponent);  // extent / 32 < 2^exponent: ≤ 33 cells a side
  cell = std::ldexp(1.0, exponent);
  inverse_cell = std::ldexp(1.0, -exponent);
  const double fx0 = std::floor(x0 * inverse_cell), fy0 = std::floor(ya * inverse_cell);
  const double fx1 = std::floor(x1 * inverse_cell), fy1 = std::floor(yb * inverse_cell);
  if (!(fx1 - fx0 < 64.0 && fy1 - fy0 < 64.0)) return;
  // One cell of margin on each side for the one-step corrections of cell_of.
  cell_x0 = static_cast<long>(fx0) - 1, cell_y0 = static_cast<long>(fy0) - 1;
  cells_x = static_cast<long>(fx1 - fx0) + 3, cells_y = static_cast<long>(fy1 - fy0) + 3;
  cells.assign(static_cast<std::size_t>(cells_x * cells_y), kUnknown);
  for (const auto& [a, b] : edges) {
    const long i0 = cell_of(std::min(a.x, b.x), cell_x0, cells_x);
    const long i1 = cell_of(std::max(a.x, b.x), cell_x0, cells_x);
    const long j0 = cell_of(std::min(a.y, b.y), cell_y0, cells_y);
    const long j1 = cell_of(std::max(a.y, b.y), cell_y0, cells_y);
    for (long j = j0; j <= j1; ++j) {
      for (long i = i0; i <= i1; ++i) cells[static_cast<std::size_t>(j * cells_x + i)] = kTouched;
    }
  }
}

Side BandedRings::locate(Vec2 q) const {
  if (!data_) return Side::kOutside;
  const Data& d = *data_;
  if (!d.cells.empty()) {
    const long i = d.cell_of(q.x, d.cell_x0, d.cells_x);
    const long j = d.cell_of(q.y, d.cell_y0, d.cells_y);
    if (i >= 0 && j >= 0) {
      std::atomic_ref<signed char> cell(d.cells[static_cast<std::size_t>(j * d.cells_x + i)]);
      const signed char known = cell.load(std::memory_order_relaxed);
      if (known == 0 || known == 1) return known == 1 ? Side::kInside : Side::kOutside;
      if (known == kUnknown) {
        // The centre of the cell: an exact double inside it, on no edge.
        const Vec2 centre{(static_cast<double>(d.cell_x0 + i) + 0.5) * d.cell,
                          (static_cast<double>(d.cell_y0 + j) + 0.5) * d.cell};
        const Side side = d.locate_in_band(centre);
        if (side != Side::kOnBoundary) {
          cell.store(side == Side::kInside ? 1 : 0, std::memory_order_relaxed);
          return side;
        }
      }
    }
  }
  return d.locate_in_band(q);
}

Side BandedRings::Data::locate_in_band(Vec2 q) const {
  bool inside = false;
  if (!(q.y == q.y)) {  // NaN: no band; every edge, as locate(q, rings) does
    for (const auto& [a, b] : edges) {
      if (cross_edge(q, a, b, inside)) return Side::kOnBoundary;
    }
    return inside ? Side::kInside : Side::kOutside;
  }
  if (edges.empty()) return Side::kOutside;
  const int k = band_of(q.y);
  for (int i = start[k]; i < start[k + 1]; ++i) {
    const auto& [a, b] = edges[items[i]];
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
