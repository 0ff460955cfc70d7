// Continuous against discrete time (time_mode_comparison.h): the discretisation's scaling,
// paths and their distance on hand-made logs, and on a coverage problem (fixed density φ ≡ 1)
// the known answers — explicit Euler on the Lloyd flow descends H for τ·k < 2 and reaches the
// same centroidal Voronoi configuration as the flow; above τ·k = 2 it overshoots and H rises.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dcv/analysis/time_mode_comparison.h"
#include "dcv/integrators/start_positions.h"
#include "dcv/maps/input_error.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

using test::library_map;

TEST(TimeModeComparison, DiscreteConfigScalesVelocitiesAndTimesByTau) {
  RunConfig c;  // v = 0.2 m/s, t_max = 2000 s, samples every 1 s
  c.map = "four_rooms_15x10";
  RunConfig d = discrete_config(c, 0.05);  // τ = 0.25 s
  EXPECT_EQ(d.time, TimeMode::kDiscrete);
  EXPECT_DOUBLE_EQ(d.speed, 0.05);
  EXPECT_DOUBLE_EQ(d.t_max, 8000);
  EXPECT_DOUBLE_EQ(d.sample_spacing, 4);
  EXPECT_TRUE(d.record_mapping_log);
  d = discrete_config(c, 0.2);  // the thesis's case: τ = 1 s, the config unchanged in time
  EXPECT_DOUBLE_EQ(d.speed, 0.2);
  EXPECT_DOUBLE_EQ(d.t_max, 2000);
  d = discrete_config(c, 0.4);  // τ = 2 s: a sample every iteration, never two per iteration
  EXPECT_DOUBLE_EQ(d.t_max, 1000);
  EXPECT_DOUBLE_EQ(d.sample_spacing, 1);
  c.t_max = 100;
  EXPECT_DOUBLE_EQ(discrete_config(c, 0.3).t_max, 67);  // ⌈100 / 1.5⌉: covers t_max

  // Single integrator u = k(m − p), |u| ≤ u_max: τ = step / u_max, gain and u_max times τ.
  c.dynamics = DynamicsKind::kSingleIntegrator;
  c.max_speed = 0.4;
  c.gain = 2.0;
  EXPECT_DOUBLE_EQ(speed_bound(c), 0.4);
  d = discrete_config(c, 0.1);  // τ = 0.25 s
  EXPECT_DOUBLE_EQ(d.gain, 0.5);
  EXPECT_DOUBLE_EQ(d.max_speed, 0.1);
}

TEST(TimeModeComparison, ImpossibleStepsAndDynamicsAreInputErrors) {
  RunConfig c;
  c.map = "m";
  EXPECT_THROW(discrete_config(c, 0.0), InputError);
  EXPECT_THROW(discrete_config(c, -0.1), InputError);
  EXPECT_THROW(discrete_config(c, std::nan("")), InputError);
  c.t_max = 1e7;
  EXPECT_THROW(discrete_config(c, 0.1), InputError);  // 2·10⁷ iterations
  c.t_max = 10;
  c.dynamics = DynamicsKind::kUnicycle;
  try {
    discrete_config(c, 0.1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "dynamics");
  }
}

MappingLogEntry entry(double t, std::vector<Vec2> positions) {
  MappingLogEntry e;
  e.t = t;
  e.positions = std::move(positions);
  e.headings.assign(e.positions.size(), 0.0);
  return e;
}

// One robot: (0,0) → (1,0) → (2,0), perturbed to (2,1) before the rebuild at t = 2, then
// (3,1) at the end: length 4, the jump counted.
TEST(TimeModeComparison, PathsFollowTheLogWithJumpsAndTheFinalPosition) {
  std::vector<MappingLogEntry> log{entry(0, {{0, 0}}), entry(1, {{1, 0}}), entry(2, {{2, 1}})};
  log[2].jumps.push_back({0, {2, 0}, {2, 1}});
  const std::vector<RobotPath> paths = robot_paths(log, 3, {{3, 1}}, 0.5);  // τ = 0.5 s
  ASSERT_EQ(paths.size(), 1u);
  ASSERT_EQ(paths[0].size(), 6u);  // 0, 1, jump from, jump to, entry 2, final
  EXPECT_DOUBLE_EQ(paths[0].back().t, 1.5);
  EXPECT_DOUBLE_EQ(path_length(paths[0]), 4.0);
  const auto at = [&](double t) { return position_at(paths[0], t); };
  EXPECT_DOUBLE_EQ(at(0.25).x, 0.5);   // between the entries
  EXPECT_DOUBLE_EQ(at(0.75).x, 1.5);
  EXPECT_DOUBLE_EQ(at(0.75).y, 0.0);   // before the jump: on the flow
  EXPECT_DOUBLE_EQ(at(1.0).y, 1.0);    // at the jump: where it landed
  EXPECT_DOUBLE_EQ(at(1.25).x, 2.5);
  EXPECT_DOUBLE_EQ(at(-1).x, 0.0);     // before the start, after the end
  EXPECT_DOUBLE_EQ(at(9).x, 3.0);
  // A final position equal to the last entry adds no point.
  EXPECT_EQ(robot_paths(log, 2, {{2, 1}}).at(0).size(), 5u);
}

// Two straight paths whose distance is t/8: with r̄ = 0.5 they part at the first compared
// time with d > 0.5, t = 5 (d(4) = 0.5 is not beyond it), the largest distance before is 0.5.
TEST(TimeModeComparison, TrajectoriesPartAtTheFirstDistanceBeyondTheThreshold) {
  const std::vector<RobotPath> a{{{0, {0, 0}}, {8, {8, 0}}}, {{0, {5, 5}}, {8, {5, 5}}}};
  const std::vector<RobotPath> b{{{0, {0, 0}}, {8, {8, 1}}}, {{0, {5, 5}}, {8, {5, 5}}}};
  TrajectoryDistance d = trajectory_distance(a, b, 1.0, 10.0, 0.5);
  ASSERT_TRUE(d.parting_time);
  EXPECT_DOUBLE_EQ(*d.parting_time, 5.0);
  EXPECT_DOUBLE_EQ(d.max_distance_before_parting, 0.5);
  EXPECT_DOUBLE_EQ(d.max_distance_time, 4.0);
  EXPECT_EQ(d.compared_times, 6u);  // t = 0 … 5
  d = trajectory_distance(a, b, 1.0, 3.5, 0.5);  // compared up to 3.5 only: never part
  EXPECT_FALSE(d.parting_time);
  EXPECT_DOUBLE_EQ(d.max_distance_before_parting, 0.375);
  EXPECT_EQ(d.compared_times, 4u);
}

/// Static coverage H_cover (3.14), φ ≡ 1, single integrator u = k(m_φ − p) in the convex
/// room: the continuous loop is the Lloyd flow and reaches the 2 × 2 grid CVT (generators
/// (3.75 | 11.25, 2.5 | 7.5), H = 1015.625 m⁴; Scenario.CoverageCoverReachesCentroidal…).
RunConfig coverage_config() {
  RunConfig c;
  c.map = "convex_15x10";
  c.sagitta = 0.05;
  c.strategy = StrategyType::kCoverageCover;
  c.dynamics = DynamicsKind::kSingleIntegrator;  // k = 1 /s, u_max = 0.2 m/s
  c.start = {{2.0, 2.0}, {4.0, 3.0}, {3.0, 6.0}, {6.0, 5.0}};
  c.t_max = 75;
  c.sample_spacing = 1;
  return c;
}

// Explicit Euler on H_i = A_i‖p_i − m_i‖² + const (fixed cells) contracts p − m by 1 − τk:
// H descends for τk < 2 and the iteration converges to the flow's CVT; at τk = 2.5 it
// overshoots (|1 − τk| > 1) until the saturation u_max·τ caps the step: H rises.
TEST(TimeModeComparison, CoverageDiscreteDescendsHForSmallTauAndReachesTheSameCVT) {
  const MapIndices indices(library_map("convex_15x10"));
  const RunConfig c = coverage_config();
  const TimeModeComparison r =
      compare_time_modes(c, indices, start_positions(c, indices, "test"), {0.05, 0.5});
  EXPECT_DOUBLE_EQ(r.speed, 0.2);
  ASSERT_EQ(r.discrete.size(), 2u);
  const ModeRun& cont = r.continuous;
  const DiscreteComparison& small = r.discrete[0];  // τ = 0.25 s, τk = 0.25
  const DiscreteComparison& large = r.discrete[1];  // τ = 2.5 s, τk = 2.5
  EXPECT_DOUBLE_EQ(small.tau, 0.25);
  EXPECT_EQ(small.run.steps, 300);  // 75 s / 0.25 s
  EXPECT_EQ(cont.status, RunStatus::kTMax);  // coverage has no exploration goal
  EXPECT_DOUBLE_EQ(small.run.final_time, 75.0);

  // Lyapunov: H never rises in the flow nor in the small-step iteration.
  ASSERT_GT(cont.lyapunov.intervals, 100u);
  EXPECT_EQ(cont.lyapunov.flow_violations, 0u);
  EXPECT_EQ(small.run.lyapunov.intervals, 300u);
  EXPECT_EQ(small.run.lyapunov.flow_violations, 0u)
      << "largest rise " << small.run.lyapunov.largest_flow_increase;
  ASSERT_TRUE(small.run.lyapunov.rise_share);
  EXPECT_EQ(*small.run.lyapunov.rise_share, 0.0);
  for (std::size_t k = 1; k < small.run.samples.size(); ++k) {
    EXPECT_LE(small.run.samples[k].H, small.run.samples[k - 1].H * (1 + 1e-6))
        << "t = " << small.run.samples[k].t;
  }
  ASSERT_TRUE(large.run.lyapunov.rise_share);
  EXPECT_GT(*large.run.lyapunov.rise_share, 0.1);

  // The same CVT: the grid, H = 1015.625, the two loops within 1 cm of each other.
  const std::vector<Vec2> grid{{3.75, 2.5}, {11.25, 2.5}, {3.75, 7.5}, {11.25, 7.5}};
  ASSERT_EQ(small.run.final_positions.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(distance(cont.final_positions[i], grid[i]), 2e-2) << "robot " << i;
    EXPECT_LT(distance(small.run.final_positions[i], grid[i]), 2e-2) << "robot " << i;
    EXPECT_LT(distance(small.run.final_positions[i], cont.final_positions[i]), 1e-2)
        << "robot " << i;
  }
  EXPECT_NEAR(small.run.samples.back().H, 1015.625, 1e-3 * 1015.625);
  EXPECT_NEAR(cont.samples.back().H, 1015.625, 1e-3 * 1015.625);
  // They never part; the small step stays within a few centimetres of the flow.
  EXPECT_FALSE(small.trajectory.parting_time);
  EXPECT_LT(small.trajectory.max_distance_before_parting, 0.05);
  EXPECT_DOUBLE_EQ(small.trajectory.compared_until, 75.0);
  EXPECT_EQ(small.trajectory.compared_times, 301u);
  // Path lengths: the saturated approach (≤ u_max·t) and positive.
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GT(small.run.path_lengths[i], 0.5);
    EXPECT_LE(small.run.path_lengths[i], 0.2 * 75 + 1e-9);
  }
}

// An exploration: milestones in seconds for both loops (discrete: iterations × τ), and the
// same inputs give the same numbers.
TEST(TimeModeComparison, ExplorationMilestonesAreSecondsAndReproducible) {
  const MapIndices indices(library_map("passage_1.2"));
  RunConfig c;
  c.map = "passage_1.2";
  c.sagitta = 0.05;
  c.integration_range = 0.25;
  c.target_fraction = 0.999;
  c.t_max = 120;
  c.sample_spacing = 2;
  const std::vector<Vec2> starts = start_positions(c, indices, "test");  // the map's two
  const TimeModeComparison a = compare_time_modes(c, indices, starts, {0.4});
  EXPECT_EQ(a.continuous.status, RunStatus::kExplored);
  ASSERT_EQ(a.discrete.size(), 1u);
  const ModeRun& d = a.discrete[0].run;
  EXPECT_EQ(d.status, RunStatus::kExplored);
  EXPECT_DOUBLE_EQ(a.discrete[0].tau, 2.0);
  ASSERT_TRUE(d.milestones[3]);
  EXPECT_DOUBLE_EQ(*d.milestones[3], d.final_time);
  EXPECT_DOUBLE_EQ(d.final_time, 2.0 * static_cast<double>(d.steps));  // iterations × τ
  EXPECT_DOUBLE_EQ(std::fmod(*d.milestones[0], 2.0), 0.0);
  ASSERT_TRUE(a.continuous.milestones[3]);
  EXPECT_DOUBLE_EQ(*a.continuous.milestones[3], a.continuous.final_time);
  // Each robot moves at most v per second (normalised law), jumps of 5 cm aside.
  EXPECT_LE(a.continuous.path_length, 2 * 0.2 * a.continuous.final_time + 1.0);
  EXPECT_GT(a.continuous.path_length, 0.2 * a.continuous.final_time);

  const TimeModeComparison b = compare_time_modes(c, indices, starts, {0.4});
  EXPECT_EQ(b.continuous.final_time, a.continuous.final_time);
  EXPECT_EQ(b.continuous.path_length, a.continuous.path_length);
  EXPECT_EQ(b.discrete[0].run.path_length, d.path_length);
  EXPECT_EQ(b.discrete[0].run.lyapunov.flow_violations, d.lyapunov.flow_violations);
  EXPECT_EQ(b.discrete[0].trajectory.max_distance_before_parting,
            a.discrete[0].trajectory.max_distance_before_parting);
  EXPECT_EQ(b.discrete[0].trajectory.parting_time, a.discrete[0].trajectory.parting_time);
}

}  // namespace
}  // namespace dcv
