// The closed loop in time: known outcomes (a single robot explores a convex room), the
// invariants of every run (robots in Q_ε, S monotone), the deadlock of Fig. 4.12, random
// starts and determinism.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "run_test_support.h"

namespace dcv {
namespace {

using test::base_config;
using test::expect_invariants;
using test::library_map;

TEST(Exploration, SingleRobotExploresConvexRoomDiscrete) {
  const MapIndices indices(library_map("convex_15x10"));
  RunConfig c = base_config("convex_15x10");
  c.time = TimeMode::kDiscrete;
  c.start = {{2.0, 2.0}};
  c.t_max = 1500;
  c.target_fraction = 0.999;
  c.sample_spacing = 10;
  const ExplorationResult r = run_discrete(c, indices, start_positions(c, indices, "test"));
  EXPECT_EQ(r.trace.status, RunStatus::kExplored) << r.trace.status_message;
  EXPECT_GE(r.explored.explored_fraction(), 0.999);
  // Time-optimal bound |Q|/(N·2·r·v) = 150/(2·2·0.2) = 187.5 iterations is a lower bound.
  EXPECT_GE(r.trace.final_time, 150.0 / (2 * 2.0 * 0.2) - 1e-9);
  ASSERT_TRUE(r.trace.milestones[0]);
  expect_invariants(r.trace, indices, c.epsilon);
  EXPECT_EQ(r.trace.solver.steps, static_cast<long>(r.trace.final_time));
}

TEST(Exploration, ContinuousCentroidalShortHorizon) {
  const MapIndices indices(library_map("convex_15x10"));
  RunConfig c = base_config("convex_15x10");
  c.start = {{2.0, 2.0}, {13.0, 2.0}};
  c.epsilon = 0.1;
  c.t_max = 2;
  const ExplorationResult r = run_continuous(c, indices, c.start);
  EXPECT_EQ(r.trace.status, RunStatus::kTMax) << r.trace.status_message;
  EXPECT_DOUBLE_EQ(r.trace.final_time, 2.0);
  EXPECT_GT(r.trace.solver.steps, 0);
  EXPECT_GT(r.trace.solver.rhs_evaluations, 0);
  EXPECT_GT(r.trace.solver.reinitialisations, 0);
  EXPECT_GT(r.trace.solver.mapping_updates, 4);
  EXPECT_EQ(r.trace.samples.size(), 3u);  // t = 0, 1, 2
  expect_invariants(r.trace, indices, c.epsilon);
  // Normalised law: each robot moves at speed v, so it travels at most v·t, plus the seeded
  // perturbations (both start at the centre of their first sensed disk, a maximum of H_i:
  // Cor. 4.2, perturbed at t = 0).
  EXPECT_EQ(r.trace.events.front().kind, "separatrix");
  const double jumps = c.separatrix.perturbation * static_cast<double>(r.trace.solver.separatrix_perturbations);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LE(distance(r.final_positions[i], c.start[i]), c.speed * c.t_max + jumps + 1e-6);
    EXPECT_GT(distance(r.final_positions[i], c.start[i]), 0.5 * c.speed * c.t_max);
  }
  EXPECT_GT(r.trace.samples.back().explored_fraction, r.trace.samples.front().explored_fraction);
}

class FourRoomsEachStrategy : public ::testing::TestWithParam<StrategyType> {};

TEST_P(FourRoomsEachStrategy, ThreeRobotsDiscreteProgressAndInvariants) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig c = base_config("four_rooms_15x10");
  c.time = TimeMode::kDiscrete;
  c.strategy = GetParam();
  c.t_max = 20;
  c.sample_spacing = 5;
  const std::vector<Vec2> starts = start_positions(c, indices, "test");
  ASSERT_EQ(starts.size(), 3u);
  const ExplorationResult r = run_discrete(c, indices, starts);
  EXPECT_EQ(r.trace.status, RunStatus::kTMax) << r.trace.status_message;
  expect_invariants(r.trace, indices, c.epsilon);
  EXPECT_GT(r.trace.samples.back().explored_fraction,
            r.trace.samples.front().explored_fraction + 0.02);
  EXPECT_TRUE(r.explored.is_valid()) << r.explored.validity_diagnostic();
}

INSTANTIATE_TEST_SUITE_P(Strategies, FourRoomsEachStrategy,
                         ::testing::Values(StrategyType::kCentroidal, StrategyType::kOrientation,
                                           StrategyType::kMinDist),
                         [](const auto& info) { return std::string(to_string(info.param)); });

/// The narrow passage of Fig. 4.12 in discrete time, r̄ = 0.5 m > r̄_max = 0.3 m.
RunConfig narrow_passage_config() {
  RunConfig c = base_config("narrow_passage_0.6");
  c.time = TimeMode::kDiscrete;
  c.t_max = 600;
  c.target_fraction = 0.999;
  c.sample_spacing = 20;
  c.integration_range = 0.5;
  return c;
}

// Fig. 4.12: r̄ above r̄_max = d_pass/2 = 0.3 m deadlocks in front of the passage, below it
// the robot passes and explores the second room.
TEST(Exploration, NarrowPassageStallsAboveRbarMaxAndCompletesBelow) {
  const MapIndices indices(library_map("narrow_passage_0.6"));
  RunConfig c = narrow_passage_config();
  c.separatrix.stall_escape = StallEscape::kNone;  // the thesis's loop: the deadlock stays
  const ExplorationResult above = run_discrete(c, indices, indices.map().start);
  EXPECT_EQ(above.trace.status, RunStatus::kStalled) << above.trace.status_message;
  EXPECT_LT(above.explored.explored_fraction(), 0.999);
  EXPECT_EQ(above.trace.solver.stall_escapes, 0);
  c.integration_range = 0.25;
  const ExplorationResult below = run_discrete(c, indices, indices.map().start);
  EXPECT_EQ(below.trace.status, RunStatus::kExplored) << below.trace.status_message;
  expect_invariants(below.trace, indices, 0.0);
}

// The same deadlock with the stall escape (the default, docs/time-integration.md): after the
// rounds of stall perturbations the robot follows MinDist to the frontier behind the passage,
// senses new area, returns to centroidal DisCoverage, and the map is explored. The trace says
// when the law was left and when it was resumed.
TEST(Exploration, StallEscapeTakesTheNarrowPassageDeadlockThrough) {
  const MapIndices indices(library_map("narrow_passage_0.6"));
  RunConfig c = narrow_passage_config();
  ASSERT_EQ(c.separatrix.stall_escape, StallEscape::kNearestFrontier);
  const ExplorationResult r = run_discrete(c, indices, indices.map().start);
  EXPECT_EQ(r.trace.status, RunStatus::kExplored) << r.trace.status_message;
  EXPECT_GE(r.trace.solver.stall_escapes, 1);
  const auto kind_count = [&](const std::string& kind) {
    return std::count_if(r.trace.events.begin(), r.trace.events.end(),
                         [&](const TraceEvent& e) { return e.kind == kind; });
  };
  EXPECT_EQ(kind_count("stall_escape"), r.trace.solver.stall_escapes);  // one robot
  EXPECT_EQ(kind_count("stall_escape_end"), r.trace.solver.stall_escapes);
  // Perturbation rounds come first (§5.3): the escape is the last resort.
  const auto first = [&](const std::string& kind) {
    return std::find_if(r.trace.events.begin(), r.trace.events.end(),
                        [&](const TraceEvent& e) { return e.kind == kind; });
  };
  ASSERT_NE(first("stall_perturbation"), r.trace.events.end());
  EXPECT_LT(first("stall_perturbation"), first("stall_escape"));
  expect_invariants(r.trace, indices, 0.0);
}

TEST(Exploration, RandomStartsAreSeededAndInQEpsilon) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  const auto a = random_starts(indices, 5, 0.3, 7);
  const auto b = random_starts(indices, 5, 0.3, 7);
  const auto d = random_starts(indices, 5, 0.3, 8);
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_TRUE(in_q_epsilon(indices, a[i], 0.3));
  }
  EXPECT_NE(a[0].x, d[0].x);
}

TEST(Exploration, StartOutsideQEpsilonIsNamed) {
  const MapIndices indices(library_map("convex_15x10"));
  RunConfig c = base_config("convex_15x10");
  c.epsilon = 0.5;
  c.start = {{2.0, 2.0}, {0.2, 5.0}};
  try {
    start_positions(c, indices, "run.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("start[1]"), std::string::npos) << e.what();
  }
}

TEST(Exploration, ImpossibleDynamicsParameterIsNamed) {
  RunConfig c = base_config("m.json");
  c.dynamics = DynamicsKind::kUnicycle;
  c.unicycle.max_turn_rate = -1.0;
  try {
    validate(c, "run.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unicycle.max_turn_rate"), std::string::npos)
        << e.what();
  }
}

/// The separatrix events of a one-iteration discrete run from `start` in the rectangle
/// [0, w] × [0, h], with `perturb`.
std::vector<TraceEvent> separatrix_events(double w, double h, Vec2 start, double sensing,
                                          double rbar, SeparatrixPerturb perturb) {
  PolygonMap map;
  map.boundary = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  const MapIndices indices(map);
  RunConfig c = base_config("rectangle");
  c.sagitta = 1e-3;
  c.time = TimeMode::kDiscrete;
  c.start = {start};
  c.sensing_range = sensing;
  c.integration_range = rbar;
  c.t_max = 1;
  c.separatrix.perturb = perturb;
  const ExplorationResult r = run_discrete(c, indices, c.start);
  std::vector<TraceEvent> events;
  for (const TraceEvent& e : r.trace.events) {
    if (e.kind == "separatrix") events.push_back(e);
  }
  return events;
}

// Fig. 4.6a, a maximum of H_i (4.12): one robot right after its first sensing (r = 1 m) in an
// open room. Perturbed always and by class; the event names the class and the eigenvalues.
TEST(Exploration, ByClassPerturbsAMaximumOfTheObjective) {
  for (const SeparatrixPerturb mode : {SeparatrixPerturb::kAlways, SeparatrixPerturb::kByClass}) {
    const std::vector<TraceEvent> e = separatrix_events(10, 6, {5, 3}, 1.0, 0.5, mode);
    ASSERT_EQ(e.size(), 1u) << to_string(mode);
    EXPECT_EQ(e[0].t, 0.0);
    EXPECT_EQ(e[0].detail.rfind("perturbed by 0.050000 m; maximum, Hessian eigenvalues -0.0387", 0), 0u)
        << e[0].detail;
  }
}

// A minimum: a room of 1 m × 0.6 m inside the r̄-disk (r̄ = 2 m), sensed to r = 0.3 m from its
// centre. The domain is the whole room, fixed, so the Hessian is 2A_φ·I > 0, and the symmetric
// density puts the centroid on the robot: an equilibrium with frontier left that is stable.
// always perturbs it (the thesis's rule); by_class records it and leaves it to the law.
TEST(Exploration, ByClassLeavesAMinimumOfTheObjectiveToTheLaw) {
  const std::vector<TraceEvent> always =
      separatrix_events(1.0, 0.6, {0.5, 0.3}, 0.3, 2.0, SeparatrixPerturb::kAlways);
  ASSERT_EQ(always.size(), 1u);
  EXPECT_EQ(always[0].detail.rfind("perturbed by 0.050000 m; minimum, Hessian eigenvalues 1.19", 0), 0u)
      << always[0].detail;
  const std::vector<TraceEvent> by_class =
      separatrix_events(1.0, 0.6, {0.5, 0.3}, 0.3, 2.0, SeparatrixPerturb::kByClass);
  ASSERT_GE(by_class.size(), 1u);
  EXPECT_EQ(by_class[0].t, 0.0);
  EXPECT_EQ(by_class[0].detail.rfind("not perturbed: minimum, Hessian eigenvalues 1.19", 0), 0u)
      << by_class[0].detail;
  EXPECT_NE(by_class[0].detail.find("left to the law"), std::string::npos);
}

}  // namespace
}  // namespace dcv
