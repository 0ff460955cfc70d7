// The closed loop on real maps and on the runs that once failed (issue "The closed loop on
// real maps"): the TurtleBot3 occupancy grid, the three seeded library runs that ended
// solver_failure through Boost.Geometry's overlays, and the four-room orientation run that
// stalled on the tip of a wall stub.
#include <gtest/gtest.h>

#include <string>

#include "dcv/maps/grid_import.h"
#include "run_test_support.h"

namespace dcv::test {
namespace {

/// The sweep configuration: 3 random robots, r = 2, r̄ = 0.5, σ = 2, v = 0.2,
/// discrete time, t_max = 1000 (the CLI's defaults otherwise).
RunConfig sweep_config(const std::string& map, StrategyType strategy, std::uint64_t seed) {
  RunConfig c;
  c.map = map;
  c.strategy = strategy;
  c.robots = 3;
  c.seed = seed;
  c.time = TimeMode::kDiscrete;
  c.t_max = 1000;
  c.sample_spacing = 10;
  return c;
}

ExplorationResult run(const RunConfig& c, const MapIndices& indices) {
  return run_exploration(c, indices, start_positions(c, indices, "test"));
}

void expect_explored(const ExplorationResult& r, const MapIndices& indices, double epsilon) {
  EXPECT_EQ(r.trace.status, RunStatus::kExplored) << r.trace.status_message;
  EXPECT_TRUE(r.explored.is_valid()) << r.explored.validity_diagnostic();
  expect_invariants(r.trace, indices, epsilon);
}

struct LibraryCase {
  std::string map;
  StrategyType strategy;
  std::uint64_t seed;
};

class FormerSolverFailures : public ::testing::TestWithParam<LibraryCase> {};

// Each ended solver_failure ("explored-area intersection failed its consistency check") with
// the double-precision overlays: convex mindist seeds 5 and 9 (t = 73, 25), four rooms
// centroidal seed 18 (t = 44).
TEST_P(FormerSolverFailures, Explore) {
  const LibraryCase& k = GetParam();
  const MapIndices indices(library_map(k.map));
  const RunConfig c = sweep_config(k.map, k.strategy, k.seed);
  expect_explored(run(c, indices), indices, c.epsilon);
}

INSTANTIATE_TEST_SUITE_P(
    Library, FormerSolverFailures,
    ::testing::Values(LibraryCase{"convex_15x10", StrategyType::kMinDist, 5},
                      LibraryCase{"convex_15x10", StrategyType::kMinDist, 9},
                      LibraryCase{"four_rooms_15x10", StrategyType::kCentroidal, 18}),
    [](const auto& info) {
      return info.param.map + "_" + std::string(to_string(info.param.strategy)) + "_seed" +
             std::to_string(info.param.seed);
    });

// Robot 0 sat on the tip of the bottom wall stub at (7.6, 1.0) with its target equal to its
// position (t = 239, 0.998 explored). Four rooms satisfies every condition of the theorems
// here, so the run must explore; the perturbation before a stall moves the robot off the tip.
TEST(RealMaps, FourRoomsOrientationSeed2ContinuousExplores) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig c = sweep_config("four_rooms_15x10", StrategyType::kOrientation, 2);
  c.time = TimeMode::kContinuous;
  c.theta = 0.5;
  c.t_max = 2000;
  expect_explored(run(c, indices), indices, c.epsilon);
}

/// The TurtleBot3 world as map_server gives it (tests/data/ros), imported as a user would.
const PolygonMap& tb3_sandbox() {
  static const PolygonMap map =
      import_ros_map(std::string(DCV_SOURCE_DIR) + "/tests/data/ros/tb3_sandbox.yaml");
  return map;
}

class TurtleBotDiscrete : public ::testing::TestWithParam<StrategyType> {};

// The real-map configuration: 3 robots, r = 2, r̄ = 0.3, ε = 0.1, σ = 2, v = 0.2. Before:
// every strategy ended solver_failure or stalled (robots pressed against the pillars).
TEST_P(TurtleBotDiscrete, ExploresWithoutFailure) {
  const MapIndices indices(tb3_sandbox());
  RunConfig c = sweep_config("tb3_sandbox", GetParam(), 1);
  c.integration_range = 0.3;
  c.epsilon = 0.1;
  const ExplorationResult r = run(c, indices);
  EXPECT_TRUE(r.explored.is_valid()) << r.explored.validity_diagnostic();
  expect_invariants(r.trace, indices, c.epsilon);
  if (GetParam() == StrategyType::kCentroidal) {
    // A finding, not a defect: condition (4.30) fails on this map (r̄_max < 0: the grid's
    // 0.1 m gaps are narrower than 2ε) and the normalised discrete law settles into a
    // 2-cycle at a local equilibrium of H with frontier left (a crevice near a wall, the
    // r̄-disk truncated by the wall; see the test with r̄ ≤ ε below). It must not fail, and
    // it explores most of the map first.
    EXPECT_NE(r.trace.status, RunStatus::kSolverFailure) << r.trace.status_message;
    EXPECT_GE(r.explored.explored_fraction(), 0.85);
  } else {
    EXPECT_EQ(r.trace.status, RunStatus::kExplored) << r.trace.status_message;
  }
}

// Continuous time, orientation: the heading slow-down parked all three robots on ∂Q_ε
// (stalled at 0.983, t = 51.6, the free range ahead < 1e-4 m). Sliding along the nearest
// wall (wall_sliding_velocity) explores the map (t100 = 36.4 s).
TEST(RealMaps, TurtleBotOrientationContinuousSlidesAlongWallsAndExplores) {
  const MapIndices indices(tb3_sandbox());
  RunConfig c = sweep_config("tb3_sandbox", StrategyType::kOrientation, 1);
  c.time = TimeMode::kContinuous;
  c.integration_range = 0.3;
  c.epsilon = 0.1;
  c.t_max = 200;
  expect_explored(run(c, indices), indices, c.epsilon);
}

// Centroidal, r̄ = 0.3 > ε stalls at a local equilibrium of H: the r̄-disk truncated by a wall
// pushes the centroid back from frontier in a crevice narrower than 2ε. With r̄ ≤ ε the
// disk around a robot in Q_ε never meets a wall, and the run explores (discrete: t100 = 74).
TEST(RealMaps, TurtleBotCentroidalWithIntegrationRangeWithinEpsilonExplores) {
  const MapIndices indices(tb3_sandbox());
  RunConfig c = sweep_config("tb3_sandbox", StrategyType::kCentroidal, 1);
  c.integration_range = 0.1;
  c.epsilon = 0.1;
  expect_explored(run(c, indices), indices, c.epsilon);
}

/// A 5.5 m × 10 m window of the ROS depot map (tests/data/ros/README.md), as imported, or
/// with import-grid --min-width.
PolygonMap depot_crop(double min_width) {
  GridImportOptions options;
  options.min_width = min_width;
  return import_ros_map(std::string(DCV_SOURCE_DIR) + "/tests/data/ros/depot_crop.yaml",
                        options);
}

// MinDist with ε = 0.1 stops for good in front of frontier that no point of Q_ε sees: in
// crevices of the jagged obstacles, and in pockets behind necks narrower than 2ε (the depot
// stalled at 0.108 explored, 0.776 after a plain opening). Imported with --min-width 0.25
// (a cell more than 2ε), every point of the map lies in a free 0.25 m square whose centre is
// in one connected part of Q_ε (docs/map-format.md), and MinDist and orientation explore.
// (The window was cut with: rows 20–219, columns 250–359 of depot.pgm, border occupied.)
TEST(RealMaps, DepotWindowExploresWithEpsilonOnceImportedWithMinWidth) {
  RunConfig c = sweep_config("depot_crop", StrategyType::kMinDist, 1);
  c.integration_range = 0.1;
  c.epsilon = 0.1;
  {
    const MapIndices as_imported(depot_crop(0.0));
    RunConfig without_escape = c;
    without_escape.separatrix.stall_escape = StallEscape::kNone;
    const ExplorationResult r = run(without_escape, as_imported);
    EXPECT_EQ(r.trace.status, RunStatus::kStalled) << r.trace.status_message;
    EXPECT_LT(r.explored.explored_fraction(), 0.9);
  }
  const MapIndices opened(depot_crop(0.25));
  for (const StrategyType s : {StrategyType::kMinDist, StrategyType::kOrientation}) {
    SCOPED_TRACE(std::string(to_string(s)));
    c.strategy = s;
    expect_explored(run(c, opened), opened, c.epsilon);
  }
}

INSTANTIATE_TEST_SUITE_P(Strategies, TurtleBotDiscrete,
                         ::testing::Values(StrategyType::kCentroidal, StrategyType::kMinDist,
                                           StrategyType::kOrientation),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace dcv::test
