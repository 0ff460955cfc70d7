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

// The cell grid's remembered sides (rings of ≥ 8 edges): a disk of 100 chords with two
// square holes, queried on the lines of every power-of-two grid that could be chosen, at
// subnormal distances from 0, twice (the second time from the remembered cells), and
// through a copy, which shares them.
TEST(PointLocation, BandedRingsCellsGiveTheRingScansAnswers) {
  Ring disk;
  for (int k = 0; k < 100; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 100;
    disk.push_back({1.7 * std::cos(a) + 0.3, 1.7 * std::sin(a) - 0.2});
  }
  // The grid's side is 1/8 here; the last hole's right edge lies one double left of the
  // grid line x = 1.25, so points on it are in the cell left of that line, not right.
  const double left_of_line = std::nextafter(1.25, 0.0);
  const std::vector<Ring> rings{disk, {{-0.5, -0.5}, {-0.5, 0.0}, {0.0, 0.0}, {0.0, -0.5}},
                                {{0.5, 0.25}, {0.5, 0.75}, {1.0, 0.75}, {1.0, 0.25}},
                                {{1.05, 0.9}, {1.05, 1.0}, {left_of_line, 1.0}, {left_of_line, 0.9}}};
  std::vector<Vec2> queries;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-2, 2.5);
  for (int k = 0; k < 20000; ++k) queries.push_back({coord(rng), coord(rng)});
  for (int e = -6; e <= 0; ++e) {  // grid lines k·2^e and their neighbouring doubles
    const double h = std::ldexp(1.0, e);
    for (double x = -2; x <= 2.5; x += h) {
      for (double y = -2; y <= 2.5; y += 4 * h) {
        queries.push_back({x, y});
        queries.push_back({std::nextafter(x, -10.0), std::nextafter(y, 10.0)});
      }
    }
  }
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (const double x : {0.0, -0.0, tiny, -tiny, 1e-310, -1e-310}) {
    for (const double y : {0.0, -0.0, tiny, -tiny, 0.25, -0.25}) queries.push_back({x, y});
  }
  for (const Ring& ring : rings) {
    for (const Vec2 v : ring) queries.push_back(v);
  }
  for (double y = 0.9; y <= 1.0; y += 0.01) queries.push_back({left_of_line, y});
  const BandedRings banded(rings);
  int inside = 0, outside = 0, boundary = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (const Vec2 q : queries) {
      const Side expected = locate(q, rings);
      ASSERT_EQ(banded.locate(q), expected) << "pass " << pass << ": " << q.x << "," << q.y;
      inside += expected == Side::kInside;
      outside += expected == Side::kOutside;
      boundary += expected == Side::kOnBoundary;
    }
  }
  const BandedRings copy = banded;
  for (const Vec2 q : queries) ASSERT_EQ(copy.locate(q), locate(q, rings)) << q.x << "," << q.y;
  EXPECT_GT(inside, 10000);
  EXPECT_GT(outside, 10000);
  EXPECT_GT(boundary, 100);
}

}  // namespace
}  // namespace dcv
