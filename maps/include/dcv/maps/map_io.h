#pragma once
/// \file
/// Reading, validating, normalising and writing map files (format: docs/map-format.md).

#include <filesystem>
#include <string>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv {

/// Reads, validates and normalises a map file. Repairs that keep the geometry meaningful
/// (dropped repeated vertices, merged touching/overlapping obstacles, obstacles touching
/// the boundary folded into it, disconnected pieces without a start dropped) are applied
/// and described, one line each, in `notes` (the CLI prints them on stderr).
/// Throws InputError naming the file, the JSON path (e.g. `obstacles[2][5]`) and the fault.
PolygonMap load_map(const std::filesystem::path& file, std::vector<std::string>* notes = nullptr);

/// As load_map, from JSON text; `label` stands for the file name in messages.
PolygonMap parse_map(const std::string& json_text, const std::string& label,
                     std::vector<std::string>* notes = nullptr);

/// Validates and normalises a map held in memory: the checks and repairs of load_map
/// (docs/map-format.md), with messages naming `label` and the JSON path each field would
/// have in a file (`boundary[3]`, `obstacles[2]`, `start[1]`). Idempotent: normalising a
/// normalised map returns it unchanged. Used by parse_map and by the grid importer.
PolygonMap normalise_map(const PolygonMap& raw, const std::string& label,
                         std::vector<std::string>* notes = nullptr);

/// Serialises a map in the file format (stable key order, round-trips exactly).
std::string map_to_json(const PolygonMap& map);

/// Writes `map` to `file` atomically (temporary file + rename): complete or not at all.
void save_map(const PolygonMap& map, const std::filesystem::path& file);

}  // namespace dcv
