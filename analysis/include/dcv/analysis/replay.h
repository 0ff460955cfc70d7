#pragma once
/// \file
/// Replay of a run's mapping log (Trace::mapping_log, config record_mapping_log): the
/// explored set S_j and the frozen snapshot of every interval [t_j, t_{j+1}), rebuilt from
/// the map, the config and the log exactly as the run built them — the same sensed polygons
/// (VisibilityIndex::limited_visibility_polygon at the logged points, the config's r and
/// sagitta) added in the same order, and the snapshot split at the logged positions. See
/// docs/analysis.md ("Replay").

#include <cstddef>
#include <optional>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"

namespace dcv {

/// Walks a mapping log forward. Keeps references to `config`, `indices` and `log`, which
/// must outlive it.
class MappingLogReplay {
 public:
  /// \throws std::invalid_argument on an empty log.
  MappingLogReplay(const RunConfig& config, const MapIndices& indices,
                   const std::vector<MappingLogEntry>& log);

  std::size_t size() const { return log_->size(); }
  /// The entry the replay stands at (0 after construction).
  std::size_t current() const { return current_; }
  const MappingLogEntry& entry() const { return (*log_)[current_]; }
  /// Moves forward to entry j, adding every polygon sensed up to it. \pre current() ≤ j < size().
  void advance_to(std::size_t j);
  /// S_j, the explored set after entry j's sensing.
  const ExploredSet& explored() const { return explored_; }
  /// The snapshot the run used during [t_j, t_{j+1}): S_j with its shares split at entry j's
  /// positions (built on first use).
  const WorldSnapshot& snapshot() const;

 private:
  void add_sensed(const MappingLogEntry& entry);
  const RunConfig* config_;
  const MapIndices* indices_;
  const std::vector<MappingLogEntry>* log_;
  std::size_t current_ = 0;
  ExploredSet explored_;
  mutable std::optional<WorldSnapshot> snapshot_;
};

/// The last entry j with t_j ≤ t (the snapshot in use at time t), or nullopt if t < t_0.
std::optional<std::size_t> entry_at(const std::vector<MappingLogEntry>& log, double t);

}  // namespace dcv
