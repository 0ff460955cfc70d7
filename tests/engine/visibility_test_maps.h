#pragma once
// Maps for the visibility tests, built inline (no files).

#include "dcv/maps/polygon_map.h"

namespace dcv::visibility_test {

inline PolygonMap rectangle_room(double w, double h) {
  PolygonMap m;
  m.name = "room";
  m.boundary = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  return m;
}

/// The 15 m × 10 m four-room map: doorways 3 m wide, walls 0.2 m thick, central cross.
inline PolygonMap four_rooms_15x10() {
  PolygonMap m;
  m.name = "four_rooms_15x10";
  m.boundary = {{0, 0},     {7.4, 0},    {7.4, 1},  {7.6, 1},  {7.6, 0},   {15, 0},   {15, 4.9},
                {13.5, 4.9}, {13.5, 5.1}, {15, 5.1}, {15, 10},  {7.6, 10},  {7.6, 9},  {7.4, 9},
                {7.4, 10},  {0, 10},     {0, 5.1},  {1.5, 5.1}, {1.5, 4.9}, {0, 4.9}};
  // The cross, clockwise (PolygonMap obstacles are CW).
  m.obstacles = {{{7.4, 4.9}, {4.5, 4.9}, {4.5, 5.1}, {7.4, 5.1}, {7.4, 6}, {7.6, 6},
                  {7.6, 5.1}, {10.5, 5.1}, {10.5, 4.9}, {7.6, 4.9}, {7.6, 4}, {7.4, 4}}};
  return m;
}

/// A 10 m square room with a 2 m square pillar [4, 6]² (its corners are reflex vertices of Q).
inline PolygonMap room_with_pillar() {
  PolygonMap m = rectangle_room(10, 10);
  m.name = "pillar";
  m.obstacles = {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}};
  return m;
}

}  // namespace dcv::visibility_test
