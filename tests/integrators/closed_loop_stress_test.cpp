// Seeded stress of the whole closed loop: many short random runs (every strategy, discrete and
// continuous time, ε = 0 and ε > 0) on the library maps and on generated obstacle fields, with
// the invariants checked after every mapping update through the run's observer (which sees
// each update after its batch: the robots' polygons of one instant, or of one discrete step):
//   S ⊆ Q        |S| ≤ |Q| and every frontier segment's midpoint strictly inside Q (exact);
//   |S| grows    the explored area never decreases from one update to the next;
//   sensing      the position sensed from is in Q (on the robot's path) and is explored;
//   validity     the explored set's own consistency checks pass;
// and, at every trace sample, robots in Q_ε (expect_invariants). No run may end
// solver_failure. DCV_STRESS_RUNS (default 1 seed per case) sets the length for longer local
// sweeps (docs/testing.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "dcv/maps/generated_maps.h"
#include "run_test_support.h"

namespace dcv::test {
namespace {

int seeds_per_case() {
  const char* v = std::getenv("DCV_STRESS_RUNS");
  return v != nullptr ? std::max(1, std::atoi(v)) : 1;
}

/// Checks the invariants after each update; counts the updates it saw.
class UpdateInvariants {
 public:
  UpdateInvariants(const MapIndices& indices, std::string where)
      : indices_(indices), where_(std::move(where)) {}

  void operator()(const MappingUpdate& u) {
    ++updates_;
    std::ostringstream at;
    at << where_ << " update " << updates_ << " (robot " << u.robot << ", t = " << u.t
       << ", at (" << u.position.x << ", " << u.position.y << "))";
    const ExploredSet& s = u.explored;
    ASSERT_TRUE(s.is_valid()) << at.str() << ": " << s.validity_diagnostic();
    ASSERT_GE(s.explored_area(), previous_area_) << at.str();
    ASSERT_LE(s.explored_area(), s.free_area()) << at.str();
    ASSERT_NE(indices_.visibility().locate(u.position), Side::kOutside) << at.str();
    ASSERT_NE(s.locate(u.position), Side::kOutside) << at.str();
    ASSERT_GE(u.t, previous_t_) << at.str();
    for (const Polyline& line : s.frontier()) {
      for (std::size_t j = 1; j < line.size(); ++j) {
        ASSERT_EQ(indices_.visibility().locate(0.5 * (line[j - 1] + line[j])), Side::kInside)
            << at.str() << ": frontier segment " << j << " on or outside ∂Q";
      }
    }
    previous_area_ = s.explored_area();
    previous_t_ = u.t;
  }
  std::size_t updates() const { return updates_; }

 private:
  const MapIndices& indices_;
  std::string where_;
  std::size_t updates_ = 0;
  double previous_area_ = 0.0;
  double previous_t_ = 0.0;
};

struct StressCase {
  std::string name;
  TimeMode time;
  double epsilon;
};

void stress_runs(const PolygonMap& map, const StressCase& k) {
  const MapIndices indices(map);
  for (const StrategyType strategy :
       {StrategyType::kCentroidal, StrategyType::kMinDist, StrategyType::kOrientation}) {
    for (int seed = 1; seed <= seeds_per_case(); ++seed) {
      RunConfig c = base_config(map.name);
      c.strategy = strategy;
      c.robots = 3;
      c.seed = static_cast<std::uint64_t>(seed);
      c.time = k.time;
      c.epsilon = k.epsilon;
      c.sensing_range = 2.0;
      c.integration_range = 0.3;
      // Short runs: 30 iterations (6 m of path per robot), or 4 s of continuous time
      // (0.8 m: a few dozen CVODE segments, each ending in a mapping update).
      c.t_max = k.time == TimeMode::kDiscrete ? 30.0 : 4.0;
      c.sample_spacing = 1.0;
      const std::string where = map.name + " " + std::string(to_string(strategy)) + " " +
                                k.name + " seed " + std::to_string(seed);
      auto checks = std::make_shared<UpdateInvariants>(indices, where);
      const ExplorationResult r =
          run_exploration(c, indices, start_positions(c, indices, "test"),
                          [checks](const MappingUpdate& u) { (*checks)(u); });
      if (::testing::Test::HasFatalFailure()) return;
      EXPECT_NE(r.trace.status, RunStatus::kSolverFailure) << where << ": "
                                                           << r.trace.status_message;
      EXPECT_EQ(checks->updates(), r.trace.solver.mapping_updates) << where;
      EXPECT_GT(checks->updates(), 3u) << where;
      expect_invariants(r.trace, indices, c.epsilon);
    }
  }
}

class ClosedLoopStress : public ::testing::TestWithParam<StressCase> {};

TEST_P(ClosedLoopStress, LibraryMaps) {
  for (const char* name : {"convex_15x10", "four_rooms_15x10", "one_obstacle_10x6",
                           "narrow_passage_0.6"}) {
    stress_runs(library_map(name), GetParam());
    if (HasFatalFailure()) return;
  }
}

TEST_P(ClosedLoopStress, GeneratedObstacleFields) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    PolygonMap field = make_obstacle_field(12, 12, 3, 3, static_cast<int>(3 + seed), seed);
    field.name = "obstacle_field_" + std::to_string(seed);
    stress_runs(field, GetParam());
    if (HasFatalFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Runs, ClosedLoopStress,
                         ::testing::Values(StressCase{"discrete", TimeMode::kDiscrete, 0.0},
                                           StressCase{"discrete_eps", TimeMode::kDiscrete, 0.1},
                                           StressCase{"continuous", TimeMode::kContinuous, 0.0},
                                           StressCase{"continuous_eps", TimeMode::kContinuous,
                                                      0.1}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace dcv::test
