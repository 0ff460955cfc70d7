// V*ε_{i,r̄} (eq. 4.21) as a StarDomain: closed-form cases and a brute-force ray/capsule
// cross-check of ρ(θ) (first entry into the ε-capsule of every boundary segment).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/maps/generated_maps.h"
#include "support/visibility_test_maps.h"

namespace dcv {
namespace {

using visibility_test::four_rooms_15x10;
using visibility_test::rectangle_room;
using visibility_test::room_with_pillar;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// ρ(θ) from the returned sectors (0 where no sector covers θ).
double rho(const StarDomain& d, double theta) {
  for (const StarSector& s : d.sectors)
    if (theta >= s.theta_begin && theta <= s.theta_end) return radial_distance(s.bound, d.center, theta);
  return 0.0;
}

/// First t ≥ 0 with |p + t·u − c| = r entering the disk (∞ if none).
double ray_disk(Vec2 p, Vec2 u, Vec2 c, double r) {
  const Vec2 w = c - p;
  const double b = dot(u, w), disc = b * b - dot(w, w) + r * r;
  if (disc < 0) return kInf;
  const double t = b - std::sqrt(disc);
  return t >= 0 ? t : kInf;
}

/// First t ≥ 0 at which the ray meets the closed segment [a, b] (∞ if none).
double ray_segment(Vec2 p, Vec2 u, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double den = cross(u, e);
  if (den == 0) return kInf;
  const double t = cross(a - p, e) / den, s = cross(a - p, u) / den;
  return (t >= 0 && s >= 0 && s <= 1) ? t : kInf;
}

/// Brute force: min(r̄, first entry into any capsule), checking both offset sides and both
/// end disks of every segment of the map (no pruning, no near-side reasoning).
double brute_force_rho(const PolygonMap& map, Vec2 p, double theta, double rbar, double eps) {
  const Vec2 u{std::cos(theta), std::sin(theta)};
  double best = rbar;
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % r.size()];
      const Vec2 t = b - a;
      const Vec2 n = (1.0 / norm(t)) * Vec2{-t.y, t.x};
      if (eps == 0) {
        best = std::min(best, ray_segment(p, u, a, b));
        continue;
      }
      best = std::min({best, ray_segment(p, u, a + eps * n, b + eps * n),
                       ray_segment(p, u, a - eps * n, b - eps * n), ray_disk(p, u, a, eps),
                       ray_disk(p, u, b, eps)});
    }
  };
  ring(map.boundary);
  for (const Ring& o : map.obstacles) ring(o);
  return best;
}

/// Sectors sorted, disjoint, inside [−π, π]; ρ matches the brute force on a dense sample and
/// just beside every breakpoint (a breakpoint off by more than ~1e-10 rad would show there).
void check_against_brute_force(const PolygonMap& map, const StarDomain& d, double rbar, double eps,
                               int samples = 4000) {
  ASSERT_FALSE(d.sectors.empty());
  for (std::size_t i = 0; i < d.sectors.size(); ++i) {
    EXPECT_LT(d.sectors[i].theta_begin, d.sectors[i].theta_end);
    EXPECT_GE(d.sectors[i].theta_begin, -kPi);
    EXPECT_LE(d.sectors[i].theta_end, kPi);
    if (i > 0) {
      EXPECT_LE(d.sectors[i - 1].theta_end, d.sectors[i].theta_begin);
    }
  }
  auto compare = [&](double th) {
    const double expected = brute_force_rho(map, d.center, th, rbar, eps);
    EXPECT_NEAR(rho(d, th), expected, 1e-9 * std::max(1.0, expected)) << "theta " << th;
  };
  for (int k = 0; k < samples; ++k) compare(-kPi + 2 * kPi * (k + 0.5) / samples);
  for (const StarSector& s : d.sectors) {
    compare(s.theta_begin + 1e-10);
    compare(s.theta_end - 1e-10);
  }
}

TEST(ContractedVisibility, EmptyRoomIsOneCircleSector) {
  const PolygonMap map = rectangle_room(100, 100);
  const ContractedVisibility cv(map);
  for (double eps : {0.0, 0.1}) {
    const StarDomain d = cv.domain({50, 50}, 0.5, eps);
    ASSERT_EQ(d.sectors.size(), 1u);
    EXPECT_EQ(d.sectors[0].bound.kind, RadialBound::Kind::kCircle);
    EXPECT_EQ(d.sectors[0].bound.r, 0.5);
    EXPECT_EQ(d.sectors[0].theta_begin, -kPi);
    EXPECT_EQ(d.sectors[0].theta_end, kPi);
    EXPECT_EQ(d.center, (Vec2{50, 50}));
  }
}

TEST(ContractedVisibility, StraightWallAtDistanceD) {
  // Wall y = 0 at distance d = 0.3 below p, r̄ = 0.5: ρ = (d − ε)/cos(θ − θn), θn = −π/2,
  // where that is below r̄; the breakpoints are θn ± acos((d − ε)/r̄).
  const PolygonMap map = rectangle_room(10, 10);
  const ContractedVisibility cv(map);
  const Vec2 p{5, 0.3};
  const double rbar = 0.5, tn = -kPi / 2;
  for (double eps : {0.0, 0.1, 0.25}) {
    const StarDomain d = cv.domain(p, rbar, eps);
    const double h = 0.3 - eps;
    ASSERT_EQ(d.sectors.size(), 3u) << eps;
    EXPECT_EQ(d.sectors[1].bound.kind, RadialBound::Kind::kLine);
    EXPECT_NEAR(d.sectors[1].theta_begin, tn - std::acos(h / rbar), 1e-12);
    EXPECT_NEAR(d.sectors[1].theta_end, tn + std::acos(h / rbar), 1e-12);
    for (int k = 0; k < 2000; ++k) {
      const double th = -kPi + 2 * kPi * (k + 0.5) / 2000;
      const double c = std::cos(th - tn);
      const double expected = c > 0 ? std::min(rbar, h / c) : rbar;
      EXPECT_NEAR(rho(d, th), expected, 1e-12) << th;
    }
  }
}

TEST(ContractedVisibility, ConvexObstacleCornerGivesArcOfRadiusEps) {
  // The pillar's corner (6, 4) is a reflex vertex of Q: in Q_ε it is rounded by an arc of
  // radius ε (Cor. 2.1), which p = (6.3, 3.7) sees head-on.
  const PolygonMap map = room_with_pillar();
  const ContractedVisibility cv(map);
  const Vec2 p{6.3, 3.7};
  const double eps = 0.1, rbar = 1.0;
  const StarDomain d = cv.domain(p, rbar, eps);
  bool corner_arc = false;
  for (const StarSector& s : d.sectors)
    if (s.bound.kind == RadialBound::Kind::kDiskEntry && s.bound.c == Vec2{6, 4}) {
      corner_arc = true;
      EXPECT_EQ(s.bound.r, eps);
      // Head-on direction (towards the corner) lies in this sector with ρ = |c − p| − ε.
      const double th = std::atan2(4 - 3.7, 6 - 6.3);
      EXPECT_GE(th, s.theta_begin);
      EXPECT_LE(th, s.theta_end);
      EXPECT_NEAR(rho(d, th), std::sqrt(0.18) - eps, 1e-14);
    }
  EXPECT_TRUE(corner_arc);
  check_against_brute_force(map, d, rbar, eps, 20000);
}

TEST(ContractedVisibility, MatchesBruteForceInFourRooms) {
  const PolygonMap map = four_rooms_15x10();
  const ContractedVisibility cv(map);
  for (Vec2 p : {Vec2{3, 2.5}, Vec2{7.5, 2.5}, Vec2{7.5, 0.5 + 0.75}, Vec2{7.0, 4.5}, Vec2{8.0, 3.7},
                 Vec2{13.0, 5.0}, Vec2{1.4, 4.6}})
    for (double eps : {0.0, 0.05, 0.1})
      for (double rbar : {0.5, 1.5, kInf}) {
        SCOPED_TRACE(testing::Message() << p.x << "," << p.y << " eps " << eps << " rbar " << rbar);
        const StarDomain d = cv.domain(p, rbar, eps);
        check_against_brute_force(map, d, rbar, eps, 1500);
      }
}

TEST(ContractedVisibility, UnlimitedVariantIsRbarInfinity) {
  const PolygonMap map = four_rooms_15x10();
  const ContractedVisibility cv(map);
  const StarDomain a = cv.unlimited_domain({3, 2.5}, 0.1);
  for (const StarSector& s : a.sectors) EXPECT_NE(s.bound.kind, RadialBound::Kind::kCircle);
  check_against_brute_force(map, a, kInf, 0.1, 3000);
}

TEST(ContractedVisibility, PositionOnTheRimOfQEps) {
  // dist(p, wall) = ε exactly: the directions into the wall's capsule have ρ = 0 (no sector).
  const PolygonMap map = rectangle_room(10, 10);
  const ContractedVisibility cv(map);
  const StarDomain d = cv.domain({5, 0.25}, 0.5, 0.25);
  EXPECT_EQ(rho(d, -kPi / 2), 0.0);
  EXPECT_EQ(rho(d, -0.1), 0.0);
  EXPECT_NEAR(rho(d, 0.1), 0.5, 1e-15);
  EXPECT_NEAR(rho(d, kPi / 2), 0.5, 1e-15);
}

TEST(ContractedVisibility, PositionsNotInQEpsAreRefused) {
  const ContractedVisibility cv(four_rooms_15x10());
  auto error_of = [&](Vec2 p, double eps) {
    try {
      (void)cv.domain(p, 0.5, eps);
    } catch (const ContractedVisibilityError& e) {
      return e;
    }
    ADD_FAILURE() << "no error";
    return ContractedVisibilityError(p, Side::kInside, 0, "");
  };
  EXPECT_EQ(error_of({7.4, 0.5}, 0.0).side(), Side::kOnBoundary);
  EXPECT_EQ(error_of({7.4, 0.5}, 0.1).side(), Side::kOnBoundary);
  EXPECT_EQ(error_of({7.5, 5.0}, 0.1).side(), Side::kOutside);
  EXPECT_EQ(error_of({-3, 2}, 0.0).side(), Side::kOutside);
  const auto close = error_of({3, 0.05}, 0.1);
  EXPECT_EQ(close.side(), Side::kInside);
  EXPECT_NEAR(close.boundary_distance(), 0.05, 1e-15);
  EXPECT_THROW((void)cv.domain({3, 2.5}, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW((void)cv.domain({3, 2.5}, 0.5, -0.1), std::invalid_argument);
}

TEST(ContractedVisibility, GeneratedMapMatchesBruteForce) {
  const PolygonMap map = make_obstacle_field(40, 40, 8, 8, 16, 3);
  const ContractedVisibility cv(map);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> coord(0, 40);
  int done = 0;
  while (done < 5) {
    const Vec2 p{coord(rng), coord(rng)};
    if (cv.locate(p) != Side::kInside || cv.boundary_distance(p) < 0.1) continue;
    ++done;
    for (double eps : {0.0, 0.1}) {
      SCOPED_TRACE(testing::Message() << p.x << "," << p.y << " eps " << eps);
      check_against_brute_force(map, cv.domain(p, 0.5, eps), 0.5, eps, 700);
      check_against_brute_force(map, cv.domain(p, 3.0, eps), 3.0, eps, 700);
    }
  }
  // The unlimited variant (fallback domain V_i^{*ε}) culls hidden pieces: still exact.
  check_against_brute_force(map, cv.unlimited_domain({0.3, 0.3}, 0.1), kInf, 0.1, 1500);
}

// The bucketed nearest-wall query gives the answer of a scan of every edge, bit for bit
// (distance and point), on a generated obstacle field: points inside, on and outside Q,
// far outside the map's box.
TEST(ContractedVisibility, NearestBoundaryPointIsThatOfAFullScan) {
  const PolygonMap map = make_obstacle_field(40, 40, 8, 8, 16, 5);
  const ContractedVisibility cv(map);
  std::vector<const Ring*> rings{&map.boundary};
  for (const Ring& o : map.obstacles) rings.push_back(&o);
  std::vector<std::pair<Vec2, Vec2>> edges;  // in ring order, boundary first
  for (const Ring* ring : rings) {
    for (std::size_t i = 0; i < ring->size(); ++i) {
      const Vec2 a = (*ring)[i], b = (*ring)[(i + 1) % ring->size()];
      if (a != b) edges.push_back({a, b});
    }
  }
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> coord(-5, 45);
  std::vector<Vec2> points{{-1e4, 3e3}, {20, 20}, map.boundary[0], map.obstacles[0][1]};
  for (int k = 0; k < 2000; ++k) points.push_back({coord(rng), coord(rng)});
  for (const Vec2 p : points) {
    double best = std::numeric_limits<double>::infinity();
    Vec2 expected = p;
    for (const auto& [a, b] : edges) {
      const Vec2 q = nearest_on_segment(p, a, b);
      if (distance(p, q) < best) best = distance(p, q), expected = q;
    }
    const Vec2 got = cv.nearest_boundary_point(p);
    ASSERT_EQ(got.x, expected.x) << p.x << "," << p.y;
    ASSERT_EQ(got.y, expected.y) << p.x << "," << p.y;
    ASSERT_EQ(cv.boundary_distance(p), best);
  }
}

}  // namespace
}  // namespace dcv
