// The explored set's lattice unions (engine/src/explored/explored_set_lattice.cpp) on operand pairs
// recorded from runs where Boost.Geometry 1.74's double-precision overlay failed: in a
// four-room run its union of two valid multipolygons (the tile's U held two polygons meeting
// at vertices 2e-15 m apart) was empty; in a MinDist run the union of 5.3 and 5.0 m² operands
// with collinear overlapping edges on the tile edge x = 12 came out as 0.18 m². Boost is used
// here only to read the recorded WKT and to show the old failure.
#include "../../../engine/src/explored/explored_set_lattice.h"
#include "dcv/engine/explored/explored_set.h"

// The recorded operands were produced and checked without Boost's integer rescaling.
#define BOOST_GEOMETRY_NO_ROBUSTNESS

#include <gtest/gtest.h>

#include <boost/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

namespace dcv::explored {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false, true>;
using BMulti = bg::model::multi_polygon<BPolygon>;

struct Operands {
  BMulti a, b;
};

Operands recorded_operands(const std::string& name) {
  std::ifstream in(std::string(DCV_SOURCE_DIR) + "/tests/data/explored_set/" + name + ".wkt");
  std::string line_a, line_b;
  std::getline(in, line_a);
  std::getline(in, line_b);
  Operands o;
  bg::read_wkt(line_a, o.a);
  bg::read_wkt(line_b, o.b);
  return o;
}

/// The explored set's lattice for a 3 m tile and η = 1e-7 m.
const Lattice& tile_lattice() {
  static const Lattice lattice(1e-7 / 16.0, 1.6, 100.0);
  return lattice;
}

cl::Paths to_paths(const BMulti& m) {
  cl::Paths out;
  for (const BPolygon& poly : m) {
    auto add = [&](const auto& ring) {
      Ring r;
      for (std::size_t k = 0; k + 1 < ring.size(); ++k) r.push_back({ring[k].x(), ring[k].y()});
      out.push_back(tile_lattice().to_path(r));
    };
    add(poly.outer());
    for (const auto& inner : poly.inners()) add(inner);
  }
  return out;
}

/// Largest lattice distance (m) from a vertex of `m` to the closed region `u`; 0 if covered.
double farthest_vertex_outside(const cl::Paths& m, const cl::Paths& u) {
  double worst = 0.0;
  for (const cl::Path& path : m) {
    for (const cl::IntPoint& p : path) {
      int winding = 0;
      bool on_boundary = false;
      for (const cl::Path& ring : u) {
        const int where = cl::PointInPolygon(p, ring);  // 0 outside, 1 inside, −1 on it
        if (where < 0) on_boundary = true;
        if (where == 1) winding += cl::Orientation(ring) ? 1 : -1;
      }
      if (on_boundary || winding > 0) continue;
      double nearest = INFINITY;
      for (const cl::Path& ring : u) {
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
          nearest = std::min(nearest, point_segment_distance(tile_lattice().to_metres(p),
                                                             tile_lattice().to_metres(ring[j]),
                                                             tile_lattice().to_metres(ring[i])));
        }
      }
      worst = std::max(worst, nearest);
    }
  }
  return worst;
}

/// union_of(a, b) lies in [max(|a|, |b|), |a| + |b|] (to 1e-9 m²) and covers every vertex of
/// both operands to one lattice unit (Clipper rounds new vertices to the nearest lattice point).
void expect_union_covers(const Operands& o) {
  const cl::Paths a = to_paths(o.a), b = to_paths(o.b);
  const cl::Paths u = union_of(a, b, tile_lattice());
  const Lattice& lattice = tile_lattice();
  EXPECT_GE(lattice.area(u), std::max(lattice.area(a), lattice.area(b)) - 1e-9);
  EXPECT_LE(lattice.area(u), lattice.area(a) + lattice.area(b) + 1e-9);
  EXPECT_NEAR(lattice.area(a), bg::area(o.a), 1e-7);
  EXPECT_LE(farthest_vertex_outside(a, u), lattice.unit());
  EXPECT_LE(farthest_vertex_outside(b, u), lattice.unit());
}

TEST(ExploredSetUnion, RecordedOperandsDefeatBoostsPlainUnion) {
  const Operands o = recorded_operands("union_of_near_touching_polygons");
  ASSERT_TRUE(bg::is_valid(o.a));
  ASSERT_TRUE(bg::is_valid(o.b));
  BMulti plain;
  bg::union_(o.a, o.b, plain);
  // The reason the explored set left Boost.Geometry: its answer is far too small.
  EXPECT_LT(bg::area(plain), std::max(bg::area(o.a), bg::area(o.b)) - 1.0);
}

TEST(ExploredSetUnion, LatticeUnionOfNearTouchingPolygons) {
  expect_union_covers(recorded_operands("union_of_near_touching_polygons"));
}

TEST(ExploredSetUnion, LatticeUnionAlongATileEdge) {
  expect_union_covers(recorded_operands("union_along_a_tile_edge"));
}

TEST(ExploredSetLattice, SpacingIsAPowerOfTwoFineEnoughAndInTheLowRange) {
  const Lattice& lattice = tile_lattice();
  EXPECT_LE(lattice.unit(), 1e-7 / 16.0);
  EXPECT_EQ(lattice.unit(), std::ldexp(1.0, -lattice.exponent()));
  EXPECT_LT(1.6 / lattice.unit(), 1073741823.0);  // a tile frame stays below 2^30
  // Lattice points convert to metres and back exactly.
  const cl::IntPoint p{123456789, -987654321};
  EXPECT_EQ(lattice.to_lattice(lattice.to_metres(p)), p);
}

TEST(ExploredSetLattice, RejectsCoordinatesBeyondExactDoubles) {
  EXPECT_THROW(Lattice(1e-9, 1.6, 1e8), std::invalid_argument);
}

TEST(ExploredSetLattice, UnionOfTwoSquaresHasTheClosedFormArea) {
  const Lattice& lattice = tile_lattice();
  const cl::Paths a{lattice.to_path({{0, 0}, {1, 0}, {1, 1}, {0, 1}})};
  const cl::Paths b{lattice.to_path({{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}})};
  EXPECT_NEAR(lattice.area(union_of(a, b, lattice)), 1.75, 1e-12);
  EXPECT_NEAR(lattice.area(intersection_of(a, b)), 0.25, 1e-12);
  EXPECT_NEAR(lattice.area(difference_of(a, b)), 0.75, 1e-12);
}

PolygonMap square(double side) {
  PolygonMap map;
  map.boundary = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  return map;
}

// A 200 km square would need 4.4e9 tiles of 3 m: the tiles grow instead (≤ 512 a side), and
// the area is still exact.
TEST(ExploredSetLattice, LargeMapsGetLargerTilesNotMoreOfThem) {
  const ExploredSet s(square(2e5));
  EXPECT_LE(s.tile_count(), 520u * 520u);
  EXPECT_NEAR(s.free_area(), 4e10, 1e-6);
  EXPECT_EQ(explored_set_limit_violation(square(2e5)), "");
}

// A map whose thinnest feature is 1e-100 m cannot be put on a lattice fine enough for its
// wall margin within the exact range: that is reported before a run, not thrown during it.
TEST(ExploredSetLattice, MapsTooFineForTheLatticeAreReported) {
  EXPECT_NE(explored_set_limit_violation(square(1e-100)), "");
  EXPECT_THROW(ExploredSet{square(1e-100)}, std::invalid_argument);
  EXPECT_EQ(explored_set_limit_violation(square(15)), "");
}

}  // namespace
}  // namespace dcv::explored
