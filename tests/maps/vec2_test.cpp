// The double-precision vector primitives of maps/include/dcv/maps/vec2.h that every module
// shares: the nearest point on a segment and the point–segment distance.
#include "dcv/maps/vec2.h"

#include <cmath>

#include <gtest/gtest.h>

namespace dcv {
namespace {

TEST(Vec2, NearestOnSegmentProjectsInsideAndReturnsTheEndPointsThemselves) {
  const Vec2 a{0.3, 0.2}, b{0.9, 0.3};
  // Beyond either end: the end point, bit for bit (0.3 + (0.9 − 0.3) is not 0.9 in double).
  EXPECT_EQ(nearest_on_segment({2.0, 0.0}, a, b), b);
  EXPECT_EQ(nearest_on_segment({-1.0, 0.0}, a, b), a);
  EXPECT_NE(a.x + (b.x - a.x), b.x);
  // Inside: the orthogonal projection; the midpoint plus a normal offset gives the midpoint.
  const Vec2 q = nearest_on_segment(Vec2{0.6, 0.25} + 0.5 * Vec2{-0.1, 0.6}, a, b);
  EXPECT_NEAR(q.x, 0.6, 1e-15);
  EXPECT_NEAR(q.y, 0.25, 1e-15);
  // A degenerate segment is its point.
  EXPECT_EQ(nearest_on_segment({5.0, 5.0}, a, a), a);
}

TEST(Vec2, PointSegmentDistanceIsTheDistanceToTheNearestPoint) {
  EXPECT_DOUBLE_EQ(point_segment_distance({0.5, 2.0}, {0.0, 0.0}, {1.0, 0.0}), 2.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({4.0, 4.0}, {0.0, 0.0}, {1.0, 0.0}), 5.0);  // 3-4-5
  EXPECT_EQ(point_segment_distance({0.3, 0.0}, {0.0, 0.0}, {1.0, 0.0}), 0.0);
}

}  // namespace
TEST(Vec2, SaturateScalesDownToTheLimitOnly) {
  const Vec2 long_u = saturate({3, 4}, 1.0);  // |u| = 5
  EXPECT_DOUBLE_EQ(long_u.x, 0.6);
  EXPECT_DOUBLE_EQ(long_u.y, 0.8);
  const Vec2 short_u = saturate({0.3, 0.4}, 1.0);
  EXPECT_EQ(short_u.x, 0.3);  // unchanged, bit for bit
  EXPECT_EQ(short_u.y, 0.4);
  EXPECT_EQ(saturate({0, 0}, 1.0).x, 0.0);
}

}  // namespace dcv
