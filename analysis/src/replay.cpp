// Replay of a mapping log (replay.h): the same sensed polygons, in the same order, as
// ExplorationLoop::sense added them; ExploredSet::add_all is the same set as the sequence of
// add() calls, so grouping the entry's points into one batch changes nothing.
#include "dcv/analysis/replay.h"

#include <stdexcept>

namespace dcv {

MappingLogReplay::MappingLogReplay(const RunConfig& config, const MapIndices& indices,
                                   const std::vector<MappingLogEntry>& log)
    : config_(&config), indices_(&indices), log_(&log), explored_(indices.map()) {
  if (log.empty()) throw std::invalid_argument("MappingLogReplay: the mapping log is empty");
  add_sensed(log.front());
}

void MappingLogReplay::add_sensed(const MappingLogEntry& entry) {
  std::vector<Ring> batch;
  std::vector<Vec2> seen_from;
  batch.reserve(entry.sensed.size());
  for (const MappingLogSensing& s : entry.sensed) {
    batch.push_back(indices_->visibility().limited_visibility_polygon(
        s.position, config_->sensing_range, config_->sagitta));
    seen_from.push_back(s.position);
  }
  if (!batch.empty()) explored_.add_all(batch, seen_from);
}

void MappingLogReplay::advance_to(std::size_t j) {
  if (j < current_ || j >= log_->size()) {
    throw std::out_of_range("MappingLogReplay::advance_to: entry " + std::to_string(j) +
                            " is behind the replay or beyond the log");
  }
  while (current_ < j) {
    ++current_;
    add_sensed((*log_)[current_]);
    snapshot_.reset();
  }
}

const WorldSnapshot& MappingLogReplay::snapshot() const {
  if (!snapshot_) {
    snapshot_.emplace(WorldSnapshot::from_explored_set(*indices_, explored_, entry().positions));
  }
  return *snapshot_;
}

std::optional<std::size_t> entry_at(const std::vector<MappingLogEntry>& log, double t) {
  std::optional<std::size_t> found;
  for (std::size_t j = 0; j < log.size() && log[j].t <= t; ++j) found = j;
  return found;
}

}  // namespace dcv
