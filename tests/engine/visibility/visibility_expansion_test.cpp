// The r-limited visibility polygon (VisibilityIndex::limited_visibility: range-limited
// triangular expansion with exact predicates, vertices constructed in double) against the
// exact polygon (CGAL's triangular expansion on Epeck, VisibilityIndex::visibility_polygon)
// cut by the same disk clip: on random points the two rings must agree vertex by vertex;
// on degenerate points (midpoints of two map vertices, points level with map vertices:
// rays through vertices, walls seen edge-on, points on triangulation edges) the two
// boundaries must lie within 1e-9 m of each other and enclose the same area. Each edge's
// provenance is checked against the map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/generated_maps.h"
#include "support/geometry_test_maps.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

double ring_area(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) a += cross(r[i], r[(i + 1) % r.size()]);
  return 0.5 * a;
}

double segment_gap(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double dd = dot(d, d);
  const double t = dd > 0 ? std::clamp(dot(x - a, d) / dd, 0.0, 1.0) : 0.0;
  return distance(x, a + t * d);
}

double boundary_gap(const Ring& r, Vec2 x) {
  double best = 1e300;
  for (std::size_t i = 0; i < r.size(); ++i) best = std::min(best, segment_gap(x, r[i], r[(i + 1) % r.size()]));
  return best;
}

/// The larger of the two directed vertex-to-boundary distances (a Hausdorff bound for
/// polygons whose edges are short compared with their separation).
double boundary_distance(const Ring& a, const Ring& b) {
  double worst = 0;
  for (Vec2 v : a) worst = std::max(worst, boundary_gap(b, v));
  for (Vec2 v : b) worst = std::max(worst, boundary_gap(a, v));
  return worst;
}

/// The exact polygon cut by the disk (the ring does not depend on the kinds).
Ring reference(const VisibilityIndex& index, Vec2 q, double r, double sagitta) {
  const Ring vis = index.visibility_polygon(q);
  return clip_star_polygon_to_disk(vis, std::vector<EdgeKind>(vis.size(), EdgeKind::kWall), q, r,
                                   sagitta)
      .ring;
}

std::vector<std::pair<Vec2, Vec2>> map_edges(const PolygonMap& map) {
  std::vector<std::pair<Vec2, Vec2>> out;
  const auto add = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) out.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add(map.boundary);
  for (const Ring& o : map.obstacles) add(o);
  return out;
}

/// Wall edges lie on a map edge, occlusion edges on a ray from q, chords on the circle.
void expect_provenance(const PolygonMap& map, const LimitedVisibility& lv, Vec2 q, double r,
                       const std::string& where) {
  const auto edges = map_edges(map);
  ASSERT_EQ(lv.ring.size(), lv.kinds.size()) << where;
  for (std::size_t i = 0; i < lv.ring.size(); ++i) {
    const Vec2 a = lv.ring[i], b = lv.ring[(i + 1) % lv.ring.size()];
    switch (lv.kinds[i]) {
      case EdgeKind::kWall: {
        bool on_wall = false;
        for (const auto& [u, v] : edges) {
          on_wall = on_wall || (segment_gap(a, u, v) <= 1e-9 && segment_gap(b, u, v) <= 1e-9);
        }
        EXPECT_TRUE(on_wall) << where << ": wall edge " << i << " (" << a.x << ", " << a.y
                             << ") → (" << b.x << ", " << b.y << ") is on no map edge";
        break;
      }
      case EdgeKind::kOcclusion:
        EXPECT_LE(std::abs(cross(a - q, b - q)), 1e-9 * norm(a - q) * norm(b - q) + 1e-15)
            << where << ": occlusion edge " << i;
        break;
      case EdgeKind::kArcChord:
        EXPECT_NEAR(distance(a, q), r, 1e-12 * r) << where << ": chord " << i;
        EXPECT_NEAR(distance(b, q), r, 1e-12 * r) << where << ": chord " << i;
        break;
    }
  }
}

struct Counts {
  int random = 0, degenerate = 0;
};

void compare_on(const PolygonMap& map, std::uint64_t seed, int random_points, Counts& counts) {
  const VisibilityIndex index(map);
  double x0 = map.boundary[0].x, x1 = x0, y0 = map.boundary[0].y, y1 = y0;
  for (Vec2 v : map.boundary) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  const double sagitta = 1e-3;
  for (int k = 0; k < random_points;) {
    const Vec2 q{ux(rng), uy(rng)};
    if (index.locate(q) != Side::kInside) continue;
    ++k;
    for (double r : {0.7, 2.0, 1e3}) {
      const std::string where = map.name + " at (" + std::to_string(q.x) + ", " +
                                std::to_string(q.y) + "), r = " + std::to_string(r);
      const LimitedVisibility lv = index.limited_visibility(q, r, sagitta);
      const Ring ref = reference(index, q, r, sagitta);
      ASSERT_EQ(lv.ring.size(), ref.size()) << where;
      std::size_t shift = lv.ring.size();
      for (std::size_t s = 0; s < lv.ring.size(); ++s) {
        if (distance(lv.ring[s], ref[0]) <= 1e-9) shift = s;
      }
      ASSERT_LT(shift, lv.ring.size()) << where;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        ASSERT_LE(distance(lv.ring[(i + shift) % ref.size()], ref[i]), 1e-9) << where << ", vertex " << i;
      }
      expect_provenance(map, lv, q, r, where);
      ++counts.random;
    }
  }
  // Degenerate points: midpoints of vertex pairs, and points level with a vertex.
  std::vector<Vec2> vertices(map.boundary.begin(), map.boundary.end());
  for (const Ring& o : map.obstacles) vertices.insert(vertices.end(), o.begin(), o.end());
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    for (std::size_t j = i + 1; j < vertices.size(); j += 1 + vertices.size() / 40) {
      points.push_back(0.5 * (vertices[i] + vertices[j]));
    }
    points.push_back({vertices[i].x, uy(rng)});
    points.push_back({ux(rng), vertices[i].y});
  }
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 400);  // ≤ ~400 per map
  for (std::size_t n = 0; n < points.size(); n += stride) {
    const Vec2 q = points[n];
    if (index.locate(q) != Side::kInside) continue;
    const double r = 2.0;
    const std::string where = map.name + " at degenerate (" + std::to_string(q.x) + ", " +
                              std::to_string(q.y) + ")";
    const LimitedVisibility lv = index.limited_visibility(q, r, sagitta);
    const Ring ref = reference(index, q, r, sagitta);
    EXPECT_LE(boundary_distance(lv.ring, ref), 1e-9) << where;
    EXPECT_NEAR(ring_area(lv.ring), ring_area(ref), 1e-9) << where;
    expect_provenance(map, lv, q, r, where);
    ++counts.degenerate;
  }
}

TEST(VisibilityExpansion, AgreesWithTheExactPolygonOnEveryLibraryMap) {
  Counts counts;
  for (const char* name : {"convex_15x10", "epuck_lab_1x1", "four_rooms_15x10", "narrow_passage_0.6",
                           "obstacle_field_15x10", "one_obstacle_10x6", "passage_1.2"}) {
    compare_on(test::library_map(name), 7, 12, counts);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GE(counts.random, 7 * 12 * 3);
  EXPECT_GT(counts.degenerate, 500);
}

TEST(VisibilityExpansion, AgreesWithTheExactPolygonOnAnObstacleFieldAndAPinch) {
  Counts counts;
  PolygonMap field = make_obstacle_field(40, 40, 8, 8, 16, 3);
  field.name = "obstacle field";
  compare_on(field, 5, 20, counts);
  if (::testing::Test::HasFatalFailure()) return;
  PolygonMap pinch = test_maps::diamond_pinched_to_wall();
  pinch.name = "diamond pinched to the wall";
  compare_on(pinch, 3, 20, counts);
  EXPECT_GE(counts.random, 2 * 20 * 3);
  EXPECT_GT(counts.degenerate, 200);
}

}  // namespace
}  // namespace dcv
