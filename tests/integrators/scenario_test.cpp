// Whole-run scenarios of issue 4 ("Tests"): the two-robot deadlock of Fig. 4.13 and its
// resolution by Thm 4.7, complete exploration around an obstacle against the time-optimal
// bound, three robots in four rooms with each strategy in continuous time, static coverage
// converging to a centroidal Voronoi configuration (Lyapunov decrease of H, eq. 3.13), and
// determinism of a continuous run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"
#include "run_test_support.h"

namespace dcv {
namespace {

using test::base_config;
using test::expect_invariants;
using test::library_map;

/// Length of robot i's path through the trace samples: a lower bound of the path travelled.
double sampled_path_length(const Trace& trace, std::size_t i) {
  double length = 0.0;
  for (std::size_t k = 1; k < trace.samples.size(); ++k) {
    length += distance(trace.samples[k].robots[i].position,
                       trace.samples[k - 1].robots[i].position);
  }
  return length;
}

// Fig. 4.13: two robots, passage d_pass = 1.2 m, ε = 0. The single-robot bound (4.29) gives
// r̄_max = 0.6 m, the N-robot bound (4.30) r̄_max = 1.2/(2·2) = 0.3 m. With r̄ = 0.55 m the
// Voronoi boundary between the robots acts as a wall in the passage: deadlock (Fig. 4.13a).
// With r̄ = 0.25 m ≤ 0.3 m both pass and the map is explored (Fig. 4.13b).
TEST(Scenario, PassageTwoRobotsStallsAboveNRobotBoundAndCompletesBelow) {
  const MapIndices indices(library_map("passage_1.2"));
  ASSERT_EQ(indices.map().start.size(), 2u);
  RunConfig c = base_config("passage_1.2");
  c.time = TimeMode::kContinuous;
  c.t_max = 200;
  c.target_fraction = 0.999;
  c.sample_spacing = 2;

  c.integration_range = 0.55;
  c.separatrix.stall_escape = StallEscape::kNone;  // the thesis's loop: the deadlock stays
  // The deadlock is reproduced with CVODE's short restarted steps. With the Runge–Kutta
  // pair's longer steps the robots get through the passage (explored 0.999 by t = 200 s):
  // like the 1 mm chords (docs/time-integration.md, "Fig. 4.13a"), the deadlock is not robust.
  c.solver.integrator = IntegratorKind::kCvode;
  const ExplorationResult above = run_continuous(c, indices, indices.map().start);
  EXPECT_EQ(above.trace.status, RunStatus::kStalled) << above.trace.status_message;
  EXPECT_LT(above.explored.explored_fraction(), 0.999);
  expect_invariants(above.trace, indices, c.epsilon);

  c.integration_range = 0.25;
  const ExplorationResult below = run_continuous(c, indices, indices.map().start);
  EXPECT_EQ(below.trace.status, RunStatus::kExplored) << below.trace.status_message;
  EXPECT_GE(below.explored.explored_fraction(), 0.999);
  expect_invariants(below.trace, indices, c.epsilon);
}

// One robot, one square obstacle: complete exploration, never faster than the time-optimal
// bound |Q|/(N·2·r·v) = 56/(1·2·2·0.2) = 70 iterations (|Q| = 60 − 4 m²).
TEST(Scenario, SingleRobotExploresOneObstacleRoomDiscrete) {
  const MapIndices indices(library_map("one_obstacle_10x6"));
  RunConfig c = base_config("one_obstacle_10x6");
  c.time = TimeMode::kDiscrete;
  c.t_max = 1500;
  c.target_fraction = 0.999;
  c.sample_spacing = 10;
  const std::vector<Vec2> starts = start_positions(c, indices, "test");
  ASSERT_EQ(starts.size(), 1u);
  const ExplorationResult r = run_discrete(c, indices, starts);
  EXPECT_EQ(r.trace.status, RunStatus::kExplored) << r.trace.status_message;
  EXPECT_GE(r.explored.explored_fraction(), 0.999);
  const double area = free_area(indices.map());
  EXPECT_NEAR(area, 56.0, 1e-12);
  EXPECT_GE(r.trace.final_time, area / (1 * 2.0 * c.sensing_range * c.speed) - 1e-9);
  EXPECT_TRUE(r.trace.milestones[0]);
  expect_invariants(r.trace, indices, c.epsilon);
  EXPECT_TRUE(r.explored.is_valid()) << r.explored.validity_diagnostic();
}

class FourRoomsContinuousEachStrategy : public ::testing::TestWithParam<StrategyType> {};

// Three robots from the map's starts, 5 s of continuous time: no outcome yet (kTMax), the
// invariants, progress, a working solver, and the normalised law's speed v: each robot's
// path is at most v·t_max (plus separatrix jumps) and, moving all the time, well above 0.3 of it.
TEST_P(FourRoomsContinuousEachStrategy, ThreeRobotsShortHorizon) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig c = base_config("four_rooms_15x10");
  c.time = TimeMode::kContinuous;
  c.strategy = GetParam();
  c.t_max = 5;
  c.sample_spacing = 0.5;
  const std::vector<Vec2> starts = start_positions(c, indices, "test");
  ASSERT_EQ(starts.size(), 3u);
  const ExplorationResult r = run_continuous(c, indices, starts);
  EXPECT_EQ(r.trace.status, RunStatus::kTMax) << r.trace.status_message;
  EXPECT_DOUBLE_EQ(r.trace.final_time, 5.0);
  expect_invariants(r.trace, indices, c.epsilon);
  EXPECT_GT(r.trace.samples.back().explored_fraction,
            r.trace.samples.front().explored_fraction + 0.01);
  EXPECT_GT(r.trace.solver.steps, 0);
  EXPECT_GT(r.trace.solver.rhs_evaluations, 0);
  EXPECT_GT(r.trace.solver.mapping_updates, 3);
  ASSERT_EQ(r.final_positions.size(), 3u);
  // A separatrix perturbation (Cor. 4.2/4.4; the orientation run has one at t ≈ 0.11 s,
  // robot 1 starting at a critical heading) displaces a robot by at most its magnitude.
  const double jumps =
      static_cast<double>(r.trace.solver.separatrix_perturbations) * c.separatrix.perturbation;
  EXPECT_LE(r.trace.solver.separatrix_perturbations, 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const double path = sampled_path_length(r.trace, i);
    EXPECT_LE(path, c.speed * c.t_max + jumps + 1e-6) << "robot " << i;
    // Moving all the time, unless the robot has reached an equilibrium of its law: the
    // robot that starts on the map's symmetry axis x = 7.5 reaches its centroid on the axis
    // within 0.5 s and chatters there at speed v (a saddle of H_i, the §5.3 perturbation's
    // case), its gradient norm ‖m_φ − p_i‖ ~1e-3 m, above the event threshold.
    const double last_gradient = r.trace.samples.back().robots[i].gradient_norm;
    if (!(c.strategy == StrategyType::kCentroidal && last_gradient < 0.01)) {
      EXPECT_GT(path, 0.3 * c.speed * c.t_max) << "robot " << i;
    }
    EXPECT_LE(distance(r.final_positions[i], starts[i]), c.speed * c.t_max + jumps + 1e-6);
  }
  EXPECT_TRUE(r.explored.is_valid()) << r.explored.validity_diagnostic();
}

INSTANTIATE_TEST_SUITE_P(Strategies, FourRoomsContinuousEachStrategy,
                         ::testing::Values(StrategyType::kCentroidal, StrategyType::kOrientation,
                                           StrategyType::kMinDist),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// Static coverage H_cover (3.14) with the single integrator u = k(m_φ − p) (3.13), φ ≡ 1, in
// a convex room: the closed loop is the continuous-time Lloyd flow, H is a Lyapunov function
// (Ḣ = −2k Σ A_φ‖m_φ − p‖² ≤ 0) and the robots converge to a centroidal Voronoi
// configuration, p_i = m_φ(V_i). The sample's `target` is m_φ(V_i). The separatrix threshold
// is set far below the quadrature's accuracy so that no perturbation kicks a converged
// robot. Coverage has no exploration goal: the run ends at t_max or, once the robots rest,
// by the stall watch (frontier left, no motion). From these starts the flow reaches the
// 2 × 2 grid CVT: cells 7.5 × 5 m, generators (3.75 | 11.25, 2.5 | 7.5), and
// H = 4·A(a² + b²)/12 = 4·37.5·(7.5² + 5²)/12 = 1015.625 m⁴ (the four-strip CVT has 1425.6).
TEST(Scenario, CoverageCoverReachesCentroidalVoronoiConfiguration) {
  const MapIndices indices(library_map("convex_15x10"));
  RunConfig c = base_config("convex_15x10");
  c.time = TimeMode::kContinuous;
  c.strategy = StrategyType::kCoverageCover;
  c.dynamics = DynamicsKind::kSingleIntegrator;
  c.start = {{2.0, 2.0}, {4.0, 3.0}, {3.0, 6.0}, {6.0, 5.0}};
  c.t_max = 75;
  c.sample_spacing = 1;
  // Measured: max ‖p_i − m_φ‖ = 0.04 m at t = 40 s (speed saturated at u_max = 0.2 m/s until
  // t ≈ 30 s), 2e-3 m at 60 s. Coverage never stalls and is never perturbed: it runs to t_max.
  const ExplorationResult r = run_continuous(c, indices, start_positions(c, indices, "test"));
  EXPECT_EQ(r.trace.status, RunStatus::kTMax) << r.trace.status_message;
  EXPECT_EQ(r.trace.solver.separatrix_perturbations, 0);
  expect_invariants(r.trace, indices, c.epsilon);
  ASSERT_GE(r.trace.samples.size(), 3u);
  const TraceSample& last = r.trace.samples.back();
  ASSERT_EQ(last.robots.size(), 4u);
  constexpr double kCentroidTolerance = 1e-2;  // m
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(distance(last.robots[i].position, last.robots[i].target), kCentroidTolerance)
        << "robot " << i << " at t = " << last.t;
  }
  // Lyapunov decrease, up to the cubature's relative tolerance (1e-4 per integral).
  for (std::size_t k = 1; k < r.trace.samples.size(); ++k) {
    const double before = r.trace.samples[k - 1].H;
    EXPECT_LE(r.trace.samples[k].H, before + 1e-3 * std::abs(before))
        << "t = " << r.trace.samples[k].t;
  }
  EXPECT_NEAR(last.H, 1015.625, 1e-3 * 1015.625);
  const std::vector<Vec2> grid{{3.75, 2.5}, {11.25, 2.5}, {3.75, 7.5}, {11.25, 7.5}};
  ASSERT_EQ(r.final_positions.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(distance(r.final_positions[i], grid[i]), 2e-2) << "robot " << i;
  }
}

// The same continuous run twice: bit-identical samples, events and solver statistics.
TEST(Scenario, ContinuousRunIsDeterministic) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig c = base_config("four_rooms_15x10");
  c.time = TimeMode::kContinuous;
  c.t_max = 2;
  c.sample_spacing = 0.5;
  const std::vector<Vec2> starts = start_positions(c, indices, "test");
  const ExplorationResult a = run_continuous(c, indices, starts);
  const ExplorationResult b = run_continuous(c, indices, starts);
  EXPECT_EQ(a.trace.status, b.trace.status);
  EXPECT_EQ(a.trace.final_time, b.trace.final_time);
  ASSERT_EQ(a.trace.samples.size(), b.trace.samples.size());
  ASSERT_GT(a.trace.samples.size(), 1u);
  for (std::size_t k = 0; k < a.trace.samples.size(); ++k) {
    const TraceSample& sa = a.trace.samples[k];
    const TraceSample& sb = b.trace.samples[k];
    EXPECT_EQ(sa.t, sb.t);
    EXPECT_EQ(sa.explored_fraction, sb.explored_fraction);
    EXPECT_EQ(sa.H, sb.H);
    ASSERT_EQ(sa.robots.size(), sb.robots.size());
    for (std::size_t i = 0; i < sa.robots.size(); ++i) {
      EXPECT_EQ(sa.robots[i].position.x, sb.robots[i].position.x) << "k = " << k;
      EXPECT_EQ(sa.robots[i].position.y, sb.robots[i].position.y) << "k = " << k;
      EXPECT_EQ(sa.robots[i].target.x, sb.robots[i].target.x) << "k = " << k;
      EXPECT_EQ(sa.robots[i].target.y, sb.robots[i].target.y) << "k = " << k;
    }
  }
  ASSERT_EQ(a.trace.events.size(), b.trace.events.size());
  for (std::size_t k = 0; k < a.trace.events.size(); ++k) {
    EXPECT_EQ(a.trace.events[k].t, b.trace.events[k].t);
    EXPECT_EQ(a.trace.events[k].kind, b.trace.events[k].kind);
    EXPECT_EQ(a.trace.events[k].robot, b.trace.events[k].robot);
  }
  const SolverSummary& x = a.trace.solver;
  const SolverSummary& y = b.trace.solver;
  EXPECT_GT(x.steps, 0);
  EXPECT_EQ(x.steps, y.steps);
  EXPECT_EQ(x.rhs_evaluations, y.rhs_evaluations);
  EXPECT_EQ(x.event_evaluations, y.event_evaluations);
  EXPECT_EQ(x.reinitialisations, y.reinitialisations);
  EXPECT_EQ(x.mapping_updates, y.mapping_updates);
  EXPECT_EQ(x.separatrix_perturbations, y.separatrix_perturbations);
  EXPECT_EQ(x.fallback_switches, y.fallback_switches);
  EXPECT_EQ(x.euler_steps, y.euler_steps);
  EXPECT_EQ(x.euler_evaluations, y.euler_evaluations);
  ASSERT_EQ(a.final_positions.size(), b.final_positions.size());
  for (std::size_t i = 0; i < a.final_positions.size(); ++i) {
    EXPECT_EQ(a.final_positions[i].x, b.final_positions[i].x);
    EXPECT_EQ(a.final_positions[i].y, b.final_positions[i].y);
  }
  EXPECT_EQ(a.explored.explored_area(), b.explored.explored_area());
}

}  // namespace
}  // namespace dcv
