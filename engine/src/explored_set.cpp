/// \file
/// ExploredSet: the tiled union U of pushed sensed polygons, S = U ∩ Q, and the frontier
/// ∂U ∩ int(Q) (section 4.1). See docs/explored-set.md.

#include "dcv/engine/explored_set.h"

#include "explored_set_boost.h"  // first: configures Boost.Geometry

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "explored_set_free_space.h"
#include "explored_set_sensed.h"

namespace dcv {

using explored::BBox;
using explored::BMulti;
using explored::BPoint;
using explored::BPolygon;
using explored::BRing;
namespace bg = boost::geometry;

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

enum class TileKind { kMixed, kAllFree, kAllBlocked };

/// One square tile: U ∩ (core grown by the overlap), with S-area and frontier of its core.
struct Tile {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // core [x0, x1] × [y0, y1]
  BBox expanded;
  BMulti q_core;            // Q ∩ core
  double q_core_area = 0.0;
  TileKind kind = TileKind::kMixed;
  std::vector<int> walls;   // indices of Q's edges meeting the closed core
  BMulti u;                 // U ∩ expanded
  double s_area = 0.0;      // |U ∩ Q ∩ core|
  std::vector<Polyline> frontier;
  double frontier_length = 0.0;
};

BBox make_box(double x0, double y0, double x1, double y1) { return BBox{{x0, y0}, {x1, y1}}; }

/// Liang–Barsky clip of [a, b] to the closed box; endpoints inside stay bit-identical.
bool clip_to_box(Vec2& a, Vec2& b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const Vec2 na = t0 > 0.0 ? a + t0 * d : a;
  const Vec2 nb = t1 < 1.0 ? a + t1 * d : b;
  a = na;
  b = nb;
  return !(a == b);
}

/// Exact crossing-number side of q against the rings of a Boost polygon set (Epick
/// predicates are exact on double input).
Side side_of_multi(const BMulti& multi, Vec2 q) {
  const Epick::Point_2 p(q.x, q.y);
  bool inside = false;
  auto visit = [&](const BRing& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
      const BPoint& a = ring[k];
      const BPoint& b = ring[k + 1];
      if (std::max(a.x, b.x) < q.x) continue;
      if (std::min(a.y, b.y) > q.y || std::max(a.y, b.y) < q.y) continue;
      const CGAL::Orientation o =
          CGAL::orientation(Epick::Point_2(a.x, a.y), Epick::Point_2(b.x, b.y), p);
      if (o == CGAL::COLLINEAR && q.x >= std::min(a.x, b.x) && q.x <= std::max(a.x, b.x)) {
        return false;  // on the boundary
      }
      const bool a_above = a.y > q.y, b_above = b.y > q.y;
      if (a_above == b_above) continue;
      const CGAL::Orientation upward = b_above ? o : CGAL::Orientation(-static_cast<int>(o));
      if (upward == CGAL::LEFT_TURN) inside = !inside;
    }
    return true;
  };
  for (const BPolygon& poly : multi) {
    if (!visit(poly.outer())) return Side::kOnBoundary;
    for (const BRing& inner : poly.inners()) {
      if (!visit(inner)) return Side::kOnBoundary;
    }
  }
  return inside ? Side::kInside : Side::kOutside;
}

BPolygon map_polygon(const PolygonMap& map) {
  BPolygon poly;
  auto convert = [](const Ring& ring) {
    BRing out;
    for (Vec2 v : ring) out.push_back({v.x, v.y});
    out.push_back({ring.front().x, ring.front().y});
    return out;
  };
  poly.outer() = convert(map.boundary);
  for (const Ring& obstacle : map.obstacles) poly.inners().push_back(convert(obstacle));
  return poly;
}

/// Q grown by `h` into the obstacles and beyond the boundary: every ring's edges moved by h
/// to their right (away from the free space) and joined by mitres. Its complement C_in
/// (points farther than ~h from Q) is stored as explored from the start: it lies outside Q,
/// so S = U ∩ Q and ∂U ∩ int(Q) are unchanged, but the wall strips of the sensed polygons
/// (depth η = 2h) merge with it, so ∂U keeps no trace along walls that are explored.
/// Returns an empty polygon if the offset is not valid (then C_in is not used).
BPolygon dilated_map_polygon(const PolygonMap& map, double h) {
  auto offset = [h](const Ring& ring) {
    const std::size_t n = ring.size();
    BRing out;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = ring[(i + n - 1) % n], v = ring[i], q = ring[(i + 1) % n];
      const Vec2 d1 = (1.0 / distance(p, v)) * (v - p), d2 = (1.0 / distance(v, q)) * (q - v);
      const Vec2 n1{d1.y, -d1.x}, n2{d2.y, -d2.x};
      const double denom = 1.0 + dot(n1, n2);
      if (denom > 0.1) {
        const Vec2 m = v + (h / denom) * (n1 + n2);
        out.push_back({m.x, m.y});
      } else {  // hairpin: square cap
        const Vec2 a = v + h * n1 + h * d1, b = v + h * n2 - h * d2;
        out.push_back({a.x, a.y});
        out.push_back({b.x, b.y});
      }
    }
    out.push_back(out.front());
    return out;
  };
  BPolygon poly;
  poly.outer() = offset(map.boundary);
  for (const Ring& obstacle : map.obstacles) poly.inners().push_back(offset(obstacle));
  if (!bg::is_valid(poly)) return {};
  return poly;
}

Ring to_ring(const BRing& ring) {
  Ring out;
  out.reserve(ring.size());
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) out.push_back({ring[k].x, ring[k].y});
  return out;
}

}  // namespace

namespace explored {

namespace {
/// A union is consistent if it is valid and its area lies in [max(|a|, |b|), |a| + |b|]
/// up to double rounding (a sanity check of the library's result, not a geometric decision).
bool consistent_union(const BMulti& a, const BMulti& b, const BMulti& u) {
  const double area_a = bg::area(a), area_b = bg::area(b), area_u = bg::area(u);
  const double slack = 1e-9 * (area_a + area_b) + 1e-15;
  return area_u >= std::max(area_a, area_b) - slack && area_u <= area_a + area_b + slack &&
         bg::is_valid(u);
}

/// `m` with every vertex rounded to a multiple of `grid` (m), repeated vertices removed and
/// then simplified by Douglas–Peucker at `grid`: the near-coincident and near-collinear
/// vertices that defeat Boost.Geometry's overlay are gone, the shape moves by ≤ ~2·grid.
BMulti regularised(const BMulti& m, double grid) {
  BMulti snapped = m;
  for (BPolygon& poly : snapped) {
    const auto snap = [grid](BRing& ring) {
      for (BPoint& p : ring) p = {std::round(p.x / grid) * grid, std::round(p.y / grid) * grid};
    };
    snap(poly.outer());
    for (BRing& inner : poly.inners()) snap(inner);
  }
  bg::unique(snapped);
  bg::correct(snapped);
  BMulti out;
  bg::simplify(snapped, out, grid);
  return out;
}

/// a ∪ b by the plain, then the rescaled, then the swapped union, the first that passes
/// consistent_union; empty if none does.
std::optional<BMulti> first_consistent_union(const BMulti& a, const BMulti& b) {
  BMulti u;
  bg::union_(a, b, u);
  if (consistent_union(a, b, u)) return u;
  u = union_with_rescaling(a, b);
  if (consistent_union(a, b, u)) return u;
  u.clear();
  bg::union_(b, a, u);
  if (consistent_union(a, b, u)) return u;
  return std::nullopt;
}
}  // namespace

BMulti checked_union(const BMulti& a, const BMulti& b) {
  if (auto u = first_consistent_union(a, b)) return std::move(*u);
  // Last resort: both operands regularised at 1 nm, then 0.1 µm — far below the sensing
  // arcs' chord tolerance (1 mm), so the explored set is unchanged at any scale that matters.
  // Seen in a four-room run: the tile's U held two polygons meeting at vertices 2e-15 m apart
  // and all three unions above returned an empty set.
  for (const double grid : {1e-9, 1e-7}) {
    const BMulti base = regularised(a, grid), piece = regularised(b, grid);
    if (piece.empty() || !bg::is_valid(piece) || !bg::is_valid(base)) continue;
    if (auto u = first_consistent_union(base, piece)) return std::move(*u);
  }
  // Then the piece shrunk by 1 nm, then 0.1 µm: collinear overlapping edges (both operands
  // clipped to the same tile edge) are the other degenerate input of the overlay. A sliver of
  // that width along the piece's outline is all that is not added (far below the sagitta).
  for (const double d : {1e-9, 1e-7}) {
    BMulti piece;
    bg::buffer(b, piece, bg::strategy::buffer::distance_symmetric<double>(-d),
               bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(),
               bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
    if (piece.empty() || !bg::is_valid(piece)) continue;
    if (auto u = first_consistent_union(a, piece)) return std::move(*u);
  }
  throw std::runtime_error("ExploredSet: polygon union failed its consistency check");
}

/// |a ∩ b| where a only ever grows between calls (the tile's U) and b is fixed (Q ∩ core),
/// so the result must lie in [previous, min(|a|, |b|)] up to rounding. Boost.Geometry's
/// intersection occasionally returns a valid but wrong result on near-degenerate input (seen
/// in four rooms: a whole tile's area lost); each candidate is checked against these bounds
/// and the next route is tried: swapped operands, then |a| − |a \ b|. All failing is an
/// error, never a silent decrease of the explored area.
double checked_intersection_area(const BMulti& a, const BMulti& b, double previous) {
  const double area_a = bg::area(a), area_b = bg::area(b);
  const double slack = 1e-9 * (area_a + area_b) + 1e-15;
  const double upper = std::min(area_a, area_b) + slack;
  auto plausible = [&](double v) { return v >= previous - slack && v <= upper; };
  BMulti i;
  bg::intersection(a, b, i);
  if (bg::is_valid(i) && plausible(bg::area(i))) return bg::area(i);
  BMulti swapped;
  bg::intersection(b, a, swapped);
  if (bg::is_valid(swapped) && plausible(bg::area(swapped))) return bg::area(swapped);
  BMulti outside;
  bg::difference(a, b, outside);
  const double by_difference = area_a - bg::area(outside);
  if (bg::is_valid(outside) && plausible(by_difference)) return std::max(previous, by_difference);
  throw std::runtime_error("ExploredSet: explored-area intersection failed its consistency check");
}

}  // namespace explored

double polyline_length(const Polyline& polyline) {
  double sum = 0.0;
  for (std::size_t k = 1; k < polyline.size(); ++k) sum += distance(polyline[k - 1], polyline[k]);
  return sum;
}

struct ExploredSet::Impl {
  double tile_size = 0.0;
  double overlap = 0.0;
  double eta = 0.0;
  std::vector<double> xs, ys;  // tile lines
  std::size_t nx = 0, ny = 0;
  std::shared_ptr<const explored::ExactFreeSpace> free_space;
  std::shared_ptr<const explored::WallClassifier> classifier;
  std::vector<Tile> tiles;
  std::size_t updates = 0;

  std::size_t tile_index(double v, const std::vector<double>& lines) const {
    const double r = std::floor((v - lines.front()) / tile_size);
    if (!(r > 0.0)) return 0;
    return std::min(lines.size() - 2, static_cast<std::size_t>(r));
  }
  const Tile& tile_at(Vec2 q) const { return tiles[tile_index(q.y, ys) * nx + tile_index(q.x, xs)]; }

  void refresh(Tile& t) const;
  void extract_ring(const Tile& t, const BRing& ring, std::vector<Polyline>& out) const;
};

void ExploredSet::Impl::extract_ring(const Tile& t, const BRing& ring,
                                     std::vector<Polyline>& out) const {
  std::vector<Polyline> lines;
  std::vector<std::pair<Vec2, Vec2>> pieces;
  auto emit = [&](Vec2 a, Vec2 b) {
    if (!lines.empty() && lines.back().back() == a) {
      lines.back().push_back(b);
    } else {
      lines.push_back({a, b});
    }
  };
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
    Vec2 a{ring[k].x, ring[k].y}, b{ring[k + 1].x, ring[k + 1].y};
    if (!clip_to_box(a, b, t.x0, t.y0, t.x1, t.y1)) continue;
    // Pieces on the core's upper or right line belong to the neighbouring tile.
    if ((a.x == t.x1 && b.x == t.x1) || (a.y == t.y1 && b.y == t.y1)) continue;
    if (t.kind == TileKind::kAllFree) {
      emit(a, b);
      continue;
    }
    pieces.clear();
    free_space->interior_pieces(a, b, t.walls, pieces);
    for (const auto& [pa, pb] : pieces) emit(pa, pb);
  }
  if (lines.size() >= 2 && lines.back().back() == lines.front().front()) {
    Polyline& last = lines.back();
    last.insert(last.end(), lines.front().begin() + 1, lines.front().end());
    lines.front() = std::move(last);
    lines.pop_back();
  }
  for (Polyline& line : lines) out.push_back(std::move(line));
}

void ExploredSet::Impl::refresh(Tile& t) const {
  t.frontier.clear();
  t.frontier_length = 0.0;
  if (t.kind == TileKind::kAllBlocked) {
    t.s_area = 0.0;
    return;
  }
  BMulti core;
  if (t.kind == TileKind::kAllFree) {
    BPolygon box;
    bg::convert(make_box(t.x0, t.y0, t.x1, t.y1), box);
    core.push_back(std::move(box));
  } else {
    core = t.q_core;
  }
  t.s_area = explored::checked_intersection_area(t.u, core, t.s_area);
  for (const BPolygon& poly : t.u) {
    extract_ring(t, poly.outer(), t.frontier);
    for (const BRing& inner : poly.inners()) extract_ring(t, inner, t.frontier);
  }
  for (const Polyline& line : t.frontier) t.frontier_length += polyline_length(line);
}

ExploredSet::ExploredSet(const PolygonMap& map, ExploredSetOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.tile_size > 0.0) || !std::isfinite(options.tile_size)) {
    throw std::invalid_argument("ExploredSet: tile_size must be positive and finite");
  }
  if (!(options.wall_margin >= 0.0) || !std::isfinite(options.wall_margin)) {
    throw std::invalid_argument("ExploredSet: wall_margin must be >= 0 and finite");
  }
  if (map.boundary.size() < 3) throw std::invalid_argument("ExploredSet: map has no boundary");
  Impl& m = *impl_;
  m.tile_size = options.tile_size;
  m.overlap = 0.01 * options.tile_size;
  m.eta = options.wall_margin > 0.0
              ? options.wall_margin
              : std::min(1e-7, 1e-3 * explored::thinnest_feature(map));

  double xmin = map.boundary.front().x, xmax = xmin, ymin = map.boundary.front().y, ymax = ymin;
  for (Vec2 v : map.boundary) {
    xmin = std::min(xmin, v.x);
    xmax = std::max(xmax, v.x);
    ymin = std::min(ymin, v.y);
    ymax = std::max(ymax, v.y);
  }
  // Tile lines start just outside the map so that the outer walls lie inside the cores.
  auto lines = [&](double lo, double hi) {
    std::vector<double> out;
    const double origin = lo - m.overlap;
    const auto count = static_cast<std::size_t>(std::ceil((hi + m.overlap - origin) / m.tile_size));
    for (std::size_t k = 0; k <= std::max<std::size_t>(count, 1); ++k) {
      out.push_back(origin + static_cast<double>(k) * m.tile_size);
    }
    return out;
  };
  m.xs = lines(xmin, xmax);
  m.ys = lines(ymin, ymax);
  m.nx = m.xs.size() - 1;
  m.ny = m.ys.size() - 1;
  m.free_space = std::make_shared<explored::ExactFreeSpace>(map, m.ys.front(), m.tile_size);
  m.classifier = std::make_shared<explored::WallClassifier>(explored::merged_walls(map),
                                                            m.tile_size, m.eta / 16.0);

  const BPolygon q = map_polygon(map);
  const BPolygon q_dilated = dilated_map_polygon(map, 0.5 * m.eta);
  const auto& edges = m.free_space->edges();
  m.tiles.resize(m.nx * m.ny);
  for (std::size_t iy = 0; iy < m.ny; ++iy) {
    for (std::size_t ix = 0; ix < m.nx; ++ix) {
      Tile& t = m.tiles[iy * m.nx + ix];
      t.x0 = m.xs[ix];
      t.x1 = m.xs[ix + 1];
      t.y0 = m.ys[iy];
      t.y1 = m.ys[iy + 1];
      t.expanded = make_box(t.x0 - m.overlap, t.y0 - m.overlap, t.x1 + m.overlap, t.y1 + m.overlap);
      bg::intersection(q, make_box(t.x0, t.y0, t.x1, t.y1), t.q_core);
      t.q_core_area = bg::area(t.q_core);
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const Vec2 a = edges[e].a, b = edges[e].b;
        if (std::max(a.x, b.x) < t.x0 || std::min(a.x, b.x) > t.x1 || std::max(a.y, b.y) < t.y0 ||
            std::min(a.y, b.y) > t.y1) {
          continue;
        }
        t.walls.push_back(static_cast<int>(e));
      }
      if (!q_dilated.outer().empty()) {
        BPolygon box;
        bg::convert(t.expanded, box);
        bg::difference(box, q_dilated, t.u);
      }
      if (t.walls.empty()) {
        const Side centre = m.free_space->side({0.5 * (t.x0 + t.x1), 0.5 * (t.y0 + t.y1)});
        t.kind = centre == Side::kInside ? TileKind::kAllFree : TileKind::kAllBlocked;
      }
    }
  }
}

ExploredSet::~ExploredSet() = default;
ExploredSet::ExploredSet(const ExploredSet& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
ExploredSet& ExploredSet::operator=(const ExploredSet& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
ExploredSet::ExploredSet(ExploredSet&&) noexcept = default;
ExploredSet& ExploredSet::operator=(ExploredSet&&) noexcept = default;

void ExploredSet::add(const Ring& sensed) {
  Impl& m = *impl_;
  const BMulti pushed = explored::pushed_polygon(sensed, *m.classifier, m.eta);
  const BBox box = bg::return_envelope<BBox>(pushed);
  const std::size_t ix0 = m.tile_index(box.min_corner().x - m.overlap, m.xs);
  const std::size_t ix1 = m.tile_index(box.max_corner().x + m.overlap, m.xs);
  const std::size_t iy0 = m.tile_index(box.min_corner().y - m.overlap, m.ys);
  const std::size_t iy1 = m.tile_index(box.max_corner().y + m.overlap, m.ys);
  for (std::size_t iy = iy0; iy <= iy1; ++iy) {
    for (std::size_t ix = ix0; ix <= ix1; ++ix) {
      Tile& t = m.tiles[iy * m.nx + ix];
      if (t.kind == TileKind::kAllBlocked || !bg::intersects(box, t.expanded)) continue;
      BMulti piece;
      bg::intersection(pushed, t.expanded, piece);
      if (piece.empty()) continue;
      BMulti merged = explored::checked_union(t.u, piece);
      t.u = std::move(merged);
      m.refresh(t);
    }
  }
  ++m.updates;
}

double ExploredSet::explored_area() const {
  double sum = 0.0;
  for (const Tile& t : impl_->tiles) sum += t.s_area;
  return sum;
}

double ExploredSet::free_area() const {
  double sum = 0.0;
  for (const Tile& t : impl_->tiles) sum += t.q_core_area;
  return sum;
}

double ExploredSet::explored_fraction() const {
  const double q = free_area();
  return q > 0.0 ? std::min(1.0, explored_area() / q) : 0.0;
}

std::vector<Polyline> ExploredSet::frontier() const {
  std::vector<Polyline> out;
  for (const Tile& t : impl_->tiles) out.insert(out.end(), t.frontier.begin(), t.frontier.end());
  return out;
}

double ExploredSet::frontier_length() const {
  double sum = 0.0;
  for (const Tile& t : impl_->tiles) sum += t.frontier_length;
  return sum;
}

Side ExploredSet::locate(Vec2 q) const {
  const Side in_q = impl_->free_space->side(q);
  if (in_q == Side::kOutside) return Side::kOutside;
  const Side in_u = side_of_multi(impl_->tile_at(q).u, q);
  if (in_q == Side::kInside) return in_u;
  return in_u == Side::kOutside ? Side::kOutside : Side::kOnBoundary;
}

std::vector<ExploredPolygon> ExploredSet::polygons() const {
  std::vector<BMulti> parts;
  for (const Tile& t : impl_->tiles) {
    if (t.u.empty() || t.kind == TileKind::kAllBlocked) continue;
    BMulti clipped;
    bg::intersection(t.u, t.q_core, clipped);
    if (!clipped.empty()) parts.push_back(std::move(clipped));
  }
  // Pairwise (tree) union keeps the total cost near O(n log n).
  while (parts.size() > 1) {
    std::vector<BMulti> next;
    for (std::size_t k = 0; k + 1 < parts.size(); k += 2) {
      BMulti merged;
      bg::union_(parts[k], parts[k + 1], merged);
      next.push_back(std::move(merged));
    }
    if (parts.size() % 2 == 1) next.push_back(std::move(parts.back()));
    parts = std::move(next);
  }
  std::vector<ExploredPolygon> out;
  if (parts.empty()) return out;
  for (const BPolygon& poly : parts.front()) {
    ExploredPolygon p;
    p.outer = to_ring(poly.outer());
    for (const BRing& inner : poly.inners()) p.holes.push_back(to_ring(inner));
    out.push_back(std::move(p));
  }
  return out;
}

std::string ExploredSet::validity_diagnostic() const {
  const Impl& m = *impl_;
  for (std::size_t k = 0; k < m.tiles.size(); ++k) {
    const Tile& t = m.tiles[k];
    std::ostringstream where;
    where << "tile " << k << " [" << t.x0 << ", " << t.x1 << "] x [" << t.y0 << ", " << t.y1 << "]: ";
    if (std::string why; !t.u.empty() && !bg::is_valid(t.u, why)) {
      return where.str() + "invalid polygon set: " + why;
    }
    if (!(t.s_area >= 0.0) || t.s_area > t.q_core_area * (1.0 + 1e-12) + 1e-12) {
      return where.str() + "explored area outside [0, |Q ∩ tile|]";
    }
    for (const Polyline& line : t.frontier) {
      if (line.size() < 2) return where.str() + "frontier polyline with < 2 vertices";
      // Vertices are exact points rounded to double (a cut on a wall may round to either
      // side of it); a segment's midpoint must not be outside Q.
      for (std::size_t j = 1; j < line.size(); ++j) {
        const Vec2 mid = 0.5 * (line[j - 1] + line[j]);
        if (m.free_space->side(mid) == Side::kOutside) {
          std::ostringstream s;
          s << where.str() << "frontier segment with midpoint (" << mid.x << ", " << mid.y
            << ") outside Q";
          return s.str();
        }
      }
    }
  }
  return {};
}

double ExploredSet::wall_margin() const { return impl_->eta; }
std::size_t ExploredSet::update_count() const { return impl_->updates; }
std::size_t ExploredSet::tile_count() const { return impl_->tiles.size(); }

}  // namespace dcv
