#pragma once
/// \file
/// The picture of a run in the figure style of Fig. 4.14 / 5.4: the map, the explored set,
/// the frontier, the Voronoi cells, the robots with their sensing and integration circles,
/// and their trajectories. Plain data in, SVG text out.

#include <string>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv::cli {

struct PictureRobot {
  Vec2 position;
  std::vector<Vec2> trajectory;  ///< from the start to `position`
  bool fallback = false;
  bool failed = false;  ///< drawn as a cross, without its ranges (config failures)
};

struct Picture {
  const PolygonMap* map = nullptr;
  /// Explored set S as polygons with holes: each entry an outer ring followed by its holes.
  std::vector<std::vector<Ring>> explored;
  std::vector<std::vector<Vec2>> frontier;  ///< polylines of s̃
  std::vector<Ring> cells;                  ///< Voronoi cells, one ring per robot (may be empty)
  std::vector<PictureRobot> robots;
  double sensing_range = 0.0;               ///< r (dashed circle)
  double integration_range = 0.0;           ///< r̄ (solid circle)
  std::string title;
};

/// SVG 1.1 text, 1 m = `pixels_per_metre` px, y axis pointing up as in the thesis's figures.
std::string render_svg(const Picture& picture, double pixels_per_metre = 50.0);

}  // namespace dcv::cli
