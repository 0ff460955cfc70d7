#pragma once
/// \file
/// The documented limits on map input (docs/map-format.md, "Limits"), checked by
/// normalise_map for every map (files and grid imports) and by the grid readers.

#include <cstdint>

namespace dcv {

/// |x|, |y| ≤ kMaxCoordinate metres for every vertex and start point. Then every area
/// (≤ 4e12 m²), squared distance (≤ 8e12 m²) and product of two coordinate differences
/// the engine forms stays finite, and one unit in the last place of a coordinate
/// (≤ 1.2e-10 m at 1e6 m) stays below the engine's absolute tolerances (1 nm snapping of
/// the explored set, 1e-9 margins), which would lose their meaning much further out.
inline constexpr double kMaxCoordinate = 1e6;

/// Largest occupancy grid a reader accepts: cells per side and in total. The import needs
/// about 20 bytes per cell (labels, traced edges, the flood-fill stack), so the largest grid
/// takes about 1 GB; a 5000 × 5000 map (250 m square at 5 cm) is far inside.
inline constexpr long kMaxGridSide = 100000;
inline constexpr std::int64_t kMaxGridCells = 50'000'000;

}  // namespace dcv
