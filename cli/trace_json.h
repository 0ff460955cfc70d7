#pragma once
/// \file
/// The JSON form of a run's trace (docs/trace-format.md, docs/trace-format.schema.json).

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::cli {

/// "0.9", "0.95", "0.98", "1.0": the key of a milestone fraction in traces, results lines and
/// reports.
std::string milestone_key(double fraction);

/// `{"0.9": t, "0.95": t, "0.98": t, "1.0": t}`, null where a fraction was not reached: the
/// milestones object of traces, results lines and the analysis reports.
nlohmann::ordered_json milestones_json(
    const std::array<std::optional<double>, kMilestoneFractions.size()>& milestones);

/// 64-bit FNV-1a of the normalised map's JSON form, as 16 hex digits: identifies the
/// geometry a trace was computed on, independently of the file's formatting.
std::string map_content_hash(const PolygonMap& map);

/// The whole trace document. Deterministic: no wall-clock values, stable key order,
/// shortest round-trip doubles — same config and seed give byte-identical output.
nlohmann::ordered_json trace_to_json(const RunConfig& config, const PolygonMap& map,
                                     const Trace& trace);

/// The trace's "mapping_log" array (written when config.record_mapping_log is set).
nlohmann::ordered_json mapping_log_json(const std::vector<MappingLogEntry>& log);

/// A trace file read back for analysis: the run's config, the map's name and hash, and what
/// the analyses need of the trace (samples, events, milestones, status, final time and the
/// mapping log; the solver counters are not read).
struct TraceFile {
  RunConfig config;
  std::string map_name;
  std::string map_hash;
  Trace trace;
};

/// Reads a trace written by trace_to_json. \throws InputError naming the file and the key
/// for anything that is not such a trace.
TraceFile read_trace_file(const std::string& path);

/// The map a trace was computed on: `override_path` if not empty, else the trace's
/// config.map; its content hash must equal the trace's. \throws InputError otherwise.
PolygonMap load_trace_map(const TraceFile& trace, const std::string& trace_path,
                          const std::string& override_path = "");

}  // namespace dcv::cli
