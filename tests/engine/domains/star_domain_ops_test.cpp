#include "dcv/engine/domains/star_domain_ops.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;

/// Sectors sorted, disjoint, non-empty, inside one turn.
void expect_well_formed(const StarDomain& d) {
  for (std::size_t i = 0; i < d.sectors.size(); ++i) {
    EXPECT_LT(d.sectors[i].theta_begin, d.sectors[i].theta_end) << i;
    if (i > 0) {
      EXPECT_LE(d.sectors[i - 1].theta_end, d.sectors[i].theta_begin) << i;
    }
  }
  if (!d.sectors.empty()) {
    EXPECT_LE(d.sectors.back().theta_end - d.sectors.front().theta_begin, 2 * kPi + 1e-12);
  }
}

TEST(StarDomainOps, DiskHasConstantRhoAndExactArea) {
  const StarDomain d = make_disk({1, 2}, 0.75);
  for (double th : {-3.0, -kPi, 0.0, 1.0, kPi, 7.5, -20.0}) EXPECT_EQ(rho(d, th), 0.75);
  EXPECT_DOUBLE_EQ(area(d), kPi * 0.75 * 0.75);
  EXPECT_TRUE(make_disk({0, 0}, 0.0).sectors.empty());
  EXPECT_THROW(make_disk({0, 0}, -1.0), std::invalid_argument);
}

TEST(StarDomainOps, RhoIsZeroWhereNoSector) {
  StarDomain half{{0, 0}, {{0.0, kPi, RadialBound::circle(2.0)}}};
  EXPECT_EQ(rho(half, 1.0), 2.0);
  EXPECT_EQ(rho(half, -1.0), 0.0);
  EXPECT_EQ(rho(half, 1.0 + 2 * kPi), 2.0);
  EXPECT_EQ(rho(half, -1.0 + 4 * kPi), 0.0);
}

TEST(StarDomainOps, SquareFromPolygon) {
  const Ring square = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const Vec2 p{0.2, -0.3};
  const StarDomain d = polygon_to_star_domain(square, p);
  expect_well_formed(d);
  ASSERT_EQ(d.sectors.size(), 4u);
  EXPECT_NEAR(area(d), 4.0, 1e-14);
  EXPECT_NEAR(rho(d, 0.0), 0.8, 1e-15);
  EXPECT_NEAR(rho(d, kPi / 2), 1.3, 1e-15);
  EXPECT_NEAR(rho(d, kPi), 1.2, 1e-15);
  EXPECT_NEAR(rho(d, -kPi / 2), 0.7, 1e-15);
  // Clockwise input gives the same domain.
  Ring cw(square.rbegin(), square.rend());
  EXPECT_NEAR(area(polygon_to_star_domain(cw, p)), 4.0, 1e-14);
}

TEST(StarDomainOps, PolygonRadialEdgeGivesNoSector) {
  // Visibility polygon of (1.5, 0.5) in the L-shape [0,2]×[0,1] ∪ [0,1]×[0,2]: the window edge
  // (1,1)–(0,2) lies on a ray from p (exactly, in doubles).
  const Ring vis = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 2}};
  const StarDomain d = polygon_to_star_domain(vis, {1.5, 0.5});
  expect_well_formed(d);
  EXPECT_EQ(d.sectors.size(), 4u);
  EXPECT_NEAR(area(d), 2.5, 1e-14);
}

TEST(StarDomainOps, PolygonRejectsBadInput) {
  const Ring square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_THROW(polygon_to_star_domain(square, {2, 0.5}), std::invalid_argument);    // outside
  EXPECT_THROW(polygon_to_star_domain(square, {0.5, 0.0}), std::invalid_argument);  // on edge
  EXPECT_THROW(polygon_to_star_domain(square, {1, 1}), std::invalid_argument);      // vertex
  const Ring lshape = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_THROW(polygon_to_star_domain(lshape, {1.9, 0.1}), std::invalid_argument);  // not in kernel
  EXPECT_NO_THROW(polygon_to_star_domain(lshape, {0.5, 0.5}));
}

TEST(StarDomainOps, CircleClippedByChordHasExactBreakpoints) {
  // Wall x = 0.5 in a unit disk around the origin: line sector on [−π/3, π/3].
  const StarDomain d = clip(make_disk({0, 0}, 1.0), RadialBound::line({0.5, 0}, {1, 0}));
  expect_well_formed(d);
  ASSERT_EQ(d.sectors.size(), 3u);
  EXPECT_EQ(d.sectors[1].bound.kind, RadialBound::Kind::kLine);
  EXPECT_NEAR(d.sectors[1].theta_begin, -kPi / 3, 1e-15);
  EXPECT_NEAR(d.sectors[1].theta_end, kPi / 3, 1e-15);
  // Area: disk minus the circular segment r² acos(h/r) − h sqrt(r² − h²).
  const double segment = std::acos(0.5) - 0.5 * std::sqrt(0.75);
  EXPECT_NEAR(area(d), kPi - segment, 1e-14);
}

TEST(StarDomainOps, DiskEntryCrossesCircleTwiceInOneSector) {
  // ε-disk at (1.2, 0), radius 0.5, in front of a robot with r̄ = 1: ρ = disk entry near θ = 0.
  const StarDomain d = clip(make_disk({0, 0}, 1.0), RadialBound::disk_entry({1.2, 0}, 0.5));
  expect_well_formed(d);
  ASSERT_EQ(d.sectors.size(), 3u);
  const double cross = std::acos((1.0 + 1.44 - 0.25) / 2.4);
  EXPECT_EQ(d.sectors[1].bound.kind, RadialBound::Kind::kDiskEntry);
  EXPECT_NEAR(d.sectors[1].theta_begin, -cross, 1e-13);
  EXPECT_NEAR(d.sectors[1].theta_end, cross, 1e-13);
}

TEST(StarDomainOps, HyperbolaCrossesCircleTwice) {
  // Geodesic bisector against anchor (1.5, 0) at offset D = 0.2: on the circle |q| = 1 it
  // satisfies |c − q| = 1 − D, so the crossing is where the two circles meet.
  const double D = 0.2;
  const StarDomain d =
      clip(make_disk({0, 0}, 1.0), RadialBound::geodesic_bisector({1.5, 0}, D));
  ASSERT_EQ(d.sectors.size(), 3u);
  const double x = (1.0 - (1.0 - D) * (1.0 - D) + 2.25) / 3.0;
  EXPECT_NEAR(d.sectors[1].theta_end, std::acos(x), 1e-13);
  EXPECT_NEAR(d.sectors[1].theta_begin, -std::acos(x), 1e-13);
}

/// Brute force: ρ of the clipped domain against min of the two radial functions.
void expect_matches_brute_force(const StarDomain& base, const StarDomain& clipped,
                                const RadialBound& b, int samples, std::mt19937& rng) {
  expect_well_formed(clipped);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < samples; ++i) {
    const double th = angle(rng);
    const double ref = std::min(rho(base, th), radial_distance(b, base.center, th));
    const double got = rho(clipped, th);
    if (std::isinf(ref)) {
      EXPECT_TRUE(std::isinf(got)) << th;
    } else {
      ASSERT_NEAR(got, ref, 1e-9 * std::max(1.0, ref)) << "theta " << th;
    }
  }
}

RadialBound random_bound(std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-3, 3), unit(0, 1);
  const Vec2 c{coord(rng), coord(rng)};
  switch (static_cast<int>(unit(rng) * 4)) {
    case 0:
      return RadialBound::circle(0.2 + 2.5 * unit(rng));
    case 1: {
      const double a = 2 * kPi * unit(rng);
      return RadialBound::line(c, {std::cos(a), std::sin(a)});
    }
    case 2:
      return RadialBound::geodesic_bisector(c, norm(c) * unit(rng));
    default:
      return RadialBound::disk_entry(c, 1.2 * norm(c) * unit(rng));
  }
}

TEST(StarDomainOps, ClipMatchesBruteForceOnRandomBounds) {
  std::mt19937 rng(20240611);
  const Ring hexagon = {{2, 0}, {1, 1.7}, {-1, 1.7}, {-2, 0}, {-1, -1.7}, {1, -1.7}};
  const StarDomain half_plane{{0, 0}, {{-kPi, kPi, RadialBound::line({0, -0.7}, {0, -1})}}};
  for (int trial = 0; trial < 300; ++trial) {
    StarDomain base;
    switch (trial % 3) {
      case 0: base = make_disk({0, 0}, 2.0); break;
      case 1: base = polygon_to_star_domain(hexagon, {0.3, -0.2}); break;
      default: base = half_plane;  // unbounded on half the directions
    }
    // A chain of clips (as the visibility and Voronoi restrictions do).
    for (int k = 0; k < 3; ++k) {
      const RadialBound b = random_bound(rng);
      const StarDomain clipped = clip(base, b);
      expect_matches_brute_force(base, clipped, b, 400, rng);
      if (HasFatalFailure()) return;
      base = clipped;
    }
  }
}

TEST(StarDomainOps, ClipOfUnboundedDomainByCircleIsBounded) {
  const StarDomain half_plane{{0, 0}, {{-kPi, kPi, RadialBound::line({0, -0.5}, {0, -1})}}};
  EXPECT_TRUE(std::isinf(area(half_plane)));
  const StarDomain d = clip(half_plane, RadialBound::circle(1.0));
  const double segment = std::acos(0.5) - 0.5 * std::sqrt(0.75);
  EXPECT_NEAR(area(d), kPi - segment, 1e-14);
}

TEST(StarDomainOps, AreaOfCurvedSectorsByQuadrature) {
  // Disk-entry and bisector sectors: compare with a brute-force trapezoid of ρ²/2.
  const StarDomain d = clip(clip(make_disk({0, 0}, 1.0), RadialBound::disk_entry({1.1, 0.2}, 0.4)),
                            RadialBound::geodesic_bisector({-1.2, 0.5}, 0.3));
  const int n = 400000;
  double ref = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = -kPi + 2 * kPi * (i + 0.5) / n;
    ref += 0.5 * rho(d, th) * rho(d, th) * 2 * kPi / n;
  }
  EXPECT_NEAR(area(d), ref, 1e-8);
}

}  // namespace
}  // namespace dcv
