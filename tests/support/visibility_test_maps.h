#pragma once
// Maps for the visibility tests, built inline (no files).

#include "dcv/maps/polygon_map.h"
#include "support/library_maps.h"

namespace dcv::visibility_test {

inline PolygonMap rectangle_room(double w, double h) {
  PolygonMap m;
  m.name = "room";
  m.boundary = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  return m;
}

/// The 15 m × 10 m four-room map: doorways 3 m wide, walls 0.2 m thick, central cross.
inline PolygonMap four_rooms_15x10() { return test::library_map("four_rooms_15x10"); }

/// A 10 m square room with a 2 m square pillar [4, 6]² (its corners are reflex vertices of Q).
inline PolygonMap room_with_pillar() {
  PolygonMap m = rectangle_room(10, 10);
  m.name = "pillar";
  m.obstacles = {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}};
  return m;
}

}  // namespace dcv::visibility_test
