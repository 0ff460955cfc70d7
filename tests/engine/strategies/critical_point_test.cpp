// The Hessian (4.12) by differences of the analytic gradient, and the class of a critical
// point: closed-form eigenvalues, a coverage minimum (Hessian 2A·I), the maximum of
// Fig. 4.6a against a one-dimensional integral, and a saddle between two frontiers.
#include "dcv/engine/strategies/critical_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/world_snapshot.h"

#include "support/geometry_test_maps.h"
namespace dcv {
namespace {

using test_maps::box;
using test_maps::make;

constexpr double kPi = std::numbers::pi;

StrategyParameters centroidal_parameters() {
  StrategyParameters s;
  s.integration_range = 0.5;
  s.sigma = 2.0;
  return s;
}

TEST(SymmetricEigen, ClosedFormAgreesWithKnownMatrices) {
  const SymmetricEigen2 a = symmetric_eigen({2.0, 1.0, 2.0});
  EXPECT_NEAR(a.values[0], 1.0, 1e-15);
  EXPECT_NEAR(a.values[1], 3.0, 1e-15);
  EXPECT_NEAR(std::abs(a.vectors[1].x), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(a.vectors[1].x * a.vectors[1].y, 0.5, 1e-15);  // (1, 1)/√2 for λ = 3
  const SymmetricEigen2 b = symmetric_eigen({-4.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(b.values[0], -4.0);
  EXPECT_DOUBLE_EQ(b.values[1], 1.0);
  EXPECT_NEAR(std::abs(b.vectors[0].x), 1.0, 1e-15);
  EXPECT_NEAR(std::abs(b.vectors[1].y), 1.0, 1e-15);
  // Nearly singular: the small root from the determinant keeps its relative accuracy.
  // [[1, 1], [1, 1 + 2⁻⁴⁰]] (exact in double): λ = det/λ_max = 2⁻⁴⁰/(2 + 2⁻⁴⁰), where
  // mean − radius would lose four digits to cancellation.
  const double tiny = std::ldexp(1.0, -40);
  const SymmetricEigen2 c = symmetric_eigen({1.0, 1.0, 1.0 + tiny});
  EXPECT_NEAR(c.values[0], 0.5 * tiny, 1e-12 * tiny);
  EXPECT_NEAR(c.values[1], 2.0 + 0.5 * tiny, 1e-15);
  // Each pair satisfies M v = λ v.
  const SymmetricMatrix2 m{0.3, -1.7, -2.2};
  const SymmetricEigen2 e = symmetric_eigen(m);
  for (int k = 0; k < 2; ++k) {
    const Vec2 v = e.vectors[k];
    EXPECT_NEAR(m.xx * v.x + m.xy * v.y, e.values[k] * v.x, 1e-14);
    EXPECT_NEAR(m.xy * v.x + m.yy * v.y, e.values[k] * v.y, 1e-14);
  }
}

TEST(CriticalPointClass, ClassifiesBySignsBeyondTheTolerance) {
  EXPECT_EQ(classify({-2.0, -1.0}, 0.1), CriticalPointClass::kMaximum);
  EXPECT_EQ(classify({1.0, 2.0}, 0.1), CriticalPointClass::kMinimum);
  EXPECT_EQ(classify({-1.0, 1.0}, 0.1), CriticalPointClass::kSaddle);
  EXPECT_EQ(classify({-1.0, 0.05}, 0.1), CriticalPointClass::kDegenerate);
  EXPECT_EQ(classify({0.05, 1.0}, 0.1), CriticalPointClass::kDegenerate);
  EXPECT_STREQ(to_string(CriticalPointClass::kSaddle), "saddle");
}

// H_cover (3.14) with φ ≡ 1 for one robot in a square: the domain is Q itself, so
// ∂H/∂p = 2A(p − m) exactly and the Hessian is 2A·I everywhere; the centroid is a minimum.
TEST(Hessian, CoverageCentroidOfASquareIsAMinimumWithHessianTwoAI) {
  const MapIndices indices(make(box(0, 0, 2, 2)));
  const WorldSnapshot snapshot(indices, {}, [](Vec2) { return true; }, {{1.0, 1.0}});
  const WorldView view(snapshot, {{1.0, 1.0}});
  const HessianProbe probe(StrategyType::kCoverageCover, centroidal_parameters());
  const HessianReport r = probe.hessian(view, 0);
  EXPECT_NEAR(r.command.objective.mass, 4.0, 1e-12);
  EXPECT_LT(r.command.objective.gradient_norm, 1e-12);
  EXPECT_NEAR(r.hessian.xx, 8.0, 1e-8);
  EXPECT_NEAR(r.hessian.yy, 8.0, 1e-8);
  EXPECT_NEAR(r.hessian.xy, 0.0, 1e-8);
  EXPECT_NEAR(r.eigen.values[0], 8.0, 1e-8);
  EXPECT_NEAR(r.eigen.values[1], 8.0, 1e-8);
  EXPECT_EQ(r.kind, CriticalPointClass::kMinimum);
  EXPECT_DOUBLE_EQ(r.step, 5e-3);  // 1e-2·r̄
  EXPECT_FALSE(r.one_sided);
  // Off the centroid the Hessian is the same: the class is a property of the point only
  // together with a vanishing gradient, which the caller checks.
  EXPECT_NEAR(probe.hessian(view, 0, {0.5, 1.5}).eigen.values[0], 8.0, 1e-8);
}

// Fig. 4.6a: one robot right after its first sensing (r = 1 m) in an open room. Inside the
// disk φ = f(|q − c|) = exp(−(R − ρ)²/2σ²) and the domain B(p, r̄) translates with p, so the
// Jacobian of G(p) = −2∫_B u φ(p + u) du at the centre is −2π∫₀^r̄ ρ² f'(ρ) dρ · I < 0:
// a maximum (4.12), the unstable equilibrium of Cor. 4.2.
TEST(Hessian, RobotRightAfterItsFirstSensingSitsOnAMaximum) {
  const MapIndices indices(make(box(0, 0, 10, 6)));
  const Vec2 c{5.0, 3.0};
  const double R = 1.0, sigma = 2.0, rbar = 0.5;
  ExploredSet explored(indices.map());
  explored.add(indices.visibility().limited_visibility_polygon(c, R, 1e-3));
  const WorldSnapshot snapshot = WorldSnapshot::from_explored_set(indices, explored, {c});
  const WorldView view(snapshot, {c});
  const HessianProbe probe(StrategyType::kCentroidal, centroidal_parameters());
  const HessianReport r = probe.hessian(view, 0);
  EXPECT_LT(norm(r.command.step), 1e-6);  // an equilibrium (4.11)
  EXPECT_EQ(r.kind, CriticalPointClass::kMaximum);

  // −2π∫₀^r̄ ρ² f'(ρ) dρ by Simpson's rule, f'(ρ) = f(ρ)(R − ρ)/σ².
  const int n = 2000;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double rho = rbar * k / n;
    const double f = std::exp(-(R - rho) * (R - rho) / (2 * sigma * sigma));
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    integral += w * rho * rho * f * (R - rho) / (sigma * sigma);
  }
  integral *= rbar / (3.0 * n);
  const double expected = -2.0 * kPi * integral;
  // The sensed disk is a polygon within the sagitta 1e-3 m of the circle, and the step's
  // truncation is ~1e-4 relative.
  EXPECT_NEAR(r.eigen.values[0], expected, 1e-2 * std::abs(expected));
  EXPECT_NEAR(r.eigen.values[1], expected, 1e-2 * std::abs(expected));
  EXPECT_LT(r.asymmetry, 1e-3 * std::abs(expected));
  EXPECT_GT(std::abs(expected), 10.0 * r.tolerance);  // decided with margin
}

// Two frontiers x = 0 and x = 4 across a corridor 0.6 m wide (r̄ = 0.5 m): at (2, 0.3) the
// pull to either frontier grows as the robot approaches it (negative along x) while the walls
// truncating the disk push the centroid back to the middle (positive along y): a saddle.
TEST(Hessian, MidpointBetweenTwoFrontiersInANarrowCorridorIsASaddle) {
  const MapIndices indices(make(box(-1, 0, 5, 0.6)));
  const std::vector<Polyline> frontier{{{0.0, 0.0}, {0.0, 0.6}}, {{4.0, 0.0}, {4.0, 0.6}}};
  const auto explored = [](Vec2 q) { return q.x >= 0.0 && q.x <= 4.0; };
  const WorldSnapshot snapshot(indices, frontier, explored, {{2.0, 0.3}});
  const WorldView view(snapshot, {{2.0, 0.3}});
  const HessianProbe probe(StrategyType::kCentroidal, centroidal_parameters());
  const HessianReport r = probe.hessian(view, 0);
  EXPECT_LT(norm(r.command.step), 1e-9);
  EXPECT_EQ(r.kind, CriticalPointClass::kSaddle);
  EXPECT_NEAR(std::abs(r.eigen.vectors[0].x), 1.0, 1e-6);  // unstable along the corridor
  EXPECT_NEAR(std::abs(r.eigen.vectors[1].y), 1.0, 1e-6);
}

TEST(Hessian, NextToAWallTheDifferenceIsOneSided) {
  const MapIndices indices(make(box(0, 0, 2, 2)));
  const WorldSnapshot snapshot(indices, {}, [](Vec2) { return true; }, {{1.0, 1.0}});
  const WorldView view(snapshot, {{1.0, 1.0}});
  const HessianProbe probe(StrategyType::kCoverageCover, centroidal_parameters());
  const HessianReport r = probe.hessian(view, 0, {1e-3, 1.0});  // closer than h to x = 0
  EXPECT_TRUE(r.one_sided);
  EXPECT_FALSE(r.undefined);
  EXPECT_NEAR(r.hessian.xx, 8.0, 1e-7);
  EXPECT_THROW(HessianProbe(StrategyType::kCentroidal, centroidal_parameters(), {.step = -1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace dcv
