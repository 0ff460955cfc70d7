#pragma once
/// \file
/// Maps for the map-geometry tests: the library maps as the CLI loads them
/// (support/library_maps.h), and small maps built inline for single features.

#include <algorithm>

#include "dcv/maps/polygon_map.h"
#include "support/library_maps.h"

namespace dcv::test_maps {

inline Ring reversed(Ring ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

/// Axis-aligned rectangle, counter-clockwise.
inline Ring box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline PolygonMap make(Ring boundary, std::vector<Ring> obstacles_ccw = {}) {
  PolygonMap map;
  map.boundary = std::move(boundary);
  for (Ring& o : obstacles_ccw) map.obstacles.push_back(reversed(std::move(o)));
  return map;
}

inline PolygonMap convex_15x10() { return test::library_map("convex_15x10"); }

inline PolygonMap four_rooms_15x10() { return test::library_map("four_rooms_15x10"); }

/// narrow_passage_0.6 (gap y ∈ [1.7, 2.3]) and passage_1.2 (gap y ∈ [1.4, 2.6]).
inline PolygonMap passage(double gap_low, double gap_high) {
  return make({{0, 0}, {3.9, 0}, {3.9, gap_low}, {4.1, gap_low}, {4.1, 0}, {8, 0}, {8, 4},
               {4.1, 4}, {4.1, gap_high}, {3.9, gap_high}, {3.9, 4}, {0, 4}});
}

inline PolygonMap one_obstacle_10x6() { return test::library_map("one_obstacle_10x6"); }

/// Rooms A = [0,6]² and B = [8,12]×[1,5] joined by a corridor of width 1 (y ∈ [2.5, 3.5]).
inline PolygonMap two_unequal_rooms() {
  return make({{0, 0}, {6, 0}, {6, 2.5}, {8, 2.5}, {8, 1}, {12, 1}, {12, 5}, {8, 5}, {8, 3.5},
               {6, 3.5}, {6, 6}, {0, 6}});
}

/// [0,10]×[0,6] with a dead-end corridor of width 0.8 (x ∈ [4.6, 5.4], y ∈ [6, 7]) leading
/// to a 2×2 chamber [4,6]×[7,9].
inline PolygonMap chamber_behind_notch() {
  return make({{0, 0}, {10, 0}, {10, 6}, {5.4, 6}, {5.4, 7}, {6, 7}, {6, 9}, {4, 9}, {4, 7},
               {4.6, 7}, {4.6, 6}, {0, 6}});
}

/// [0,10]×[0,6] with a dead-end slot of width 0.4 (x ∈ [4.8, 5.2], y ∈ [6, 8]).
inline PolygonMap dead_end_slot() {
  return make({{0, 0}, {10, 0}, {10, 6}, {5.2, 6}, {5.2, 8}, {4.8, 8}, {4.8, 6}, {0, 6}});
}

/// [0,10]×[0,6] with a diamond obstacle (centre (5,5), half-diagonal 1) touching the top wall
/// at (5,6), merged into the boundary: the boundary ring passes through (5,6) twice.
inline PolygonMap diamond_pinched_to_wall() {
  return make({{0, 0}, {10, 0}, {10, 6}, {5, 6}, {6, 5}, {5, 4}, {4, 5}, {5, 6}, {0, 6}});
}

}  // namespace dcv::test_maps
