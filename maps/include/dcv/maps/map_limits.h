#pragma once
/// \file
/// The documented limits on map input (docs/map-format.md, "Limits"), checked by
/// normalise_map for every map (files and grid imports) and by the grid readers.

#include <cstdint>

namespace dcv {

/// |x|, |y| ≤ kMaxCoordinate metres for every vertex and start point. Then every area
/// (≤ 4e12 m²), squared distance (≤ 8e12 m²) and product of two coordinate differences
/// the engine forms stays finite, one unit in the last place of a coordinate (≤ 1.2e-10 m
/// at 1e6 m) stays below the engine's absolute tolerances (1e-9 m margins, the 1e-7 m wall
/// margin), and the explored set's lattice (2^-29 m, at most 2^53 units) holds ~1.7e7 m.
inline constexpr double kMaxCoordinate = 1e6;

/// Largest occupancy grid a reader accepts: cells per side and in total. The import needs
/// about 20 bytes per cell (labels, traced edges, the flood-fill stack), so the largest grid
/// takes about 1 GB; a 5000 × 5000 map (250 m square at 5 cm) is far inside.
inline constexpr long kMaxGridSide = 100000;
inline constexpr std::int64_t kMaxGridCells = 50'000'000;

}  // namespace dcv
