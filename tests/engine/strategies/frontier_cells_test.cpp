// The frontier as grid cells (frontier_cells.h) and MinDist on it (MinDistStrategy with
// frontier_cell > 0): known cell points, every point on the frontier near its cell's centre,
// and the nearest cell by brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dcv/engine/strategies/frontier_cells.h"
#include "dcv/engine/strategies/grid_paths.h"
#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

FrontierShare share_of(std::vector<Polyline> pieces) {
  FrontierShare s;
  for (const Polyline& p : pieces) {
    for (std::size_t k = 0; k + 1 < p.size(); ++k) s.length += distance(p[k], p[k + 1]);
  }
  s.pieces = std::move(pieces);
  return s;
}

TEST(FrontierCells, AHorizontalSegmentGivesTheCentresOfTheCellsItCrosses) {
  const std::vector<FrontierCell> cells = frontier_cells(share_of({{{0.05, 0.1}, {0.55, 0.1}}}), 0.2);
  ASSERT_EQ(cells.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(cells[k].point.x, 0.1 + 0.2 * static_cast<double>(k), 1e-12);
    EXPECT_EQ(cells[k].point.y, 0.1);
  }
}

TEST(FrontierCells, APieceOffTheCentreGivesItsPointNearestToTheCentre) {
  // Inside cell (0, 0) of size 0.2 (centre (0.1, 0.1)): the end (0.05, 0.02) is nearest.
  const std::vector<FrontierCell> one = frontier_cells(share_of({{{0.01, 0.01}, {0.05, 0.02}}}), 0.2);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].point.x, 0.05, 1e-12);
  EXPECT_NEAR(one[0].point.y, 0.02, 1e-12);
  // Two pieces in one cell: one point, the nearer of the two to the centre.
  const std::vector<FrontierCell> two =
      frontier_cells(share_of({{{0.01, 0.01}, {0.05, 0.02}}, {{0.0, 0.12}, {0.19, 0.12}}}), 0.2);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_NEAR(two[0].point.x, 0.1, 1e-12);
  EXPECT_NEAR(two[0].point.y, 0.12, 1e-12);
}

TEST(FrontierCells, EveryPointLiesOnTheFrontierWithinHalfADiagonalOfItsCentre) {
  // A 64-gon of radius 2 about (5.03, 3.01): every cell point is on a chord, in its cell.
  Polyline circle;
  for (int k = 0; k <= 64; ++k) {
    const double a = 2 * std::acos(-1.0) * k / 64;
    circle.push_back({5.03 + 2 * std::cos(a), 3.01 + 2 * std::sin(a)});
  }
  const double h = 0.2;
  const std::vector<FrontierCell> cells = frontier_cells(share_of({circle}), h);
  // A closed curve of length ≈ 4π crosses between L/h and L·√2/h cells.
  EXPECT_GE(cells.size(), static_cast<std::size_t>(4 * std::acos(-1.0) / h));
  EXPECT_LE(cells.size(), static_cast<std::size_t>(4 * std::acos(-1.0) * std::sqrt(2.0) / h) + 8);
  for (const FrontierCell& fc : cells) {
    const Vec2 q = fc.point;
    EXPECT_EQ(fc.row, static_cast<long>(std::floor(q.y / h)));
    EXPECT_EQ(fc.column, static_cast<long>(std::floor(q.x / h)));
    double on = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < circle.size(); ++k) {
      on = std::min(on, point_segment_distance(q, circle[k], circle[k + 1]));
    }
    EXPECT_LT(on, 1e-12);
    const Vec2 centre{(std::floor(q.x / h) + 0.5) * h, (std::floor(q.y / h) + 0.5) * h};
    EXPECT_LE(distance(q, centre), h * std::sqrt(0.5) + 1e-12);
  }
}

TEST(FrontierCells, GridMinDistGoesToTheNearestCellNotTheNearestPoint) {
  const MapIndices indices(test::library_map("convex_15x10"));
  // The frontier x = 7.03 for y ∈ [0.5, 9.5]; robot at (5, 3.05). Exact MinDist targets
  // (7.03, 3.05); on 0.2 m cells the cell points are the projections (7.03, 0.1 + 0.2k) of
  // the centres, and the nearest is (7.03, 3.1).
  const Vec2 p{5, 3.05};
  const WorldSnapshot snap(indices, {{{7.03, 0.5}, {7.03, 9.5}}},
                           [](Vec2 q) { return q.x <= 7.03; }, {p});
  const WorldView view(snap, {p});
  StrategyParameters params;
  const Command exact = make_strategy(StrategyType::kMinDist, params)->command(view, 0);
  EXPECT_NEAR(exact.target.y, 3.05, 1e-12);
  params.frontier_cell = 0.2;
  const Command grid = make_strategy(StrategyType::kMinDist, params)->command(view, 0);
  const std::vector<FrontierCell> cells = frontier_cells(snap.share(0), 0.2);
  double best = std::numeric_limits<double>::infinity();
  for (const FrontierCell& q : cells) best = std::min(best, distance(p, q.point));
  EXPECT_NEAR(grid.objective.H, best, 1e-12);  // convex: d_g is the Euclidean distance
  EXPECT_NEAR(grid.target.x, 7.03, 1e-12);
  EXPECT_NEAR(grid.target.y, 3.1, 1e-12);
  EXPECT_NEAR(norm(grid.velocity_direction), 1.0, 1e-12);
  EXPECT_NEAR(grid.velocity_direction.y * (grid.target.x - p.x),
              grid.velocity_direction.x * (grid.target.y - p.y), 1e-12);
}

// The 8-connected grid of a 1 m × 1 m room (25 free cells of 0.2 m): octile lengths.
TEST(GridPaths, OctileLengthsAndTheFirstCellInAnEmptyRoom) {
  PolygonMap room;
  room.boundary = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const MapIndices indices(room);
  const GridPaths grid(indices, 0.2);
  EXPECT_EQ(grid.free_cells(), 25u);
  const Vec2 p{0.1, 0.1};  // the centre of cell (0, 0)
  const std::vector<FrontierCell> far{{4, 4, {0.9, 0.9}}, {2, 4, {0.9, 0.5}}};
  const GridPaths::Path diagonal = grid.nearest(p, {far[0]});
  EXPECT_NEAR(diagonal.length, 4 * 0.2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(diagonal.heading_point.x, 0.3, 1e-12);
  EXPECT_NEAR(diagonal.heading_point.y, 0.3, 1e-12);
  // Two diagonal and two straight steps: 0.4·√2 + 0.4 < 0.8·√2; the nearer one wins.
  const GridPaths::Path both = grid.nearest(p, far);
  EXPECT_EQ(both.target, 1u);
  EXPECT_NEAR(both.length, 0.4 * std::sqrt(2.0) + 0.4, 1e-12);
  // The robot's own cell: it heads for the cell's point.
  const GridPaths::Path own = grid.nearest({0.12, 0.15}, {{0, 0, {0.05, 0.0}}});
  EXPECT_NEAR(own.heading_point.x, 0.05, 1e-12);
  EXPECT_NEAR(own.length, distance({0.12, 0.15}, {0.1, 0.1}), 1e-12);
}

// With ε the free cells are those whose centres lie in Q_ε: in the 1 m room with ε = 0.15
// the ring of cells along the walls (centres 0.1 m from a wall) is not free, 3 × 3 are.
TEST(GridPaths, FreeCellsLieInQEpsilon) {
  PolygonMap room;
  room.boundary = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const MapIndices indices(room);
  EXPECT_EQ(GridPaths(indices, 0.2, 0.15).free_cells(), 9u);
  EXPECT_EQ(GridPaths(indices, 0.2, 0.05).free_cells(), 25u);
}

// Around the walls of four rooms the grid path is never shorter than d_g and at most the
// octile detour (≤ 1.0824·d_g, the worst ratio at 22.5°) plus the cells at its two ends.
TEST(GridPaths, ThroughTheDoorwaysOfFourRoomsNoShorterThanTheGeodesic) {
  const MapIndices indices(test::library_map("four_rooms_15x10"));
  const GridPaths grid(indices, 0.2);
  const Vec2 p{3.0, 2.0};
  for (const Vec2 q : {Vec2{3.1, 8.3}, Vec2{12.1, 8.5}, Vec2{12.7, 1.3}, Vec2{0.5, 9.5}}) {
    const FrontierCell target{static_cast<long>(std::floor(q.y / 0.2)),
                              static_cast<long>(std::floor(q.x / 0.2)), q};
    const GridPaths::Path path = grid.nearest(p, {target});
    const double dg = indices.geodesic().distance(p, q);
    ASSERT_TRUE(std::isfinite(path.length)) << q.x << ", " << q.y;
    EXPECT_GE(path.length, dg - 0.2 * std::sqrt(2.0)) << q.x << ", " << q.y;
    EXPECT_LE(path.length, 1.0824 * dg + 4 * 0.2) << q.x << ", " << q.y;
    EXPECT_LE(distance(path.heading_point, p), 2 * 0.2 * std::sqrt(2.0) + 1e-12);
  }
}

}  // namespace
}  // namespace dcv
