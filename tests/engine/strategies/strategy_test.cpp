// Strategies: known answers (closed forms, hand-computed geodesics, brute force) and a
// conformance test over every strategy type.
#include "dcv/engine/strategies/strategy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "dcv/engine/domains/star_domain_ops.h"
#include "dcv/engine/strategies/centroidal.h"
#include "dcv/engine/strategies/control_law.h"
#include "dcv/engine/strategies/integration_domains.h"
#include "dcv/engine/strategies/orientation.h"
#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/maps/angles.h"
#include "dcv/engine/explored/explored_set.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;

Ring box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

PolygonMap make_map(Ring boundary, std::vector<Ring> obstacles_ccw = {}) {
  PolygonMap map;
  map.boundary = std::move(boundary);
  for (Ring& o : obstacles_ccw) {
    std::reverse(o.begin(), o.end());
    map.obstacles.push_back(std::move(o));
  }
  return map;
}

/// four_rooms_15x10 of the map library: 3 m doorways around a central cross.
PolygonMap four_rooms() { return test::library_map("four_rooms_15x10"); }

/// Shared per-map indices (built once per test binary: the CGAL structures are the slow part).
const MapIndices& room() {
  static const MapIndices indices(make_map(box(0, 0, 10, 6)));
  return indices;
}
const MapIndices& rooms4() {
  static const MapIndices indices(four_rooms());
  return indices;
}
const MapIndices& rectangle() {
  static const MapIndices indices(make_map(box(0, 0, 4, 2)));
  return indices;
}

/// Explored: x < x_front (everything else unexplored); frontier given explicitly.
ExploredPredicate explored_left_of(double x_front) {
  return [x_front](Vec2 q) { return q.x <= x_front; };
}
ExploredPredicate all_explored() {
  return [](Vec2) { return true; };
}

void expect_near(Vec2 a, Vec2 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

StrategyParameters defaults() {
  StrategyParameters s;
  s.integration_range = 0.5;
  s.sigma = 2.0;
  s.theta = 0.5;
  s.quadrature.relative = 1e-10;
  s.quadrature.absolute = 1e-14;
  return s;
}

// ---------------------------------------------------------------- centroidal DisCoverage

TEST(CentroidalStrategy, PointsTowardTheFrontierAndMatchesBruteForce) {
  const WorldSnapshot snap(room(), {{{7, 0.5}, {7, 5.5}}}, explored_left_of(7), {{5, 3}});
  const WorldView view(snap, {{5, 3}});
  const StrategyParameters params = defaults();
  const Command c = CentroidalDisCoverage(params).command(view, 0);
  EXPECT_EQ(c.mode, RobotMode::kExplore);
  EXPECT_GT(c.target.x, 5.0 + 1e-3);
  EXPECT_NEAR(c.target.y, 3.0, 1e-9);
  expect_near(c.velocity_direction, {1, 0}, 1e-9);
  EXPECT_NEAR(c.frontier_length, 5.0, 1e-12);

  // Brute force: midpoint rule on the disk of radius r̄ with φ = exp(−(7 − x)²/2σ²)
  // (the nearest frontier point is horizontal for |y − 3| ≤ 0.5 < 2.5).
  const int n = 1000;
  const double r = 0.5, h = 2 * r / n;
  double mass = 0, mx = 0, my = 0, polar = 0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double x = 5 - r + (a + 0.5) * h, y = 3 - r + (b + 0.5) * h;
      const double d2 = (x - 5) * (x - 5) + (y - 3) * (y - 3);
      if (d2 > r * r) continue;
      const double phi = std::exp(-(7 - x) * (7 - x) / 8.0);
      mass += phi * h * h, mx += x * phi * h * h, my += y * phi * h * h;
      polar += d2 * phi * h * h;
    }
  }
  EXPECT_NEAR(c.objective.mass, mass, 2e-3 * mass);
  expect_near(c.target, {mx / mass, my / mass}, 1e-4);
  EXPECT_NEAR(c.objective.H, polar, 5e-3 * polar);
  // ∂H/∂p = 2A_φ(p − m_φ) (4.7).
  expect_near(c.objective.gradient, 2.0 * c.objective.mass * (Vec2{5, 3} - c.target), 1e-12);
  EXPECT_NEAR(c.objective.gradient_norm, norm(c.objective.gradient), 1e-15);
}

TEST(CentroidalStrategy, NegativeDistanceDensityAlsoMovesTowardTheFrontier) {
  const WorldSnapshot snap(room(), {{{7, 0.5}, {7, 5.5}}}, explored_left_of(7), {{5, 3}});
  const WorldView view(snap, {{5, 3}});
  StrategyParameters params = defaults();
  params.density = FrontierDensityKind::kNegativeDistance;  // (4.6)
  const Command c = CentroidalDisCoverage(params).command(view, 0);
  EXPECT_LT(c.objective.mass, 0.0);
  expect_near(c.velocity_direction, {1, 0}, 1e-9);
  // The true gradient 2A_φ(p − m_φ) with A_φ < 0 points away from the frontier.
  EXPECT_LT(c.objective.gradient.x, 0.0);
}

TEST(CentroidalStrategy, VisibilityDomainEqualsVoronoiDomainInAConvexMapWithZeroEpsilon) {
  const WorldSnapshot snap(room(), {{{7, 0.5}, {7, 5.5}}}, explored_left_of(7),
                           {{5, 3}, {5.6, 3.3}});
  const WorldView view(snap, {{5, 3}, {5.6, 3.3}});
  StrategyParameters a = defaults(), b = defaults();
  a.domain = DomainModel::kVoronoi;     // (4.1) on V_{i,r̄}
  b.domain = DomainModel::kVisibility;  // (4.22) on V*ε_{i,r̄} ∩ V_i
  for (std::size_t i = 0; i < 2; ++i) {
    const Command ca = CentroidalDisCoverage(a).command(view, i);
    const Command cb = CentroidalDisCoverage(b).command(view, i);
    expect_near(ca.target, cb.target, 1e-9);
    EXPECT_NEAR(ca.objective.mass, cb.objective.mass, 1e-9);
  }
}

TEST(CentroidalStrategy, NoFrontierGivesFallbackToTheRoomCentre) {
  const WorldSnapshot snap(room(), {}, all_explored(), {{2, 2}});
  const WorldView view(snap, {{2, 2}});
  for (DomainModel model : {DomainModel::kAuto, DomainModel::kVisibility}) {
    StrategyParameters params = defaults();
    params.domain = model;
    params.epsilon = model == DomainModel::kVisibility ? 0.3 : 0.0;  // Q_ε is still centred
    const Command c = CentroidalDisCoverage(params).command(view, 0);
    EXPECT_EQ(c.mode, RobotMode::kFallback);
    expect_near(c.target, {5, 3}, 1e-9);
    EXPECT_NEAR(c.objective.mass, model == DomainModel::kAuto ? 60.0 : 9.4 * 5.4, 1e-9);
    // Section 5.2.2: u = m − p limited to ‖u‖ ≤ 1 → full speed here.
    const Vec2 v = normalised_velocity(c, 0.2);
    EXPECT_NEAR(norm(v), 0.2, 1e-12);
  }
}

TEST(CentroidalStrategy, FallbackSlowsDownOnlyToReachTheCentroid) {
  const WorldSnapshot snap(room(), {}, all_explored(), {{5.3, 3.4}});
  const WorldView view(snap, {{5.3, 3.4}});
  const Command c = FallbackStrategy(defaults()).command(view, 0);
  expect_near(normalised_velocity(c, 0.2), 0.2 * Vec2{-0.3, -0.4}, 1e-9);
  // The other reading (fallback_speed full): speed v while the centroid (5, 3) is farther
  // than v = 0.2 (here 0.5 m), u itself within v of it.
  expect_near(normalised_velocity(c, 0.2, FallbackSpeed::kFull), 0.2 * Vec2{-0.6, -0.8}, 1e-9);
  const WorldView near_view(snap, {{5.06, 3.08}});
  const Command near = FallbackStrategy(defaults()).command(near_view, 0);
  expect_near(normalised_velocity(near, 0.2, FallbackSpeed::kFull), {-0.06, -0.08}, 1e-9);
  expect_near(normalised_velocity(near, 0.2), 0.2 * Vec2{-0.06, -0.08}, 1e-9);
}

TEST(CentroidalStrategy, FallbackOfTwoRobotsTargetsTheCentroidsOfTheirHalves) {
  const WorldSnapshot snap(room(), {}, all_explored(), {{2, 3}, {8, 3}});
  const WorldView view(snap, {{2, 3}, {8, 3}});
  StrategyParameters params = defaults();
  for (DomainModel model : {DomainModel::kAuto, DomainModel::kVisibility}) {
    params.domain = model;
    const FallbackStrategy fallback(params);
    expect_near(fallback.command(view, 0).target, {2.5, 3}, 1e-9);
    expect_near(fallback.command(view, 1).target, {7.5, 3}, 1e-9);
  }
}

TEST(CentroidalStrategy, GradientVanishesAtTheCentroidalConfiguration) {
  const WorldSnapshot snap(room(), {}, all_explored(), {{5, 3}});
  const WorldView view(snap, {{5, 3}});
  const Command c = FallbackStrategy(defaults()).command(view, 0);
  EXPECT_LT(c.objective.gradient_norm, 1e-10);
  EXPECT_EQ(normalised_velocity(c, 0.2).x, 0.2 * c.step.x);
  EXPECT_LT(norm(normalised_velocity(c, 0.2)), 1e-12);
}

TEST(CentroidalStrategy, SharesAreSplitByTheGeodesicVoronoiOwner) {
  // Frontier x = 7 split between robots at (6, 1) and (6, 5) at y = 3.
  const WorldSnapshot snap(room(), {{{7, 0.5}, {7, 5.5}}}, explored_left_of(7),
                           {{6, 1}, {6, 5}});
  EXPECT_NEAR(snap.share(0).length, 2.5, 1e-8);
  EXPECT_NEAR(snap.share(1).length, 2.5, 1e-8);
  EXPECT_NEAR(snap.share_field(0).distance({7, 5}), 2.0, 1e-8);  // to (7, 3)
}

// ---------------------------------------------------------------- Voronoi restriction

TEST(VoronoiRestriction, MatchesBisectionAroundTheCrossInFourRooms) {
  // Robots on both sides of the cross's vertical bar: the geodesic bisector bends around
  // the reflex vertices (7.4, 4) and (7.6, 4).
  const std::vector<Vec2> robots{{7.0, 4.5}, {8.0, 4.5}, {3.0, 2.0}};
  const GeodesicVoronoi voronoi(rooms4().geodesic(), robots);
  for (double reach : {std::numeric_limits<double>::infinity(), 1.5}) {
    const StarDomain visible = std::isinf(reach)
                                   ? rooms4().contracted().unlimited_domain(robots[0], 0.0)
                                   : rooms4().contracted().domain(robots[0], reach, 0.0);
    const StarDomain cell =
        restrict_to_voronoi_cell(visible, voronoi, rooms4().geodesic(), 0, reach, 0.02);
    int cut = 0;
    for (int k = 0; k < 720; ++k) {
      const double theta = -kPi + (k + 0.37) * 2 * kPi / 720;
      // Just short of the wall: the reference's distance queries are for points in int(Q).
      const double t_max = rho(visible, theta) * (1 - 1e-10);
      const double expected = voronoi.voronoi_radius_by_bisection(0, theta, t_max, 1e-11);
      if (expected < t_max - 1e-9) ++cut;
      EXPECT_NEAR(rho(cell, theta), expected, 1e-8) << "theta " << theta << " reach " << reach;
    }
    EXPECT_GT(cut, 20);  // the restriction really cuts
  }
}

TEST(VoronoiRestriction, DistantRobotsCannotCutTheLimitedDomain) {
  const std::vector<Vec2> robots{{5, 3}, {6.0, 3}};  // |p_i − p_j| = 1 = 2r̄: no cut
  const GeodesicVoronoi voronoi(room().geodesic(), robots);
  const StarDomain disk = room().contracted().domain(robots[0], 0.5, 0.0);
  const StarDomain cell = restrict_to_voronoi_cell(disk, voronoi, room().geodesic(), 0, 0.5, 0.02);
  EXPECT_NEAR(area(cell), kPi * 0.25, 1e-12);
}

TEST(CentroidalStrategy, NonconvexDomainAndDensityMatchBruteForce) {
  // Two robots on both sides of the cross's vertical bar, 0.8 m apart: V*_{0,r̄} ∩ V_0 is cut
  // by the bar (visibility) and by the geodesic bisector bending at (7.4, 4).
  const std::vector<Vec2> robots{{7.1, 4.2}, {7.9, 4.2}};
  const WorldSnapshot snap(rooms4(), {{{2, 0.5}, {2, 4.5}}},
                           [](Vec2 q) { return q.x >= 2; }, robots);
  const WorldView view(snap, robots);
  StrategyParameters params = defaults();
  params.quadrature.relative = 1e-9;
  const Command c = CentroidalDisCoverage(params).command(view, 0);
  ASSERT_EQ(c.mode, RobotMode::kExplore);
  // Brute force: midpoint rule over the disk, q counted if visible from p_0 and owned by 0.
  const Vec2 p = robots[0];
  const double r = params.integration_range, h = 0.004;
  const int n = static_cast<int>(2 * r / h);
  double mass = 0, mx = 0, my = 0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const Vec2 q{p.x - r + (a + 0.5) * h, p.y - r + (b + 0.5) * h};
      if (distance(q, p) > r || rooms4().visibility().locate(q) != Side::kInside) continue;
      if (!rooms4().geodesic().visible(p, q) || view.voronoi().owner(q) != 0) continue;
      const double d = snap.share_field(0).distance(q);
      const double phi = std::exp(-d * d / (2 * params.sigma * params.sigma));
      mass += phi * h * h, mx += q.x * phi * h * h, my += q.y * phi * h * h;
    }
  }
  EXPECT_NEAR(c.objective.mass, mass, 5e-3 * mass);
  expect_near(c.target, {mx / mass, my / mass}, 2e-3);
  // The domain is really cut: its mass is well below the half disk.
  EXPECT_LT(c.objective.mass, 0.75 * kPi * r * r);
}

TEST(CentroidalStrategy, SnapshotFromAnExploredSetSteersIntoUnexploredSpace) {
  ExploredSet explored(room().map());
  const Vec2 p{2, 3};
  explored.add(room().visibility().limited_visibility_polygon(p, 1.0, 1e-3));
  const WorldSnapshot snap = WorldSnapshot::from_explored_set(room(), explored, {p});
  ASSERT_FALSE(snap.share(0).empty());
  EXPECT_NEAR(snap.share(0).length, 2 * kPi, 0.01);  // the sensing circle (chords)
  // Off-centre in the explored disk: the nearest frontier is to the right.
  const WorldView view(snap, {{2.6, 3}});
  StrategyParameters params = defaults();
  params.sigma = 0.3;
  const Command c = CentroidalDisCoverage(params).command(view, 0);
  EXPECT_EQ(c.mode, RobotMode::kExplore);
  EXPECT_GT(c.velocity_direction.x, 0.99);
}

TEST(WorldSnapshot, ShareNearIsKeptForNearbyCentresAndAnswersAsTheField) {
  // Four rooms, one robot sensing in a room next to a doorway: its share has hidden parts.
  ExploredSet explored(rooms4().map());
  const Vec2 p{6.0, 3.5};
  explored.add(rooms4().visibility().limited_visibility_polygon(p, 2.0, 1e-3));
  const WorldSnapshot snap = WorldSnapshot::from_explored_set(rooms4(), explored, {p});
  ASSERT_FALSE(snap.share(0).empty());
  const auto first = snap.share_near(0, p, 0.5, 0.0);
  // Within kNearReuse of the kept centre and with the same radius: the same Near.
  EXPECT_EQ(snap.share_near(0, p + Vec2{0.03, 0.03}, 0.5, 0.0), first);
  // Farther, or another radius: a new one.
  const auto moved = snap.share_near(0, p + Vec2{0.2, 0.0}, 0.5, 0.0);
  EXPECT_NE(moved, first);
  EXPECT_NE(snap.share_near(0, p + Vec2{0.2, 0.0}, 0.4, 0.0), moved);
  // The kept Near answers as the field for every point within radius + kNearReuse of its
  // centre (the points of a later robot position's domain).
  const Vec2 c = p + Vec2{0.2, 0.0};
  const auto near = snap.share_near(0, c, 0.5, 0.0);
  const SegmentDistanceField& field = snap.share_field(0);
  for (int k = 0; k < 400; ++k) {
    const double angle = 0.1 * k, radius = (0.5 + WorldSnapshot::kNearReuse) * (k % 20) / 19.0;
    const Vec2 q = c + radius * Vec2{std::cos(angle), std::sin(angle)};
    ASSERT_DOUBLE_EQ(near->distance(q), field.distance(q)) << q.x << ", " << q.y;
  }
}

TEST(VoronoiRestriction, TangentWindowsOfTheContractedDomainAreClosed) {
  // V*ε ends disk-entry sectors at tangent windows where ρ rounds to +∞; the quadrature needs
  // finite ends. The closed domain has the same area and finite ρ at every sector end.
  for (Vec2 p : {Vec2{3, 8}, Vec2{9, 2.5}, Vec2{12.5, 7.5}}) {
    const StarDomain raw = rooms4().contracted().unlimited_domain(p, 0.1);
    const StarDomain closed = close_tangent_windows(raw);
    EXPECT_NEAR(area(closed), area(raw), 1e-9);
    for (const StarSector& s : closed.sectors) {
      EXPECT_TRUE(std::isfinite(radial_distance(s.bound, p, s.theta_begin)));
      EXPECT_TRUE(std::isfinite(radial_distance(s.bound, p, s.theta_end)));
    }
    EXPECT_NO_THROW(weighted_moments(closed, ConstantDensity(1.0)));
  }
}

// ---------------------------------------------------------------- MinDist

TEST(MinDistStrategy, NearestFrontierPointInAConvexRoom) {
  const WorldSnapshot snap(room(), {{{7, 0.5}, {7, 5.5}}}, explored_left_of(7), {{5, 3}});
  const WorldView view(snap, {{5, 3}});
  const Command c = make_strategy(StrategyType::kMinDist, defaults())->command(view, 0);
  expect_near(c.target, {7, 3}, 1e-12);
  expect_near(c.velocity_direction, {1, 0}, 1e-12);
  EXPECT_NEAR(c.objective.H, 2.0, 1e-12);
  expect_near(c.step, {2, 0}, 1e-12);
}

TEST(MinDistStrategy, FirstPathSegmentAroundTheCrossPointsToTheRightCorner) {
  // From (5, 2.5) in the bottom-left room to the frontier x = 11, y ∈ [5.6, 6.6] in the top-
  // right room: straight through the bottom doorway to the cross's corner (10.5, 4.9), then
  // to the endpoint (11, 5.6). The way over the top-left room is longer (≈ 9.3 m).
  const Vec2 p{5, 2.5};
  const WorldSnapshot snap(rooms4(), {{{11, 5.6}, {11, 6.6}}}, explored_left_of(11), {p});
  const WorldView view(snap, {p});
  const Command c = make_strategy(StrategyType::kMinDist, defaults())->command(view, 0);
  expect_near(c.target, {11, 5.6}, 1e-12);
  const Vec2 corner{10.5, 4.9};
  expect_near(c.velocity_direction, (1.0 / distance(corner, p)) * (corner - p), 1e-12);
  EXPECT_NEAR(c.objective.H, distance(p, corner) + distance(corner, {11, 5.6}), 1e-12);
}

// With ε > 0 the heading passes the corner at distance ε (the first leg of the path in Q_ε):
// e(p, w) turned away from the corner by β = asin(ε/|w − p|), on the side that keeps the
// corner inside the turn (left turn at w: clockwise). On the circle of radius ε about the
// corner the heading is its tangent; H stays d_g in Q. The same at the end of a frontier
// segment (the corner of a wall where a shadow edge starts).
TEST(MinDistStrategy, WithEpsilonTheHeadingPassesTheCornerAtDistanceEpsilon) {
  const auto rotated = [](Vec2 u, double a) {
    return Vec2{std::cos(a) * u.x - std::sin(a) * u.y, std::sin(a) * u.x + std::cos(a) * u.y};
  };
  StrategyParameters params = defaults();
  params.epsilon = 0.1;
  const auto strategy = make_strategy(StrategyType::kMinDist, params);
  const Vec2 corner{10.5, 4.9};
  for (const double d : {distance(corner, Vec2{5, 2.5}), 0.1}) {
    SCOPED_TRACE(d);
    const Vec2 u = (1.0 / distance(corner, Vec2{5, 2.5})) * (corner - Vec2{5, 2.5});
    const Vec2 p = corner - d * u;
    const WorldSnapshot snap(rooms4(), {{{11, 5.6}, {11, 6.6}}}, explored_left_of(11), {p});
    const Command c = strategy->command(WorldView(snap, {p}), 0);
    expect_near(c.velocity_direction, rotated(u, -std::asin(0.1 / d)), 1e-12);
    EXPECT_NEAR(c.objective.H, d + distance(corner, {11, 5.6}), 1e-12);
  }
  // A frontier segment from (7, 3) up to (7, 5.5) in the convex room, the robot below its
  // lower end: the nearest point is that end, and the path turns left there.
  const Vec2 p{6.95, 2.9};
  const WorldSnapshot snap(room(), {{{7, 3}, {7, 5.5}}}, explored_left_of(7), {p});
  const Command c = strategy->command(WorldView(snap, {p}), 0);
  expect_near(c.target, {7, 3}, 1e-12);
  const Vec2 u = (1.0 / distance(Vec2{7, 3}, p)) * (Vec2{7, 3} - p);
  expect_near(c.velocity_direction, rotated(u, -std::asin(0.1 / distance(Vec2{7, 3}, p))), 1e-12);
}

// A frontier end at a wall corner, with a shadow edge cast by that corner: the edge is
// nearly collinear with p and the corner, so the turn of p → corner → the edge's other end
// says nothing about the obstacle. The heading passes the corner away from the walls that
// leave it (both left of the line from p: clockwise). Depot in continuous time: the turn
// test sent the robot straight into the step, where sliding left it no motion.
TEST(MinDistStrategy, WithEpsilonTheHeadingAtAFrontierEndPassesAwayFromTheWall) {
  // The floor steps up from y = 0 to y = 0.05 at x = 2: the step's top corner w = (2, 0.05)
  // is a reflex vertex; its edges go down to (2, 0) and right to (4, 0.05).
  static const MapIndices step(
      make_map({{0, 0}, {2, 0}, {2, 0.05}, {4, 0.05}, {4, 2}, {0, 2}}));
  StrategyParameters params = defaults();
  params.epsilon = 0.1;
  const auto strategy = make_strategy(StrategyType::kMinDist, params);
  const Vec2 w{2, 0.05};
  struct Case {
    Vec2 p;
    Vec2 shadow_end;  // the frontier runs from w to here, on the floor
  };
  // On ∂Q_ε above the step, the shadow edge turning right by 0.03° (what the old turn test
  // sent into the wall); and directly above the corner at distance ε.
  for (const Case& k : {Case{{2.1, 0.15}, {1.9499, 0}}, Case{{2.1, 0.15}, {1.9501, 0}},
                        Case{{2, 0.15}, {1.95, 0}}}) {
    SCOPED_TRACE(k.p.x);
    const WorldSnapshot snap(step, {{w, k.shadow_end}}, all_explored(), {k.p});
    const Command c = strategy->command(WorldView(snap, {k.p}), 0);
    expect_near(c.target, w, 1e-12);
    // Tangent to the ε-circle about w on the side away from the step: from (2.1, 0.15)
    // (45° off) and from (2, 0.15) (on the circle) both give −x.
    expect_near(c.velocity_direction, {-1, 0}, 1e-12);
  }
}

// ---------------------------------------------------------------- orientation

TEST(OrientationStrategy, HeadingTowardASingleFrontierSegment) {
  const Vec2 p{5, 3};
  const WorldSnapshot snap(room(), {{{4.5, 5}, {5.5, 5}}}, all_explored(), {p});
  for (HeadingSearchMode mode : {HeadingSearchMode::kLocal, HeadingSearchMode::kGlobal}) {
    StrategyParameters params = defaults();
    params.heading_search = mode;
    for (double start : {1.0, 2.2, -0.5}) {
      const WorldView view(snap, {p}, {start});
      const Command c = OrientationDisCoverage(params).command(view, 0);
      EXPECT_NEAR(c.heading, kPi / 2, 1e-8) << "start " << start;
      expect_near(c.velocity_direction, {0, 1}, 1e-8);
      // H_orient(δ*) (4.39) against a midpoint rule with 10⁵ points on the segment
      // q = (x, 5): α = atan2(2, x − 5) − π/2, d = |q − p|.
      double brute = 0.0;
      const int n = 100000;
      for (int k = 0; k < n; ++k) {
        const double x = 4.5 + (k + 0.5) / n;
        const double a = std::atan2(2.0, x - 5.0) - kPi / 2;
        const double d2 = (x - 5.0) * (x - 5.0) + 4.0;
        brute += std::exp(-a * a / (2 * 0.5 * 0.5) - d2 / (2 * 2.0 * 2.0)) / n;
      }
      EXPECT_NEAR(c.objective.H, brute, 1e-9 * brute);
      // The target is the free r̄-range along δ*: p + 0.5·(0, 1).
      expect_near(c.target, {5, 3.5}, 1e-7);
    }
  }
}

/// A frontier segment 2 m from p in the direction `angle`, across it, of half-length `half`.
Polyline frontier_across(Vec2 p, double angle, double half) {
  const Vec2 c = p + 2.0 * Vec2{std::cos(angle), std::sin(angle)};
  const Vec2 t{-std::sin(angle), std::cos(angle)};
  return Polyline{c - half * t, c + half * t};
}

TEST(OrientationStrategy, LocalMaximumIsFollowedGlobalOptionFindsTheLargerLobe) {
  // Remark 4.17 / Fig. 4.24: a short segment toward −π/4, a long one toward 3π/4.
  const Vec2 p{5, 3};
  const auto perpendicular = [&](double angle, double half) {
    return frontier_across(p, angle, half);
  };
  const WorldSnapshot snap(room(), {perpendicular(-kPi / 4, 0.25), perpendicular(3 * kPi / 4, 1.0)},
                           all_explored(), {p});
  const WorldView view(snap, {p}, {-0.3});
  StrategyParameters params = defaults();
  const Command local = OrientationDisCoverage(params).command(view, 0);
  EXPECT_NEAR(local.heading, -kPi / 4, 1e-3);
  params.heading_search = HeadingSearchMode::kGlobal;
  const Command global = OrientationDisCoverage(params).command(view, 0);
  EXPECT_NEAR(global.heading, 3 * kPi / 4, 1e-3);
  EXPECT_GT(global.objective.H, local.objective.H);
}

// The local search from 64 starts around the circle against a reference walk: steps of
// 1e-3 rad uphill from δ0 until H decreases, then bisection on the sign of H' (4.43) to
// 1e-13. The search's parabola start and Newton's method must reach the same maximiser,
// to the precision the sum of H' allows (its rounding bound over |H''|).
TEST(OrientationStrategy, LocalSearchReachesTheUphillMaximumFromEveryStart) {
  const Vec2 p{5, 3};
  const auto perpendicular = [&](double angle, double half) {
    return frontier_across(p, angle, half);
  };
  const WorldSnapshot snap(room(), {perpendicular(-kPi / 4, 0.25), perpendicular(3 * kPi / 4, 1.0),
                                    perpendicular(0.4, 0.1)},
                           all_explored(), {p});
  const WorldView view(snap, {p}, {0.0});
  const HeadingObjective h(view, 0, defaults());
  ASSERT_GT(h.node_count(), 0U);
  const auto reference = [&](double delta0) {
    const double s = h.derivative(delta0) > 0 ? 1.0 : -1.0;
    double x = delta0;
    while (h.value(x + s * 1e-3) >= h.value(x)) x += s * 1e-3;
    double lo = x - 1e-3, hi = x + 1e-3;  // H' > 0 at lo, < 0 at hi
    while (hi - lo > 1e-13) {
      const double m = 0.5 * (lo + hi);
      (h.derivative(m) > 0 ? lo : hi) = m;
    }
    return wrap_angle(0.5 * (lo + hi));
  };
  for (int k = 0; k < 64; ++k) {
    const double delta0 = -kPi + (k + 0.5) * 2 * kPi / 64;
    double start_slope = 0.0;
    const double found = h.local_maximum(delta0, &start_slope);
    EXPECT_EQ(start_slope, h.derivative(delta0));
    const double expected = reference(delta0);
    double curvature = 0.0, rounding = 0.0;
    h.slope(found, &curvature, &rounding);
    ASSERT_LT(curvature, 0.0) << "start " << delta0;
    const double precision = std::max(1e-12, 2.0 * rounding / -curvature);
    EXPECT_NEAR(wrap_angle(found - expected), 0.0, precision) << "start " << delta0;
  }
}

TEST(OrientationStrategy, StarShapedTransformAroundTheCross) {
  // Every frontier point is reached over the corner (10.5, 4.9): all e(p, q) coincide, so
  // δ* = ∠(corner − p) exactly (4.49 with T_p of Def. 4.1).
  const Vec2 p{5, 2.5};
  const WorldSnapshot snap(rooms4(), {{{11, 5.6}, {11, 6.6}}}, explored_left_of(11), {p});
  const WorldView view(snap, {p}, {0.0});
  const Command c = OrientationDisCoverage(defaults()).command(view, 0);
  EXPECT_NEAR(c.heading, std::atan2(2.4, 5.5), 1e-8);
  // (4.43) at the current heading: sign says turn left (counter-clockwise).
  const HeadingObjective objective(view, 0, defaults());
  EXPECT_GT(objective.derivative(0.0), 0.0);
  EXPECT_NEAR(objective.derivative(c.heading), 0.0, 1e-9);
}

// With ε > 0 a node behind a corner w is seen along the first leg of its path in Q_ε: the
// tangent to the ε-circle about w, on the side away from w's walls (as MinDist's heading).
// A robot on ∂Q_ε just beside the corner then heads along the wall instead of into it
// (the depot's orientation stall in continuous time). With ε = 0: δ* = ∠(w − p).
TEST(OrientationStrategy, WithEpsilonNodesBehindACornerAreSeenAlongTheTangentPastIt) {
  // Obstacle [1, 2] × [2, 3] in a 4 m room; the robot 0.1 m below its bottom edge, 0.01 m
  // short of the corner w = (2, 2); the frontier on the obstacle's right, hidden by w.
  static const MapIndices block(make_map(box(0, 0, 4, 4), {box(1, 2, 2, 3)}));
  const Vec2 p{1.99, 1.9};
  const WorldSnapshot snap(block, {{{2.02, 2.3}, {2.02, 2.9}}}, all_explored(), {p});
  const WorldView view(snap, {p}, {1.0});
  StrategyParameters params = defaults();
  params.heading_search = HeadingSearchMode::kGlobal;
  EXPECT_NEAR(OrientationDisCoverage(params).command(view, 0).heading, std::atan2(0.1, 0.01),
              1e-8);
  // ε = 0.1: every node's direction is e(p, w) turned clockwise by asin(0.1/|w − p|) =
  // ∠(w − p), that is 0 (along the bottom edge, to the right).
  params.epsilon = 0.1;
  EXPECT_NEAR(OrientationDisCoverage(params).command(view, 0).heading, 0.0, 1e-8);
}

// ---------------------------------------------------------------- coverage

TEST(CoverageStrategy, TwoRobotsInARectangleTargetTheCentroidsOfTheirHalves) {
  const std::vector<Vec2> robots{{1, 0.7}, {3, 0.7}};
  const WorldSnapshot snap(rectangle(), {}, all_explored(), robots);
  const WorldView view(snap, robots);
  for (DomainModel model : {DomainModel::kAuto, DomainModel::kVisibility}) {
    StrategyParameters params = defaults();
    params.domain = model;
    const auto cover = make_strategy(StrategyType::kCoverageCover, params);
    const Command c0 = cover->command(view, 0), c1 = cover->command(view, 1);
    expect_near(c0.target, {1, 1}, 1e-9);
    expect_near(c1.target, {3, 1}, 1e-9);
    // (3.14): J = A((w² + h²)/12 + |c − p|²) for the 2 × 2 half; (3.16): 2A(p − m).
    EXPECT_NEAR(c0.objective.H, 4.0 * (8.0 / 12.0 + 0.09), 1e-9);
    expect_near(c0.objective.gradient, {0, -2.4}, 1e-9);
  }
  // At the centroidal Voronoi configuration the gradients vanish.
  const std::vector<Vec2> cvt{{1, 1}, {3, 1}};
  const WorldSnapshot snap2(rectangle(), {}, all_explored(), cvt);
  const WorldView view2(snap2, cvt);
  const auto cover = make_strategy(StrategyType::kCoverageCover, defaults());
  EXPECT_LT(cover->command(view2, 0).objective.gradient_norm, 1e-10);
  EXPECT_LT(cover->command(view2, 1).objective.gradient_norm, 1e-10);
}

TEST(CoverageStrategy, LimitedAndAreaGradientsNearAWall) {
  // One robot at distance d = 0.3 from the wall x = 0, range r = 0.5.
  const Vec2 p{0.3, 3};
  const WorldSnapshot snap(room(), {}, all_explored(), {p});
  const WorldView view(snap, {p});
  StrategyParameters params = defaults();
  // (3.19): −∂H_area/∂p = ∫ n φ ds over the arc x ≥ 0 = (2√(r² − d²), 0).
  const Command area = make_strategy(StrategyType::kCoverageArea, params)->command(view, 0);
  expect_near(area.step, {2 * std::sqrt(0.25 - 0.09), 0}, 1e-12);
  // Same with a non-constant density: the adaptive θ-integral against the closed form
  // φ ≡ 2 (FunctionDensity hides the constant).
  params.coverage_density = std::make_shared<FunctionDensity>([](Vec2) { return 2.0; });
  const Command area2 = make_strategy(StrategyType::kCoverageArea, params)->command(view, 0);
  expect_near(area2.step, {4 * std::sqrt(0.25 - 0.09), 0}, 1e-9);
  // (3.22): the limited centroid is pushed away from the wall; far from walls it is p.
  const Command lim = make_strategy(StrategyType::kCoverageLimited, defaults())->command(view, 0);
  EXPECT_GT(lim.target.x, p.x);
  EXPECT_NEAR(lim.target.y, 3.0, 1e-12);
  const WorldSnapshot free_snap(room(), {}, all_explored(), {{5, 3}});
  const WorldView free_view(free_snap, {{5, 3}});
  EXPECT_LT(make_strategy(StrategyType::kCoverageLimited, defaults())->command(free_view, 0)
                .objective.gradient_norm,
            1e-12);
  EXPECT_LT(make_strategy(StrategyType::kCoverageArea, defaults())->command(free_view, 0)
                .objective.gradient_norm,
            1e-12);
}

TEST(CoverageStrategy, GaussianMixtureShiftsTheCentroidTowardTheMean) {
  const WorldSnapshot snap(room(), {}, all_explored(), {{5, 3}});
  const WorldView view(snap, {{5, 3}});
  StrategyParameters params = defaults();
  params.coverage_density =
      std::make_shared<GaussianMixtureDensity>(std::vector<GaussianComponent>{{{8, 3}, 1.0, 1.0}});
  const Command c = make_strategy(StrategyType::kCoverageCover, params)->command(view, 0);
  EXPECT_GT(c.target.x, 7.0);
  EXPECT_NEAR(c.target.y, 3.0, 1e-6);
}

// ---------------------------------------------------------------- control laws

TEST(ControlLaw, SingleIntegratorFoldsTheGainAndSaturates) {
  Command c;
  c.step = {0.3, 0.4};
  c.objective.gradient = 2.0 * 5.0 * Vec2{-0.3, -0.4};  // 2A(p − m) with A = 5
  expect_near(single_integrator_velocity(c, 0.2, 1.0), {0.06, 0.08}, 1e-15);
  expect_near(single_integrator_velocity(c, 0.2, 1.0, GainConvention::kFullGradient),
              {0.6, 0.8}, 1e-15);
  expect_near(single_integrator_velocity(c, 10.0, 0.2), {0.12, 0.16}, 1e-15);
  c.velocity_direction = {0.6, 0.8};
  expect_near(normalised_velocity(c, 0.2), {0.12, 0.16}, 1e-15);
}

// ---------------------------------------------------------------- conformance

struct Scene {
  std::unique_ptr<WorldSnapshot> snapshot;
  std::unique_ptr<WorldView> view;
};

/// Three robots in four rooms; frontier only in the right half (x = 12 line and a piece in
/// the top-right room), so robot 0 (top-left) has no share.
Scene four_rooms_scene() {
  const std::vector<Vec2> robots{{3, 8}, {9, 2.5}, {12.5, 7.5}};
  Scene s;
  s.snapshot = std::make_unique<WorldSnapshot>(
      rooms4(), std::vector<Polyline>{{{12, 0.5}, {12, 4.5}}, {{11, 6}, {14, 6}, {14, 9}}},
      explored_left_of(12), robots);
  s.view = std::make_unique<WorldView>(*s.snapshot, robots, std::vector<double>{0.1, 2.0, -1.0});
  return s;
}

template <StrategyType T>
struct Kind {
  static constexpr StrategyType value = T;
};
template <class K>
class StrategyConformance : public ::testing::Test {};
using AllStrategies =
    ::testing::Types<Kind<StrategyType::kCentroidal>, Kind<StrategyType::kOrientation>,
                     Kind<StrategyType::kMinDist>, Kind<StrategyType::kFallback>,
                     Kind<StrategyType::kCoverageCover>, Kind<StrategyType::kCoverageArea>,
                     Kind<StrategyType::kCoverageLimited>>;
/// Test names by strategy (StrategyConformance/centroidal, …), not by the template argument.
struct KindName {
  template <class K>
  static std::string GetName(int) {
    switch (K::value) {
      case StrategyType::kCentroidal: return "centroidal";
      case StrategyType::kOrientation: return "orientation";
      case StrategyType::kMinDist: return "mindist";
      case StrategyType::kFallback: return "fallback";
      case StrategyType::kCoverageCover: return "coverage_cover";
      case StrategyType::kCoverageArea: return "coverage_area";
      case StrategyType::kCoverageLimited: return "coverage_limited";
    }
    return "unknown";
  }
};
TYPED_TEST_SUITE(StrategyConformance, AllStrategies, KindName);

TYPED_TEST(StrategyConformance, CommandsAreFiniteUnitAndInsideQ) {
  const Scene scene = four_rooms_scene();
  StrategyParameters params = defaults();
  params.quadrature.relative = 1e-6;
  const auto strategy = make_strategy(TypeParam::value, params);
  EXPECT_FALSE(strategy->name().empty());
  const bool exploring = TypeParam::value == StrategyType::kCentroidal ||
                         TypeParam::value == StrategyType::kOrientation ||
                         TypeParam::value == StrategyType::kMinDist;
  for (std::size_t i = 0; i < 3; ++i) {
    const Command c = strategy->command(*scene.view, i);
    const double len = norm(c.velocity_direction);
    EXPECT_TRUE(len == 0.0 || std::abs(len - 1.0) < 1e-12) << strategy->name() << " " << i;
    // Every robot here has mass or frontier in its cell, so its objective is positive
    // (polar moment, frontier weight or distance to the frontier), and the gradient norm
    // is the norm of the gradient reported (orientation's is |∂H/∂δ| (4.43), a scalar).
    if (TypeParam::value == StrategyType::kCoverageArea) {
      // H_area (3.18) = −A_φ(V_i ∩ B_r̄): each robot's r̄-disk lies inside its cell here.
      EXPECT_NEAR(c.objective.H,
                  -std::numbers::pi * params.integration_range * params.integration_range,
                  1e-9)
          << " robot " << i;
    } else {
      EXPECT_GT(c.objective.H, 0.0) << strategy->name() << " robot " << i;
    }
    if (TypeParam::value != StrategyType::kOrientation) {
      EXPECT_DOUBLE_EQ(c.objective.gradient_norm, norm(c.objective.gradient))
          << strategy->name() << " robot " << i;
    }
    if (TypeParam::value != StrategyType::kCoverageArea) {  // its target is p + ∫n φ ds
      EXPECT_NE(rooms4().visibility().locate(c.target), Side::kOutside)
          << strategy->name() << " robot " << i;
    }
    if (exploring) {
      EXPECT_EQ(c.mode, i == 0 ? RobotMode::kFallback : RobotMode::kExplore) << i;
    }
    if (TypeParam::value == StrategyType::kFallback) {
      EXPECT_EQ(c.mode, RobotMode::kFallback);
    }
    const Vec2 v = normalised_velocity(c, 0.2);
    EXPECT_LE(norm(v), 0.2 + 1e-12);
  }
  EXPECT_THROW(strategy->command(*scene.view, 3), std::out_of_range);
  // Same invariants in the ε-contraction (robots are ≥ 0.1 m from every wall).
  params.epsilon = 0.1;
  const auto contracted = make_strategy(TypeParam::value, params);
  for (std::size_t i = 0; i < 3; ++i) {
    const Command c = contracted->command(*scene.view, i);
    const double len = norm(c.velocity_direction);
    EXPECT_TRUE(len == 0.0 || std::abs(len - 1.0) < 1e-12) << contracted->name() << " " << i;
    if (TypeParam::value != StrategyType::kCoverageArea) {
      EXPECT_NE(rooms4().visibility().locate(c.target), Side::kOutside);
    }
  }
}

TEST(CentroidalStrategy, CoincidentRobotsTheLowerIndexKeepsTheCell) {
  const std::vector<Vec2> robots{{5, 3}, {5, 3}};
  const WorldSnapshot snap(rooms4(), {}, all_explored(), robots);
  const WorldView view(snap, robots);
  const FallbackStrategy fallback(defaults());
  EXPECT_GT(fallback.command(view, 0).objective.mass, 1.0);
  const Command c1 = fallback.command(view, 1);
  EXPECT_EQ(c1.objective.mass, 0.0);
  expect_near(c1.target, robots[1], 0.0);
  EXPECT_EQ(norm(c1.velocity_direction), 0.0);
}

TEST(StrategyParameters, ImpossibleValuesAreRejected) {
  StrategyParameters s = defaults();
  s.sigma = 0;
  EXPECT_THROW(make_strategy(StrategyType::kCentroidal, s), std::invalid_argument);
  s = defaults();
  s.epsilon = -1;
  EXPECT_THROW(make_strategy(StrategyType::kMinDist, s), std::invalid_argument);
  s = defaults();
  s.integration_range = 0;
  EXPECT_THROW(make_strategy(StrategyType::kCoverageLimited, s), std::invalid_argument);
}

TEST(WorldView, SizesMustMatchTheSnapshot) {
  const WorldSnapshot snap(room(), {}, all_explored(), {{5, 3}});
  EXPECT_THROW(WorldView(snap, {{5, 3}, {6, 3}}), std::invalid_argument);
  EXPECT_THROW(WorldView(snap, {{5, 3}}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(WorldSnapshot(room(), {}, all_explored(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace dcv
