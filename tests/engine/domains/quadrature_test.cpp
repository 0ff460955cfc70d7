#include "dcv/engine/domains/quadrature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "dcv/engine/domains/density.h"
#include "dcv/engine/domains/star_domain_ops.h"

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// Checks |error| ≤ max(abs, rel·|mass|) and that the estimate bounds the true errors.
void expect_tolerance_met(const WeightedMoments& m, double mass, Vec2 first, double polar,
                          Vec2 p, const QuadratureTolerance& tol) {
  const double allowed = std::max(tol.absolute, tol.relative * std::abs(mass));
  const double R = m.radius_scale;
  EXPECT_TRUE(m.converged);
  EXPECT_LE(std::abs(m.mass - mass), allowed);
  EXPECT_LE(std::abs(m.mass - mass), m.error_estimate);
  const Vec2 rel_got = m.first_moment - m.mass * p, rel_ref = first - mass * p;
  EXPECT_LE(std::abs(rel_got.x - rel_ref.x), m.error_estimate * R + 1e-15);
  EXPECT_LE(std::abs(rel_got.y - rel_ref.y), m.error_estimate * R + 1e-15);
  EXPECT_LE(std::abs(m.polar_moment - polar), m.error_estimate * R * R + 1e-15);
  EXPECT_LE(m.error_estimate, allowed);
}

TEST(Quadrature, DiskWithConstantDensityIsExact) {
  const Vec2 p{0.3, -1.2};
  const double r = 1.7;
  const StarDomain disk = make_disk(p, r);
  const WeightedMoments m = weighted_moments(disk, ConstantDensity(1.0));
  EXPECT_EQ(m.evaluations, 0);
  EXPECT_NEAR(m.mass, kPi * r * r, 1e-12 * kPi * r * r);
  EXPECT_NEAR(m.centroid().x, p.x, 1e-12);
  EXPECT_NEAR(m.centroid().y, p.y, 1e-12);
  EXPECT_NEAR(m.polar_moment, kPi * std::pow(r, 4) / 2, 1e-12 * std::pow(r, 4));
  // The adaptive cubature (a non-constant-typed density that happens to be 1) agrees.
  const WeightedMoments a =
      weighted_moments(disk, FunctionDensity([](Vec2) { return 1.0; }), {1e-13, 1e-13, 200000});
  EXPECT_NEAR(a.mass, kPi * r * r, 1e-12 * kPi * r * r);
  EXPECT_NEAR(a.centroid().x, p.x, 1e-12);
  EXPECT_NEAR(a.centroid().y, p.y, 1e-12);
  EXPECT_NEAR(a.polar_moment, kPi * std::pow(r, 4) / 2, 1e-12 * std::pow(r, 4));
}

// A sector of V*_ε closed exactly at the tangency of an ε-disk around a wall vertex (recorded
// from a maze run, ε = 0.05): ρ is finite up to the sector's end but not one ulp beyond, where
// the sampling begin + (end − begin)·4/4 once rounded to ("domain is unbounded").
TEST(Quadrature, SectorClosedAtADiskTangencyIsIntegrable) {
  const Vec2 p{7.7049832471184327, 1.184996622997702};
  const RadialBound disk = RadialBound::disk_entry({8, 1.2000000000000002}, 0.05);
  const StarDomain d{p, {{0.061157717715881008, 0.22089423118786519, disk}}};
  ASSERT_TRUE(std::isfinite(radial_distance(disk, p, d.sectors[0].theta_end)));
  double reference = 0.0;  // midpoint rule of ∫ ρ²/2 dθ
  const int n = 20000;
  const double a = d.sectors[0].theta_begin, b = d.sectors[0].theta_end;
  for (int k = 0; k < n; ++k) {
    const double rho = radial_distance(disk, p, a + (b - a) * (k + 0.5) / n);
    reference += 0.5 * rho * rho * (b - a) / n;
  }
  const WeightedMoments closed = weighted_moments(d, ConstantDensity(1.0));
  EXPECT_NEAR(closed.mass, reference, 1e-6 * reference);
  const WeightedMoments adaptive =
      weighted_moments(d, FunctionDensity([](Vec2) { return 1.0; }), {1e-10, 1e-14, 200000});
  EXPECT_NEAR(adaptive.mass, reference, 1e-6 * reference);
}

// A kDiskEntry sector 9e-6 rad wide right next to the tangency (the fallback domain of a robot
// on a grid map, ε = 0.05): both ends meet the disk, yet rounding makes interior rays miss it.
// The integrand uses the tangent distance there (sector_radius): finite moments, equal to a
// midpoint rule of ∫ ρ²/2 dθ with the same radius.
TEST(Quadrature, SectorInsideTheRoundingZoneOfATangencyIsFinite) {
  const Vec2 p{5.7938875174970228, 0.94111429973079175};
  const StarSector s{0.014650248862516604, 0.014659100474186827,
                     RadialBound::disk_entry({6.4000000000000004, 1}, 0.050000000000000003)};
  const StarDomain d{p, {s}};
  double reference = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double rho = sector_radius(s, p, s.theta_begin + (s.theta_end - s.theta_begin) * (k + 0.5) / n);
    ASSERT_TRUE(std::isfinite(rho));
    reference += 0.5 * rho * rho * (s.theta_end - s.theta_begin) / n;
  }
  const WeightedMoments m = weighted_moments(d, ConstantDensity(1.0));
  ASSERT_TRUE(std::isfinite(m.mass));
  ASSERT_TRUE(std::isfinite(m.polar_moment));
  EXPECT_NEAR(m.mass, reference, 1e-6 * reference);
}

TEST(Quadrature, HalfDiskCentroidIsFourROverThreePiFromTheWall) {
  // Robot on the wall y = 0: it sees the upper half-disk only (one circle sector).
  const double r = 1.3;
  const StarDomain half{{0, 0}, {{0.0, kPi, RadialBound::circle(r)}}};
  const WeightedMoments m = weighted_moments(half, ConstantDensity(2.0));
  EXPECT_NEAR(m.mass, kPi * r * r, 1e-14);
  EXPECT_NEAR(m.centroid().x, 0.0, 1e-15);
  EXPECT_NEAR(m.centroid().y, 4 * r / (3 * kPi), 1e-15);
  // Robot at distance h from the wall x = h: disk minus the circular segment (kLine + kCircle).
  const double h = 0.4;
  const StarDomain cut = clip(make_disk({0, 0}, r), RadialBound::line({h, 0}, {1, 0}));
  const double alpha = std::acos(h / r);
  const double seg_area = r * r * (alpha - std::sin(alpha) * std::cos(alpha));
  const double seg_centroid = 4 * r * std::pow(std::sin(alpha), 3) / (3 * (2 * alpha - std::sin(2 * alpha)));
  const double area = kPi * r * r - seg_area;
  const double cx = -seg_area * seg_centroid / area;
  const WeightedMoments c = weighted_moments(cut, ConstantDensity(1.0));
  EXPECT_NEAR(c.mass, area, 1e-14);
  EXPECT_NEAR(c.centroid().x, cx, 1e-14);
  EXPECT_NEAR(c.centroid().y, 0.0, 1e-15);
  const QuadratureTolerance tol{1e-14, 1e-10, 200000};
  const WeightedMoments a = weighted_moments(cut, FunctionDensity([](Vec2) { return 1.0; }), tol);
  expect_tolerance_met(a, area, Vec2{cx * area, 0.0}, c.polar_moment, {0, 0}, tol);
}

TEST(Quadrature, CentredGaussianOverDiskMatchesClosedForm) {
  const Vec2 p{1, 2};
  const double r = 1.0;
  for (double sigma : {0.2, 0.5, 2.0}) {
    const GaussianMixtureDensity phi({{p, sigma, 1.0}});
    const double x = r * r / (2 * sigma * sigma);
    const double mass = 2 * kPi * sigma * sigma * (1 - std::exp(-x));
    const double polar = 4 * kPi * std::pow(sigma, 4) * (1 - std::exp(-x) * (1 + x));
    for (double rel : {1e-4, 1e-6, 1e-9}) {
      const QuadratureTolerance tol{1e-14, rel, 200000};
      const WeightedMoments m = weighted_moments(make_disk(p, r), phi, tol);
      expect_tolerance_met(m, mass, mass * p, polar, p, tol);
    }
  }
}

TEST(Quadrature, OffCentreGaussianOverHalfPlaneMatchesErfClosedForm) {
  // Domain: disk of radius 5 around the origin cut by the wall x = a. The Gaussian at μ is
  // ≥ 15σ away from the circle, so the domain is the half-plane x ≤ a for it (tail < e^-100).
  const double sigma = 0.3, a = 0.5;
  const Vec2 mu{0.4, 0.2};
  const StarDomain d = clip(make_disk({0, 0}, 5.0), RadialBound::line({a, 0}, {1, 0}));
  const GaussianMixtureDensity phi({{mu, sigma, 1.0}});
  const double z = (a - mu.x) / sigma, root2pi = std::sqrt(2 * kPi);
  const double gy = sigma * root2pi;                     // ∫ exp(−(y−μy)²/2σ²) dy
  const double gx0 = sigma * root2pi * normal_cdf(z);    // ∫_{−∞}^{a} exp(−(x−μx)²/2σ²) dx
  const double ez = std::exp(-z * z / 2);
  const double gx1 = mu.x * gx0 - sigma * sigma * ez;    // ∫ x · …
  const double gx2 = sigma * (mu.x * mu.x * root2pi * normal_cdf(z) - 2 * mu.x * sigma * ez +
                              sigma * sigma * (root2pi * normal_cdf(z) - z * ez));  // ∫ x² · …
  const double mass = gx0 * gy;
  const Vec2 first{gx1 * gy, mu.y * mass};
  const double polar = gx2 * gy + gx0 * (mu.y * mu.y + sigma * sigma) * gy;
  for (double rel : {1e-5, 1e-7, 1e-9}) {
    const QuadratureTolerance tol{1e-14, rel, 400000};
    const WeightedMoments m = weighted_moments(d, phi, tol);
    expect_tolerance_met(m, mass, first, polar, {0, 0}, tol);
  }
}

TEST(Quadrature, MixtureOverClippedPolygonMatchesFineReference) {
  const Ring pentagon = {{0, -1}, {1.5, -0.5}, {1.2, 1.0}, {-0.4, 1.3}, {-1.1, 0.1}};
  const Vec2 p{0.1, 0.05};
  StarDomain d = polygon_to_star_domain(pentagon, p);
  d = clip(d, RadialBound::circle(1.1));
  d = clip(d, RadialBound::disk_entry({1.2, 0.6}, 0.3));
  d = clip(d, RadialBound::geodesic_bisector({-0.9, -0.8}, 0.25));
  const GaussianMixtureDensity phi({{{1, 1}, 0.4, 1.0}, {{-0.5, 0.2}, 0.7, 0.5}});
  const WeightedMoments ref = weighted_moments_fixed(d, phi, 48, 48);
  for (double rel : {1e-4, 1e-6, 1e-8}) {
    const QuadratureTolerance tol{1e-14, rel, 400000};
    const WeightedMoments m = weighted_moments(d, phi, tol);
    expect_tolerance_met(m, ref.mass, ref.first_moment, ref.polar_moment, p, tol);
  }
}

TEST(Quadrature, FixedRuleConvergesWithOrderEight) {
  // Genz–Malik degree 7: composite error ∝ h⁸ for a smooth integrand.
  const Vec2 p{0, 0};
  const StarDomain d = clip(make_disk(p, 1.0), RadialBound::line({0.6, 0}, {1, 0}));
  const GaussianMixtureDensity phi({{{0.5, 0.3}, 0.5, 1.0}});
  const double ref = weighted_moments_fixed(d, phi, 96, 96).mass;  // error ~1e-14·(32/96)⁸
  double previous = 0.0;
  for (int n : {4, 8, 16}) {
    const double err = std::abs(weighted_moments_fixed(d, phi, n, n).mass - ref);
    if (n > 4) {
      const double order = std::log2(previous / err);
      EXPECT_GT(order, 6.5) << "n = " << n << " err " << err;
      EXPECT_LT(order, 10.5) << "n = " << n << " err " << err;
    }
    previous = err;
  }
}

TEST(Quadrature, FrontierDensityMeetsTolerance) {
  // Explored: y < 0.3; frontier: the segment y = 0.3, x ∈ [−2, 2]; φ of eq. 4.5, σ = 0.4.
  auto dist = [](Vec2 q) {
    const double x = std::clamp(q.x, -2.0, 2.0);
    return std::hypot(q.x - x, q.y - 0.3);
  };
  const FrontierDensity phi(dist, [](Vec2 q) { return q.y < 0.3; }, 0.4);
  const StarDomain d = clip(make_disk({0.2, -0.4}, 1.0), RadialBound::line({0, -1.1}, {0, -1}));
  const WeightedMoments ref = weighted_moments_fixed(d, phi, 128, 128);
  const QuadratureTolerance tol{1e-14, 1e-6, 400000};
  const WeightedMoments m = weighted_moments(d, phi, tol);
  expect_tolerance_met(m, ref.mass, ref.first_moment, ref.polar_moment, d.center, tol);
}

TEST(Quadrature, ConstantDensityOnCurvedSectorsMatchesCubature) {
  StarDomain d = clip(make_disk({0, 0}, 1.0), RadialBound::disk_entry({0.9, 0.1}, 0.3));
  d = clip(d, RadialBound::geodesic_bisector({-1.0, 0.4}, 0.2));
  const WeightedMoments c = constant_density_moments(d, 1.0);
  const QuadratureTolerance tol{1e-15, 1e-12, 2000000};
  const WeightedMoments a = weighted_moments(d, FunctionDensity([](Vec2) { return 1.0; }), tol);
  EXPECT_NEAR(c.mass, area(d), 1e-13);
  EXPECT_NEAR(c.mass, a.mass, 1e-11);
  EXPECT_NEAR(c.first_moment.x, a.first_moment.x, 1e-11);
  EXPECT_NEAR(c.first_moment.y, a.first_moment.y, 1e-11);
  EXPECT_NEAR(c.polar_moment, a.polar_moment, 1e-11);
}

TEST(Quadrature, UnboundedDomainIsRejected) {
  const StarDomain half_plane{{0, 0}, {{-kPi, kPi, RadialBound::line({0, -0.5}, {0, -1})}}};
  EXPECT_THROW(weighted_moments(half_plane, ConstantDensity(1.0)), std::invalid_argument);
  EXPECT_THROW(weighted_moments(half_plane, FunctionDensity([](Vec2) { return 1.0; })),
               std::invalid_argument);
}

TEST(Quadrature, EvaluationBudgetReportsNonConvergence) {
  const GaussianMixtureDensity phi({{{0.5, 0.3}, 0.05, 1.0}});
  const WeightedMoments m = weighted_moments(make_disk({0, 0}, 1.0), phi, {0.0, 1e-12, 200});
  EXPECT_FALSE(m.converged);
  EXPECT_LE(m.evaluations, 200);
}

TEST(LineIntegral, PolynomialAndGaussianAlongSegments) {
  // ∫ x² ds over (0,0)→(1,0)→(1,2) = 1/3 + 2.
  const std::vector<LineSegment> path = {{{0, 0}, {1, 0}}, {{1, 0}, {1, 0}}, {{1, 0}, {1, 2}}};
  const LineIntegralResult poly = line_integral(path, [](Vec2 q) { return q.x * q.x; });
  EXPECT_NEAR(poly.value, 1.0 / 3.0 + 2.0, 1e-13);
  EXPECT_TRUE(poly.converged);
  // Gaussian across a long segment: σ√(2π)(Φ(b/σ) − Φ(a/σ)).
  const double sigma = 0.1;
  const std::vector<LineSegment> seg = {{{-1, 0.5}, {3, 0.5}}};
  const QuadratureTolerance tol{1e-14, 1e-10, 100000};
  const LineIntegralResult g =
      line_integral(seg, [&](Vec2 q) { return std::exp(-q.x * q.x / (2 * sigma * sigma)); }, tol);
  const double exact = sigma * std::sqrt(2 * kPi) * (normal_cdf(3 / sigma) - normal_cdf(-1 / sigma));
  EXPECT_LE(std::abs(g.value - exact), tol.relative * exact);
  EXPECT_LE(std::abs(g.value - exact), g.error_estimate);
  EXPECT_EQ(line_integral({}, [](Vec2) { return 1.0; }).value, 0.0);
}

TEST(DegreeOfStarShapedness, ConvexCellIsOneAndLShapeIsFiveSixths) {
  // Convex cell: everything is visible (eq. 4.35).
  const Ring square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_NEAR(degree_of_star_shapedness(polygon_to_star_domain(square, {0.5, 1.5}), 4.0), 1.0,
              1e-15);
  // L-shape [0,2]×[0,1] ∪ [0,1]×[0,2] (area 3) seen from (1.5, 0.5): the lower arm (area 2)
  // and, of the upper arm, the triangle (0,1), (1,1), (0,2) below the ray through the reflex
  // corner (area 1/2): J* = 2.5 / 3.
  const Ring visible = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 2}};
  EXPECT_NEAR(degree_of_star_shapedness(polygon_to_star_domain(visible, {1.5, 0.5}), 3.0),
              5.0 / 6.0, 1e-15);
  EXPECT_THROW(degree_of_star_shapedness(make_disk({0, 0}, 1), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace dcv
