// Geodesic distance (Def. 2.5, Def. 4.1, Remark 4.1) against an independent brute force
// (geodesic_brute_force.h: dense visibility graph over ALL vertices of Q + Dijkstra).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "dcv/engine/geodesic/geodesic.h"
#include "dcv/maps/generated_maps.h"
#include "support/geodesic_brute_force.h"

namespace dcv {
namespace {

using namespace testing_geodesic;

void expect_matches_brute_force(const PolygonMap& map, int pairs, std::uint64_t seed) {
  const GeodesicMap geo(map);
  const Brute brute(map);
  const auto pts = random_points(brute, 2 * pairs, seed);
  int hidden = 0;
  for (int k = 0; k < pairs; ++k) {
    const Vec2 p = pts[2 * k], q = pts[2 * k + 1];
    const double expected = brute.distance_pq(p, q);
    ASSERT_LT(expected, kInf);
    EXPECT_NEAR(geo.distance(p, q), expected, 1e-9) << "p=(" << p.x << "," << p.y << ") q=(" << q.x << "," << q.y << ")";
    const auto path = geo.shortest_path(p, q);
    double len = 0;
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      EXPECT_TRUE(brute.visible(path[s], path[s + 1]));
      len += distance(path[s], path[s + 1]);
    }
    EXPECT_NEAR(len, expected, 1e-9);
    hidden += path.size() > 2;
  }
  EXPECT_GT(hidden, pairs / 10) << "too few pairs exercise the reflex graph";
}

TEST(Geodesic, FourRoomsMatchesBruteForceOn1000Pairs) {
  expect_matches_brute_force(four_rooms(), 1000, 7);
}

TEST(Geodesic, ObstacleFieldMatchesBruteForce) {
  // 36 convex holes, 220 vertices (every obstacle vertex is reflex in Q).
  expect_matches_brute_force(make_obstacle_field(30, 30, 6, 6, 6, 3), 1000, 11);
}

TEST(GeodesicSource, SeesAllOfOnlyWhatItSeesWhole) {
  // Whenever the certificate holds, every one of 64 points of [a, b] is visible from the
  // source by the independent brute-force test; it holds often enough to matter, and fails
  // for a segment a corner of the cross hides in part although its ends are seen.
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map);
  const auto pts = random_points(brute, 3000, 5);
  int certified = 0;
  for (int k = 0; k + 2 < static_cast<int>(pts.size()); k += 3) {
    const Vec2 p = pts[k], a = pts[k + 1];
    const Vec2 b = a + 0.2 * (pts[k + 2] - a);  // frontier-chord-like: short
    if (!GeodesicSource(geo, p).sees_all_of(a, b)) continue;
    ++certified;
    for (int j = 0; j <= 63; ++j) {
      const Vec2 y = a + (j / 63.0) * (b - a);
      ASSERT_TRUE(brute.visible(p, y)) << "p=(" << p.x << "," << p.y << ") y=(" << y.x << "," << y.y << ")";
    }
  }
  EXPECT_GT(certified, 200);
  EXPECT_FALSE(GeodesicSource(geo, {6.0, 3.0}).sees_all_of({6.5, 3.0}, {7.0, 3.0}));  // collinear
}

TEST(GeodesicSource, SeesAllOfFailsAroundAnIsland) {
  // A small square inside the triangle (p, a, b): p sees a and b, a sees b, but not the
  // middle of [a, b].
  PolygonMap map;
  map.boundary = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  map.obstacles.push_back({{5, 5}, {5, 5.2}, {5.2, 5.2}, {5.2, 5}});
  const GeodesicMap geo(map);
  const Vec2 p{5.1, 2.0}, a{3.0, 8.0}, b{7.0, 8.0};
  ASSERT_TRUE(geo.visible(p, a));
  ASSERT_TRUE(geo.visible(p, b));
  ASSERT_FALSE(geo.visible(p, {5.1, 8.0}));
  EXPECT_FALSE(GeodesicSource(geo, p).sees_all_of(a, b));
  // Without the island in it (a triangle to the left of the square) it holds.
  EXPECT_TRUE(GeodesicSource(geo, p).sees_all_of(a, {4.0, 8.0}));
}

TEST(Geodesic, ReflexVerticesOfFourRooms) {
  const GeodesicMap geo(four_rooms());
  // 8 at the door jambs of the outer wall, 8 at the tips of the cross.
  EXPECT_EQ(geo.reflex_vertices().size(), 16u);
}

TEST(Geodesic, PathAroundTheCrossHasHandComputedLength) {
  const GeodesicMap geo(four_rooms());
  const Vec2 p{6, 3}, q{9.5, 7};
  // p → (10.5, 4.9) → (10.5, 5.1) → q: passes below the vertical bar, round the east arm tip.
  const double expected = std::sqrt(4.5 * 4.5 + 1.9 * 1.9) + 0.2 + std::sqrt(1.0 + 1.9 * 1.9);
  EXPECT_NEAR(geo.distance(p, q), expected, 1e-12);
  const auto path = geo.shortest_path(p, q);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[1], (Vec2{10.5, 4.9}));
  EXPECT_EQ(path[2], (Vec2{10.5, 5.1}));
  // e(p, q) of Def. 4.1 points to the right corner, the east tip's lower vertex.
  const Vec2 e = geo.first_direction(p, q);
  const double len = std::sqrt(4.5 * 4.5 + 1.9 * 1.9);
  EXPECT_NEAR(e.x, 4.5 / len, 1e-15);
  EXPECT_NEAR(e.y, 1.9 / len, 1e-15);
  // Symmetric query and a visible pair.
  EXPECT_NEAR(geo.distance(q, p), expected, 1e-12);
  EXPECT_DOUBLE_EQ(geo.distance({1, 1}, {5, 3}), std::hypot(4.0, 2.0));
  EXPECT_EQ(geo.first_direction(p, p), (Vec2{0, 0}));
}

TEST(Geodesic, VisibilityConventionsAreExact) {
  const GeodesicMap geo(four_rooms());
  EXPECT_TRUE(geo.visible({7.4, 1}, {7.4, 4}));        // door, between two reflex vertices
  EXPECT_TRUE(geo.visible({7.4, 4}, {7.4, 4.9}));      // along a wall of the cross
  EXPECT_FALSE(geo.visible({7.4, 4}, {7.4, 6}));       // through the east–west arm
  EXPECT_TRUE(geo.visible({7.0, 0.5}, {7.4, 0.5}));    // ends on a wall, from free space
  EXPECT_FALSE(geo.visible({7.0, 0.5}, {7.5, 0.5}));   // into the jamb
  EXPECT_TRUE(geo.visible({6.9, 4.5}, {7.9, 3.5}));     // grazes the reflex corner (7.4, 4)
  EXPECT_FALSE(geo.visible({6.9, 4.5001}, {7.9, 3.5})); // clips the bar just above it
  EXPECT_TRUE(geo.visible({0, 0}, {7.4, 0}));          // the whole bottom wall
}

TEST(Geodesic, DiameterOfLShapeIsAttainedThroughTheReflexCorner) {
  PolygonMap l;
  l.boundary = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const GeodesicMap geo(l);
  EXPECT_NEAR(geo.diameter(), 2 * std::sqrt(2.0), 1e-12);  // (2,0)–(0,2) grazes (1,1)
  EXPECT_NEAR(geo.distance({2, 1}, {0, 2}), 1 + std::sqrt(2.0), 1e-12);
}

TEST(Geodesic, DiameterOfFourRoomsMatchesBruteForceOverVertexPairs) {
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map);
  double expected = 0;
  for (std::size_t a = 0; a < brute.verts.size(); ++a) {
    for (std::size_t b = a + 1; b < brute.verts.size(); ++b) {
      expected = std::max(expected, brute.distance_pq(brute.verts[a], brute.verts[b]));
    }
  }
  EXPECT_NEAR(geo.diameter(), expected, 1e-9);
}

// ---------------------------------------------------------------- segment distance field

TEST(SegmentDistanceField, FourRoomsMatchesSampledBruteForce) {
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map);
  const std::vector<Segment2> segs = {{{1, 8}, {5, 9.5}},    {{12, 1}, {14, 3}},
                                      {{10, 6}, {11, 9}},   {{0, 2}, {3, 2}},
                                      {{8, 7.5}, {14, 7.5}}, {{2, 6}, {6.5, 8.5}}};
  for (const auto& s : segs) ASSERT_TRUE(brute.visible(s.a, s.b));
  const SegmentDistanceField field(geo, segs);
  constexpr int kSamples = 200;
  const auto queries = random_points(brute, 30, 5);
  for (Vec2 q : queries) {
    // Brute force: d_g(q, σ) = min over samples x of σ of the dense-graph distance.
    const std::size_t n = brute.verts.size();
    std::vector<double> to_v(n);
    for (std::size_t v = 0; v < n; ++v) to_v[v] = brute.distance_pq(q, brute.verts[v]);
    double sampled = kInf;
    for (const auto& s : segs) {
      for (int k = 0; k <= kSamples; ++k) {
        const Vec2 x = s.a + (static_cast<double>(k) / kSamples) * (s.b - s.a);
        double d = brute.visible(q, x) ? distance(q, x) : kInf;
        for (std::size_t v = 0; v < n; ++v) {
          if (to_v[v] + distance(brute.verts[v], x) < d && brute.visible(brute.verts[v], x)) {
            d = to_v[v] + distance(brute.verts[v], x);
          }
        }
        sampled = std::min(sampled, d);
      }
    }
    const SegmentDistance r = field.query(q);
    // Exact minimum ≤ sampled minimum ≤ exact minimum + sample spacing (d_g is 1-Lipschitz).
    EXPECT_LE(r.distance, sampled + 1e-12);
    EXPECT_GE(r.distance, sampled - 6.5 / kSamples);
    // The reported nearest point is on its segment and really at that geodesic distance.
    ASSERT_GE(r.segment, 0);
    const auto& s = segs[r.segment];
    EXPECT_NEAR(cross(s.b - s.a, r.nearest - s.a), 0.0, 1e-12);
    EXPECT_NEAR(brute.distance_pq(q, r.nearest), r.distance, 1e-9);
    EXPECT_TRUE(brute.visible(q, r.first_waypoint));
  }
}

TEST(SegmentDistanceField, PointSourcesAgreeWithPointDistanceOnObstacleField) {
  const PolygonMap map = make_obstacle_field(40, 40, 8, 8, 16, 1);
  const GeodesicMap geo(map);
  const Brute brute(map, /*with_graph=*/false);  // only its inside test
  const auto pts = random_points(brute, 120, 9);
  const SegmentDistanceField field(geo, {{pts[0], pts[0]}});
  for (std::size_t k = 1; k < pts.size(); ++k) {
    EXPECT_NEAR(field.distance(pts[k]), geo.distance(pts[0], pts[k]), 1e-9);
  }
  const SegmentDistanceField empty(geo, {});
  EXPECT_TRUE(std::isinf(empty.distance(pts[1])));
}

// Queries near a centre scan only the candidate segments: the same distances bit for bit as
// the full field, inside the radius (where candidates are used) and outside it, for a
// frontier of many short chords around the centre (the shape of a sensed circle) on an
// obstacle field, where many nearest points are hidden.
TEST(SegmentDistanceField, NearQueriesGiveTheFieldsDistances) {
  const PolygonMap map = make_obstacle_field(40, 40, 8, 8, 16, 1);
  const GeodesicMap geo(map);
  const Brute brute(map, /*with_graph=*/false);
  const auto pts = random_points(brute, 400, 17);
  std::vector<Segment2> chords;
  const Vec2 c = pts[0];
  for (int k = 0; k < 120; ++k) {  // a 3 m circle around the centre, and a far line
    const double a0 = 2 * std::numbers::pi * k / 120, a1 = 2 * std::numbers::pi * (k + 1) / 120;
    chords.push_back({c + 3.0 * Vec2{std::cos(a0), std::sin(a0)}, c + 3.0 * Vec2{std::cos(a1), std::sin(a1)}});
  }
  chords.push_back({{1, 1}, {39, 39}});
  const SegmentDistanceField field(geo, chords);
  for (const double radius : {0.5, 2.0}) {
    const SegmentDistanceField::Near near = field.near(c, radius);
    EXPECT_GT(near.candidate_count(), 0u);
    EXPECT_LE(near.candidate_count(), chords.size());
    int inside = 0;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      // Points pulled towards the centre so that about half lie within the radius.
      const Vec2 q = c + (radius / 12.0) * (pts[k] - c);
      if (!brute.inside(q) || brute.on_edge(q)) continue;
      inside += distance(q, c) <= radius;
      ASSERT_EQ(near.distance(q), field.distance(q)) << q.x << "," << q.y;
    }
    EXPECT_GT(inside, 20);
  }
  EXPECT_EQ(SegmentDistanceField(geo, {}).near(c, 1.0).candidate_count(), 0u);
}

// The same on the four-room map (few reflex vertices: Near's own search over its sorted
// candidates answers the hidden cases) with a sensed-circle frontier that reaches through
// the walls into the next rooms, with and without the wall-free disk: every distance equal
// bit for bit to the field's, and the hidden cases (answers longer than the Euclidean
// distance to the chords, some through a door corner) really occur.
TEST(SegmentDistanceField, NearQueriesThroughWallsGiveTheFieldsDistancesOnFourRooms) {
  const PolygonMap map = four_rooms();
  const GeodesicMap geo(map);
  const Brute brute(map, /*with_graph=*/false);
  double clear = kInf;
  std::vector<std::pair<Vec2, Vec2>> edges;
  const auto add_edges = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) edges.push_back({ring[k], ring[(k + 1) % ring.size()]});
  };
  add_edges(map.boundary);
  for (const Ring& o : map.obstacles) add_edges(o);
  const Vec2 c{6.2, 3.1};  // in the lower-left room, 1.3 m from the inner wall at x = 7.5
  ASSERT_TRUE(brute.inside(c));
  for (const auto& [a, b] : edges) clear = std::min(clear, distance(c, nearest_on_segment(c, a, b)));
  std::vector<Segment2> chords;
  for (int k = 0; k < 100; ++k) {  // r = 2 m, the sensing circle
    const double a0 = 2 * std::numbers::pi * k / 100, a1 = 2 * std::numbers::pi * (k + 1) / 100;
    chords.push_back({c + 2.0 * Vec2{std::cos(a0), std::sin(a0)}, c + 2.0 * Vec2{std::cos(a1), std::sin(a1)}});
  }
  const SegmentDistanceField field(geo, chords);
  const auto pts = random_points(brute, 600, 29);
  int hidden = 0, via_vertex = 0, compared = 0;
  for (const double disk : {0.0, (1.0 - 1e-9) * clear}) {
    const SegmentDistanceField::Near near = field.near(c, 1.0, disk);
    for (const Vec2 p : pts) {
      const Vec2 q = c + (1.0 / 8.0) * (p - c);  // pulled into the 1 m disk, mostly
      if (!brute.inside(q) || brute.on_edge(q)) continue;
      const SegmentDistance r = field.query(q);
      ASSERT_EQ(near.distance(q), r.distance) << q.x << "," << q.y << " disk " << disk;
      ++compared;
      double euclid = kInf;
      for (const Segment2& sg : chords) euclid = std::min(euclid, distance(q, nearest_on_segment(q, sg.a, sg.b)));
      hidden += r.distance > euclid;
      via_vertex += !(r.first_waypoint == r.nearest);
    }
  }
  EXPECT_GT(compared, 400);
  EXPECT_GT(hidden, 10);
  EXPECT_GT(via_vertex, 0);
}

TEST(GeodesicSource, PathStartsFromOneSourceMatchBruteForceAndShortestPaths) {
  // The candidates of a fixed source are generated lazily in order of reach; the route
  // must be the one of GeodesicMap (same length bit for bit) and the brute force's.
  const PolygonMap map = make_obstacle_field(30, 30, 6, 6, 6, 3);
  const GeodesicMap geo(map);
  const Brute brute(map);
  const auto pts = random_points(brute, 401, 23);
  int hidden = 0;
  for (int s = 0; s < 4; ++s) {
    const Vec2 p = pts[100 * s];
    const GeodesicSource source(geo, p);
    for (int k = 1; k < 100; ++k) {
      const Vec2 q = pts[100 * s + k];
      const GeodesicSource::Start start = source.path_start(q);
      EXPECT_EQ(start.length, geo.distance(p, q));
      EXPECT_NEAR(start.length, brute.distance_pq(p, q), 1e-9);
      const auto path = geo.shortest_path(p, q);
      ASSERT_GE(path.size(), 2u);
      EXPECT_EQ(start.first.x, path[1].x);
      EXPECT_EQ(start.first.y, path[1].y);
      hidden += path.size() > 2;
    }
  }
  EXPECT_GT(hidden, 100) << "too few targets exercise the reflex graph";
}

}  // namespace
}  // namespace dcv
