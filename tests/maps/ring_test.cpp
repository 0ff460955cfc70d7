#include <gtest/gtest.h>

#include "dcv/maps/ring.h"

namespace dcv {
namespace {

TEST(Ring, ShoelaceAreaSignFollowsOrientation) {
  const Ring ccw{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  const Ring cw{{0, 0}, {0, 3}, {4, 3}, {4, 0}};
  EXPECT_DOUBLE_EQ(signed_area(ccw), 12.0);
  EXPECT_DOUBLE_EQ(signed_area(cw), -12.0);
  EXPECT_DOUBLE_EQ(ring_perimeter(ccw), 14.0);
}

TEST(Ring, CentroidOfLShapeIsClosedForm) {
  // L = [0,2]x[0,1] ∪ [0,1]x[1,2]: area 3, centroid (5/6, 5/6).
  const Ring l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Vec2 c = ring_centroid(l);
  EXPECT_NEAR(c.x, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(c.y, 5.0 / 6.0, 1e-15);
}

TEST(Ring, FreeAreaSubtractsObstacles) {
  PolygonMap map;
  map.boundary = {{0, 0}, {10, 0}, {10, 6}, {0, 6}};
  map.obstacles = {{{4, 2}, {4, 4}, {6, 4}, {6, 2}}};
  EXPECT_DOUBLE_EQ(free_area(map), 56.0);
}

}  // namespace
}  // namespace dcv
