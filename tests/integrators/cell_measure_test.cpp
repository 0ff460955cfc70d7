// The grid simulator's explored fraction (config measure_cell): the share of 0.2 m cells of
// Q lying entirely in S, checked by brute force on a convex room, and a pure measurement (the
// run's motion is unchanged).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dcv/integrators/run_exploration.h"
#include "run_test_support.h"

namespace dcv {
namespace {

using test::base_config;
using test::library_map;

RunConfig convex_run(double measure_cell) {
  RunConfig c = base_config("convex_15x10");
  c.time = TimeMode::kDiscrete;
  c.start = {{5.1, 5.05}, {11.3, 2.2}};
  c.measure_cell = measure_cell;
  c.sample_spacing = 1;
  return c;
}

// After the first sensing (t_max 1: the sample at t = 0) S is two convex polygons (no walls
// inside the room): a cell lies in S iff its four corners lie in one of them. In the convex
// room every one of the 75 × 50 cells lies in Q.
TEST(CellMeasure, FirstSensingMatchesTheCornerCountOnAConvexRoom) {
  const MapIndices indices(library_map("convex_15x10"));
  RunConfig c = convex_run(0.2);
  c.t_max = 1;
  const ExplorationResult r = run_discrete(c, indices, c.start);
  const Ring first = indices.visibility().limited_visibility_polygon(c.start[0], c.sensing_range,
                                                                     c.sagitta);
  const Ring second = indices.visibility().limited_visibility_polygon(c.start[1], c.sensing_range,
                                                                      c.sagitta);
  const auto inside = [](const Ring& ring, Vec2 q) {  // convex, counter-clockwise or not
    double sign = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      const double cross = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
      if (cross == 0.0) continue;
      if (sign == 0.0) sign = cross;
      if ((cross > 0) != (sign > 0)) return false;
    }
    return true;
  };
  int covered = 0;
  for (int row = 0; row < 50; ++row) {
    for (int col = 0; col < 75; ++col) {
      bool in_first = true, in_second = true;
      for (const Vec2 corner : {Vec2{0.2 * col, 0.2 * row}, Vec2{0.2 * (col + 1), 0.2 * row},
                                Vec2{0.2 * col, 0.2 * (row + 1)},
                                Vec2{0.2 * (col + 1), 0.2 * (row + 1)}}) {
        in_first = in_first && inside(first, corner);
        in_second = in_second && inside(second, corner);
      }
      covered += in_first || in_second;
    }
  }
  ASSERT_FALSE(r.trace.samples.empty());
  EXPECT_DOUBLE_EQ(r.trace.samples.front().explored_fraction, covered / 3750.0);
  EXPECT_GT(covered, 2 * 250);  // two disks of π·2² ≈ 12.6 m² hold > 250 cells each
}

// The measure changes what the trace reports, never the motion: the same positions at every
// sample, the measured fraction at most the exact one (in the convex room the cells tile Q),
// and the same end (the run ends on |S|/|Q|).
TEST(CellMeasure, APureMeasurementThatLagsTheExactFraction) {
  const MapIndices indices(library_map("convex_15x10"));
  RunConfig exact = convex_run(0.0);
  exact.t_max = 400;
  exact.target_fraction = 0.999;
  RunConfig cells = exact;
  cells.measure_cell = 0.2;
  const ExplorationResult a = run_discrete(exact, indices, exact.start);
  const ExplorationResult b = run_discrete(cells, indices, cells.start);
  ASSERT_EQ(a.trace.samples.size(), b.trace.samples.size());
  bool lagged = false;
  for (std::size_t k = 0; k < a.trace.samples.size(); ++k) {
    const TraceSample& sa = a.trace.samples[k];
    const TraceSample& sb = b.trace.samples[k];
    EXPECT_EQ(sa.robots[0].position.x, sb.robots[0].position.x);
    EXPECT_EQ(sa.robots[1].position.y, sb.robots[1].position.y);
    EXPECT_LE(sb.explored_fraction, sa.explored_fraction + 1e-12) << "t = " << sa.t;
    lagged = lagged || sb.explored_fraction < sa.explored_fraction - 0.01;
  }
  EXPECT_TRUE(lagged);
  EXPECT_EQ(a.trace.final_time, b.trace.final_time);
  ASSERT_TRUE(a.trace.milestones[0] && b.trace.milestones[0]);
  EXPECT_GE(*b.trace.milestones[0], *a.trace.milestones[0]);
  EXPECT_EQ(b.trace.samples.back().explored_fraction, 1.0);
}

}  // namespace
}  // namespace dcv
