// Tests of the explored set S and the frontier s̃ = ∂S \ ∂Q (section 4.1).
//
// The maps here are axis-aligned, so "strictly inside Q" is decided exactly by double
// comparisons in the test itself, independently of the code under test.

#include "dcv/engine/explored/explored_set.h"

#include <gtest/gtest.h>
#include <polyclipping/clipper.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;

PolygonMap rectangle_map(double w, double h) {
  PolygonMap map;
  map.name = "rect";
  map.boundary = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  return map;
}

/// [0,10] × [0,8] with the square obstacle [4,6] × [3,5] (clockwise).
PolygonMap room_with_obstacle() {
  PolygonMap map = rectangle_map(10, 8);
  map.obstacles.push_back({{4, 3}, {4, 5}, {6, 5}, {6, 3}});
  return map;
}

/// Exact for axis-aligned maps: q strictly inside the boundary rectangle and strictly
/// outside every (axis-aligned rectangular) obstacle's closure.
bool strictly_inside(const PolygonMap& map, Vec2 q) {
  double x0 = map.boundary[0].x, x1 = x0, y0 = map.boundary[0].y, y1 = y0;
  for (Vec2 v : map.boundary) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  if (!(q.x > x0 && q.x < x1 && q.y > y0 && q.y < y1)) return false;
  for (const Ring& o : map.obstacles) {
    double a0 = o[0].x, a1 = a0, b0 = o[0].y, b1 = b0;
    for (Vec2 v : o) {
      a0 = std::min(a0, v.x), a1 = std::max(a1, v.x), b0 = std::min(b0, v.y), b1 = std::max(b1, v.y);
    }
    if (q.x >= a0 && q.x <= a1 && q.y >= b0 && q.y <= b1) return false;
  }
  return true;
}

Ring disk(Vec2 c, double r, int n = 64) {
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * kPi * k / n;
    ring.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return ring;
}

/// Sutherland–Hodgman clip of a convex ring to [x0,x1] × [y0,y1]; cut vertices lie exactly
/// on the clip lines.
Ring clip_to_rect(const Ring& ring, double x0, double y0, double x1, double y1) {
  Ring out = ring;
  auto clip = [&](auto inside, auto cut) {
    Ring in = out;
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Vec2 a = in[i], b = in[(i + 1) % in.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) out.push_back(cut(a, b));
    }
  };
  auto at_x = [](Vec2 a, Vec2 b, double x) {
    return Vec2{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)};
  };
  auto at_y = [](Vec2 a, Vec2 b, double y) {
    return Vec2{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y};
  };
  clip([&](Vec2 p) { return p.x >= x0; }, [&](Vec2 a, Vec2 b) { return at_x(a, b, x0); });
  clip([&](Vec2 p) { return p.x <= x1; }, [&](Vec2 a, Vec2 b) { return at_x(a, b, x1); });
  clip([&](Vec2 p) { return p.y >= y0; }, [&](Vec2 a, Vec2 b) { return at_y(a, b, y0); });
  clip([&](Vec2 p) { return p.y <= y1; }, [&](Vec2 a, Vec2 b) { return at_y(a, b, y1); });
  return out;
}

/// Length of the ring's edges that do not lie on the rectangle's sides.
double non_wall_length(const Ring& ring, double x0, double y0, double x1, double y1) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const bool on_wall = (a.x == x0 && b.x == x0) || (a.x == x1 && b.x == x1) ||
                         (a.y == y0 && b.y == y0) || (a.y == y1 && b.y == y1);
    if (!on_wall) sum += distance(a, b);
  }
  return sum;
}

double total_length(const std::vector<Polyline>& lines) {
  double sum = 0.0;
  for (const Polyline& l : lines) sum += polyline_length(l);
  return sum;
}

/// Every frontier segment's midpoint strictly inside Q (exact for these maps).
void expect_frontier_off_walls(const PolygonMap& map, const ExploredSet& s) {
  for (const Polyline& line : s.frontier()) {
    ASSERT_GE(line.size(), 2u);
    for (std::size_t k = 1; k < line.size(); ++k) {
      const Vec2 mid = 0.5 * (line[k - 1] + line[k]);
      ASSERT_TRUE(strictly_inside(map, mid)) << "frontier midpoint on or beyond a wall at ("
                                             << mid.x << ", " << mid.y << ")";
    }
  }
}

/// A visibility-like polygon by ray casting in the room with the square obstacle: `rays`
/// directions, each cut at the first wall or at range r (rounded hit points: they lie on
/// the walls only up to rounding, as the visibility code's vertices do).
Ring ray_cast_polygon(const PolygonMap& map, Vec2 p, double r, int rays) {
  std::vector<std::pair<Vec2, Vec2>> walls;
  auto add = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) walls.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add(map.boundary);
  for (const Ring& o : map.obstacles) add(o);
  Ring ring;
  for (int k = 0; k < rays; ++k) {
    const double t = 2.0 * kPi * k / rays + 0.01;
    const Vec2 u{std::cos(t), std::sin(t)};
    double best = r;
    for (const auto& [a, b] : walls) {
      const Vec2 e = b - a;
      const double den = cross(u, e);
      if (den == 0.0) continue;
      const double s = cross(a - p, e) / den;  // along the ray
      const double w = cross(a - p, u) / den;  // along the wall
      if (s > 0.0 && w >= 0.0 && w <= 1.0) best = std::min(best, s);
    }
    ring.push_back(p + best * u);
  }
  return ring;
}

/// U's vertices are lattice points: every sensed vertex and every new intersection vertex is
/// rounded by at most √2/2 lattice units, so an area moves by at most that times the boundary
/// length, and a polyline's length by at most √2 units per vertex.
double area_rounding_bound(const ExploredSet& s, double boundary_length) {
  return boundary_length * s.lattice_unit();
}
double length_rounding_bound(const ExploredSet& s, int vertices) {
  return 1.5 * vertices * s.lattice_unit();
}

// --- closed-form cases -------------------------------------------------------------------

TEST(ExploredSet, EmptySetHasNoFrontierAndZeroArea) {
  const ExploredSet s(rectangle_map(15, 10));
  EXPECT_EQ(s.explored_area(), 0.0);
  EXPECT_EQ(s.explored_fraction(), 0.0);
  EXPECT_TRUE(s.frontier().empty());
  EXPECT_NEAR(s.free_area(), 150.0, 1e-12);
  EXPECT_EQ(s.locate({7, 5}), Side::kOutside);
  EXPECT_TRUE(s.is_valid());
  EXPECT_DOUBLE_EQ(s.wall_margin(), 1e-7);
}

TEST(ExploredSet, DiskInsideRoomHasItsPerimeterAsFrontier) {
  const PolygonMap map = rectangle_map(15, 10);
  ExploredSet s(map);
  const Ring d = disk({7.5, 5}, 2.0);
  s.add(d);
  const double perimeter = 64 * 2 * 2.0 * std::sin(kPi / 64);
  const double area = 32 * 4.0 * std::sin(2 * kPi / 64);
  // 64 vertices plus at most 8 cuts at tile seams.
  EXPECT_NEAR(s.frontier_length(), perimeter, length_rounding_bound(s, 64 + 8));
  EXPECT_NEAR(total_length(s.frontier()), s.frontier_length(), 1e-12);
  EXPECT_NEAR(s.explored_area(), area, area_rounding_bound(s, perimeter));
  EXPECT_NEAR(s.explored_fraction(), area / 150.0, area_rounding_bound(s, perimeter) / 150.0);
  EXPECT_TRUE(s.is_valid()) << s.validity_diagnostic();
  expect_frontier_off_walls(map, s);
  EXPECT_EQ(s.locate({7.5, 5}), Side::kInside);
  EXPECT_EQ(s.locate({9.6, 5}), Side::kOutside);
  EXPECT_EQ(s.locate(d[0]), Side::kOnBoundary);  // (9.5, 5): a vertex and a lattice point
  EXPECT_EQ(s.locate({-1, 5}), Side::kOutside);
}

TEST(ExploredSet, DiskCutByWallHasOnlyTheArcAsFrontier) {
  const PolygonMap map = rectangle_map(15, 10);
  ExploredSet s(map);
  const Ring cut = clip_to_rect(disk({1, 5}, 2.0), 0, 0, 15, 10);
  s.add(cut);
  EXPECT_NEAR(s.frontier_length(), non_wall_length(cut, 0, 0, 15, 10), 1e-9);
  EXPECT_NEAR(s.explored_area(), signed_area(cut), 1e-9);
  expect_frontier_off_walls(map, s);
  EXPECT_TRUE(s.is_valid()) << s.validity_diagnostic();
  EXPECT_EQ(s.locate({0, 5}), Side::kOnBoundary);    // an explored wall point
  EXPECT_EQ(s.locate({0, 8.5}), Side::kOutside);     // an unexplored wall point
  EXPECT_EQ(s.locate({-1e-9, 5}), Side::kOutside);   // beyond the wall, inside U
}

TEST(ExploredSet, DiskInCornerTouchingTwoWalls) {
  const PolygonMap map = rectangle_map(15, 10);
  ExploredSet s(map);
  const Ring cut = clip_to_rect(disk({0.5, 9.2}, 2.0), 0, 0, 15, 10);
  s.add(cut);
  EXPECT_NEAR(s.frontier_length(), non_wall_length(cut, 0, 0, 15, 10), 1e-9);
  EXPECT_NEAR(s.explored_area(), signed_area(cut), 1e-9);
  EXPECT_EQ(s.frontier().size() <= 2u, true);  // one arc, possibly broken at a tile seam
  expect_frontier_off_walls(map, s);
  EXPECT_EQ(s.locate({0, 10}), Side::kOnBoundary);
}

TEST(ExploredSet, HandBuiltVisibilityPolygonsAroundAnObstacle) {
  const PolygonMap map = room_with_obstacle();
  ExploredSet s(map);
  EXPECT_NEAR(s.free_area(), 76.0, 1e-12);
  // Every sensed polygon below has a boundary shorter than 50 m.
  const double area_tol = area_rounding_bound(s, 50.0), length_tol = length_rounding_bound(s, 30);
  // From (2, 4): the obstacle's left face is seen; its shadow reaches the two right corners.
  s.add({{0, 0}, {10, 0}, {4, 3}, {4, 5}, {10, 8}, {0, 8}});
  EXPECT_NEAR(s.explored_area(), 50.0, area_tol);
  EXPECT_NEAR(s.frontier_length(), 2 * std::sqrt(45.0), length_tol);
  expect_frontier_off_walls(map, s);
  // From (8, 4), symmetric: two unseen triangles remain above and below the obstacle.
  s.add({{0, 0}, {10, 0}, {10, 8}, {0, 8}, {6, 5}, {6, 3}});
  EXPECT_NEAR(s.explored_area(), 75.0, area_tol);
  EXPECT_NEAR(s.frontier_length(), 4 * std::sqrt(1.25), length_tol);
  expect_frontier_off_walls(map, s);
  EXPECT_EQ(s.locate({5, 2.75}), Side::kOutside);
  EXPECT_EQ(s.locate({5, 2.5}), Side::kOnBoundary);  // apex of the unseen triangle
  EXPECT_EQ(s.locate({5, 3}), Side::kOutside);        // unexplored obstacle face
  EXPECT_EQ(s.locate({4, 4}), Side::kOnBoundary);     // explored obstacle face
  EXPECT_EQ(s.locate({5, 4}), Side::kOutside);        // inside the obstacle
  // From (5, 1): the bottom face; from (5, 7): the top face. Then everything is explored.
  s.add({{0, 0}, {10, 0}, {10, 8}, {8.5, 8}, {6, 3}, {4, 3}, {1.5, 8}, {0, 8}});
  EXPECT_NEAR(s.explored_area(), 75.5, area_tol);
  EXPECT_NEAR(s.frontier_length(), 2 * std::sqrt(1.25), length_tol);
  s.add({{0, 0}, {1.5, 0}, {4, 5}, {6, 5}, {8.5, 0}, {10, 0}, {10, 8}, {0, 8}});
  EXPECT_NEAR(s.explored_fraction(), 1.0, area_tol / 76.0);
  EXPECT_TRUE(s.frontier().empty());
  EXPECT_TRUE(s.is_valid()) << s.validity_diagnostic();
  EXPECT_EQ(s.locate({5, 3}), Side::kOnBoundary);
}

TEST(ExploredSet, LocateInteriorAgreesWithLocateInsideQ) {
  // Two sensed polygons around the obstacle (its shadow triangles unexplored): on a grid of
  // points in the interior of Q (off walls and obstacle), locate_interior is locate.
  const PolygonMap map = room_with_obstacle();
  ExploredSet s(map);
  s.add({{0, 0}, {10, 0}, {4, 3}, {4, 5}, {10, 8}, {0, 8}});
  s.add({{0, 0}, {10, 0}, {10, 8}, {0, 8}, {6, 5}, {6, 3}});
  int inside = 0, outside = 0, boundary = 0;
  for (int ix = 1; ix < 100; ++ix) {
    for (int iy = 1; iy < 80; ++iy) {
      const Vec2 q{0.1 * ix + 0.013, 0.1 * iy + 0.007};
      if (q.x >= 3.95 && q.x <= 6.05 && q.y >= 2.95 && q.y <= 5.05) continue;  // obstacle
      const Side side = s.locate(q);
      ASSERT_EQ(s.locate_interior(q), side) << q.x << ", " << q.y;
      (side == Side::kInside ? inside : side == Side::kOutside ? outside : boundary)++;
    }
  }
  // Both answers occur (the unexplored shadows), so the agreement is not vacuous.
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 50);
  // The shadow edges' apexes and lattice points aside, exactly on the boundary is rare.
  EXPECT_LT(boundary, 20);
}

TEST(ExploredSet, EdgePartlyAlongAWallIsFrontierOnlyOffTheWall) {
  // The top edge y = 3 of this rectangle runs along the obstacle's bottom face for x ∈ [4, 6].
  const PolygonMap map = room_with_obstacle();
  ExploredSet s(map);
  s.add({{0, 0}, {10, 0}, {10, 3}, {0, 3}});
  EXPECT_NEAR(s.frontier_length(), 8.0, 1e-12);
  expect_frontier_off_walls(map, s);
  EXPECT_NEAR(s.explored_area(), 30.0, 1e-9);
  EXPECT_EQ(s.locate({5, 3}), Side::kOnBoundary);
  EXPECT_EQ(s.locate({2, 3}), Side::kOnBoundary);
}

TEST(ExploredSet, RingOfRectanglesLeavesAHole) {
  const PolygonMap map = rectangle_map(15, 10);
  ExploredSet s(map);
  s.add({{2, 2}, {13, 2}, {13, 3}, {2, 3}});
  s.add({{12, 2}, {13, 2}, {13, 8}, {12, 8}});
  s.add({{2, 7}, {13, 7}, {13, 8}, {2, 8}});
  s.add({{2, 2}, {3, 2}, {3, 8}, {2, 8}});
  const auto polys = s.polygons();
  ASSERT_EQ(polys.size(), 1u);
  EXPECT_EQ(polys[0].holes.size(), 1u);
  EXPECT_NEAR(signed_area(polys[0].outer) + signed_area(polys[0].holes[0]), s.explored_area(), 1e-9);
  EXPECT_NEAR(s.explored_area(), 66.0 - 36.0, 1e-9);
  EXPECT_NEAR(s.frontier_length(), 2 * (11 + 6) + 2 * (9 + 4), 1e-9);
  EXPECT_EQ(s.locate({7, 5}), Side::kOutside);
  EXPECT_EQ(s.locate({7, 4}), Side::kOutside);
  EXPECT_EQ(s.locate({7, 3}), Side::kOnBoundary);
}

TEST(ExploredSet, ThinWallSetsTheMarginAndIsNotSeenThrough) {
  PolygonMap map = rectangle_map(10, 10);
  map.obstacles.push_back({{5, 2}, {5, 8}, {5 + 1e-5, 8}, {5 + 1e-5, 2}});
  ExploredSet s(map);
  EXPECT_NEAR(s.wall_margin(), 1e-8, 1e-15);
  // The left side up to the thin wall's left face, from x = 1 to x = 5.
  s.add({{1, 3}, {5, 3}, {5, 7}, {1, 7}});
  EXPECT_EQ(s.locate({5 + 2e-5, 5}), Side::kOutside);  // just beyond the wall
  EXPECT_EQ(s.locate({5, 5}), Side::kOnBoundary);
  EXPECT_NEAR(s.frontier_length(), 4 + 4 + 4, 1e-9);
  expect_frontier_off_walls(map, s);
}

TEST(ExploredSet, CopyIsASnapshot) {
  ExploredSet s(rectangle_map(15, 10));
  s.add(disk({3, 3}, 1.0));
  const ExploredSet snapshot = s;
  s.add(disk({10, 5}, 1.0));
  EXPECT_EQ(snapshot.update_count(), 1u);
  EXPECT_EQ(s.update_count(), 2u);
  EXPECT_LT(snapshot.explored_area(), s.explored_area());
  EXPECT_EQ(snapshot.locate({10, 5}), Side::kOutside);
}

TEST(ExploredSet, RejectsBadInput) {
  ExploredSet s(rectangle_map(15, 10));
  EXPECT_THROW(s.add({{1, 1}, {2, 2}}), std::invalid_argument);
  EXPECT_THROW(s.add({{1, 1}, {1, 2}, {2, 1}}), std::invalid_argument);            // clockwise
  EXPECT_THROW(s.add({{1, 1}, {3, 3}, {3, 1}, {1, 3}}), std::invalid_argument);    // bow tie
  EXPECT_THROW(s.add({{1, 1}, {2, 1}, {2, NAN}}), std::invalid_argument);
  EXPECT_THROW(ExploredSet(rectangle_map(1, 1), {.tile_size = 0.0}), std::invalid_argument);
  EXPECT_EQ(s.update_count(), 0u);
  EXPECT_TRUE(s.frontier().empty());
}

// --- scripted sweeps ---------------------------------------------------------------------

TEST(ExploredSet, LawnmowerSweepOfConvexRoomExploresEverything) {
  const PolygonMap map = rectangle_map(15, 10);
  ExploredSet s(map);
  double last_area = 0.0;
  int step = 0;
  for (double y : {1.0, 4.0, 7.0, 9.0}) {
    for (int k = 0; k <= 30; ++k) {
      const double x = (static_cast<int>(y) % 2 == 0) ? 15.0 - 0.5 * k : 0.5 * k;
      const Ring d = clip_to_rect(disk({x, y}, 2.0), 0, 0, 15, 10);
      s.add(d);
      ++step;
      ASSERT_TRUE(s.is_valid()) << "after update " << step << ": " << s.validity_diagnostic();
      const double area = s.explored_area();
      ASSERT_GE(area, last_area) << "area decreased at update " << step;
      last_area = area;
      expect_frontier_off_walls(map, s);
    }
  }
  EXPECT_NEAR(s.explored_fraction(), 1.0, 1e-9);
  EXPECT_TRUE(s.frontier().empty()) << total_length(s.frontier());
  EXPECT_EQ(s.locate({7.3, 5.1}), Side::kInside);
  EXPECT_EQ(s.locate({15, 5.1}), Side::kOnBoundary);
}

TEST(ExploredSet, RayCastSweepAroundObstacleStaysValid) {
  const PolygonMap map = room_with_obstacle();
  ExploredSet s(map);
  double last_area = 0.0;
  const std::vector<Vec2> path = {{1, 1}, {9, 1}, {9, 7}, {1, 7}, {1, 1.5}};
  int step = 0;
  for (std::size_t leg = 0; leg + 1 < path.size(); ++leg) {
    for (int k = 0; k < 12; ++k) {
      const Vec2 p = path[leg] + (k / 12.0) * (path[leg + 1] - path[leg]);
      s.add(ray_cast_polygon(map, p, 3.0, 256));
      ++step;
      ASSERT_TRUE(s.is_valid()) << "after update " << step << ": " << s.validity_diagnostic();
      ASSERT_GE(s.explored_area(), last_area);
      last_area = s.explored_area();
      expect_frontier_off_walls(map, s);
    }
  }
  // Unlimited range from four points around the obstacle sees everything.
  for (Vec2 p : {Vec2{2, 4}, Vec2{8, 4}, Vec2{5, 1}, Vec2{5, 7}, Vec2{1, 1}, Vec2{9, 7}}) {
    s.add(ray_cast_polygon(map, p, 100.0, 2048));
  }
  EXPECT_TRUE(s.is_valid()) << s.validity_diagnostic();
  EXPECT_GT(s.explored_fraction(), 0.999);
  EXPECT_LE(s.explored_fraction(), 1.0);
  expect_frontier_off_walls(map, s);
}

/// Area of the symmetric difference of two explored sets' polygons, m² (Clipper on the
/// sets' common lattice, whose points the polygons' vertices are exactly).
double symmetric_difference_area(const ExploredSet& a, const ExploredSet& b) {
  namespace cl = ClipperLib;
  const double unit = a.lattice_unit();
  const auto paths = [unit](const ExploredSet& s) {
    cl::Paths out;
    const auto add = [&](const Ring& ring) {
      cl::Path& path = out.emplace_back();
      for (Vec2 v : ring) {
        path.push_back({static_cast<cl::cInt>(std::llround(v.x / unit)),
                        static_cast<cl::cInt>(std::llround(v.y / unit))});
      }
    };
    for (const ExploredPolygon& p : s.polygons()) {
      add(p.outer);
      for (const Ring& hole : p.holes) add(hole);
    }
    return out;
  };
  cl::Clipper clipper;
  clipper.AddPaths(paths(a), cl::ptSubject, true);
  clipper.AddPaths(paths(b), cl::ptClip, true);
  cl::Paths x;
  clipper.Execute(cl::ctXor, x, cl::pftNonZero, cl::pftNonZero);
  double area = 0.0;
  for (const cl::Path& path : x) area += cl::Area(path);
  return std::abs(area) * unit * unit;
}

// add_all is the same set as the sequence of add() calls, up to where the rounding of new
// vertices to the lattice falls: three robots' paths around the obstacle, sensed every 5 cm
// and added in batches of 12 (a discrete step's 4 points each), against one by one; with
// the sensing points given (add_all(rings, seen_from)), the wall push of a ring that winds
// once around its point skips the overlay, and the set must be the same too. The
// symmetric difference must stay within the rounding bound (lattice unit × the perimeters
// of the polygons added); a batch clip with even-odd fill (overlapping pieces cancel) or a
// dropped piece misses it by orders of magnitude.
TEST(ExploredSet, BatchIsTheSameSetAsOneByOne) {
  const PolygonMap map = room_with_obstacle();
  const std::vector<std::vector<Vec2>> paths = {
      {{1, 1}, {9, 1}, {9, 7}}, {{1, 7}, {3.5, 2}, {8, 2.5}}, {{5, 7.5}, {7, 4}, {5, 0.5}}};
  ExploredSet one_by_one(map), batched(map), star_batched(map);
  std::vector<Ring> batch;
  std::vector<Vec2> seen_from;
  double perimeters = 0.0;
  std::size_t added = 0;
  for (int k = 0; k <= 160; ++k) {
    for (const std::vector<Vec2>& path : paths) {
      const double s = 0.05 * k;  // arc length along the path
      const double first = distance(path[0], path[1]);
      const Vec2 p = s <= first ? path[0] + (s / first) * (path[1] - path[0])
                                : path[1] + std::min(1.0, (s - first) / distance(path[1], path[2])) *
                                                (path[2] - path[1]);
      Ring sensed = ray_cast_polygon(map, p, 2.0, 256);
      for (std::size_t j = 0; j < sensed.size(); ++j) perimeters += distance(sensed[j], sensed[(j + 1) % sensed.size()]);
      one_by_one.add(sensed);
      batch.push_back(std::move(sensed));
      seen_from.push_back(p);
      ++added;
    }
    if (batch.size() == 12 || k == 160) {
      batched.add_all(batch);
      star_batched.add_all(batch, seen_from);  // the push without overlay where it may
      batch.clear();
      seen_from.clear();
      ASSERT_TRUE(batched.is_valid()) << batched.validity_diagnostic();
      ASSERT_TRUE(star_batched.is_valid()) << star_batched.validity_diagnostic();
    }
  }
  EXPECT_THROW(star_batched.add_all({disk({5, 1}, 0.5)}, {{5, 1}, {5, 2}}), std::invalid_argument);
  EXPECT_EQ(batched.update_count(), added);
  EXPECT_EQ(one_by_one.update_count(), added);
  const double bound = batched.lattice_unit() * perimeters;
  EXPECT_GT(one_by_one.explored_fraction(), 0.5);
  EXPECT_NEAR(batched.explored_area(), one_by_one.explored_area(), bound);
  EXPECT_LE(symmetric_difference_area(batched, one_by_one), bound);
  EXPECT_NEAR(batched.frontier_length(), one_by_one.frontier_length(), 1e-6);
  expect_frontier_off_walls(map, batched);
  EXPECT_EQ(star_batched.update_count(), added);
  EXPECT_NEAR(star_batched.explored_area(), one_by_one.explored_area(), bound);
  EXPECT_LE(symmetric_difference_area(star_batched, one_by_one), bound);
  EXPECT_NEAR(star_batched.frontier_length(), one_by_one.frontier_length(), 1e-6);
  expect_frontier_off_walls(map, star_batched);
}

// A tile whose core is explored completely ignores later polygons (their only addition to U
// would lie outside Q). Two passes of a sweep around the obstacle, added one by one (the
// tiles complete during the first pass skip the second), against all the rings in one
// add_all (nothing is complete at its start, so nothing is skipped): the same set and
// frontier. Skipping a tile that still has unexplored area (e.g. any tile without frontier,
// also an unexplored one) misses the reference by square metres.
TEST(ExploredSet, CompletedTilesIgnoreFurtherPolygons) {
  const PolygonMap map = room_with_obstacle();
  ExploredSet one_by_one(map), all_at_once(map);
  std::vector<Ring> rings;
  double perimeters = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    for (double y : {1.0, 4.0, 7.0}) {
      for (int k = 0; k <= 36; ++k) {
        const Vec2 p{0.5 + 0.25 * k, y};
        if (strictly_inside(map, p) && !(p.x > 3.5 && p.x < 6.5 && p.y > 2.5 && p.y < 5.5)) {
          Ring sensed = ray_cast_polygon(map, p, 2.0, 256);
          for (std::size_t j = 0; j < sensed.size(); ++j) {
            perimeters += distance(sensed[j], sensed[(j + 1) % sensed.size()]);
          }
          one_by_one.add(sensed);
          rings.push_back(std::move(sensed));
        }
      }
    }
  }
  all_at_once.add_all(rings);
  ASSERT_TRUE(one_by_one.is_valid()) << one_by_one.validity_diagnostic();
  EXPECT_EQ(one_by_one.update_count(), rings.size());
  EXPECT_GT(all_at_once.explored_fraction(), 0.99);
  const double bound = one_by_one.lattice_unit() * perimeters;
  EXPECT_NEAR(one_by_one.explored_area(), all_at_once.explored_area(), bound);
  EXPECT_LE(symmetric_difference_area(one_by_one, all_at_once), bound);
  EXPECT_NEAR(one_by_one.frontier_length(), all_at_once.frontier_length(), 1e-6);
  expect_frontier_off_walls(map, one_by_one);
}

// --- frontier ownership ------------------------------------------------------------------

TEST(SplitFrontier, HalvesOfACentredDisk) {
  ExploredSet s(rectangle_map(15, 10));
  s.add(disk({7.5, 5}, 2.0));
  const auto shares = split_frontier(
      s.frontier(), 2, [](Vec2 q) { return q.x < 7.5 ? std::size_t{0} : std::size_t{1}; }, 1e-10);
  ASSERT_EQ(shares.size(), 2u);
  const double perimeter = 64 * 2 * 2.0 * std::sin(kPi / 64);
  EXPECT_NEAR(shares[0].length, perimeter / 2, 1e-9);
  EXPECT_NEAR(shares[1].length, perimeter / 2, 1e-9);
  for (const Polyline& l : shares[0].pieces) {
    for (Vec2 v : l) EXPECT_LE(v.x, 7.5 + 1e-9);
  }
  for (const Polyline& l : shares[1].pieces) {
    for (Vec2 v : l) EXPECT_GE(v.x, 7.5 - 1e-9);
  }
}

TEST(SplitFrontier, ThreeBandsMatchIndependentClipping) {
  ExploredSet s(rectangle_map(15, 10));
  const Ring d = disk({7.5, 5}, 2.0);
  s.add(d);
  auto band = [](Vec2 q) { return q.x < 6.3 ? std::size_t{0} : q.x < 8.1 ? std::size_t{1} : std::size_t{2}; };
  const auto shares = split_frontier(s.frontier(), 4, band, 1e-10);
  // Independent: length of the disk polygon's edges inside each band.
  double expected[3] = {0, 0, 0};
  const double cuts[4] = {-1e9, 6.3, 8.1, 1e9};
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Vec2 a = d[i], b = d[(i + 1) % d.size()];
    for (int j = 0; j < 3; ++j) {
      const double lo = std::max(std::min(a.x, b.x), cuts[j]);
      const double hi = std::min(std::max(a.x, b.x), cuts[j + 1]);
      if (hi > lo) expected[j] += (hi - lo) / std::abs(b.x - a.x) * distance(a, b);
    }
  }
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(shares[static_cast<std::size_t>(j)].length, expected[j], 1e-8);
  EXPECT_TRUE(shares[3].empty());  // robot 3 is unemployed
}

// A frontier vertex cut exactly at a wall and rounded may lie a few ulps outside Q, where the
// geodesic Voronoi owner is undefined (seen on the TurtleBot3 map: (1.2000000000000008,
// 0.14999999994673341)). Such a sample takes the owner of the nearest owned point inward.
TEST(SplitFrontier, SamplesWithoutOwnerTakeTheOwnerInward) {
  const std::vector<Polyline> f = {{{0, 0}, {1, 0}, {2, 0}}};
  const auto owner = [](Vec2 q) {
    if (q.x <= 0.0 || q.x >= 2.0) return kNoOwner;  // both ends "outside Q"
    return q.x < 1.5 ? std::size_t{0} : std::size_t{1};
  };
  const auto shares = split_frontier(f, 2, owner, 1e-9, 0.25);
  EXPECT_NEAR(shares[0].length, 1.5, 1e-8);
  EXPECT_NEAR(shares[1].length, 0.5, 1e-8);
  EXPECT_EQ(shares[0].pieces.front().front(), (Vec2{0, 0}));  // the ends stay where they were
  EXPECT_EQ(shares[1].pieces.back().back(), (Vec2{2, 0}));
  // A segment of which no point has an owner is an internal error, not a silent drop.
  EXPECT_THROW(split_frontier(f, 2, [](Vec2) { return kNoOwner; }, 1e-9), std::logic_error);
}

TEST(SplitFrontier, RejectsBadArguments) {
  std::vector<Polyline> f = {{{0, 0}, {1, 0}}};
  EXPECT_THROW(split_frontier(f, 1, [](Vec2) { return std::size_t{0}; }, 0.0), std::invalid_argument);
  EXPECT_THROW(split_frontier(f, 1, [](Vec2) { return std::size_t{3}; }, 1e-6), std::out_of_range);
  EXPECT_TRUE(split_frontier({}, 2, [](Vec2) { return std::size_t{0}; }, 1e-6)[1].empty());
}

}  // namespace
}  // namespace dcv

// Regression: the sensing positions of a discrete centroidal run in four rooms (three robots,
// r = 2 m, chords of sagitta 5 cm) on which Boost.Geometry's intersection once returned a
// valid but wrong U ∩ Q for a tile and the explored area dropped by 5.5 m² (update 146).
// The explored area must never decrease, whatever the library does.
TEST(ExploredSetRegression, FourRoomsCentroidalPathNeverLosesArea) {
  const dcv::PolygonMap map = dcv::test::library_map("four_rooms_15x10");
  const dcv::VisibilityIndex visibility(map);
  dcv::ExploredSet explored(map);
  std::ifstream path(std::string(DCV_SOURCE_DIR) +
                     "/tests/data/explored_set/four_rooms_centroidal_path.txt");
  ASSERT_TRUE(path.good());
  double x = 0, y = 0, previous = 0;
  int updates = 0;
  while (path >> x >> y) {
    explored.add(visibility.limited_visibility_polygon({x, y}, 2.0, 0.05));
    const double area = explored.explored_area();
    ASSERT_GE(area, previous) << "update " << updates << " at (" << x << ", " << y << ")";
    previous = area;
    ++updates;
  }
  EXPECT_EQ(updates, 264);
  EXPECT_TRUE(explored.is_valid()) << explored.validity_diagnostic();
  EXPECT_GT(explored.explored_fraction(), 0.39);
}
