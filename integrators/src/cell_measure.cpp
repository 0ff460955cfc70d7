// The grid simulator's explored fraction (cell_measure.h).
#include "cell_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dcv::detail {
namespace {

/// The open parameter interval (lo, hi) of t where lo_x < a + t·d < hi_x; all t when d = 0
/// and a is strictly inside, none when d = 0 and it is not.
void axis_interval(double a, double d, double lo_x, double hi_x, double& lo, double& hi) {
  if (d == 0.0) {
    if (!(lo_x < a && a < hi_x)) lo = 1.0, hi = 0.0;  // empty
    return;
  }
  double t0 = (lo_x - a) / d, t1 = (hi_x - a) / d;
  if (t0 > t1) std::swap(t0, t1);
  lo = std::max(lo, t0);
  hi = std::min(hi, t1);
}

}  // namespace

bool segment_meets_open_box(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  axis_interval(a.x, b.x - a.x, x0, x1, lo, hi);
  axis_interval(a.y, b.y - a.y, y0, y1, lo, hi);
  // (lo, hi) is open, [0, 1] closed: they overlap iff lo < hi, lo < 1 and hi > 0.
  return lo < hi && lo < 1.0 && hi > 0.0;
}

template <class F>
void CellMeasure::for_each_cell_met(Vec2 a, Vec2 b, F&& f) const {
  grid_.for_each_in_box(a, b, [&](long r, long c) {
    const double x0 = static_cast<double>(c) * grid_.cell, y0 = static_cast<double>(r) * grid_.cell;
    if (segment_meets_open_box(a, b, x0, y0, x0 + grid_.cell, y0 + grid_.cell)) f(r, c);
  });
}

CellMeasure::CellMeasure(const MapIndices& indices, double cell)
    : grid_(GridExtent::of(indices.map(), cell, "measure_cell")) {
  std::vector<char> walled(grid_.size(), 0);
  const auto walls_of = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      for_each_cell_met(ring[k], ring[(k + 1) % ring.size()],
                        [&](long r, long c) { walled[grid_.index(r, c)] = 1; });
    }
  };
  walls_of(indices.map().boundary);
  for (const Ring& o : indices.map().obstacles) walls_of(o);
  slot_.assign(walled.size(), -1);
  for (long r = grid_.row0; r < grid_.row0 + grid_.rows; ++r) {
    for (long c = grid_.column0; c < grid_.column0 + grid_.columns; ++c) {
      const std::size_t g = grid_.index(r, c);
      if (walled[g] || indices.contracted().locate(grid_.centre(r, c)) != Side::kInside) continue;
      slot_[g] = static_cast<long>(cells_.size());
      cells_.push_back({r, c});
    }
  }
  crossed_at_.assign(cells_.size(), 0);
}

double CellMeasure::fraction(const std::vector<Polyline>& frontier,
                             const ExploredPredicate& is_explored) {
  if (cells_.empty()) return 1.0;
  ++calls_;
  for (const Polyline& piece : frontier) {
    for (std::size_t k = 0; k + 1 < piece.size(); ++k) {
      for_each_cell_met(piece[k], piece[k + 1], [&](long r, long c) {
        const long s = slot_[grid_.index(r, c)];
        if (s >= 0) crossed_at_[static_cast<std::size_t>(s)] = calls_;
      });
    }
  }
  for (std::size_t s = 0; s < cells_.size(); ++s) {
    Cell& cell = cells_[s];
    if (cell.explored || crossed_at_[s] == calls_) continue;
    if (is_explored(grid_.centre(cell.row, cell.column))) {
      cell.explored = true;
      ++explored_;
    }
  }
  return static_cast<double>(explored_) / static_cast<double>(cells_.size());
}

}  // namespace dcv::detail
