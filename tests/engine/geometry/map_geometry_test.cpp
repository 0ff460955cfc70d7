#include "dcv/engine/geometry/map_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/geometry_test_maps.h"

namespace dcv {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(MapGeometry, ConvexRectangle) {
  const MapMetrics m = measure_map(test_maps::convex_15x10());
  EXPECT_DOUBLE_EQ(m.area, 150.0);
  EXPECT_DOUBLE_EQ(m.perimeter, 50.0);
  EXPECT_EQ(m.vertices, 4);
  EXPECT_EQ(m.holes, 0);
  EXPECT_EQ(m.reflex_vertices, 0);
  EXPECT_TRUE(m.convex);
  EXPECT_NEAR(m.smallest_interior_angle, 90.0 * kDeg, 1e-14);
}

TEST(MapGeometry, FourRooms) {
  const MapMetrics m = measure_map(test_maps::four_rooms_15x10());
  EXPECT_NEAR(m.area, 147.44, 1e-12);
  // Outer 50 + four wall stubs (2·1.5 + 2·1 each side pair) + the cross.
  const double boundary = 50.0 + 2 * (1.0 + 1.0) + 2 * (1.5 + 1.5);
  const double cross = 2 * (2.9 + 2.9 + 0.9 + 0.9) + 4 * 0.2;
  EXPECT_NEAR(m.perimeter, boundary + cross, 1e-12);
  EXPECT_EQ(m.vertices, 32);
  EXPECT_EQ(m.holes, 1);
  // Boundary: 4 notches × 2 reflex corners; cross: its 8 outer corners are reflex in Q,
  // its 4 inner corners are convex in Q.
  EXPECT_EQ(m.reflex_vertices, 8 + 8);
  EXPECT_FALSE(m.convex);
  EXPECT_NEAR(m.smallest_interior_angle, 90.0 * kDeg, 1e-14);
}

TEST(MapGeometry, ObstacleCornersAreMeasuredFromFreeSpace) {
  // A triangular obstacle with a 30° corner: seen from Q that corner is 330°, so the
  // smallest angle is the rectangle's 90°, and all three corners are reflex.
  const PolygonMap map = test_maps::make(
      test_maps::box(0, 0, 10, 10), {{{2, 2}, {2 + std::sqrt(3.0), 2}, {2 + std::sqrt(3.0), 3}}});
  const MapMetrics m = measure_map(map);
  EXPECT_EQ(m.reflex_vertices, 3);
  EXPECT_NEAR(m.smallest_interior_angle, 90.0 * kDeg, 1e-14);
  EXPECT_FALSE(m.convex);
}

TEST(MapGeometry, AcuteBoundaryCorner) {
  // Right triangle with a 30° corner at the origin.
  const PolygonMap map = test_maps::make({{0, 0}, {std::sqrt(3.0), 0}, {std::sqrt(3.0), 1}});
  const MapMetrics m = measure_map(map);
  EXPECT_NEAR(m.smallest_interior_angle, 30.0 * kDeg, 1e-14);
  EXPECT_TRUE(m.convex);
  EXPECT_NEAR(m.area, std::sqrt(3.0) / 2.0, 1e-15);
}

TEST(MapGeometry, CollinearVertexIsNotReflex) {
  const PolygonMap map = test_maps::make({{0, 0}, {5, 0}, {10, 0}, {10, 6}, {0, 6}});
  const MapMetrics m = measure_map(map);
  EXPECT_EQ(m.reflex_vertices, 0);
  EXPECT_TRUE(m.convex);
  EXPECT_EQ(m.vertices, 5);
  EXPECT_NEAR(m.smallest_interior_angle, 90.0 * kDeg, 1e-14);
}

TEST(MapGeometry, NarrowPassageIsNotConvex) {
  const MapMetrics m = measure_map(test_maps::passage(1.7, 2.3));
  EXPECT_EQ(m.vertices, 12);
  EXPECT_EQ(m.reflex_vertices, 4);
  EXPECT_NEAR(m.area, 32.0 - 0.2 * 3.4, 1e-12);
  EXPECT_FALSE(m.convex);
}

TEST(MapGeometry, PinchedBoundaryCountsEachPassage) {
  // The boundary passes twice through (5,6); each passage is a 45° corner of Q.
  const MapMetrics m = measure_map(test_maps::diamond_pinched_to_wall());
  EXPECT_EQ(m.vertices, 9);
  EXPECT_EQ(m.holes, 0);
  EXPECT_EQ(m.reflex_vertices, 3);  // the diamond's other corners
  EXPECT_FALSE(m.convex);
  EXPECT_NEAR(m.smallest_interior_angle, 45.0 * kDeg, 1e-14);
  EXPECT_NEAR(m.area, 60.0 - 2.0, 1e-12);
}

}  // namespace
}  // namespace dcv
