#pragma once
/// \file
/// Occupancy-grid import (docs/map-format.md, "Grid import"): ROS map_server maps
/// (YAML + PGM) and plain ASCII grids become polygon maps whose free space is exactly the
/// union of the free cells.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dcv/maps/map_limits.h"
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
  /// Free-space features narrower than this (m) are removed before tracing: the free cells
  /// are opened with a k × k square, k = min_width/resolution rounded up to whole cells
  /// (opening_cells), so a free cell stays free only if some all-free k × k block covers
  /// it. Removes the slits, crevices and gaps of a real occupancy grid that no robot of
  /// diameter ≥ min_width enters. The component kept is then one part of the blocks
  /// (BlockParts): free space reached only through a neck narrower than k cells goes too,
  /// so every point of the map lies in a free k × k square whose centre a robot of that
  /// width reaches (docs/map-format.md, "Removing features narrower than the robots").
  /// 0: off (the grid as it is).
  double min_width = 0.0;
};

/// k of GridImportOptions::min_width: 0 for 0, else min_width/resolution rounded up to whole
/// cells (a value within 1e-9 of a whole number counts as it). \throws InputError
/// ("--min-width") unless min_width is finite and ≥ 0, or if k > 4096.
int opening_cells(double min_width, double resolution);
/// Morphological opening of the free cells with a k × k square (erosion, then dilation):
/// free cells that no all-free k × k block of the grid covers become occupied. Unknown and
/// occupied cells count as not free. Returns the number of cells removed; k ≤ 1 changes
/// nothing. O(width·height).
long open_free_cells(OccupancyGrid& grid, int k);

/// The all-free k × k blocks of a grid, grouped into parts: blocks at 4-adjacent positions
/// (one cell apart) belong to one part, so a k × k square slides from any block of a part to
/// any other without leaving the free cells. Two blocks that only overlap diagonally, across
/// a neck narrower than k cells, are in different parts unless a chain of adjacent blocks
/// joins them. Parts are numbered in row order of their first block from the bottom.
struct BlockParts {
  int k = 0;
  int columns = 0, rows = 0;  ///< block positions (lower-left cells): (width−k+1) × (height−k+1)
  std::vector<int> part;      ///< per block position, row-major; −1: the block is not all free
  std::vector<long> cells;    ///< free cells covered by the blocks of each part
};
/// \pre k ≥ 1. O(width·height) for the labels; the cell counts cost the sum of the parts'
/// bounding boxes.
BlockParts block_parts(const OccupancyGrid& grid, int k);
/// The part with most cells among those with a block covering cell (i, j); −1 if none.
int part_covering(const BlockParts& parts, int i, int j);
/// Free cells that no block of `part` covers become occupied; returns how many.
long keep_block_part(OccupancyGrid& grid, const BlockParts& parts, int part);

/// The keys of a ROS map_server YAML file that the import uses.
struct RosMapYaml {
  std::string image;        ///< as written in the file (relative to the YAML file's folder)
  double resolution = 0.0;  ///< metres per cell, in (0, kMaxCoordinate]
  Vec2 origin{};            ///< bottom-left corner of the bottom-left pixel, within the range
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;
};

/// Parses the flat `key: value` YAML of a map_server map (keys image, resolution,
/// origin [x, y, yaw], occupied_thresh, free_thresh, negate, mode). Any other key is
/// ignored with one note `line N: KEY: unknown key ignored`, as map_server ignores it.
/// Throws InputError naming the file and the line.
RosMapYaml parse_ros_yaml(const std::string& text, const std::string& label,
                          std::vector<std::string>* notes = nullptr);

/// The image a RosMapYaml names: its bytes and the name used for it in messages.
struct RosImage {
  std::string label;
  std::string bytes;
};
/// Supplies the image named by the YAML's `image` value (as written in the file).
using RosImageReader = std::function<RosImage(const std::string& image)>;

/// A ROS map_server map from its YAML text and the image `read_image` returns: occupancy
/// p = (maxval − v)/maxval, or v/maxval if negate; a cell is occupied if
/// p > occupied_thresh, free if p < free_thresh, unknown otherwise. Throws InputError
/// naming the file and line (YAML) or pixel (PGM).
OccupancyGrid parse_ros_map(const std::string& yaml_text, const std::string& label,
                            const RosImageReader& read_image,
                            std::vector<std::string>* notes = nullptr);

/// parse_ros_map on a YAML file, the image (P5 or P2 PGM) read relative to its folder.
OccupancyGrid read_ros_map(const std::filesystem::path& yaml_file,
                           std::vector<std::string>* notes = nullptr);

/// Parses a PGM image (P5 binary or P2 ASCII) into a grid with the given thresholds. The
/// image must have at most kMaxGridSide pixels per side and kMaxGridCells in all
/// (map_limits.h), and the grid must stay within the coordinate range.
OccupancyGrid parse_pgm(const std::string& bytes, const std::string& label, double resolution,
                        Vec2 origin, double occupied_thresh, double free_thresh, bool negate);

/// Parses a plain ASCII grid: '#' obstacle, '.' free, first line = top row, all lines the
/// same length; the bottom-left corner of the grid is at (0, 0). Throws InputError naming
/// the line and column of a bad character, or the size limit (as parse_pgm) exceeded.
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
