#pragma once
/// \file
/// Small pieces shared by the subcommands: loading a map with its notes on stderr,
/// the facts the bounds need, number formatting.

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "dcv/analysis/range_bounds.h"
#include "dcv/engine/geometry/contraction.h"
#include "dcv/engine/geometry/map_geometry.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::cli {

/// load_map, printing each normalisation note as "FILE: note: ..." on stderr.
PolygonMap load_map_reporting(const std::filesystem::path& file);

/// Everything `info` reports and `bounds` needs, computed once per map.
struct MapReport {
  MapMetrics metrics;
  PassageAnalysis passages;
  MapFacts facts() const;
};
MapReport analyse_map(const PolygonMap& map);

/// The conditions of `bounds --json` (and `verify --json`): one object each, {equation,
/// quantity, relation, value, limit, holds}.
nlohmann::ordered_json conditions_json(const RangeBounds& bounds);

/// 64-bit FNV-1a of `text` as 16 hex digits: the content ids of maps (traces) and batches.
std::string content_hash(std::string_view text);

/// Fixed-point text with `digits` decimals (for human-readable output only; JSON output
/// keeps full double precision).
std::string fixed(double value, int digits = 3);

/// JSON text for output (stdout, traces): a string that is not valid UTF-8 — a file name in
/// another encoding — has its bad bytes replaced by U+FFFD instead of failing the command.
template <class Json>
std::string json_text(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace dcv::cli
