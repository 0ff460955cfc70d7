#pragma once
/// \file
/// Occupancy-grid import (docs/map-format.md, "Grid import"): ROS map_server maps
/// (YAML + PGM) and plain ASCII grids become polygon maps whose free space is exactly the
/// union of the free cells.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv {

enum class GridCell : std::uint8_t { kFree, kOccupied, kUnknown };

/// A grid of square cells. Row j = 0 is the BOTTOM row; cell (i, j) covers
/// [origin.x + i·resolution, origin.x + (i+1)·resolution] × [origin.y + j·resolution, …].
struct OccupancyGrid {
  int width = 0;
  int height = 0;
  std::vector<GridCell> cells;  ///< cells[j * width + i]
  double resolution = 1.0;      ///< metres per cell side
  Vec2 origin{};                ///< bottom-left corner of cell (0, 0), metres
  std::string label;            ///< source file, for messages and `source`

  GridCell at(int i, int j) const { return cells[static_cast<std::size_t>(j) * width + i]; }
};

/// Which connected component of the free cells (4-connected: cells meeting only at a
/// corner are not connected) becomes the map.
enum class ComponentChoice {
  kLargest,          ///< the one with most cells (ties: the one first in row order from the bottom)
  kContainingPoint,  ///< the one whose cell contains GridImportOptions::point
  kRequireSingle,    ///< refuse (InputError) if there is more than one
};

struct GridImportOptions {
  ComponentChoice component = ComponentChoice::kLargest;
  Vec2 point{};      ///< metres, map frame; used with kContainingPoint
  std::string name;  ///< map name; empty: the file's stem
};

/// Reads a ROS map_server map: the YAML file (keys image, resolution, origin [x, y, yaw],
/// occupied_thresh, free_thresh, negate, mode) and the PGM image it names (P5 or P2,
/// relative to the YAML file). Occupancy p = (maxval − v)/maxval, or v/maxval if negate;
/// a cell is occupied if p > occupied_thresh, free if p < free_thresh, unknown otherwise.
/// Throws InputError naming the file and line (YAML) or pixel (PGM).
OccupancyGrid read_ros_map(const std::filesystem::path& yaml_file);

/// Parses a PGM image (P5 binary or P2 ASCII) into a grid with the given thresholds.
OccupancyGrid parse_pgm(const std::string& bytes, const std::string& label, double resolution,
                        Vec2 origin, double occupied_thresh, double free_thresh, bool negate);

/// Parses a plain ASCII grid: '#' obstacle, '.' free, first line = top row, all lines the
/// same length; the bottom-left corner of the grid is at (0, 0). Throws InputError naming
/// the line and column of a bad character.
OccupancyGrid parse_ascii_grid(const std::string& text, const std::string& label, double resolution);
OccupancyGrid read_ascii_grid(const std::filesystem::path& file, double resolution);

/// The polygon map of one connected component of the free cells: its boundary traced
/// along cell edges on the integer lattice (exact), collinear vertices merged, a ring
/// passing twice through a corner where two free cells meet diagonally (a pinch), then
/// scaled by the resolution and shifted by the origin; finally validated by normalise_map.
PolygonMap grid_to_map(const OccupancyGrid& grid, const GridImportOptions& options = {},
                       std::vector<std::string>* notes = nullptr);

/// read_ros_map + grid_to_map.
PolygonMap import_ros_map(const std::filesystem::path& yaml_file,
                          const GridImportOptions& options = {},
                          std::vector<std::string>* notes = nullptr);
/// read_ascii_grid + grid_to_map.
PolygonMap import_ascii_grid(const std::filesystem::path& file, double resolution,
                             const GridImportOptions& options = {},
                             std::vector<std::string>* notes = nullptr);

}  // namespace dcv
