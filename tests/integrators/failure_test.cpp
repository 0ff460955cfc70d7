// Robot failures (config.failures): a failed robot stands still and leaves the partition,
// the survivors finish; a failure at t = 0 gives exactly the survivors' run; bad failure
// lists are input errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/input_error.h"
#include "run_test_support.h"

namespace dcv {
namespace {

using test::base_config;
using test::expect_invariants;
using test::library_map;

RunConfig four_rooms(TimeMode time) {
  RunConfig c = base_config("four_rooms_15x10");
  c.time = time;
  c.start = {{2.0, 2.0}, {13.0, 8.0}, {2.5, 8.0}};
  c.t_max = 400;
  c.target_fraction = 0.99;
  c.sample_spacing = 1;
  return c;
}

/// After its failure at t_f a robot's samples are "failed" at one position, before it they
/// are not; the unemployment counts the team only (a multiple of 1/(N − failed)).
void expect_failure_recorded(const Trace& trace, std::size_t robot, double t_f, std::size_t n) {
  std::optional<Vec2> stood;
  for (const TraceSample& s : trace.samples) {
    ASSERT_EQ(s.robots.size(), n);
    const RobotSample& r = s.robots[robot];
    if (s.t < t_f) {
      EXPECT_FALSE(r.failed) << "t = " << s.t;
      continue;
    }
    if (s.t == t_f && !r.failed) continue;  // the sample at t_f may precede the failure
    EXPECT_TRUE(r.failed) << "t = " << s.t;
    if (!stood) stood = r.position;
    EXPECT_EQ(r.position.x, stood->x);
    EXPECT_EQ(r.position.y, stood->y);
    const double team = static_cast<double>(n - 1);
    EXPECT_DOUBLE_EQ(s.unemployment * team, std::round(s.unemployment * team)) << "t = " << s.t;
  }
  ASSERT_TRUE(stood) << "no sample after the failure";
  int events = 0;
  for (const TraceEvent& e : trace.events) {
    if (e.kind == "failure") {
      ++events;
      EXPECT_EQ(e.robot, static_cast<int>(robot));
      EXPECT_DOUBLE_EQ(e.t, t_f);
    }
  }
  EXPECT_EQ(events, 1);
}

class FailureEachTimeMode : public ::testing::TestWithParam<TimeMode> {};

TEST_P(FailureEachTimeMode, FailedRobotStopsAndTheOthersFinish) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig c = four_rooms(GetParam());
  c.failures = {{1, 20.0}};
  const ExplorationResult r = run_exploration(c, indices, start_positions(c, indices, "test"));
  EXPECT_EQ(r.trace.status, RunStatus::kExplored) << r.trace.status_message;
  expect_invariants(r.trace, indices, c.epsilon);
  expect_failure_recorded(r.trace, 1, 20.0, 3);
  EXPECT_EQ(r.final_positions.size(), 3u);
  EXPECT_EQ(r.final_positions[1].x, r.trace.samples.back().robots[1].position.x);
}

// A robot failing at t = 0 never senses and owns no cell: robot 0's run is the 1-robot run
// from its start, sample for sample (same seed: the same perturbations).
TEST_P(FailureEachTimeMode, FailureAtZeroIsTheSurvivorsRun) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig two = four_rooms(GetParam());
  two.start = {{2.0, 2.0}, {13.0, 8.0}};
  two.t_max = 60;
  two.failures = {{1, 0.0}};
  RunConfig one = two;
  one.start = {{2.0, 2.0}};
  one.failures.clear();
  const ExplorationResult a = run_exploration(two, indices, two.start);
  const ExplorationResult b = run_exploration(one, indices, one.start);
  ASSERT_EQ(a.trace.samples.size(), b.trace.samples.size());
  for (std::size_t k = 0; k < a.trace.samples.size(); ++k) {
    const TraceSample& sa = a.trace.samples[k];
    const TraceSample& sb = b.trace.samples[k];
    EXPECT_EQ(sa.t, sb.t);
    EXPECT_EQ(sa.explored_fraction, sb.explored_fraction) << "t = " << sa.t;
    EXPECT_EQ(sa.robots[0].position.x, sb.robots[0].position.x) << "t = " << sa.t;
    EXPECT_EQ(sa.robots[0].position.y, sb.robots[0].position.y) << "t = " << sa.t;
    EXPECT_EQ(sa.unemployment, sb.unemployment);
    EXPECT_TRUE(sa.robots[1].failed);
    EXPECT_EQ(sa.robots[1].position.x, 13.0);
  }
  EXPECT_EQ(a.trace.solver.mapping_updates, b.trace.solver.mapping_updates);
  EXPECT_EQ(a.trace.final_time, b.trace.final_time);
}

INSTANTIATE_TEST_SUITE_P(Modes, FailureEachTimeMode,
                         ::testing::Values(TimeMode::kDiscrete, TimeMode::kContinuous),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// Losing robots costs time: two failures early make the run slower than none (the same
// starts and seed), and the failed robots' cells go to the survivor.
TEST(Failure, FewerRobotsTakeLonger) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  RunConfig c = four_rooms(TimeMode::kDiscrete);
  c.t_max = 1500;
  const ExplorationResult all = run_discrete(c, indices, c.start);
  c.failures = {{0, 5.0}, {2, 5.0}};
  const ExplorationResult lone = run_discrete(c, indices, c.start);
  ASSERT_EQ(all.trace.status, RunStatus::kExplored);
  ASSERT_EQ(lone.trace.status, RunStatus::kExplored) << lone.trace.status_message;
  EXPECT_GT(lone.trace.final_time, all.trace.final_time);
  // After t = 5 the survivor owns every frontier piece: it is never unemployed while
  // frontier is left.
  for (const TraceSample& s : lone.trace.samples) {
    if (s.t > 5.0 && s.explored_fraction < c.target_fraction) {
      EXPECT_EQ(s.unemployment, 0.0) << "t = " << s.t;
      EXPECT_GT(s.robots[1].frontier_length, 0.0) << "t = " << s.t;
    }
  }
}

TEST(Failure, BadListsAreInputErrors) {
  const MapIndices indices(library_map("four_rooms_15x10"));
  const auto fault = [&](std::vector<RobotFailure> failures) -> std::string {
    RunConfig c = four_rooms(TimeMode::kDiscrete);
    c.failures = std::move(failures);
    try {
      validate(c, "cfg");
      (void)start_positions(c, indices, "cfg");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(fault({{3, 1.0}}).find("failures[0].robot"), std::string::npos);
  EXPECT_NE(fault({{-1, 1.0}}).find("failures[0].robot"), std::string::npos);
  EXPECT_NE(fault({{0, -1.0}}).find("failures[0].t"), std::string::npos);
  EXPECT_NE(fault({{0, 1.0}, {0, 2.0}}).find("failures[1].robot"), std::string::npos);
  EXPECT_NE(fault({{0, 1.0}, {1, 2.0}, {2, 3.0}}).find("at least one must survive"),
            std::string::npos);
  EXPECT_EQ(fault({{0, 1.0}, {2, 3.0}}), "");
  RunConfig logged = four_rooms(TimeMode::kDiscrete);
  logged.failures = {{0, 1.0}};
  logged.record_mapping_log = true;
  EXPECT_THROW(validate(logged, "cfg"), InputError);
}

}  // namespace
}  // namespace dcv
