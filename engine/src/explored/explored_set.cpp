/// \file
/// ExploredSet: the tiled union U of pushed sensed polygons, S = U ∩ Q, and the frontier
/// ∂U ∩ int(Q) (section 4.1). See docs/explored-set.md.

#include "dcv/engine/explored/explored_set.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <span>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "explored/explored_set_free_space.h"
#include "explored/explored_set_lattice.h"
#include "explored/explored_set_sensed.h"
#include "dcv/maps/point_location.h"

namespace dcv {

namespace cl = ClipperLib;
using explored::Lattice;

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

enum class TileKind { kMixed, kAllFree, kAllBlocked };

/// One square tile: U ∩ (core grown by the overlap), with S-area and frontier of its core.
/// Polygons are lattice paths in the tile's frame (lattice coordinates minus `origin`).
struct Tile {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // core [x0, x1] × [y0, y1], m
  cl::IntPoint origin;      // the tile's frame: the lattice point nearest the core's centre
  cl::Path expanded;        // core grown by the overlap
  cl::Paths q_core;         // Q ∩ core (a box for an all-free tile)
  double q_core_area = 0.0;
  TileKind kind = TileKind::kMixed;
  std::vector<int> walls;   // indices of Q's edges meeting the closed core
  cl::Paths u;              // U ∩ expanded
  std::vector<Ring> u_rings;  // u in metres (exact lattice points), for the frontier
  BandedRings u_locator;      // u_rings in bands, for locate
  double s_area = 0.0;      // |U ∩ Q ∩ core|
  std::vector<Polyline> frontier;
  double frontier_length = 0.0;
};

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

/// Q on the lattice: the boundary ring counter-clockwise, obstacle rings clockwise.
cl::Paths map_paths(const PolygonMap& map, const Lattice& lattice) {
  cl::Paths out{lattice.to_path(map.boundary)};
  for (const Ring& obstacle : map.obstacles) out.push_back(lattice.to_path(obstacle));
  return out;
}

/// Q grown by `h` m into the obstacles and beyond the boundary (Clipper's mitred offset of
/// the lattice rings). Its complement C_in (points farther than ~h from Q) is stored as
/// explored from the start: it lies outside Q, so S = U ∩ Q and ∂U ∩ int(Q) are unchanged,
/// but the wall strips of the sensed polygons (depth η = 2h) merge with it, so ∂U keeps no
/// trace along walls that are explored. Obstacles thinner than 2h vanish from it (there
/// C_in is simply not used).
cl::Paths dilated_map(const cl::Paths& q, double h, const Lattice& lattice) {
  cl::ClipperOffset offset(4.0);
  offset.AddPaths(q, cl::jtMiter, cl::etClosedPolygon);
  cl::Paths out;
  offset.Execute(out, h / lattice.unit());
  return out;
}

/// The lattice of a map: it resolves the wall margin (η ≥ 16 units: the push and the 2τ = η/8
/// shift of wall-touching vertices survive the rounding) and keeps a tile's frame in
/// Clipper's low range. \throws std::invalid_argument if the map's coordinates do not fit.
Lattice lattice_for(const PolygonMap& map, double tile_size, double eta) {
  double max_abs = 0.0;
  for (Vec2 v : map.boundary) max_abs = std::max({max_abs, std::abs(v.x), std::abs(v.y)});
  return Lattice(eta / 16.0, 0.5 * tile_size + 0.02 * tile_size, max_abs + 2.0 * tile_size);
}

}  // namespace

namespace {

/// The tile size and wall margin η of an explored set of `map` — one choice shared by the
/// constructor and explored_set_limit_violation: at most kMaxTilesPerSide tiles along a side
/// (a 200 km map with 3 m tiles would need 4e9), and η = options.wall_margin, or
/// min(1e-7 m, 1e-3 × the map's thinnest feature).
struct TileChoice {
  double tile_size = 0.0;
  double eta = 0.0;
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;  ///< bounding box of the boundary
};

TileChoice tile_choice(const PolygonMap& map, const ExploredSetOptions& options) {
  double xmin = map.boundary.front().x, xmax = xmin, ymin = map.boundary.front().y, ymax = ymin;
  for (Vec2 v : map.boundary) {
    xmin = std::min(xmin, v.x);
    xmax = std::max(xmax, v.x);
    ymin = std::min(ymin, v.y);
    ymax = std::max(ymax, v.y);
  }
  TileChoice c;
  c.xmin = xmin, c.xmax = xmax, c.ymin = ymin, c.ymax = ymax;
  c.tile_size = std::max(options.tile_size, std::max(xmax - xmin, ymax - ymin) / kMaxTilesPerSide);
  c.eta = options.wall_margin > 0.0 ? options.wall_margin
                                    : std::min(1e-7, 1e-3 * explored::thinnest_feature(map));
  return c;
}

}  // namespace

std::string explored_set_limit_violation(const PolygonMap& map, ExploredSetOptions options) {
  if (map.boundary.size() < 3) return "the map has no boundary";
  try {
    const TileChoice c = tile_choice(map, options);
    if (!(c.eta > 0.0)) return "the map's thinnest feature is 0: walls touch";
    (void)lattice_for(map, c.tile_size, c.eta);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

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
  std::shared_ptr<const Lattice> lattice;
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
  void extract_ring(const Tile& t, const Ring& ring, std::vector<Polyline>& out) const;
};

void ExploredSet::Impl::extract_ring(const Tile& t, const Ring& ring,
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
  for (std::size_t k = 0; k < ring.size(); ++k) {
    Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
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
  t.u_rings.clear();
  for (const cl::Path& path : t.u) t.u_rings.push_back(lattice->to_ring(path, t.origin));
  t.u_locator = BandedRings(t.u_rings);
  if (t.kind == TileKind::kAllBlocked) {
    t.s_area = 0.0;
    return;
  }
  // |U ∩ Q ∩ core| never decreases (U only grows); Clipper's result may differ from the exact
  // area by the rounding of its new vertices, bounded by unit × the operands' perimeters.
  const cl::Paths s_core = explored::intersection_of(t.u, t.q_core);
  const double area = lattice->area(s_core);
  const double slack = lattice->unit() * (lattice->perimeter(t.u) + lattice->perimeter(t.q_core));
  if (!(area >= t.s_area - slack && area <= t.q_core_area + slack)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "ExploredSet: explored area of tile [" << t.x0 << ", " << t.x1 << "] x [" << t.y0
        << ", " << t.y1 << "] went from " << t.s_area << " to " << area << " m² (internal error)";
    throw std::logic_error(msg.str());
  }
  t.s_area = std::clamp(area, t.s_area, t.q_core_area);
  for (const Ring& ring : t.u_rings) extract_ring(t, ring, t.frontier);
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
  const TileChoice choice = tile_choice(map, options);
  const double xmin = choice.xmin, xmax = choice.xmax, ymin = choice.ymin, ymax = choice.ymax;
  m.tile_size = choice.tile_size;
  m.overlap = 0.01 * m.tile_size;
  m.eta = choice.eta;
  m.lattice = std::make_shared<Lattice>(lattice_for(map, m.tile_size, m.eta));
  const Lattice& lattice = *m.lattice;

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

  const cl::Paths q = map_paths(map, lattice);
  const cl::Paths q_dilated = dilated_map(q, 0.5 * m.eta, lattice);
  const auto& edges = m.free_space->edges();
  m.tiles.resize(m.nx * m.ny);
  for (std::size_t iy = 0; iy < m.ny; ++iy) {
    for (std::size_t ix = 0; ix < m.nx; ++ix) {
      Tile& t = m.tiles[iy * m.nx + ix];
      t.x0 = m.xs[ix];
      t.x1 = m.xs[ix + 1];
      t.y0 = m.ys[iy];
      t.y1 = m.ys[iy + 1];
      t.origin = lattice.to_lattice({0.5 * (t.x0 + t.x1), 0.5 * (t.y0 + t.y1)});
      t.expanded = explored::box_path(lattice.to_lattice({t.x0 - m.overlap, t.y0 - m.overlap}, t.origin),
                            lattice.to_lattice({t.x1 + m.overlap, t.y1 + m.overlap}, t.origin));
      const cl::Paths core{explored::box_path(lattice.to_lattice({t.x0, t.y0}, t.origin),
                                    lattice.to_lattice({t.x1, t.y1}, t.origin))};
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const Vec2 a = edges[e].a, b = edges[e].b;
        if (std::max(a.x, b.x) < t.x0 || std::min(a.x, b.x) > t.x1 || std::max(a.y, b.y) < t.y0 ||
            std::min(a.y, b.y) > t.y1) {
          continue;
        }
        t.walls.push_back(static_cast<int>(e));
      }
      if (t.walls.empty()) {
        const Side centre = m.free_space->side({0.5 * (t.x0 + t.x1), 0.5 * (t.y0 + t.y1)});
        t.kind = centre == Side::kInside ? TileKind::kAllFree : TileKind::kAllBlocked;
      }
      if (t.kind == TileKind::kAllBlocked) continue;
      t.q_core = t.kind == TileKind::kAllFree
                     ? core
                     : explored::intersection_of(explored::translated(q, -t.origin.X, -t.origin.Y), core);
      t.q_core_area = lattice.area(t.q_core);
      if (t.kind == TileKind::kMixed && !q_dilated.empty()) {
        t.u = explored::difference_of(
            {t.expanded}, explored::translated(q_dilated, -t.origin.X, -t.origin.Y));
      }
      m.refresh(t);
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

void ExploredSet::add(const Ring& sensed) { add_all({sensed}); }

void ExploredSet::add_all(const std::vector<Ring>& sensed) { add_all(sensed, {}); }

void ExploredSet::add_all(const std::vector<Ring>& sensed, const std::vector<Vec2>& seen_from) {
  if (!seen_from.empty() && seen_from.size() != sensed.size()) {
    throw std::invalid_argument("ExploredSet::add_all: one sensing point per ring, or none");
  }
  Impl& m = *impl_;
  // Every ring is checked (and may throw) before the set changes.
  for (const Ring& ring : sensed) explored::check_sensed_ring(ring);
  // A tile whose core is explored completely (no frontier, |S ∩ core| = |Q ∩ core|: its U
  // contains int(Q) ∩ core) is left as it is. A polygon adds nothing to S there, and what
  // it would add to U lies outside Q (its wall strips), so neither S nor the frontier, now
  // or after later updates, depends on it. A ring whose box meets only such tiles (or
  // blocked ones) is not pushed at all.
  const auto wanted = [](const Tile& t) {
    return t.kind != TileKind::kAllBlocked && !(t.frontier.empty() && t.s_area == t.q_core_area);
  };
  const auto for_tiles = [&m](Vec2 lo, Vec2 hi, auto&& visit) {
    const std::size_t ix0 = m.tile_index(lo.x - m.overlap, m.xs);
    const std::size_t ix1 = m.tile_index(hi.x + m.overlap, m.xs);
    const std::size_t iy0 = m.tile_index(lo.y - m.overlap, m.ys);
    const std::size_t iy1 = m.tile_index(hi.y + m.overlap, m.ys);
    for (std::size_t iy = iy0; iy <= iy1; ++iy) {
      for (std::size_t ix = ix0; ix <= ix1; ++ix) visit(iy * m.nx + ix);
    }
  };
  std::vector<explored::PushedPolygon> pushed;
  pushed.reserve(sensed.size());
  for (std::size_t i = 0; i < sensed.size(); ++i) {
    ++m.updates;
    // The pushed polygon lies within 8η of the ring's box (a mitre moves a vertex by at most
    // η·√(2/0.05) ≈ 6.3η, every other push by η; the lattice rounding is η/16 at most).
    Vec2 lo = sensed[i].front(), hi = lo;
    for (Vec2 v : sensed[i]) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
    const Vec2 margin{8.0 * m.eta, 8.0 * m.eta};
    bool any = false;
    for_tiles(lo - margin, hi + margin, [&](std::size_t k) { any = any || wanted(m.tiles[k]); });
    if (!any) continue;
    pushed.push_back(explored::pushed_polygon(sensed[i], *m.classifier, m.eta, *m.lattice,
                                              seen_from.empty() ? nullptr : &seen_from[i]));
  }
  // Each tile meets the batch's polygons once: their pieces, clamped outside its box, are
  // clipped to it in one Clipper pass (non-zero fill: the union of the pieces; every path is
  // a Clipper result, outer rings counter-clockwise and holes clockwise) and that is united
  // with the tile's U in one more. Per polygon and tile this was a clip and a union, each a
  // sweep over all of U's vertices in the tile.
  std::vector<cl::Paths> pieces(m.tiles.size());
  std::vector<char> is_met(m.tiles.size(), 0);
  std::vector<std::size_t> met;
  for (const explored::PushedPolygon& p : pushed) {
    for_tiles(p.lo, p.hi, [&](std::size_t k) {
      const Tile& t = m.tiles[k];
      if (!wanted(t)) return;
      if (!is_met[k]) {
        is_met[k] = 1;
        met.push_back(k);
      }
      cl::Paths clamped = explored::clamped_outside(
          explored::translated(p.paths, p.origin.X - t.origin.X, p.origin.Y - t.origin.Y),
          t.expanded[0], t.expanded[2]);
      for (cl::Path& path : clamped) pieces[k].push_back(std::move(path));
    });
  }
  std::sort(met.begin(), met.end());
  std::vector<std::size_t> touched;
  for (const std::size_t k : met) {
    Tile& t = m.tiles[k];
    const cl::Paths piece = explored::intersection_of(pieces[k], {t.expanded});
    if (piece.empty()) continue;
    cl::Paths grown = explored::union_of(t.u, piece, *m.lattice);
    // A piece already inside U leaves Clipper's union as it was: the tile's frontier,
    // area and point location (refresh, a function of U alone) stay the same.
    if (grown == t.u) continue;
    t.u = std::move(grown);
    touched.push_back(k);
  }
  for (const std::size_t k : touched) m.refresh(m.tiles[k]);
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
  const Side in_u = impl_->tile_at(q).u_locator.locate(q);
  if (in_q == Side::kInside) return in_u;
  return in_u == Side::kOutside ? Side::kOutside : Side::kOnBoundary;
}

Side ExploredSet::locate_interior(Vec2 q) const { return impl_->tile_at(q).u_locator.locate(q); }

std::vector<ExploredPolygon> ExploredSet::polygons() const {
  const Impl& m = *impl_;
  // S ∩ core per tile, in lattice coordinates, merged by one union (the cores only share
  // their edges).
  cl::Clipper clipper;
  for (const Tile& t : m.tiles) {
    if (t.u.empty() || t.kind == TileKind::kAllBlocked) continue;
    clipper.AddPaths(explored::translated(explored::intersection_of(t.u, t.q_core), t.origin.X, t.origin.Y),
                     cl::ptSubject, true);
  }
  cl::PolyTree tree;
  clipper.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
  std::vector<ExploredPolygon> out;
  for (const cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
    if (node->IsHole()) continue;
    ExploredPolygon p;
    p.outer = m.lattice->to_ring(node->Contour);
    for (const cl::PolyNode* hole : node->Childs) p.holes.push_back(m.lattice->to_ring(hole->Contour));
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
    for (const cl::Path& path : t.u) {
      if (path.size() < 3) return where.str() + "polygon with fewer than 3 vertices";
    }
    if (!(t.s_area >= 0.0) || t.s_area > t.q_core_area) {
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
double ExploredSet::lattice_unit() const { return impl_->lattice->unit(); }
std::size_t ExploredSet::update_count() const { return impl_->updates; }
std::size_t ExploredSet::tile_count() const { return impl_->tiles.size(); }

}  // namespace dcv
