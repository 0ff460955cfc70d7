/// \file
/// Wall recognition and the outward push of wall edges (docs/explored-set.md, "Pushing").

#include "explored/explored_set_sensed.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dcv/maps/ring.h"

namespace dcv::explored {
namespace {

/// Unit normal on the right of the wall's direction: into the obstacle.
Vec2 wall_normal(const WallEdge& w) {
  const Vec2 d = w.b - w.a;
  const double len = norm(d);
  return {d.y / len, -d.x / len};
}


// GCC's and Clang's 128-bit integer (an extension: exact products of lattice coordinates,
// which Clipper keeps below 2^62).
__extension__ using Int128 = __int128;

/// Exact sign of cross(b − a, c − a) on lattice points (128-bit products).
int orientation(const cl::IntPoint& a, const cl::IntPoint& b, const cl::IntPoint& c) {
  const Int128 d = static_cast<Int128>(b.X - a.X) * (c.Y - a.Y) -
                   static_cast<Int128>(b.Y - a.Y) * (c.X - a.X);
  return (d > 0) - (d < 0);
}

}  // namespace

bool winds_once_around(const cl::Path& path, const cl::IntPoint& c) {
  int winding = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const cl::IntPoint& a = path[i];
    const cl::IntPoint& b = path[(i + 1) % path.size()];
    const int turn = orientation(c, a, b);
    if (turn < 0) return false;
    if (turn == 0 && std::min(a.X, b.X) <= c.X && c.X <= std::max(a.X, b.X) &&
        std::min(a.Y, b.Y) <= c.Y && c.Y <= std::max(a.Y, b.Y)) {
      return false;  // c on the edge (or the edge is a point at c)
    }
    // Winding number by signed crossings of the ray from c in +x (Sunday's rule).
    if (a.Y <= c.Y) {
      if (b.Y > c.Y && turn > 0) ++winding;
    } else if (b.Y <= c.Y && turn < 0) {
      --winding;
    }
  }
  return winding == 1;
}

WallClassifier::WallClassifier(std::vector<WallEdge> walls, double cell_size, double tolerance)
    : walls_(std::move(walls)), tolerance_(tolerance), cell_size_(cell_size) {
  double x1 = 0.0, y1 = 0.0;
  if (!walls_.empty()) {
    x0_ = x1 = walls_.front().a.x;
    y0_ = y1 = walls_.front().a.y;
  }
  for (const WallEdge& w : walls_) {
    x0_ = std::min({x0_, w.a.x, w.b.x});
    x1 = std::max({x1, w.a.x, w.b.x});
    y0_ = std::min({y0_, w.a.y, w.b.y});
    y1 = std::max({y1, w.a.y, w.b.y});
  }
  nx_ = static_cast<std::size_t>(std::ceil((x1 - x0_) / cell_size_)) + 1;
  ny_ = static_cast<std::size_t>(std::ceil((y1 - y0_) / cell_size_)) + 1;
  cells_.assign(nx_ * ny_, {});
  const double pad = 2.0 * tolerance_;
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const WallEdge& w = walls_[i];
    const auto lo = [&](double v, double o) {
      return static_cast<std::size_t>(std::max(0.0, std::floor((v - pad - o) / cell_size_)));
    };
    const std::size_t cx0 = lo(std::min(w.a.x, w.b.x), x0_);
    const std::size_t cy0 = lo(std::min(w.a.y, w.b.y), y0_);
    const std::size_t cx1 =
        std::min(nx_ - 1, lo(std::max(w.a.x, w.b.x) + 2.0 * pad, x0_));
    const std::size_t cy1 =
        std::min(ny_ - 1, lo(std::max(w.a.y, w.b.y) + 2.0 * pad, y0_));
    for (std::size_t cy = cy0; cy <= cy1; ++cy) {
      for (std::size_t cx = cx0; cx <= cx1; ++cx) cells_[cy * nx_ + cx].push_back(static_cast<int>(i));
    }
  }
}

std::size_t WallClassifier::cell_of(Vec2 p) const {
  const auto clampi = [](double v, std::size_t n) {
    if (!(v > 0.0)) return std::size_t{0};
    return std::min(n - 1, static_cast<std::size_t>(v));
  };
  return clampi(std::floor((p.y - y0_) / cell_size_), ny_) * nx_ +
         clampi(std::floor((p.x - x0_) / cell_size_), nx_);
}

int WallClassifier::wall_of(Vec2 a, Vec2 b) const {
  for (int index : cells_[cell_of(a)]) {
    const WallEdge& w = walls_[static_cast<std::size_t>(index)];
    if (point_segment_distance(a, w.a, w.b) <= tolerance_ &&
        point_segment_distance(b, w.a, w.b) <= tolerance_) {
      return index;
    }
  }
  return -1;
}

void check_sensed_ring(const Ring& sensed) {
  if (sensed.size() < 3) {
    throw std::invalid_argument("ExploredSet::add: sensed ring has fewer than 3 vertices");
  }
  for (Vec2 v : sensed) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw std::invalid_argument("ExploredSet::add: sensed ring has a non-finite coordinate");
    }
  }
  if (!(signed_area(sensed) > 0.0)) {
    throw std::invalid_argument(
        "ExploredSet::add: sensed ring must be counter-clockwise with positive area");
  }
}

PushedPolygon pushed_polygon(const Ring& sensed, const WallClassifier& walls, double eta,
                             const Lattice& lattice, const Vec2* seen_from) {
  const std::size_t n = sensed.size();

  std::vector<int> wall(n);
  for (std::size_t i = 0; i < n; ++i) {
    wall[i] = walls.wall_of(sensed[i], sensed[(i + 1) % n]);
  }

  auto normal = [&](std::size_t edge) {
    return wall_normal(walls.walls()[static_cast<std::size_t>(wall[edge])]);
  };
  std::vector<Vec2> out;
  out.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t in = (i + n - 1) % n;
    const Vec2 v = sensed[i];
    const bool w_in = wall[in] >= 0, w_out = wall[i] >= 0;
    if (!w_in && !w_out) {
      // A vertex on a wall (up to the input's rounding) between two non-wall edges is moved
      // just behind the wall, so that no piece of its edges shorter than the rounding
      // remains inside Q.
      const int touching = walls.wall_of(v, v);
      out.push_back(touching < 0 ? v
                                 : v + (2.0 * walls.tolerance()) *
                                           wall_normal(walls.walls()[static_cast<std::size_t>(touching)]));
    } else if (!w_in) {
      out.push_back(v);
      out.push_back(v + eta * normal(i));
    } else if (!w_out) {
      out.push_back(v + eta * normal(in));
      out.push_back(v);
    } else {
      const Vec2 n_in = normal(in), n_out = normal(i);
      const double turn = cross(n_in, n_out);  // same sign as the turn of the walls
      const double alignment = dot(n_in, n_out);
      if (std::abs(turn) <= 1e-12 && alignment > 0.0) {
        out.push_back(v + eta * n_in);  // collinear walls
      } else if (turn > 0.0) {
        out.push_back(v + eta * n_in);  // convex corner of the sensed ring: bevel
        out.push_back(v + eta * n_out);
      } else if (1.0 + alignment > 0.05) {
        out.push_back(v + (eta / (1.0 + alignment)) * (n_in + n_out));  // reflex: mitre
      } else {
        out.push_back(v + eta * n_in);  // hairpin: its loop is resolved by the union below
        out.push_back(v);
        out.push_back(v + eta * n_out);
      }
    }
  }
  PushedPolygon result;
  result.origin = lattice.to_lattice(sensed.front());
  result.lo = result.hi = out.front();
  for (Vec2 p : out) {
    result.lo = {std::min(result.lo.x, p.x), std::min(result.lo.y, p.y)};
    result.hi = {std::max(result.hi.x, p.x), std::max(result.hi.y, p.y)};
  }
  // The pushed ring differs from the sensed ring by one counter-clockwise loop per strip and
  // per bevel, and at a mitre by a clockwise loop inside the overlap of two strips, so its
  // winding number is at least 1 on the sensed ring and on every strip. If it winds once
  // around the sensing point without turning back (exact check), its winding number is
  // only 0 or 1, and its region alone is the union below — without the overlay, up to
  // slivers of a lattice unit where a bevel of nearly collinear walls rounds inside out.
  if (seen_from != nullptr) {
    cl::Path ring = lattice.to_path(out, result.origin);
    if (winds_once_around(ring, lattice.to_lattice(*seen_from, result.origin))) {
      result.paths.push_back(std::move(ring));
      return result;
    }
  }
  // Subject: the sensed ring and the strips, all counter-clockwise (positive fill); clip: the
  // pushed ring, whose degenerate loops may wind either way (non-zero fill). Their union.
  cl::Paths subject{lattice.to_path(sensed, result.origin)};
  for (std::size_t i = 0; i < n; ++i) {
    if (wall[i] < 0) continue;
    const Vec2 a = sensed[i], b = sensed[(i + 1) % n], off = eta * normal(i);
    subject.push_back(lattice.to_path({a, a + off, b + off, b}, result.origin));
  }
  cl::Clipper clipper;
  clipper.AddPaths(subject, cl::ptSubject, true);
  clipper.AddPath(lattice.to_path(out, result.origin), cl::ptClip, true);
  if (!clipper.Execute(cl::ctUnion, result.paths, cl::pftPositive, cl::pftNonZero)) {
    throw std::logic_error("ExploredSet::add: Clipper rejected the sensed polygon");
  }
  return result;
}

}  // namespace dcv::explored
