#include "dcv/engine/geometry/contraction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "support/geometry_test_maps.h"

namespace dcv {
namespace {

using test_maps::box;
using test_maps::make;

constexpr double kExact = 1e-9;  // the medial-axis answers are exact up to double rounding

// ---- δ_split and δ_max (Cor. 2.2, Thm 4.6, eq. 4.9) -------------------------------------

TEST(Passages, ConvexRoomNeverSplits) {
  const PassageAnalysis p = analyse_passages(test_maps::convex_15x10());
  EXPECT_FALSE(p.delta_split.has_value());
  EXPECT_FALSE(p.narrowest_passage().has_value());
  EXPECT_NEAR(p.delta_max, 5.0, kExact);
}

TEST(Passages, FourRoomsDoorwaysAreThreeMetres) {
  const PassageAnalysis p = analyse_passages(test_maps::four_rooms_15x10());
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.narrowest_passage(), 3.0, kExact);
  // Largest inscribed disk: centred on a doorway's axis, touching the far wall and both
  // door jambs: r = (1.5² + 4.9²) / (2 · 4.9).
  EXPECT_NEAR(p.delta_max, (1.5 * 1.5 + 4.9 * 4.9) / (2 * 4.9), kExact);
}

TEST(Passages, NarrowPassage06) {
  const PassageAnalysis p = analyse_passages(test_maps::passage(1.7, 2.3));
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.narrowest_passage(), 0.6, kExact);
  EXPECT_NEAR(p.delta_max, (3.9 * 3.9 + 0.3 * 0.3) / (2 * 3.9), kExact);
}

TEST(Passages, Passage12) {
  const PassageAnalysis p = analyse_passages(test_maps::passage(1.4, 2.6));
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.narrowest_passage(), 1.2, kExact);
  EXPECT_NEAR(p.delta_max, (3.9 * 3.9 + 0.6 * 0.6) / (2 * 3.9), kExact);
}

TEST(Passages, OneObstacleRingBreaksIntoTwoAtOnce) {
  // Corridors of height 2 above and below the obstacle both break at δ = 1, leaving the
  // left and right parts (inscribed radius 2 each).
  const PassageAnalysis p = analyse_passages(test_maps::one_obstacle_10x6());
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 1.0, kExact);
  EXPECT_NEAR(p.delta_max, 2.0, kExact);
  EXPECT_EQ(count_contraction_components(test_maps::one_obstacle_10x6(), 0.99), 1);
  EXPECT_EQ(count_contraction_components(test_maps::one_obstacle_10x6(), 1.01), 2);
}

TEST(Passages, BreakingTheRingIsNotASplit) {
  // Lower corridor height 1 breaks at δ = 0.5: Q_δ turns from an annulus into a disk, still
  // one component. It splits only when the upper corridor (height 2) breaks at δ = 1.
  const PolygonMap map = make(box(0, 0, 10, 6), {box(4, 1, 6, 4)});
  const PassageAnalysis p = analyse_passages(map);
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 1.0, kExact);
  EXPECT_NEAR(p.delta_max, 2.0, kExact);
  EXPECT_EQ(count_contraction_components(map, 0.6), 1);
  EXPECT_EQ(count_contraction_components(map, 1.1), 2);
}

TEST(Passages, TwoRoomsOfDifferentSize) {
  const PolygonMap map = test_maps::two_unequal_rooms();
  const PassageAnalysis p = analyse_passages(map);
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 0.5, kExact);
  EXPECT_NEAR(p.delta_max, 3.0, kExact);
  EXPECT_EQ(count_contraction_components(map, 0.49), 1);
  EXPECT_EQ(count_contraction_components(map, 0.51), 2);
  EXPECT_EQ(count_contraction_components(map, 1.99), 2);
  EXPECT_EQ(count_contraction_components(map, 2.01), 1);  // the 4×4 room has vanished
  EXPECT_EQ(count_contraction_components(map, 3.01), 0);
}

TEST(Passages, ChamberBehindANarrowNotchSplitsOff) {
  const PolygonMap map = test_maps::chamber_behind_notch();
  const PassageAnalysis p = analyse_passages(map);
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 0.4, kExact);
  // The room's largest disk bulges into the notch mouth: y = 6 − sqrt(y² − 0.4²).
  EXPECT_NEAR(p.delta_max, (36.0 + 0.16) / 12.0, kExact);
  EXPECT_EQ(count_contraction_components(map, 0.5), 2);
  EXPECT_EQ(count_contraction_components(map, 1.01), 1);
}

TEST(Passages, DeadEndSlotDoesNotSplit) {
  const PassageAnalysis p = analyse_passages(test_maps::dead_end_slot());
  EXPECT_FALSE(p.delta_split.has_value());
  EXPECT_NEAR(p.delta_max, (36.0 + 0.04) / 12.0, kExact);  // bulging into the slot mouth
}

TEST(Passages, CollinearVertexChangesNothing) {
  const PassageAnalysis p = analyse_passages(make({{0, 0}, {5, 0}, {15, 0}, {15, 10}, {0, 10}}));
  EXPECT_FALSE(p.delta_split.has_value());
  EXPECT_NEAR(p.delta_max, 5.0, kExact);
}

TEST(Passages, PinchedBoundaryVertex) {
  // The pinch at (5,6) separates two 45° corners of Q, not Q itself; the split happens
  // where the gap below the diamond (vertex (5,4) to the floor) breaks, at δ = 2.
  const PolygonMap map = test_maps::diamond_pinched_to_wall();
  const PassageAnalysis p = analyse_passages(map);
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 2.0, kExact);
  EXPECT_EQ(count_contraction_components(map, 0.1), 1);
  EXPECT_EQ(count_contraction_components(map, 2.01), 2);
}

TEST(Passages, ObstaclesTouchingAtACornerDoNotCutQ) {
  // Two square obstacles meeting at (5,5), merged into one ring through (5,5) twice.
  const PolygonMap map = make(box(0, 0, 10, 10),
                              {{{3, 3}, {5, 3}, {5, 5}, {7, 5}, {7, 7}, {5, 7}, {5, 5}, {3, 5}}});
  const PassageAnalysis p = analyse_passages(map);
  EXPECT_EQ(count_contraction_components(map, 0.05), 1);
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_GT(*p.delta_split, 0.5);
}

// ---- Q_δ as polygons (Def. 2.7, Cor. 2.1) ------------------------------------------------

/// Distance from q to the boundary of Q.
double distance_to_boundary(const PolygonMap& map, Vec2 q) {
  double best = INFINITY;
  auto ring_distance = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      const double t = std::clamp(dot(q - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
      best = std::min(best, distance(q, a + t * (b - a)));
    }
  };
  ring_distance(map.boundary);
  for (const Ring& o : map.obstacles) ring_distance(o);
  return best;
}

/// Every vertex of the result lies on the offset curve, up to the chord sagitta.
void expect_vertices_on_offset(const PolygonMap& map, const std::vector<ContractedRegion>& rs,
                               double delta, double sagitta) {
  for (const ContractedRegion& r : rs) {
    std::vector<Ring> rings = r.holes;
    rings.push_back(r.outer);
    for (const Ring& ring : rings) {
      for (const Vec2& v : ring) {
        const double d = distance_to_boundary(map, v);
        EXPECT_GE(d, delta - sagitta - 1e-12) << v.x << "," << v.y;
        EXPECT_LE(d, delta + 1e-12) << v.x << "," << v.y;
      }
    }
  }
}

TEST(Contract, RectangleIsExact) {
  const std::vector<ContractedRegion> rs = contract(test_maps::convex_15x10(), 1.0);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_NEAR(rs[0].area, 13.0 * 8.0, 1e-12);
  EXPECT_EQ(rs[0].outer.size(), 4u);  // convex corners stay sharp, no arcs
  EXPECT_TRUE(rs[0].holes.empty());
  const std::vector<ContractedRegion> thin = contract(test_maps::convex_15x10(), 4.9);
  ASSERT_EQ(thin.size(), 1u);
  EXPECT_NEAR(thin[0].area, (15.0 - 9.8) * (10.0 - 9.8), 1e-12);
  EXPECT_TRUE(contract(test_maps::convex_15x10(), 5.1).empty());
}

TEST(Contract, SquareObstacleHasQuarterCircleArcs) {
  // [0,10]² with obstacle [4,6]²: Q_δ = [δ, 10−δ]² minus the obstacle grown by δ, whose four
  // corners are quarter circles: |Q_δ| = (10−2δ)² − (4 + 8δ + πδ²).
  const PolygonMap map = make(box(0, 0, 10, 10), {box(4, 4, 6, 6)});
  const double delta = 1.0, sagitta = 1e-3;
  const std::vector<ContractedRegion> rs = contract(map, delta, sagitta);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].holes.size(), 1u);
  const double exact = 64.0 - (4.0 + 8.0 + std::numbers::pi);
  // Chords err outward: the area is too large by at most sagitta × arc length (2πδ).
  EXPECT_GE(rs[0].area, exact);
  EXPECT_LE(rs[0].area - exact, 2.0 * std::numbers::pi * delta * sagitta);
  // Sharper: m chords per quarter arc remove the fan area 4 · (m/2) δ² sin(π/(2m)).
  const int m = static_cast<int>(
      std::ceil((std::numbers::pi / 2) / (2 * std::acos(1 - sagitta / delta))));
  EXPECT_NEAR(rs[0].area, 64.0 - 12.0 - 2.0 * m * std::sin(std::numbers::pi / (2 * m)), 1e-9);
  expect_vertices_on_offset(map, rs, delta, sagitta);
}

TEST(Contract, SagittaControlsTheError) {
  const PolygonMap map = make(box(0, 0, 10, 10), {box(4, 4, 6, 6)});
  const double exact = 64.0 - (4.0 + 8.0 + std::numbers::pi);
  for (double sagitta : {1e-2, 1e-4, 1e-6}) {
    const std::vector<ContractedRegion> rs = contract(map, 1.0, sagitta);
    ASSERT_EQ(rs.size(), 1u);
    EXPECT_GE(rs[0].area, exact);
    EXPECT_LE(rs[0].area - exact, 2.0 * std::numbers::pi * sagitta) << sagitta;
  }
}

TEST(Contract, FourRoomsSplitsIntoFourEqualRooms) {
  const PolygonMap map = test_maps::four_rooms_15x10();
  const std::vector<ContractedRegion> before = contract(map, 1.49);
  ASSERT_EQ(before.size(), 1u);
  const std::vector<ContractedRegion> after = contract(map, 1.51);
  ASSERT_EQ(after.size(), 4u);
  for (const ContractedRegion& r : after) EXPECT_NEAR(r.area, after[0].area, 1e-9);
  expect_vertices_on_offset(map, after, 1.51, 1e-3);
}

TEST(Contract, ComponentsMatchTheMedialAxis) {
  const std::vector<PolygonMap> maps = {
      test_maps::four_rooms_15x10(),       test_maps::passage(1.7, 2.3),
      test_maps::passage(1.4, 2.6),        test_maps::one_obstacle_10x6(),
      test_maps::two_unequal_rooms(),      test_maps::chamber_behind_notch(),
      test_maps::dead_end_slot(),          test_maps::diamond_pinched_to_wall()};
  for (const PolygonMap& map : maps) {
    const PassageAnalysis p = analyse_passages(map);
    std::vector<double> deltas = {0.05, 0.37, 1.13, 2.21, p.delta_max * 0.999,
                                  p.delta_max * 1.001};
    if (p.delta_split) {
      deltas.push_back(*p.delta_split * 0.99);
      deltas.push_back(*p.delta_split * 1.01);
    }
    for (double delta : deltas) {
      const int expected = count_contraction_components(map, delta);
      EXPECT_EQ(static_cast<int>(contract(map, delta).size()), expected)
          << "map " << map.boundary.size() << " vertices, delta " << delta;
      if (p.delta_split && delta == *p.delta_split * 0.99) {
        EXPECT_EQ(expected, 1);
      }
      if (p.delta_split && delta == *p.delta_split * 1.01) {
        EXPECT_GE(expected, 2);
      }
    }
  }
}

TEST(Contract, PinchedBoundaryIsHandled) {
  const PolygonMap map = test_maps::diamond_pinched_to_wall();
  const std::vector<ContractedRegion> rs = contract(map, 0.3, 1e-3);
  ASSERT_EQ(rs.size(), 1u);
  expect_vertices_on_offset(map, rs, 0.3, 1e-3);
}

TEST(Contract, RejectsBadArguments) {
  EXPECT_THROW(contract(test_maps::convex_15x10(), 0.0), std::invalid_argument);
  EXPECT_THROW(contract(test_maps::convex_15x10(), -1.0), std::invalid_argument);
  EXPECT_THROW(contract(test_maps::convex_15x10(), 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace dcv
