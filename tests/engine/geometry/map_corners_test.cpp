// MapCorners: the ring neighbours of a vertex of Q, found by its coordinates.
#include "dcv/engine/geometry/map_corners.h"

#include <gtest/gtest.h>

namespace dcv {
namespace {

void expect_corner(const MapCorner& c, Vec2 vertex, Vec2 previous, Vec2 next) {
  EXPECT_EQ(c.vertex, vertex);
  EXPECT_EQ(c.previous, previous);
  EXPECT_EQ(c.next, next);
}

// A room with two square obstacles touching at (4, 4) (clockwise rings, as in a map file).
PolygonMap touching_blocks() {
  PolygonMap map;
  map.boundary = {{0, 0}, {10, 0}, {10, 8}, {0, 8}};
  map.obstacles = {{{3, 3}, {3, 4}, {4, 4}, {4, 3}}, {{4, 4}, {4, 5}, {5, 5}, {5, 4}}};
  return map;
}

TEST(MapCorners, EveryRingOccurrenceWithItsNeighbours) {
  const MapCorners corners(touching_blocks());
  EXPECT_EQ(corners.size(), 12u);
  const std::span<const MapCorner> boundary = corners.near({10, 0}, 0.0);
  ASSERT_EQ(boundary.size(), 1u);
  expect_corner(boundary[0], {10, 0}, {0, 0}, {10, 8});
  // The touching corner belongs to both obstacles.
  const std::span<const MapCorner> shared = corners.near({4, 4}, 0.0);
  ASSERT_EQ(shared.size(), 2u);
  expect_corner(shared[0], {4, 4}, {3, 4}, {4, 3});
  expect_corner(shared[1], {4, 4}, {5, 4}, {4, 5});
}

TEST(MapCorners, WithinTheToleranceOnlyAndNeverAmbiguous) {
  const MapCorners corners(touching_blocks());
  EXPECT_EQ(corners.near({10 - 1e-7, 1e-7}, 2e-7).size(), 1u);   // 1.4e-7 away
  EXPECT_TRUE(corners.near({10 - 2e-7, 2e-7}, 2e-7).empty());    // 2.8e-7 away
  EXPECT_TRUE(corners.near({5, 0}, 1.0).empty());                 // on an edge, no vertex
  // Two vertices within the tolerance: no corner is named.
  PolygonMap close;
  close.boundary = {{0, 0}, {1, 0}, {1, 1e-7}, {1, 1}, {0, 1}};
  const MapCorners near_pair(close);
  EXPECT_TRUE(near_pair.near({1, 0.5e-7}, 1e-7).empty());
  EXPECT_EQ(near_pair.near({1, 0}, 0.5e-7).size(), 1u);
}

}  // namespace
}  // namespace dcv
