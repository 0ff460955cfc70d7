// V*ε_{i,r̄} (eq. 4.21): the candidate radial pieces of every boundary capsule near p
// (near offset wall + endpoint disks, Cor. 2.1) and the range circle, then their lower
// envelope (contracted_visibility_envelope.cpp).

#include "dcv/engine/visibility/contracted_visibility.h"

#include <algorithm>
#include <ranges>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "visibility/contracted_visibility_envelope.h"
#include "visibility/map_segments.h"

namespace dcv {
namespace {

using detail::RadialPiece;
constexpr double kPi = std::numbers::pi;
/// Relative slack on dist(p, ∂Q) ≥ ε for positions rounded onto ∂Q_ε.
constexpr double kRimSlack = 1e-12;

double angle(Vec2 v) { return std::atan2(v.y, v.x); }

/// The open half-plane of directions around `towards` (a capsule boundary through p).
void add_blocked(Vec2 towards, std::vector<RadialPiece>& pieces) {
  RadialPiece blocked;
  blocked.type = RadialPiece::Type::kBlocked;
  detail::add_piece_on_interval(blocked, angle(towards) - 0.5 * kPi, kPi, pieces);
}

/// The near offset wall of the capsule of segment [a, b]: the segment moved by ε towards p.
void add_offset_wall(Vec2 p, Vec2 a, Vec2 b, double epsilon, double slack,
                     std::vector<RadialPiece>& pieces) {
  const Vec2 t = b - a;
  const double len = norm(t);
  Vec2 n_side = (1.0 / len) * Vec2{-t.y, t.x};  // unit normal, towards p below
  double h = dot(p - a, n_side);
  if (h < 0.0) n_side = -1.0 * n_side, h = -h;
  const double d = h - epsilon;  // distance from p to the offset line
  const double along = dot(p - a, t) / (len * len);
  const bool within = along >= 0.0 && along <= 1.0;
  if (d <= slack) {
    // p on the offset line (or on the line of the segment beyond its ends when ε = 0):
    // blocked half-plane if p faces the offset wall, otherwise the disks cover it.
    if (within && epsilon > 0.0) add_blocked(-1.0 * n_side, pieces);
    return;
  }
  const Vec2 a_off = a + epsilon * n_side, b_off = b + epsilon * n_side;
  Vec2 from = a_off - p, to = b_off - p;
  if (cross(from, to) < 0.0) std::swap(from, to);
  const double width = std::atan2(cross(from, to), dot(from, to));
  if (!(width > 0.0)) return;
  RadialPiece line;
  line.type = RadialPiece::Type::kLine;
  line.n = -1.0 * n_side;
  line.d = d;
  line.bound = RadialBound::line(a_off, line.n);
  detail::add_piece_on_interval(line, angle(from), width, pieces);
}

/// The ε-disk around boundary vertex c (entry arc only), or a blocked half-plane when p is
/// on its circle.
void add_vertex_disk(Vec2 p, Vec2 c, double epsilon, double slack,
                     std::vector<RadialPiece>& pieces) {
  const Vec2 w = c - p;
  const double dist = norm(w);
  if (dist - epsilon <= slack) {
    add_blocked(w, pieces);
    return;
  }
  RadialPiece disk;
  disk.type = RadialPiece::Type::kDisk;
  disk.w = w;
  disk.e = epsilon;
  disk.bound = RadialBound::disk_entry(c, epsilon);
  const double half = std::asin(epsilon / dist);
  detail::add_piece_on_interval(disk, angle(w) - half, 2.0 * half, pieces);
}

std::string describe(Vec2 p, Side side, double dist, double epsilon) {
  std::ostringstream s;
  s.precision(17);
  s << "robot position (" << p.x << ", " << p.y << ") is not in the eps-contraction Q_eps: ";
  if (side == Side::kOutside) s << "it is outside the free space";
  else if (side == Side::kOnBoundary) s << "it is on a wall or vertex";
  else s << "its distance to the boundary " << dist << " is below eps = " << epsilon;
  return s.str();
}

}  // namespace

struct ContractedVisibility::Impl {
  explicit Impl(const PolygonMap& map) : segments(map) {}
  detail::MapSegments segments;
};

ContractedVisibility::ContractedVisibility(const PolygonMap& map)
    : impl_(std::make_unique<Impl>(map)) {}
ContractedVisibility::~ContractedVisibility() = default;
ContractedVisibility::ContractedVisibility(ContractedVisibility&&) noexcept = default;
ContractedVisibility& ContractedVisibility::operator=(ContractedVisibility&&) noexcept = default;

Side ContractedVisibility::locate(Vec2 p) const { return impl_->segments.locate(p); }

Vec2 ContractedVisibility::nearest_boundary_point(Vec2 p) const {
  const auto& all = impl_->segments.segments();
  // The nearest of a list of edges (increasing index, strict <: the first among equals).
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest = p;
  const auto scan = [&](auto&& indices) {
    for (const std::size_t i : indices) {
      const Vec2 q = nearest_on_segment(p, all[i].a, all[i].b);
      const double d = distance(p, q);
      if (d < best) {
        best = d;
        nearest = q;
      }
    }
  };
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    scan(std::views::iota(std::size_t{0}, all.size()));
    return nearest;
  }
  // Growing box queries of the bucket grid: an edge whose bounding box misses the box of
  // half-width h around p is farther than h from p, so once the best edge in the box is
  // within h no edge outside can be as near, and the answer (first among equals included)
  // is that of a scan of every edge.
  thread_local std::vector<std::size_t> near;
  for (double h = impl_->segments.cell_size();; h *= 2.0) {
    near.clear();
    impl_->segments.query_box({p.x - h, p.y - h}, {p.x + h, p.y + h}, near);
    best = std::numeric_limits<double>::infinity();
    nearest = p;
    scan(near);
    if (best <= h || near.size() == all.size()) return nearest;
  }
}

double ContractedVisibility::boundary_distance(Vec2 p) const {
  if (impl_->segments.segments().empty()) return std::numeric_limits<double>::infinity();
  return distance(p, nearest_boundary_point(p));
}

StarDomain ContractedVisibility::domain(Vec2 p, double rbar, double epsilon) const {
  if (!(rbar > 0.0)) throw std::invalid_argument("contracted visibility: rbar must be > 0");
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
    throw std::invalid_argument("contracted visibility: epsilon must be finite and >= 0");
  const Side side = impl_->segments.locate(p);
  if (side != Side::kInside)
    throw ContractedVisibilityError(p, side, std::nan(""), describe(p, side, 0.0, epsilon));

  // Candidates: segments whose capsule can be entered within r̄ (box query, then distance).
  const auto& all = impl_->segments.segments();
  std::vector<std::size_t> near;
  if (std::isfinite(rbar)) {
    const double reach = rbar + epsilon;
    impl_->segments.query_box({p.x - reach, p.y - reach}, {p.x + reach, p.y + reach}, near);
  } else {
    near.resize(all.size());
    for (std::size_t i = 0; i < near.size(); ++i) near[i] = i;
  }
  const double slack = kRimSlack * epsilon;
  std::vector<RadialPiece> pieces;
  std::vector<std::size_t> disk_vertices;
  for (std::size_t i : near) {
    const auto& s = all[i];
    const double dist = point_segment_distance(p, s.a, s.b);
    if (dist < epsilon - slack)
      throw ContractedVisibilityError(p, Side::kInside, dist, describe(p, Side::kInside, dist, epsilon));
    if (dist - epsilon >= rbar) continue;  // its capsule lies beyond the range
    add_offset_wall(p, s.a, s.b, epsilon, slack, pieces);
    if (epsilon > 0.0) {
      disk_vertices.push_back(s.ia);
      disk_vertices.push_back(s.ib);
    }
  }
  // One disk per vertex (both segments at a vertex share it); a vertex ring index repeats
  // at a pinch, so deduplicate by coordinates too.
  std::vector<Vec2> centres;
  for (std::size_t v : disk_vertices) centres.push_back(impl_->segments.vertices()[v]);
  std::sort(centres.begin(), centres.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  centres.erase(std::unique(centres.begin(), centres.end()), centres.end());
  for (const Vec2& c : centres)
    if (distance(p, c) - epsilon < rbar) add_vertex_disk(p, c, epsilon, slack, pieces);

  if (std::isfinite(rbar)) {
    RadialPiece circle;
    circle.type = RadialPiece::Type::kCircle;
    circle.e = rbar;
    circle.bound = RadialBound::circle(rbar);
    detail::add_piece_on_interval(circle, -kPi, 2.0 * kPi, pieces);
  }
  return StarDomain{p, detail::lower_envelope(pieces)};
}

StarDomain ContractedVisibility::unlimited_domain(Vec2 p, double epsilon) const {
  return domain(p, std::numeric_limits<double>::infinity(), epsilon);
}

}  // namespace dcv
