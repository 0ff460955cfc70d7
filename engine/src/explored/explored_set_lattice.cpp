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
