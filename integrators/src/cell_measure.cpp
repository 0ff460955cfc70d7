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

CellMeasure::CellMeasure(const MapIndices& indices, double cell) : size_(cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) throw std::invalid_argument("CellMeasure: cell <= 0");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec2 v : indices.map().boundary) {
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  }
  row0_ = static_cast<long>(std::floor(y0 / cell));
  column0_ = static_cast<long>(std::floor(x0 / cell));
  rows_ = static_cast<long>(std::floor(y1 / cell)) - row0_ + 1;
  columns_ = static_cast<long>(std::floor(x1 / cell)) - column0_ + 1;
  if (static_cast<double>(rows_) * static_cast<double>(columns_) > 4e6) {
    throw std::invalid_argument("CellMeasure: more than 4e6 cells (use a larger measure_cell)");
  }
  std::vector<char> walled(static_cast<std::size_t>(rows_ * columns_), 0);
  const auto mark = [&](Vec2 a, Vec2 b, std::vector<char>& out) {
    const long r0 = std::max(row0_, static_cast<long>(std::floor(std::min(a.y, b.y) / cell)));
    const long r1 = std::min(row0_ + rows_ - 1, static_cast<long>(std::floor(std::max(a.y, b.y) / cell)));
    const long c0 = std::max(column0_, static_cast<long>(std::floor(std::min(a.x, b.x) / cell)));
    const long c1 = std::min(column0_ + columns_ - 1, static_cast<long>(std::floor(std::max(a.x, b.x) / cell)));
    for (long r = r0; r <= r1; ++r) {
      for (long c = c0; c <= c1; ++c) {
        const double bx = static_cast<double>(c) * cell, by = static_cast<double>(r) * cell;
        if (segment_meets_open_box(a, b, bx, by, bx + cell, by + cell)) {
          out[static_cast<std::size_t>((r - row0_) * columns_ + (c - column0_))] = 1;
        }
      }
    }
  };
  const auto walls_of = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) mark(ring[k], ring[(k + 1) % ring.size()], walled);
  };
  walls_of(indices.map().boundary);
  for (const Ring& o : indices.map().obstacles) walls_of(o);
  slot_.assign(walled.size(), -1);
  for (long r = row0_; r < row0_ + rows_; ++r) {
    for (long c = column0_; c < column0_ + columns_; ++c) {
      const std::size_t g = static_cast<std::size_t>((r - row0_) * columns_ + (c - column0_));
      const Vec2 centre{(static_cast<double>(c) + 0.5) * cell, (static_cast<double>(r) + 0.5) * cell};
      if (walled[g] || indices.contracted().locate(centre) != Side::kInside) continue;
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
      const Vec2 a = piece[k], b = piece[k + 1];
      const long r0 = std::max(row0_, static_cast<long>(std::floor(std::min(a.y, b.y) / size_)));
      const long r1 = std::min(row0_ + rows_ - 1, static_cast<long>(std::floor(std::max(a.y, b.y) / size_)));
      const long c0 = std::max(column0_, static_cast<long>(std::floor(std::min(a.x, b.x) / size_)));
      const long c1 = std::min(column0_ + columns_ - 1, static_cast<long>(std::floor(std::max(a.x, b.x) / size_)));
      for (long r = r0; r <= r1; ++r) {
        for (long c = c0; c <= c1; ++c) {
          const long s = slot_[static_cast<std::size_t>((r - row0_) * columns_ + (c - column0_))];
          if (s < 0 || cells_[static_cast<std::size_t>(s)].explored) continue;
          const double bx = static_cast<double>(c) * size_, by = static_cast<double>(r) * size_;
          if (segment_meets_open_box(a, b, bx, by, bx + size_, by + size_)) {
            crossed_at_[static_cast<std::size_t>(s)] = calls_;
          }
        }
      }
    }
  }
  for (std::size_t s = 0; s < cells_.size(); ++s) {
    Cell& cell = cells_[s];
    if (cell.explored || crossed_at_[s] == calls_) continue;
    const Vec2 centre{(static_cast<double>(cell.column) + 0.5) * size_,
                      (static_cast<double>(cell.row) + 0.5) * size_};
    if (is_explored(centre)) {
      cell.explored = true;
      ++explored_;
    }
  }
  return static_cast<double>(explored_) / static_cast<double>(cells_.size());
}

}  // namespace dcv::detail
