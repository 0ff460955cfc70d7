// The one exact point location (point_location.h): known answers, and BandedRings against
// the ring scan it must equal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dcv/maps/generated_maps.h"
#include "dcv/maps/point_location.h"

namespace dcv {
namespace {

// A 4 × 3 room with a 1 × 1 hole at [1, 2] × [1, 2].
const Ring kRoom{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
const Ring kHole{{1, 1}, {1, 2}, {2, 2}, {2, 1}};

TEST(PointLocation, KnownAnswersOnARoomWithAHole) {
  const std::vector<Ring> rings{kRoom, kHole};
  EXPECT_EQ(locate(Vec2{3, 1.5}, rings), Side::kInside);
  EXPECT_EQ(locate(Vec2{1.5, 1.5}, rings), Side::kOutside);  // in the hole
  EXPECT_EQ(locate(Vec2{5, 1.5}, rings), Side::kOutside);
  EXPECT_EQ(locate(Vec2{1, 1.5}, rings), Side::kOnBoundary);  // the hole's edge
  EXPECT_EQ(locate(Vec2{4, 3}, rings), Side::kOnBoundary);    // a corner
  EXPECT_EQ(locate(Vec2{2, 0}, rings), Side::kOnBoundary);    // a horizontal edge
  // The ray through a vertex's height (y = 1, 2: the hole's horizontal edges and corners).
  EXPECT_EQ(locate(Vec2{0.5, 1}, rings), Side::kInside);
  EXPECT_EQ(locate(Vec2{0.5, 2}, rings), Side::kInside);
  EXPECT_EQ(locate(Vec2{3, 2}, rings), Side::kInside);
  // One ulp off the wall is decided exactly.
  EXPECT_EQ(locate(Vec2{std::nextafter(4.0, 5.0), 1.5}, rings), Side::kOutside);
  EXPECT_EQ(locate(Vec2{std::nextafter(4.0, 3.0), 1.5}, rings), Side::kInside);
  EXPECT_EQ(locate(Vec2{3, 1.5}, kRoom), Side::kInside);
  EXPECT_EQ(locate(Vec2{1.5, 1.5}, kHole), Side::kInside);
}

TEST(PointLocation, BandedRingsGiveTheRingScansAnswers) {
  const PolygonMap map = make_obstacle_field(40, 40, 8, 8, 7, 2);
  std::vector<Ring> rings{map.boundary};
  rings.insert(rings.end(), map.obstacles.begin(), map.obstacles.end());
  const BandedRings banded(rings);
  std::vector<Vec2> queries;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-2, 42);
  for (int k = 0; k < 20000; ++k) queries.push_back({coord(rng), coord(rng)});
  for (const Ring& ring : rings) {  // vertices, edge midpoints, points at vertex heights
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      queries.push_back(a);
      queries.push_back(0.5 * (a + b));
      queries.push_back({coord(rng), a.y});
      queries.push_back({std::nextafter(a.x, 1e9), a.y});
    }
  }
  int inside = 0, boundary = 0;
  for (const Vec2 q : queries) {
    const Side expected = locate(q, rings);
    ASSERT_EQ(banded.locate(q), expected) << q.x << "," << q.y;
    inside += expected == Side::kInside;
    boundary += expected == Side::kOnBoundary;
  }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(boundary, 100);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(banded.locate({nan, nan}), locate(Vec2{nan, nan}, rings));
  EXPECT_EQ(banded.locate({1, std::numeric_limits<double>::infinity()}), Side::kOutside);
  EXPECT_EQ(BandedRings().locate({1, 1}), Side::kOutside);
  const std::vector<Ring> flat{{{0, 1}, {2, 1}}};  // all edges horizontal: one band
  EXPECT_EQ(BandedRings(flat).locate({1, 1}), Side::kOnBoundary);
}

}  // namespace
}  // namespace dcv
