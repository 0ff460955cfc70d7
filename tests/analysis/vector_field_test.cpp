// The field of a strategy at one state with known answers: Fig. 4.6a (one maximum at the
// robot, the field pointing outward), Fig. 4.6b (a line of critical points), a symmetric
// two-frontier corridor (the separatrix on the axis, Fig. 4.7), and Assumption 4.2 measured
// (agreement in a convex room, disagreement beside a reflex vertex).
#include "dcv/analysis/vector_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/world_snapshot.h"

#include "support/geometry_test_maps.h"
namespace dcv {
namespace {

using test_maps::box;
using test_maps::make;

StrategyParameters parameters() {
  StrategyParameters s;
  s.integration_range = 0.5;
  s.sigma = 2.0;
  s.quadrature.relative = 1e-4;  // a run's
  s.quadrature.absolute = 1e-12;
  return s;
}

// Fig. 4.6a: one robot right after its first sensing (r = 1 m) in an open room: the only
// critical point is the robot's position, a maximum; everywhere else the field points away
// from it, to the frontier.
TEST(VectorField, FirstSensingInAnOpenRoomHasOneMaximumAtTheRobot) {
  const MapIndices indices(make(box(0, 0, 10, 6)));
  const Vec2 c{5.0, 3.0};
  ExploredSet explored(indices.map());
  explored.add(indices.visibility().limited_visibility_polygon(c, 1.0, 1e-3));
  const WorldSnapshot snapshot = WorldSnapshot::from_explored_set(indices, explored, {c});
  const WorldView view(snapshot, {c});
  FieldOptions options;
  options.resolution = 0.25;
  const FieldAnalysis f = analyse_field(StrategyType::kCentroidal, parameters(), view, options);
  EXPECT_GT(f.points.size(), 40u);  // the disk of radius 1 at 0.25 m: ~50 nodes
  EXPECT_EQ(f.failed_nodes, 0u);
  ASSERT_EQ(f.critical_points.size(), 1u);
  const CriticalPoint& cp = f.critical_points[0];
  EXPECT_LT(distance(cp.position, c), 1e-4);
  EXPECT_LT(cp.measure, options.critical_threshold);
  EXPECT_EQ(cp.hessian.kind, CriticalPointClass::kMaximum);
  EXPECT_LT(cp.hessian.eigen.values[1], -10.0 * cp.hessian.tolerance);
  for (const FieldPoint& p : f.points) {
    const Vec2 out = p.position - c;
    EXPECT_GT(dot(p.field, out), 0.5 * norm(p.field) * norm(out))  // within 60° of radial
        << "at (" << p.position.x << ", " << p.position.y << ")";
  }
  EXPECT_TRUE(f.separatrix.empty());  // a round frontier has a ridge point, not a line
}

// Fig. 4.6b: the explored corridor [2, 6] × [2, 4] the robot sensed on its way east to the
// wall x = 6, frontier on both long sides and at the west end. Where the r̄-disk reaches
// neither the west frontier (x ≥ 3.5) nor the wall (x ≤ 5.5) φ depends on y alone: every
// point of the midline y = 3 is critical, unstable across it and neutral along it.
TEST(VectorField, RobotAtAWallHasALineOfCriticalPoints) {
  const MapIndices indices(make(box(0, 0, 6, 6)));
  const std::vector<Polyline> frontier{{{6.0, 2.0}, {2.0, 2.0}, {2.0, 4.0}, {6.0, 4.0}}};
  const auto in_corridor = [](Vec2 q) { return q.x >= 2 && q.y >= 2 && q.y <= 4; };
  const Vec2 robot{5.8, 3.0};
  const WorldSnapshot snapshot(indices, frontier, in_corridor, {robot});
  const WorldView view(snapshot, {robot});
  FieldOptions options;
  options.resolution = 0.25;
  options.separatrix = false;
  const FieldAnalysis f = analyse_field(StrategyType::kCentroidal, parameters(), view, options);
  ASSERT_GE(f.critical_points.size(), 7u);
  double x_lo = 1e9, x_hi = -1e9;
  for (const CriticalPoint& cp : f.critical_points) {
    EXPECT_NEAR(cp.position.y, 3.0, 1e-5);
    EXPECT_EQ(cp.hessian.kind, CriticalPointClass::kDegenerate);
    EXPECT_LT(cp.hessian.eigen.values[0], -10.0 * cp.hessian.tolerance);  // across: unstable
    EXPECT_LE(std::abs(cp.hessian.eigen.values[1]), cp.hessian.tolerance);  // along: neutral
    EXPECT_NEAR(std::abs(cp.hessian.eigen.vectors[0].y), 1.0, 1e-3);
    x_lo = std::min(x_lo, cp.position.x), x_hi = std::max(x_hi, cp.position.x);
  }
  EXPECT_LT(x_lo, 3.8);
  EXPECT_GT(x_hi, 5.2);
  // Beside the wall the field points back along the line, away from the wall.
  for (const FieldPoint& p : f.points) {
    if (p.position.x > 5.7 && std::abs(p.position.y - 3.0) < 0.2) {
      EXPECT_LT(p.field.x, 0.0);
    }
  }
}

// Two frontiers x = 1 and x = 5 across a corridor: the separatrix — the points of maximal
// distance to the frontier, where the way to the frontier jumps (Fig. 4.7) — is the axis x = 3.
TEST(VectorField, SymmetricTwoFrontierCorridorHasTheSeparatrixOnTheAxis) {
  const MapIndices indices(make(box(0, 0, 6, 3)));
  const std::vector<Polyline> frontier{{{1.0, 0.0}, {1.0, 3.0}}, {{5.0, 0.0}, {5.0, 3.0}}};
  const auto between = [](Vec2 q) { return q.x >= 1 && q.x <= 5; };
  const WorldSnapshot snapshot(indices, frontier, between, {{3.0, 1.5}});
  const WorldView view(snapshot, {{3.0, 1.5}});
  FieldOptions options;
  options.resolution = 0.25;
  options.critical_points = false;
  const FieldAnalysis f = analyse_field(StrategyType::kCentroidal, parameters(), view, options);
  ASSERT_FALSE(f.separatrix.empty());
  double y_lo = 1e9, y_hi = -1e9;
  for (const SeparatrixLine& line : f.separatrix) {
    EXPECT_EQ(line.robot, 0u);
    for (const Vec2& q : line.points) {
      EXPECT_NEAR(q.x, 3.0, 1e-9);
      y_lo = std::min(y_lo, q.y), y_hi = std::max(y_hi, q.y);
    }
  }
  EXPECT_EQ(f.separatrix.size(), 1u);  // one unbroken polyline
  EXPECT_LT(y_lo, 0.25);
  EXPECT_GT(y_hi, 2.75);
  // On either side the field points away from the axis, to the nearer frontier.
  for (const FieldPoint& p : f.points) {
    EXPECT_GT(p.field.x * (p.position.x - 3.0), 0.0);
  }
}

TEST(VectorField, RobotWithoutFrontierHasNoCriticalPointsAndBadOptionsAreRefused) {
  const MapIndices indices(make(box(0, 0, 10, 4)));
  // The frontier x = 1 lies in robot 0's cell only: robot 1 (at x = 8) is unemployed.
  const std::vector<Polyline> frontier{{{1.0, 0.0}, {1.0, 4.0}}};
  const auto right_of = [](Vec2 q) { return q.x >= 1; };
  const WorldSnapshot snapshot(indices, frontier, right_of, {{2.0, 2.0}, {8.0, 2.0}});
  const WorldView view(snapshot, {{2.0, 2.0}, {8.0, 2.0}});
  FieldOptions options;
  options.resolution = 0.5;
  options.robots = {1};
  const FieldAnalysis f = analyse_field(StrategyType::kCentroidal, parameters(), view, options);
  EXPECT_GT(f.points.size(), 20u);
  for (const FieldPoint& p : f.points) {
    EXPECT_EQ(p.robot, 1u);
    EXPECT_EQ(p.mode, RobotMode::kFallback);
  }
  EXPECT_TRUE(f.critical_points.empty());
  EXPECT_TRUE(f.separatrix.empty());
  options.robots = {2};
  EXPECT_THROW(analyse_field(StrategyType::kCentroidal, parameters(), view, options),
               std::invalid_argument);
  options.robots = {};
  options.resolution = 0.0;
  EXPECT_THROW(analyse_field(StrategyType::kCentroidal, parameters(), view, options),
               std::invalid_argument);
  options.resolution = 1e-6;  // 4e13 nodes
  EXPECT_THROW(analyse_field(StrategyType::kCentroidal, parameters(), view, options),
               std::invalid_argument);
}

// Assumption 4.2 in a convex room: the domain's only moving boundary is the r̄-circle, whose
// term the r̄² part of H* cancels, so (4.23) is the exact gradient of H* — with the Voronoi
// domain (4.1) and with V*ε (4.21) forced — to the difference error.
TEST(AssumptionFourTwo, ConvexRoomAgreesToTheDifferenceError) {
  const MapIndices indices(make(box(0, 0, 4, 3)));
  const std::vector<Polyline> frontier{{{3.0, 0.0}, {3.0, 3.0}}};
  const auto left_of = [](Vec2 q) { return q.x <= 3; };
  const WorldSnapshot snapshot(indices, frontier, left_of, {{1.5, 1.5}});
  const WorldView view(snapshot, {{1.5, 1.5}});
  for (const DomainModel model : {DomainModel::kAuto, DomainModel::kVisibility}) {
    StrategyParameters s = parameters();
    s.domain = model;
    FieldOptions options;
    options.resolution = 0.5;
    options.critical_points = false;
    options.separatrix = false;
    options.assumption = true;
    const FieldAnalysis f = analyse_field(StrategyType::kCentroidal, s, view, options);
    ASSERT_TRUE(f.assumption.has_value());
    const AssumptionStatistics& a = *f.assumption;
    EXPECT_GE(a.counted, 30u);
    EXPECT_LT(a.max_relative_error, 1e-4);
    EXPECT_LT(a.max_angle_deg, 1e-2);
    EXPECT_EQ(a.share_over_90_deg, 0.0);
    EXPECT_DOUBLE_EQ(f.assumption_step, 5e-4);
  }
}

// Beside a reflex vertex w the shadow edge behind w moves with p, and its boundary term
// ∮(‖q − p‖² − r̄²)φ v·n ds is what Assumption 4.2 drops: there the gradients differ.
TEST(AssumptionFourTwo, BesideAReflexVertexTheGradientsDiffer) {
  const MapIndices indices(make(box(0, 0, 3, 2.5), {box(1.5, 0.75, 2.25, 1.75)}));
  const std::vector<Polyline> frontier{{{2.75, 0.0}, {2.75, 2.5}}};
  const auto left_of = [](Vec2 q) { return q.x <= 2.75; };
  const WorldSnapshot snapshot(indices, frontier, left_of, {{0.75, 1.25}});
  const WorldView view(snapshot, {{0.75, 1.25}});
  FieldOptions options;
  options.resolution = 0.5;
  options.critical_points = false;
  options.separatrix = false;
  options.assumption = true;
  const FieldAnalysis f = analyse_field(StrategyType::kCentroidal, parameters(), view, options);
  const std::vector<Vec2> reflex{{1.5, 0.75}, {2.25, 0.75}, {2.25, 1.75}, {1.5, 1.75}};
  double far_worst = 0.0, near_worst = 0.0;
  for (const FieldPoint& p : f.points) {
    ASSERT_TRUE(p.assumption.has_value());
    if (!p.assumption->counted()) continue;
    double d = 1e9;
    for (const Vec2& w : reflex) d = std::min(d, distance(w, p.position));
    (d > 0.5 + 1e-2 ? far_worst : near_worst) =
        std::max(d > 0.5 + 1e-2 ? far_worst : near_worst, p.assumption->relative_error);
  }
  EXPECT_LT(far_worst, 1e-4);   // no reflex vertex within r̄: exact
  EXPECT_GT(near_worst, 1e-2);  // a shadow edge in the domain: Assumption 4.2 bites
  ASSERT_TRUE(f.assumption.has_value());
  EXPECT_GT(f.assumption->max_relative_error, 1e-2);
  EXPECT_GT(f.assumption->max_angle_deg, 0.5);
  // The one-state measurement for the Lyapunov analysis: the same numbers at a node.
  const FieldPoint& p = f.points.front();
  std::vector<Vec2> moved = view.positions();
  moved[0] = p.position;
  const WorldView at(snapshot, moved);
  const AssumptionSample s = measure_assumption_4_2(StrategyType::kCentroidal, parameters(), at, 0);
  EXPECT_EQ(s.relative_error, p.assumption->relative_error);
  EXPECT_EQ(s.angle_deg, p.assumption->angle_deg);
  EXPECT_THROW(AssumptionProbe(StrategyType::kOrientation, parameters()), std::invalid_argument);
}

}  // namespace
}  // namespace dcv
