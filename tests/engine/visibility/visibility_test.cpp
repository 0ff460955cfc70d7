// Visibility polygon (Def. 2.9) and r-limited visibility (Def. 2.11): known answers,
// exact point-in-visibility tests and brute-force cross-checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/generated_maps.h"
#include "support/visibility_test_maps.h"

namespace dcv {
namespace {

using visibility_test::four_rooms_15x10;
using visibility_test::rectangle_room;
constexpr double kPi = std::numbers::pi;

double ring_area(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) a += cross(r[i], r[(i + 1) % r.size()]);
  return 0.5 * a;
}

/// `actual` equals `expected` as a cyclic vertex sequence, vertex by vertex within `tol`.
void expect_same_ring(const Ring& actual, const Ring& expected, double tol) {
  ASSERT_EQ(actual.size(), expected.size());
  std::size_t shift = actual.size();
  for (std::size_t s = 0; s < actual.size(); ++s)
    if (distance(actual[s], expected[0]) <= tol) shift = s;
  ASSERT_LT(shift, actual.size()) << "first expected vertex not found";
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LE(distance(actual[(i + shift) % actual.size()], expected[i]), tol) << "vertex " << i;
}

/// Distance from x to the polygon boundary (double).
double boundary_gap(const Ring& r, Vec2 x) {
  double best = 1e300;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], d = r[(i + 1) % r.size()] - a;
    const double t = std::clamp(dot(x - a, d) / dot(d, d), 0.0, 1.0);
    best = std::min(best, distance(x, a + t * d));
  }
  return best;
}

/// Crossing-number point in polygon (double); callers keep x away from the boundary.
bool inside_ring(const Ring& r, Vec2 x) {
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    if ((r[i].y > x.y) != (r[j].y > x.y) &&
        x.x < (r[j].x - r[i].x) * (x.y - r[i].y) / (r[j].y - r[i].y) + r[i].x)
      in = !in;
  }
  return in;
}

/// Brute-force visibility by segment intersection against every wall, in doubles.
/// Returns -1 when the configuration is too close to degenerate to decide reliably.
int brute_force_visible(const PolygonMap& map, Vec2 q, Vec2 x) {
  const double tol = 1e-9;
  auto orient = [](Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); };
  auto test_ring = [&](const Ring& ring) -> int {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      const double lqx = norm(x - q), lab = norm(b - a);
      const double o1 = orient(q, x, a) / lqx, o2 = orient(q, x, b) / lqx;
      const double o3 = orient(a, b, q) / lab, o4 = orient(a, b, x) / lab;
      if (std::abs(o3) < tol || std::abs(o4) < tol) return -1;
      if ((std::abs(o1) < tol || std::abs(o2) < tol) && (o3 > 0) != (o4 > 0)) return -1;
      if ((o1 > 0) != (o2 > 0) && (o3 > 0) != (o4 > 0)) return 0;
    }
    return 1;
  };
  int v = test_ring(map.boundary);
  for (const Ring& o : map.obstacles) {
    if (v != 1) break;
    v = test_ring(o);
  }
  return v;
}

TEST(Visibility, LocateIsExact) {
  const VisibilityIndex index(four_rooms_15x10());
  EXPECT_EQ(index.locate({3, 2.5}), Side::kInside);
  EXPECT_EQ(index.locate({7.5, 2}), Side::kInside);        // in the doorway
  EXPECT_EQ(index.locate({7.4, 0.5}), Side::kOnBoundary);  // on the stub's wall
  EXPECT_EQ(index.locate({7.4, 1}), Side::kOnBoundary);    // on a vertex
  EXPECT_EQ(index.locate({7.5, 0.5}), Side::kOutside);     // inside the wall stub
  EXPECT_EQ(index.locate({7.5, 5.0}), Side::kOutside);     // inside the cross
  EXPECT_EQ(index.locate({-1, 5}), Side::kOutside);
  EXPECT_EQ(index.locate({0, 7}), Side::kOnBoundary);
}

TEST(Visibility, SquareRoomSeesTheRoom) {
  const VisibilityIndex index(rectangle_room(1, 1));
  const Ring v = index.visibility_polygon({0.3, 0.7});
  expect_same_ring(v, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.0);
  EXPECT_DOUBLE_EQ(ring_area(v), 1.0);
}

TEST(Visibility, FourRoomsFromTheBottomLeftRoom) {
  // Worked out by hand from q = (3, 2.5): the whole room, the wedge through the east
  // doorway (limited by the corners (7.6, 1) and (7.6, 4)) into the bottom-right room and on
  // through its north doorway (corners (13.5, 5.1) and (10.5, 4.9)), and the wedge through
  // the north doorway (corners (4.5, 5.1) and (1.5, 5.1)) into the top-left room.
  const VisibilityIndex index(four_rooms_15x10());
  const Ring expected = {{0, 0},
                         {7.4, 0},
                         {7.4, 1},
                         {7.6, 1},
                         {7.6 + 4.6 / 1.5, 0},
                         {15, 0},
                         {15, 4.9},
                         {13.5, 4.9},
                         {13.5, 5.1},
                         {15, 5.1 + 1.5 * 2.6 / 10.5},
                         {15, 2.5 + 12 * 0.32},
                         {10.5, 4.9},
                         {7.6 + 0.9 * 4.6 / 1.5, 4.9},
                         {7.6, 4},
                         {7.4, 4},
                         {7.4, 4.9},
                         {4.5, 4.9},
                         {4.5, 5.1},
                         {4.5 + 4.9 * 1.5 / 2.6, 10},
                         {0, 10},
                         {0, 7.7},
                         {1.5, 5.1},
                         {1.5, 4.9},
                         {0, 4.9}};
  const Ring v = index.visibility_polygon({3, 2.5});
  expect_same_ring(v, expected, 1e-12);
  EXPECT_NEAR(ring_area(v), ring_area(expected), 1e-9);
  EXPECT_GT(ring_area(v), 0.0);  // counter-clockwise
}

TEST(Visibility, NothingBehindTheCrossIsSeen) {
  const VisibilityIndex index(four_rooms_15x10());
  const Vec2 q{3, 2.5};
  // Top-right room behind the cross: hidden.
  for (Vec2 x : {Vec2{9, 8}, Vec2{12, 9}, Vec2{8, 5.5}, Vec2{14.5, 9.5}, Vec2{14.9, 6.5}})
    EXPECT_EQ(index.visibility_side(q, x), Side::kOutside) << x.x << "," << x.y;
  // Bottom-right room above the occlusion ray through (7.6, 4): hidden.
  EXPECT_EQ(index.visibility_side(q, {9, 4.8}), Side::kOutside);
  // Seen through both doorways.
  EXPECT_EQ(index.visibility_side(q, {14.9, 6}), Side::kInside);
  EXPECT_EQ(index.visibility_side(q, {12, 2}), Side::kInside);
  EXPECT_EQ(index.visibility_side(q, {3, 9}), Side::kInside);
  // Exactly on the visibility boundary: a wall point and a doorway corner.
  EXPECT_EQ(index.visibility_side(q, {15, 6}), Side::kOnBoundary);
  EXPECT_EQ(index.visibility_side(q, {13.5, 5.1}), Side::kOnBoundary);
}

TEST(Visibility, QueryPointsNotInTheInteriorAreRefused) {
  const VisibilityIndex index(four_rooms_15x10());
  auto side_of_error = [&](Vec2 q) {
    try {
      (void)index.visibility_polygon(q);
    } catch (const VisibilityQueryError& e) {
      EXPECT_EQ(e.point(), q);
      return e.side();
    }
    ADD_FAILURE() << "no error for " << q.x << "," << q.y;
    return Side::kInside;
  };
  EXPECT_EQ(side_of_error({7.4, 0.5}), Side::kOnBoundary);  // wall
  EXPECT_EQ(side_of_error({7.6, 4}), Side::kOnBoundary);    // reflex vertex
  EXPECT_EQ(side_of_error({0, 0}), Side::kOnBoundary);      // convex vertex
  EXPECT_EQ(side_of_error({7.5, 5}), Side::kOutside);       // inside the cross
  EXPECT_EQ(side_of_error({20, 5}), Side::kOutside);        // outside the map
  EXPECT_THROW((void)index.limited_visibility({7.5, 5}, 1.0), VisibilityQueryError);
  EXPECT_THROW((void)index.limited_visibility({3, 2.5}, 0.0), std::invalid_argument);
}

TEST(Visibility, LimitedInEmptyRoomIsInscribedDiskPolygon) {
  const VisibilityIndex index(rectangle_room(10, 10));
  const Vec2 q{5, 5};
  for (double r : {0.5, 2.0, 4.9}) {
    for (double sagitta : {1e-3, 1e-2}) {
      const LimitedVisibility lv = index.limited_visibility(q, r, sagitta);
      const std::size_t n = lv.ring.size();
      ASSERT_GE(n, 3u);
      double max_chord_sagitta = 0;
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR(distance(lv.ring[i], q), r, 1e-12 * r);
        EXPECT_EQ(lv.kinds[i], EdgeKind::kArcChord);
        const double half_chord = 0.5 * distance(lv.ring[i], lv.ring[(i + 1) % n]);
        max_chord_sagitta = std::max(max_chord_sagitta, r - std::sqrt(r * r - half_chord * half_chord));
      }
      EXPECT_LE(max_chord_sagitta, sagitta * (1 + 1e-9));
      // Equal chords: the area of the regular inscribed n-gon, and at least πr² minus n
      // circular segments of the largest allowed sagitta.
      const double area = ring_area(lv.ring);
      EXPECT_NEAR(area, 0.5 * static_cast<double>(n) * r * r * std::sin(2 * kPi / static_cast<double>(n)),
                  1e-12 * r * r);
      const double alpha = 2 * std::acos(1 - sagitta / r);
      const double segment = 0.5 * r * r * (alpha - std::sin(alpha));
      EXPECT_GE(area, kPi * r * r - static_cast<double>(n) * segment - 1e-12);
      EXPECT_LT(area, kPi * r * r);
    }
  }
}

/// r-limited polygon = visibility polygon ∩ disk, checked on random points away from all
/// boundaries; chord vertices on the circle; provenance of edges consistent.
void check_limited_against_clip(const VisibilityIndex& index, Vec2 q, double r, double sagitta,
                                std::mt19937_64& rng) {
  const Ring vis = index.visibility_polygon(q);
  const LimitedVisibility lv = index.limited_visibility(q, r, sagitta);
  ASSERT_EQ(lv.ring.size(), lv.kinds.size());
  EXPECT_GT(ring_area(lv.ring), 0.0);
  for (std::size_t i = 0; i < lv.ring.size(); ++i) {
    const Vec2 a = lv.ring[i], b = lv.ring[(i + 1) % lv.ring.size()];
    EXPECT_LE(distance(a, q), r * (1 + 1e-12));
    if (lv.kinds[i] == EdgeKind::kArcChord) {
      EXPECT_NEAR(distance(a, q), r, 1e-12 * r);
      EXPECT_NEAR(distance(b, q), r, 1e-12 * r);
    }
    if (lv.kinds[i] == EdgeKind::kOcclusion) {
      EXPECT_NEAR(cross(a - q, b - q), 0.0, 1e-9);
    }
  }
  std::uniform_real_distribution<double> ang(-kPi, kPi), rad(0, 1);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = r * 1.2 * std::sqrt(rad(rng)), th = ang(rng);
    const Vec2 x{q.x + t * std::cos(th), q.y + t * std::sin(th)};
    if (std::abs(distance(x, q) - r) < 2 * sagitta) continue;
    if (boundary_gap(vis, x) < 1e-7 || boundary_gap(lv.ring, x) < 1e-7) continue;
    const bool expected = inside_ring(vis, x) && distance(x, q) < r;
    EXPECT_EQ(inside_ring(lv.ring, x), expected) << x.x << "," << x.y;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(Visibility, LimitedInFourRoomsIsClippedVisibility) {
  const VisibilityIndex index(four_rooms_15x10());
  std::mt19937_64 rng(11);
  for (Vec2 q : {Vec2{3, 2.5}, Vec2{7.5, 2.5}, Vec2{11, 7}, Vec2{6.9, 4.6}, Vec2{13.4, 5}})
    for (double r : {1.0, 2.0, 5.0, 30.0}) check_limited_against_clip(index, q, r, 1e-3, rng);
}

TEST(Visibility, LimitedProvenanceInFourRooms) {
  const VisibilityIndex index(four_rooms_15x10());
  // From (3, 2.5) with r = 3.5: the floor and the west wall cut the disk; the north doorway
  // corners (1.5, 5.1) and (4.5, 5.1) are at 3.0017 < r, so the occlusion rays behind them
  // start inside the disk and leave it.
  const LimitedVisibility lv = index.limited_visibility({3, 2.5}, 3.5);
  int walls = 0, occlusions = 0, chords = 0;
  for (EdgeKind k : lv.kinds) {
    walls += k == EdgeKind::kWall;
    occlusions += k == EdgeKind::kOcclusion;
    chords += k == EdgeKind::kArcChord;
  }
  EXPECT_GE(walls, 3);       // floor, and the wall segments beside the north doorway
  EXPECT_EQ(occlusions, 2);  // the two occlusion rays of the north doorway
  EXPECT_GT(chords, 10);
}

TEST(Visibility, GeneratedMapAgreesWithBruteForce) {
  const PolygonMap map = make_obstacle_field(40, 40, 8, 8, 16, 3);
  ASSERT_EQ(map.obstacles.size(), 64u);
  const VisibilityIndex index(map);
  const ContractedVisibility distances(map);
  EXPECT_EQ(index.segment_count(), 1028u);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(0, 40);
  int queries = 0, compared = 0;
  while (queries < 12) {
    const Vec2 q{coord(rng), coord(rng)};
    if (index.locate(q) != Side::kInside) continue;
    ++queries;
    const Ring vis = index.visibility_polygon(q);
    ASSERT_GE(vis.size(), 3u);
    EXPECT_GT(ring_area(vis), 0.0);
    for (const Vec2& v : vis)  // exact vertices rounded to double: in Q up to rounding
      EXPECT_TRUE(index.locate(v) != Side::kOutside || distances.boundary_distance(v) < 1e-12);
    for (int k = 0; k < 60; ++k) {
      const Vec2 x{coord(rng), coord(rng)};
      if (index.locate(x) != Side::kInside) continue;
      const int bf = brute_force_visible(map, q, x);
      if (bf < 0) continue;
      const Side exact = index.visibility_side(q, x);
      EXPECT_EQ(exact == Side::kInside, bf == 1) << q.x << "," << q.y << " -> " << x.x << "," << x.y;
      if (boundary_gap(vis, x) > 1e-7) {
        EXPECT_EQ(inside_ring(vis, x), bf == 1);
      }
      ++compared;
    }
    check_limited_against_clip(index, q, 2.0, 1e-3, rng);
  }
  EXPECT_GT(compared, 300);
}

}  // namespace
}  // namespace dcv
