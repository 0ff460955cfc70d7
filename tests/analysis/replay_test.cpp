// Replay of the mapping log: the explored set and the snapshots the run used, rebuilt from the
// log alone, bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "dcv/analysis/replay.h"
#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/integrators/run_exploration.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

RunConfig logged_config(const std::string& map, TimeMode time) {
  RunConfig c;
  c.map = map;
  c.sagitta = 0.05;
  c.time = time;
  c.record_mapping_log = true;
  return c;
}

TEST(MappingLogReplay, DiscreteRunsSnapshotsAreRebuiltBitForBit) {
  const MapIndices indices(test::library_map("four_rooms_15x10"));
  RunConfig c = logged_config("four_rooms_15x10", TimeMode::kDiscrete);
  c.start = {{2.0, 2.0}, {13.0, 2.0}};
  c.t_max = 25;
  const ExplorationResult r = run_exploration(c, indices, c.start);
  const std::vector<MappingLogEntry>& log = r.trace.mapping_log;
  // One entry per rebuild: the start and every iteration.
  ASSERT_EQ(log.size(), static_cast<std::size_t>(r.trace.final_time) + 1);
  MappingLogReplay replay(c, indices, log);
  const std::unique_ptr<Strategy> strategy = make_strategy(c.strategy, strategy_parameters(c));
  std::size_t compared = 0;
  for (const TraceSample& s : r.trace.samples) {
    const std::optional<std::size_t> j = entry_at(log, s.t);
    ASSERT_TRUE(j);
    replay.advance_to(*j);
    // A discrete sample at t = k is taken on the snapshot rebuilt at t = k at the same
    // positions: the replayed snapshot gives the same objective, bit for bit.
    const WorldView view(replay.snapshot(), replay.entry().positions, replay.entry().headings);
    double H = 0.0;
    for (std::size_t i = 0; i < view.robot_count(); ++i) {
      EXPECT_EQ(replay.entry().positions[i], s.robots[i].position);
      H += strategy->command(view, i).objective.H;
    }
    EXPECT_EQ(H, s.H) << "t = " << s.t;
    EXPECT_EQ(replay.explored().explored_fraction(), s.explored_fraction) << "t = " << s.t;
    ++compared;
  }
  EXPECT_GE(compared, 20u);
  EXPECT_EQ(replay.explored().explored_area(), r.explored.explored_area());
  EXPECT_EQ(replay.explored().frontier(), r.explored.frontier());
}

TEST(MappingLogReplay, ContinuousRunsFinalExploredSetIsRebuilt) {
  const MapIndices indices(test::library_map("convex_15x10"));
  RunConfig c = logged_config("convex_15x10", TimeMode::kContinuous);
  c.start = {{2.0, 2.0}, {13.0, 2.0}};
  c.t_max = 6;
  const ExplorationResult r = run_exploration(c, indices, c.start);
  const std::vector<MappingLogEntry>& log = r.trace.mapping_log;
  ASSERT_GT(log.size(), 10u);
  std::size_t sensed = 0;
  for (const MappingLogEntry& e : log) sensed += e.sensed.size();
  EXPECT_EQ(static_cast<long>(sensed), r.trace.solver.mapping_updates);
  MappingLogReplay replay(c, indices, log);
  replay.advance_to(log.size() - 1);
  EXPECT_EQ(replay.explored().explored_area(), r.explored.explored_area());
  EXPECT_EQ(replay.explored().frontier(), r.explored.frontier());
  EXPECT_EQ(replay.entry().positions, r.final_positions);
}

TEST(MappingLogReplay, EntryAtFindsTheSnapshotInUse) {
  std::vector<MappingLogEntry> log(3);
  log[0].t = 0.0, log[1].t = 0.5, log[2].t = 0.5;
  EXPECT_FALSE(entry_at(log, -1e-9));
  EXPECT_EQ(entry_at(log, 0.0), 0u);
  EXPECT_EQ(entry_at(log, 0.49), 0u);
  EXPECT_EQ(entry_at(log, 0.5), 2u);  // the last of equal times: the state after the jump
  EXPECT_EQ(entry_at(log, 7.0), 2u);
}

TEST(MappingLogReplay, RecordingChangesNothingElse) {
  const MapIndices indices(test::library_map("four_rooms_15x10"));
  RunConfig c = logged_config("four_rooms_15x10", TimeMode::kDiscrete);
  c.start = {{2.0, 2.0}, {13.0, 8.0}};
  c.t_max = 15;
  const ExplorationResult with_log = run_exploration(c, indices, c.start);
  c.record_mapping_log = false;
  const ExplorationResult without = run_exploration(c, indices, c.start);
  EXPECT_TRUE(without.trace.mapping_log.empty());
  ASSERT_EQ(with_log.trace.samples.size(), without.trace.samples.size());
  for (std::size_t k = 0; k < without.trace.samples.size(); ++k) {
    EXPECT_EQ(with_log.trace.samples[k].H, without.trace.samples[k].H);
  }
  EXPECT_EQ(with_log.final_positions, without.final_positions);
}

}  // namespace
}  // namespace dcv
