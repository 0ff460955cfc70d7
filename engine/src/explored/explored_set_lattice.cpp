/// \file
/// The explored set's integer lattice and its Clipper set operations (docs/explored-set.md).

#include "explored/explored_set_lattice.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dcv::explored {

namespace {

constexpr double kLowRange = 1073741823.0;            // Clipper's loRange, 2^30 − 1
constexpr double kExactDouble = 9007199254740992.0;   // 2^53

cl::Paths execute(cl::ClipType type, const cl::Paths& a, const cl::Paths& b) {
  cl::Clipper clipper;
  clipper.AddPaths(a, cl::ptSubject, true);
  clipper.AddPaths(b, cl::ptClip, true);
  cl::Paths out;
  if (!clipper.Execute(type, out, cl::pftNonZero, cl::pftNonZero)) {
    throw std::logic_error("ExploredSet: Clipper rejected its input");
  }
  return out;
}

}  // namespace

Lattice::Lattice(double finest_needed, double frame_half_extent, double max_abs_coordinate) {
  if (!(finest_needed > 0.0) || !(frame_half_extent > 0.0) || !std::isfinite(max_abs_coordinate)) {
    throw std::invalid_argument("ExploredSet: lattice parameters must be positive and finite");
  }
  // Coarsest spacing that keeps a frame within the low range, then refined until fine enough.
  k_ = static_cast<int>(std::floor(std::log2(kLowRange / frame_half_extent)));
  while (std::ldexp(1.0, -k_) > finest_needed) ++k_;
  scale_ = std::ldexp(1.0, k_);
  unit_ = std::ldexp(1.0, -k_);
  if (max_abs_coordinate * scale_ >= kExactDouble) {
    std::ostringstream msg;
    msg << "ExploredSet: coordinates up to " << max_abs_coordinate
        << " m do not fit the explored set's lattice of spacing " << unit_
        << " m (2^53 lattice units at most)";
    throw std::invalid_argument(msg.str());
  }
}

cl::IntPoint Lattice::to_lattice(Vec2 v, cl::IntPoint origin) const {
  return {static_cast<cl::cInt>(std::llround(v.x * scale_)) - origin.X,
          static_cast<cl::cInt>(std::llround(v.y * scale_)) - origin.Y};
}

Vec2 Lattice::to_metres(cl::IntPoint p, cl::IntPoint origin) const {
  return {static_cast<double>(p.X + origin.X) * unit_, static_cast<double>(p.Y + origin.Y) * unit_};
}

cl::Path Lattice::to_path(const Ring& ring, cl::IntPoint origin) const {
  cl::Path path;
  path.reserve(ring.size());
  for (Vec2 v : ring) {
    const cl::IntPoint p = to_lattice(v, origin);
    if (path.empty() || !(path.back() == p)) path.push_back(p);
  }
  while (path.size() > 1 && path.front() == path.back()) path.pop_back();
  return path;
}

Ring Lattice::to_ring(const cl::Path& path, cl::IntPoint origin) const {
  Ring ring;
  ring.reserve(path.size());
  for (const cl::IntPoint& p : path) ring.push_back(to_metres(p, origin));
  return ring;
}

double Lattice::area(const cl::Paths& paths) const {
  double sum = 0.0;
  for (const cl::Path& path : paths) sum += cl::Area(path);
  return sum * unit_ * unit_;
}

double Lattice::perimeter(const cl::Paths& paths) const {
  double sum = 0.0;
  for (const cl::Path& path : paths) {
    for (std::size_t i = 0, j = path.size() - 1; i < path.size(); j = i++) {
      sum += std::hypot(static_cast<double>(path[i].X - path[j].X),
                        static_cast<double>(path[i].Y - path[j].Y));
    }
  }
  return sum * unit_;
}

cl::Paths translated(const cl::Paths& paths, cl::cInt dx, cl::cInt dy) {
  cl::Paths out = paths;
  for (cl::Path& path : out) {
    for (cl::IntPoint& p : path) {
      p.X += dx;
      p.Y += dy;
    }
  }
  return out;
}

cl::Path box_path(cl::IntPoint lo, cl::IntPoint hi) {
  return {{lo.X, lo.Y}, {hi.X, lo.Y}, {hi.X, hi.Y}, {lo.X, hi.Y}};
}

cl::Paths clamped_outside(const cl::Paths& paths, cl::IntPoint lo, cl::IntPoint hi) {
  // Outcode bits: beyond x = lo.X (1), x = hi.X (2), y = lo.Y (4), y = hi.Y (8), strictly.
  const auto outcode = [&](const cl::IntPoint& p) {
    return (p.X < lo.X ? 1 : 0) | (p.X > hi.X ? 2 : 0) | (p.Y < lo.Y ? 4 : 0) | (p.Y > hi.Y ? 8 : 0);
  };
  const cl::cInt x0 = lo.X - 1, x1 = hi.X + 1, y0 = lo.Y - 1, y1 = hi.Y + 1;
  // b between a and c on one line of the grown box (only clamped vertices can be there).
  const auto same_line = [&](const cl::IntPoint& a, const cl::IntPoint& b, const cl::IntPoint& c) {
    return (a.X == b.X && b.X == c.X && (b.X == x0 || b.X == x1)) ||
           (a.Y == b.Y && b.Y == c.Y && (b.Y == y0 || b.Y == y1));
  };
  cl::Paths out;
  out.reserve(paths.size());
  std::vector<int> code;
  for (const cl::Path& path : paths) {
    const std::size_t n = path.size();
    code.resize(n);
    for (std::size_t i = 0; i < n; ++i) code[i] = outcode(path[i]);
    cl::Path reduced;
    reduced.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
      cl::IntPoint p = path[i];
      if ((code[prev] & code[i]) != 0 && (code[i] & code[next]) != 0) {
        p = {std::clamp(p.X, x0, x1), std::clamp(p.Y, y0, y1)};
      }
      bool repeated = false;
      while (!reduced.empty()) {
        if (reduced.back() == p) {
          repeated = true;
          break;
        }
        if (reduced.size() < 2 || !same_line(reduced[reduced.size() - 2], reduced.back(), p)) break;
        reduced.pop_back();
      }
      if (!repeated) reduced.push_back(p);
    }
    // The seam: the same two rules across the path's end.
    bool changed = true;
    while (changed && reduced.size() >= 3) {
      changed = false;
      if (reduced.front() == reduced.back()) {
        reduced.pop_back();
        changed = true;
      } else if (same_line(reduced[reduced.size() - 2], reduced.back(), reduced.front())) {
        reduced.pop_back();
        changed = true;
      } else if (same_line(reduced.back(), reduced.front(), reduced[1])) {
        reduced.erase(reduced.begin());
        changed = true;
      }
    }
    out.push_back(std::move(reduced));
  }
  return out;
}

cl::Paths union_of(const cl::Paths& a, const cl::Paths& b, const Lattice& lattice) {
  cl::Paths u = execute(cl::ctUnion, a, b);
  // Each new vertex is rounded by at most √2/2 unit; the area moves by at most that times the
  // length of the edges meeting it, bounded by the operands' perimeters.
  const double area_a = lattice.area(a), area_b = lattice.area(b), area_u = lattice.area(u);
  const double slack =
      lattice.unit() * (lattice.perimeter(a) + lattice.perimeter(b)) + 1e-12 * (area_a + area_b);
  if (!(area_u >= std::max(area_a, area_b) - slack && area_u <= area_a + area_b + slack)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "ExploredSet: union of areas " << area_a << " and " << area_b << " m² has area "
        << area_u << " m² (internal error)";
    throw std::logic_error(msg.str());
  }
  return u;
}

cl::Paths intersection_of(const cl::Paths& a, const cl::Paths& b) {
  return execute(cl::ctIntersection, a, b);
}

cl::Paths difference_of(const cl::Paths& a, const cl::Paths& b) {
  return execute(cl::ctDifference, a, b);
}

}  // namespace dcv::explored
