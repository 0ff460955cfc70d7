#pragma once
/// \file
/// The closed loop of Fig. 4.8 run in time: the continuous-time run (CVODE, stop and
/// re-initialise at every mapping update, root functions for the separatrix of
/// Cor. 4.2/4.4) and the discrete-time iteration of section 5.2, with what a run produces
/// and an observer of its mapping updates. See docs/time-integration.md ("Exploration runs")
/// and docs/run-config.md.
#include <functional>
#include <vector>
#include "dcv/engine/explored/explored_set.h"
#include "dcv/integrators/run_config.h"
#include "dcv/integrators/start_positions.h"
#include "dcv/integrators/trace.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// Everything a run produces: the trace and the final explored set (for the picture).
struct ExplorationResult {
  Trace trace;
  ExploredSet explored;
  std::vector<Vec2> final_positions;
};

/// One mapping update S ← S ∪ V*_r(p_i) (Def. 2.11), seen right after it was made: the time,
/// the robot, the position it sensed from (a point of the robot's path, in Q_ε) and the
/// explored set after the batch that made it (the robots' polygons of one instant, or of the
/// points along one discrete step, are added together). Valid only during the observer's
/// call.
struct MappingUpdate {
  double t = 0.0;
  std::size_t robot = 0;
  Vec2 position{};
  const ExploredSet& explored;
};
/// Called after every mapping update of a run, in the order they are made (for invariant
/// checks in stress tests, and for logs of the updates). An exception it throws ends the run
/// and propagates out of run_exploration.
using MappingUpdateObserver = std::function<void(const MappingUpdate&)>;

/// Runs the closed loop in config.time mode from `starts` (docs/time-integration.md).
/// Never throws for an outcome of the algorithm: a solver or model failure ends the run
/// with RunStatus::kSolverFailure and the trace so far. \pre validate(config) passed.
ExplorationResult run_exploration(const RunConfig& config, const MapIndices& indices,
                                  const std::vector<Vec2>& starts,
                                  const MappingUpdateObserver& observer = {});
ExplorationResult run_continuous(const RunConfig& config, const MapIndices& indices,
                                 const std::vector<Vec2>& starts,
                                 const MappingUpdateObserver& observer = {});
ExplorationResult run_discrete(const RunConfig& config, const MapIndices& indices,
                               const std::vector<Vec2>& starts,
                               const MappingUpdateObserver& observer = {});

}  // namespace dcv
