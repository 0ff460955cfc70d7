#pragma once
/// \file
/// The JSON form of a run's trace (docs/trace-format.md, docs/trace-format.schema.json).

#include <nlohmann/json.hpp>
#include <string>

#include "dcv/integrators/run_config.h"
#include "dcv/integrators/trace.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::cli {

/// 64-bit FNV-1a of the normalised map's JSON form, as 16 hex digits: identifies the
/// geometry a trace was computed on, independently of the file's formatting.
std::string map_content_hash(const PolygonMap& map);

/// The whole trace document. Deterministic: no wall-clock values, stable key order,
/// shortest round-trip doubles — same config and seed give byte-identical output.
nlohmann::ordered_json trace_to_json(const RunConfig& config, const PolygonMap& map,
                                     const Trace& trace);

}  // namespace dcv::cli
