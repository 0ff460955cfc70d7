// Voronoi partitions: Algorithm A.1 and Def. 2.13 in convex maps; geodesic membership,
// cells and neighbours (Def. 2.12, section 4.1) against a brute-force labelling.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/maps/ring.h"
#include "support/geodesic_brute_force.h"

namespace dcv {
namespace {

using namespace testing_geodesic;
constexpr double kPi = std::numbers::pi;

bool in_rings(const std::vector<Ring>& rings, Vec2 x) {  // even-odd over all rings
  bool in = false;
  for (const Ring& r : rings) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Vec2 a = r[k], b = r[(k + 1) % r.size()];
      if ((a.y > x.y) != (b.y > x.y) && x.x < a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
  }
  return in;
}

int euclidean_owner(const std::vector<Vec2>& robots, Vec2 q) {
  int best = 0;
  for (int j = 1; j < static_cast<int>(robots.size()); ++j) {
    if (distance(robots[j], q) < distance(robots[best], q)) best = j;
  }
  return best;
}

/// ρ of a star domain along θ (0 where no sector covers θ).
double star_radius(const StarDomain& d, double theta) {
  for (const auto& s : d.sectors) {
    const double t = s.theta_begin + std::remainder(theta - s.theta_begin, 2 * kPi);
    for (double tt : {t, t + 2 * kPi}) {
      if (tt >= s.theta_begin && tt <= s.theta_end) return radial_distance(s.bound, d.center, tt);
    }
  }
  return 0.0;
}

/// Distance from p (inside) along θ to the boundary of a convex CCW polygon.
double ray_exit(const Ring& poly, Vec2 p, double theta) {
  const Vec2 u{std::cos(theta), std::sin(theta)};
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    const Vec2 e = b - a;
    const double den = cross(u, e);
    if (den == 0) continue;
    const double t = cross(a - p, e) / den, s = cross(a - p, u) / den;
    if (t > 0 && s >= -1e-12 && s <= 1 + 1e-12) best = std::min(best, t);
  }
  return best;
}

std::vector<Vec2> random_in_box(int n, double w, double h, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, w), uy(0, h);
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) v.push_back({ux(rng), uy(rng)});
  return v;
}

TEST(ConvexVoronoi, CellsOfRandomRobotsPartitionTheMap) {
  const Ring square = {{0, 0}, {10, 0}, {10, 8}, {0, 8}};
  const auto robots = random_in_box(9, 10, 8, 21);
  std::vector<Ring> cells;
  double area = 0;
  for (int i = 0; i < 9; ++i) {
    cells.push_back(convex_voronoi_cell(square, robots, i));
    ASSERT_GE(cells.back().size(), 3u);
    EXPECT_GT(signed_area(cells.back()), 0);  // CCW, non-degenerate
    area += signed_area(cells.back());
  }
  EXPECT_NEAR(area, 80.0, 1e-9);
  for (Vec2 q : random_in_box(4000, 10, 8, 22)) {
    int count = 0, which = -1;
    for (int i = 0; i < 9; ++i) {
      if (in_rings({cells[i]}, q)) ++count, which = i;
    }
    ASSERT_EQ(count, 1) << q.x << "," << q.y;
    EXPECT_EQ(which, euclidean_owner(robots, q));
  }
}

TEST(ConvexVoronoi, CoincidentRobotsLowerIndexKeepsTheCell) {
  const Ring square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const std::vector<Vec2> robots = {{1, 1}, {1, 1}};
  EXPECT_NEAR(signed_area(convex_voronoi_cell(square, robots, 0)), 16.0, 1e-12);
  EXPECT_TRUE(convex_voronoi_cell(square, robots, 1).empty());
}

TEST(ConvexVoronoi, LimitedCellIsCellIntersectDiskAlongEveryRay) {
  const Ring square = {{0, 0}, {10, 0}, {10, 8}, {0, 8}};
  const auto robots = random_in_box(6, 10, 8, 31);
  for (double r_bar : {0.7, 2.0, 5.0}) {
    for (int i = 0; i < 6; ++i) {
      const Ring cell = convex_voronoi_cell(square, robots, i);
      const StarDomain d = limited_voronoi_cell(square, robots, i, r_bar);
      ASSERT_FALSE(d.sectors.empty());
      EXPECT_NEAR(d.sectors.back().theta_end - d.sectors.front().theta_begin, 2 * kPi, 1e-12);
      for (std::size_t s = 1; s < d.sectors.size(); ++s) {
        EXPECT_NEAR(d.sectors[s].theta_begin, d.sectors[s - 1].theta_end, 1e-15);
      }
      // ρ(θ) = min(r̄, exit distance of the clipped polygon) on a fine set of rays.
      for (int k = 0; k < 720; ++k) {
        const double th = 2 * kPi * (k + 0.37) / 720;
        const double expected = std::min(r_bar, ray_exit(cell, robots[i], th));
        EXPECT_NEAR(star_radius(d, th), expected, 1e-9) << "r̄=" << r_bar << " i=" << i;
      }
    }
  }
}

TEST(ConvexVoronoi, LimitedCellUsesBisectorBoundsAgainstNeighbours) {
  const Ring square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<Vec2> robots = {{3, 5}, {7, 5}};
  const StarDomain d = limited_voronoi_cell(square, robots, 0, 3.0);
  // Bisector x = 5 at distance 2 < r̄ = 3 → a kGeodesicBisector sector of half-width acos(2/3).
  int bisectors = 0;
  for (const auto& s : d.sectors) {
    if (s.bound.kind == RadialBound::Kind::kGeodesicBisector) {
      ++bisectors;
      EXPECT_EQ(s.bound.c, (Vec2{7, 5}));
      EXPECT_NEAR(s.theta_end - s.theta_begin, 2 * std::acos(2.0 / 3.0), 1e-12);
    }
  }
  EXPECT_EQ(bisectors, 1);
}

// ---------------------------------------------------------------- geodesic Voronoi

std::vector<std::vector<double>> brute_distances(const Brute& b, const std::vector<Vec2>& robots,
                                                 const std::vector<Vec2>& pts) {
  std::vector<std::vector<double>> d(robots.size());
  for (std::size_t j = 0; j < robots.size(); ++j) {
    for (Vec2 q : pts) d[j].push_back(b.distance_pq(robots[j], q));
  }
  return d;
}

int brute_owner(const std::vector<std::vector<double>>& d, std::size_t k) {
  int best = 0;
  for (int j = 1; j < static_cast<int>(d.size()); ++j) {
    if (d[j][k] < d[best][k]) best = j;
  }
  return best;
}

TEST(GeodesicVoronoi, OwnerMatchesBruteForceInFourRooms) {
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map);
  const std::vector<Vec2> robots = {{3, 2.5}, {11.5, 3.0}, {6.0, 8.0}};
  const GeodesicVoronoi vor(geo, robots);
  const auto pts = random_points(brute, 1500, 41);
  const auto d = brute_distances(brute, robots, pts);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const int expected = brute_owner(d, k);
    EXPECT_EQ(owner(geo, pts[k], robots), expected);
    EXPECT_EQ(vor.owner(pts[k]), expected);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(vor.distance(j, pts[k]), d[j][k], 1e-9);
  }
  // Ties go to the lowest index.
  EXPECT_EQ(owner(geo, {5, 5.5}, {{4, 5.5}, {6, 5.5}}), 0);
  EXPECT_EQ(owner(geo, {5, 5.5}, {{6, 5.5}, {4, 5.5}}), 0);
  EXPECT_EQ(owner(geo, {5, 5.5}, {}), -1);
}

TEST(GeodesicVoronoi, DistanceIsThePointFieldsDoubleAlsoFromTwoThreads) {
  // distance() answers visible targets itself and builds a robot's point field only for
  // hidden ones (once, under std::call_once): the doubles must be the field's, whichever
  // thread builds it.
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map, /*with_graph=*/false);
  const std::vector<Vec2> robots = {{3, 2.5}, {11.5, 3.0}, {6.0, 8.0}};
  const GeodesicVoronoi vor(geo, robots);
  const auto pts = random_points(brute, 600, 47);
  std::vector<std::vector<double>> got(2, std::vector<double>(3 * pts.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t k = 0; k < pts.size(); ++k) {
        for (int j = 0; j < 3; ++j) got[t][3 * k + j] = vor.distance(j, pts[k]);
      }
    });
  }
  for (auto& th : threads) th.join();
  int hidden = 0;
  for (int j = 0; j < 3; ++j) {
    const SegmentDistanceField field(geo, {{robots[j], robots[j]}});
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const double expected = field.distance(pts[k]);
      EXPECT_EQ(got[0][3 * k + j], expected);
      EXPECT_EQ(got[1][3 * k + j], expected);
      hidden += !geo.visible(robots[j], pts[k]);
    }
  }
  EXPECT_GT(hidden, 300) << "too few hidden targets to exercise the lazily built fields";
}

// Owner queries of the share split ask for frontier samples that may lie a few ulps outside
// a wall. Outside Q there is no finite geodesic distance, and it is answered at once (an
// exact point-in-Q test) instead of after testing every reflex vertex. Points on ∂Q keep
// their finite distance.
TEST(GeodesicVoronoi, PointsOutsideQHaveNoFiniteDistanceAndWallPointsDo) {
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const std::vector<Vec2> robots = {{3, 2.5}, {11.5, 3.0}};
  const GeodesicVoronoi vor(geo, robots);
  // The central cross (x ∈ [7.4, 7.6] for y ∈ [4, 6]): its centre, a point one ulp inside its
  // west face; the boundary's stub x ∈ [7.4, 7.6], y ∈ [0, 1]; beyond the boundary.
  for (const Vec2 q : {Vec2{7.5, 5.0}, Vec2{std::nextafter(7.4, 8.0), 4.5}, Vec2{7.5, 0.5},
                       Vec2{-1.0, 5.0}, Vec2{3.0, std::nextafter(0.0, -1.0)}}) {
    EXPECT_EQ(vor.distance(0, q), std::numeric_limits<double>::infinity()) << q.x << ", " << q.y;
    EXPECT_EQ(vor.owner(q), -1) << q.x << ", " << q.y;
    const SegmentDistanceField field(geo, {{robots[0], robots[0]}});
    EXPECT_EQ(field.distance(q), std::numeric_limits<double>::infinity()) << q.x << ", " << q.y;
  }
  // The cross's east face x = 7.6 is on ∂Q and hidden from robot 0: reached around it.
  const Vec2 face{7.6, 4.5};
  const double d = vor.distance(0, face);
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_GT(d, distance(robots[0], face) + 1e-3);
  EXPECT_NEAR(d, geo.distance(robots[0], face), 1e-9);
}

TEST(GeodesicVoronoi, CellsEqualBruteForceLabellingUpToTolerance) {
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map);
  const std::vector<Vec2> robots = {{3, 2.5}, {11.5, 3.0}, {6.0, 8.0}};
  const GeodesicVoronoi vor(geo, robots);
  constexpr double h = 0.25;
  const auto cells = vor.cells(h);
  ASSERT_EQ(cells.size(), 3u);
  double area = 0;
  for (const auto& rings : cells) {
    ASSERT_FALSE(rings.empty());
    for (const Ring& r : rings) area += signed_area(r);
  }
  EXPECT_NEAR(area, free_area(map), 1e-6);  // the pieces tile the mesh of Q exactly
  const auto pts = random_points(brute, 1500, 43);
  const auto d = brute_distances(brute, robots, pts);
  int mismatches = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    int count = 0, which = -1;
    for (int i = 0; i < 3; ++i) {
      if (in_rings(cells[i], pts[k])) ++count, which = i;
    }
    ASSERT_EQ(count, 1) << pts[k].x << "," << pts[k].y;
    const int expected = brute_owner(d, k);
    if (which != expected) {
      ++mismatches;
      // Stated tolerance: misattributed points are within h of the true boundary.
      EXPECT_LE(d[which][k] - d[expected][k], 2 * h);
    }
  }
  EXPECT_LT(mismatches, 30);  // boundary strip of width ~h: a few percent at most
}

TEST(GeodesicVoronoi, NeighboursOfOneRobotPerRoom) {
  const GeodesicMap geo(four_rooms());
  const GeodesicVoronoi vor(geo, {{3, 2.5}, {11, 2.5}, {11, 7.5}, {3, 7.5}});
  const auto pairs = vor.neighbours(0.25);
  const std::set<std::pair<int, int>> got(pairs.begin(), pairs.end());
  const std::set<std::pair<int, int>> expected = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  EXPECT_EQ(got, expected);
}

/// ρ_vis along θ by bisection on exact visibility (test helper).
double visible_extent(const GeodesicMap& geo, Vec2 p, double theta) {
  const Vec2 u{std::cos(theta), std::sin(theta)};
  double lo = 0, hi = 20;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (geo.visible(p, p + mid * u) ? lo : hi) = mid;
  }
  return lo;
}

TEST(GeodesicVoronoi, AnchorBoundsGiveTheRadialVoronoiRestriction) {
  const GeodesicMap geo(four_rooms());
  const std::vector<Vec2> robots = {{3, 2.5}, {11.5, 3.0}, {10.0, 8.0}};
  const GeodesicVoronoi vor(geo, robots);
  const auto anchors = vor.anchors(0);
  ASSERT_FALSE(anchors.empty());
  for (const auto& a : anchors) {
    EXPECT_NE(a.robot, 0);
    EXPECT_NEAR(a.offset, geo.distance(robots[a.robot], a.anchor), 1e-9);
  }
  int hidden_anchor_rays = 0;
  for (int k = 0; k < 360; ++k) {
    const double th = 2 * kPi * (k + 0.5) / 360;
    const double vis = visible_extent(geo, robots[0], th);
    int active = -2;
    const double rho = vor.voronoi_radius(0, anchors, th, vis, &active);
    EXPECT_NEAR(rho, vor.voronoi_radius_by_bisection(0, th, vis), 1e-7) << "θ=" << th;
    EXPECT_GE(active, -1);
    // The unfiltered minimum over all anchors is never larger, and sometimes cuts too early.
    double unfiltered = vis;
    for (const auto& a : anchors) unfiltered = std::min(unfiltered, radial_distance(a.bound(), robots[0], th));
    EXPECT_LE(unfiltered, rho + 1e-12);
    hidden_anchor_rays += unfiltered < rho - 1e-6;
  }
  EXPECT_GT(hidden_anchor_rays, 0) << "the configuration should exercise the visibility filter";
}

}  // namespace
}  // namespace dcv
