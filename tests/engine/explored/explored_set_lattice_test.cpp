// The tile clip's pre-reduction (explored::clamped_outside, engine/src/explored/
// explored_set_lattice.cpp): clamping the vertices whose two edges lie outside a box leaves the
// paths' intersection with the box unchanged — the same set, and almost always Clipper's same
// output paths.
#include "../../../engine/src/explored/explored_set_lattice.h"
#include "../../../engine/src/explored/explored_set_sensed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <set>
#include <utility>

namespace dcv::explored {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::size_t vertex_count(const cl::Paths& paths) {
  std::size_t n = 0;
  for (const cl::Path& p : paths) n += p.size();
  return n;
}

double perimeter(const cl::Paths& paths) {
  double sum = 0.0;
  for (const cl::Path& p : paths) {
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      sum += std::hypot(static_cast<double>(p[i].X - p[j].X), static_cast<double>(p[i].Y - p[j].Y));
    }
  }
  return sum;
}

/// A sensed-polygon-like ring: a star around (cx, cy) with radii in [0.3, 1] · r, n vertices,
/// counter-clockwise, in lattice units.
cl::Path star(std::mt19937_64& rng, cl::cInt cx, cl::cInt cy, double r, int n) {
  std::uniform_real_distribution<double> radius(0.3 * r, r);
  cl::Path path;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    const double rho = (i % 7 == 0) ? radius(rng) : r;  // arcs with occasional shadows
    path.push_back({cx + static_cast<cl::cInt>(std::llround(rho * std::cos(a))),
                    cy + static_cast<cl::cInt>(std::llround(rho * std::sin(a)))});
  }
  return path;
}

TEST(ClampedOutside, IntersectionWithTheBoxIsClippersSameOutput) {
  std::mt19937_64 rng(20261222);
  const cl::IntPoint lo{-3000, -3000}, hi{3000, 3000};
  const cl::Path box = box_path(lo, hi);
  std::uniform_int_distribution<cl::cInt> centre(-6000, 6000);
  std::size_t before = 0, after = 0, nonempty = 0, identical = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    cl::Paths subject{star(rng, centre(rng), centre(rng), 4000.0, 100)};
    if (trial % 3 == 0) {  // a union of two: holes and several rings
      subject = union_of(subject, {star(rng, centre(rng), centre(rng), 3000.0, 80)},
                         Lattice(1.0 / 1024, 100.0, 100.0));
    }
    const cl::Paths reduced = clamped_outside(subject, lo, hi);
    const cl::Paths expected = intersection_of(subject, {box});
    // The same set; the new vertices where edges cross the box are each rounded to a
    // lattice point by Clipper, which can pick the neighbouring point when the rest of the
    // path changed (its scanbeams do), so the two results may differ by that rounding: each
    // boundary point by ≤ √2 units, hence a symmetric difference ≤ √2 · perimeter.
    const cl::Paths got = intersection_of(reduced, {box});
    if (got == expected) {
      ++identical;
    } else {
      cl::Clipper x;
      x.AddPaths(got, cl::ptSubject, true);
      x.AddPaths(expected, cl::ptClip, true);
      cl::Paths sym;
      x.Execute(cl::ctXor, sym, cl::pftNonZero, cl::pftNonZero);
      double sym_area = 0.0;
      for (const cl::Path& p : sym) sym_area += std::abs(cl::Area(p));
      ASSERT_LE(sym_area, std::sqrt(2.0) * perimeter(expected)) << "trial " << trial;
    }
    before += vertex_count(subject);
    after += vertex_count(reduced);
    if (!expected.empty()) ++nonempty;
    // Every vertex is an original one or a clamped one: outside the closed box, on a line of
    // the box grown by one unit.
    std::set<std::pair<cl::cInt, cl::cInt>> original;
    for (const cl::Path& p : subject) {
      for (const cl::IntPoint& v : p) original.insert({v.X, v.Y});
    }
    for (const cl::Path& p : reduced) {
      for (const cl::IntPoint& v : p) {
        if (original.count({v.X, v.Y}) != 0) continue;
        const bool on_grown = v.X == lo.X - 1 || v.X == hi.X + 1 || v.Y == lo.Y - 1 || v.Y == hi.Y + 1;
        const bool in_grown = v.X >= lo.X - 1 && v.X <= hi.X + 1 && v.Y >= lo.Y - 1 && v.Y <= hi.Y + 1;
        ASSERT_TRUE(on_grown && in_grown) << "trial " << trial << ": (" << v.X << ", " << v.Y << ")";
      }
    }
  }
  EXPECT_GT(nonempty, 500U);
  // Measured: 1995 of these 2000 self-overlapping stars give Clipper's very same paths.
  EXPECT_GE(identical, 1980U);
  EXPECT_LT(after, before / 2) << "the reduction should drop most outside vertices";
}

TEST(ClampedOutside, RingAroundTheBoxKeepsItsWinding) {
  // An annulus-like ring whose inside contains the box: all its vertices are outside, and the
  // intersection must still be the whole box, not empty.
  const cl::IntPoint lo{0, 0}, hi{100, 100};
  cl::Path ring;
  for (int i = 0; i < 64; ++i) {
    const double a = 2.0 * kPi * i / 64;
    ring.push_back({50 + static_cast<cl::cInt>(std::llround(400 * std::cos(a))),
                    50 + static_cast<cl::cInt>(std::llround(400 * std::sin(a)))});
  }
  const cl::Paths reduced = clamped_outside({ring}, lo, hi);
  EXPECT_LE(vertex_count(reduced), 8U);
  const cl::Paths cut = intersection_of(reduced, {box_path(lo, hi)});
  ASSERT_EQ(cut.size(), 1U);
  EXPECT_DOUBLE_EQ(std::abs(cl::Area(cut[0])), 100.0 * 100.0);
  EXPECT_EQ(cut, intersection_of({ring}, {box_path(lo, hi)}));
}

TEST(ClampedOutside, EdgeCrossingTheBoxKeepsItsEndPoints) {
  // A triangle whose edge from (−50, 80) to (80, −50) cuts the box's corner: those two
  // vertices are outside but must not move (that edge is not trivially outside).
  const cl::IntPoint lo{0, 0}, hi{100, 100};
  const cl::Path triangle{{-50, 80}, {80, -50}, {-500, -500}};
  const cl::Paths reduced = clamped_outside({triangle}, lo, hi);
  ASSERT_EQ(reduced.size(), 1U);
  EXPECT_EQ(reduced[0][0], triangle[0]);
  EXPECT_EQ(reduced[0][1], triangle[1]);
  // The far vertex's edges lie left of x = 0 and below y = 0: it is clamped to the grown
  // box's corner.
  EXPECT_EQ(reduced[0][2], (cl::IntPoint{-1, -1}));
  EXPECT_EQ(intersection_of(reduced, {box_path(lo, hi)}),
            intersection_of({triangle}, {box_path(lo, hi)}));
}

TEST(ClampedOutside, FarRunCollapsesOntoTheGrownBox) {
  // A square far left of the box, joined to the box by nothing: every vertex is clamped onto
  // x = lo.X − 1, and the ring degenerates to a segment there (empty intersection).
  const cl::IntPoint lo{0, 0}, hi{100, 100};
  const cl::Path square{{-500, 10}, {-400, 10}, {-400, 90}, {-500, 90}};
  const cl::Paths reduced = clamped_outside({square}, lo, hi);
  ASSERT_EQ(reduced.size(), 1U);
  for (const cl::IntPoint& v : reduced[0]) EXPECT_EQ(v.X, -1);
  EXPECT_LE(reduced[0].size(), 2U);
  EXPECT_TRUE(intersection_of(reduced, {box_path(lo, hi)}).empty());
}

// The check that lets the wall push skip its overlay (pushed_polygon with a sensing point):
// a lattice ring winds once around c without turning back.
TEST(WindsOnceAround, StarShapedRingsOnlyAndNotThroughTheCentre) {
  const cl::IntPoint c{0, 0};
  const cl::Path square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  EXPECT_TRUE(winds_once_around(square, c));
  EXPECT_FALSE(winds_once_around(cl::Path(square.rbegin(), square.rend()), c));  // clockwise
  EXPECT_FALSE(winds_once_around(square, {20, 0}));                               // outside
  EXPECT_FALSE(winds_once_around(square, {10, 3}));                               // on an edge
  EXPECT_FALSE(winds_once_around(square, {10, 10}));                              // on a vertex
  // Twice round: every turn counter-clockwise, winding 2.
  cl::Path twice = square;
  twice.insert(twice.end(), square.begin(), square.end());
  EXPECT_FALSE(winds_once_around(twice, c));
  // A radial step (an occlusion edge) and a zero-area spike along a ray are fine.
  EXPECT_TRUE(winds_once_around({{-10, -10}, {10, -10}, {10, 0}, {20, 0}, {20, 10}, {-10, 10}}, c));
  EXPECT_TRUE(winds_once_around({{-10, -10}, {10, -10}, {10, 5}, {30, 15}, {10, 5}, {-10, 10}}, c));
  // One step back clockwise as seen from c (a pushed vertex that overtook its neighbour).
  EXPECT_FALSE(winds_once_around({{-10, -10}, {10, -10}, {10, 5}, {12, 4}, {10, 10}, {-10, 10}}, c));
  // Orientations beyond 64 bits: coordinates near Clipper's 2^62 range.
  const cl::cInt big = cl::cInt{1} << 61;
  EXPECT_TRUE(winds_once_around({{-big, -big}, {big, -big}, {big, big}, {-big, big}}, c));
  EXPECT_FALSE(winds_once_around({{-big, -big}, {big, -big}, {big, big}, {big - 1, big - 2}, {-big, big}}, c));
}

}  // namespace
}  // namespace dcv::explored
