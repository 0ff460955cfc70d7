// The explored set's checked union (engine/src/explored_set.cpp) on operands recorded from a
// four-room run, where Boost.Geometry 1.74 returns an empty union for two valid
// multipolygons (the tile's U held two polygons meeting at vertices 2e-15 m apart).
#include "../../engine/src/explored_set_boost.h"  // first: configures Boost.Geometry

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace dcv::explored {
namespace {

struct Operands {
  BMulti a, b;
};

Operands recorded_operands(const std::string& name = "union_of_near_touching_polygons") {
  std::ifstream in(std::string(DCV_SOURCE_DIR) + "/tests/data/explored_set/" + name + ".wkt");
  std::string line_a, line_b;
  std::getline(in, line_a);
  std::getline(in, line_b);
  Operands o;
  bg::read_wkt(line_a, o.a);
  bg::read_wkt(line_b, o.b);
  return o;
}

/// Largest distance from a vertex of `m` to the region `u` (0 when u covers every vertex).
double farthest_vertex_outside(const BMulti& m, const BMulti& u) {
  double worst = 0.0;
  for (const BPolygon& poly : m) {
    for (const BPoint& p : poly.outer()) worst = std::max(worst, double(bg::distance(p, u)));
  }
  return worst;
}

/// checked_union(a, b) is valid, its area lies in [max(|a|, |b|), |a| + |b|] (to 1e-6 m²)
/// and it covers every vertex of both operands to 3e-7 m (regularisation moves vertices by at
/// most ~2e-9 m at the 1 nm grid or ~2e-7 m at 0.1 µm; the shrunk piece by its 1e-9/1e-7).
void expect_checked_union_covers(const Operands& o) {
  const BMulti u = checked_union(o.a, o.b);
  EXPECT_TRUE(bg::is_valid(u));
  const double area_a = bg::area(o.a), area_b = bg::area(o.b), area_u = bg::area(u);
  EXPECT_GE(area_u, std::max(area_a, area_b) - 1e-6);
  EXPECT_LE(area_u, area_a + area_b + 1e-6);
  EXPECT_LE(farthest_vertex_outside(o.a, u), 3e-7);
  EXPECT_LE(farthest_vertex_outside(o.b, u), 3e-7);
}

TEST(ExploredSetUnion, RecordedOperandsDefeatThePlainUnion) {
  const Operands o = recorded_operands();
  ASSERT_TRUE(bg::is_valid(o.a));
  ASSERT_TRUE(bg::is_valid(o.b));
  BMulti plain;
  bg::union_(o.a, o.b, plain);
  // The reason for the last-resort route: the library's own answer is far too small.
  EXPECT_LT(bg::area(plain), std::max(bg::area(o.a), bg::area(o.b)) - 1.0);
}

TEST(ExploredSetUnion, CheckedUnionCoversBothOperands) {
  expect_checked_union_covers(recorded_operands());
}

// A MinDist run: both operands have collinear overlapping edges on the tile edge x = 12 and
// Boost's union returns 0.18 m² for operands of 5.3 and 5.0 m².
TEST(ExploredSetUnion, CheckedUnionAlongATileEdge) {
  const Operands o = recorded_operands("union_along_a_tile_edge");
  ASSERT_TRUE(bg::is_valid(o.a));
  ASSERT_TRUE(bg::is_valid(o.b));
  expect_checked_union_covers(o);
}

}  // namespace
}  // namespace dcv::explored
