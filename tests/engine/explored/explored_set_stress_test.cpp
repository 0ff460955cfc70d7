// Seeded stress of the mapping update S ← S ∪ V*_r(p): random sensing positions on the library
// maps and on generated obstacle fields, the invariants checked after every update:
// S ⊆ Q (|S| ≤ |Q|, every frontier segment's midpoint strictly inside Q, decided exactly),
// |S| never decreases, the sensing position itself is explored, and the set is valid.
// DCV_STRESS_UPDATES (default 300 per map) sets the length for longer local runs
// (docs/testing.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/generated_maps.h"
#include "dcv/maps/map_io.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

int updates_per_map() {
  const char* v = std::getenv("DCV_STRESS_UPDATES");
  return v != nullptr ? std::max(1, std::atoi(v)) : 300;
}

Vec2 random_point_in(const VisibilityIndex& q, const Ring& boundary, std::mt19937_64& rng) {
  double x0 = boundary.front().x, x1 = x0, y0 = boundary.front().y, y1 = y0;
  for (Vec2 v : boundary) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  while (true) {
    const Vec2 p{ux(rng), uy(rng)};
    if (q.locate(p) == Side::kInside) return p;
  }
}

void stress(const PolygonMap& map, std::uint64_t seed) {
  const VisibilityIndex q(map);
  ExploredSet s(map);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> range(0.5, 3.0);
  // A walk with occasional jumps: consecutive polygons overlap (the closed loop's case) and
  // far ones meet old pieces at arbitrary angles.
  Vec2 p = random_point_in(q, map.boundary, rng);
  double previous = 0.0;
  const int n = updates_per_map();
  for (int k = 0; k < n; ++k) {
    if (k % 10 == 9) {
      p = random_point_in(q, map.boundary, rng);
    } else {
      const Vec2 next = random_point_in(q, map.boundary, rng);
      const Vec2 step = 0.05 * (next - p);
      if (q.locate(p + step) == Side::kInside && q.visibility_side(p, p + step) == Side::kInside) {
        p = p + step;
      }
    }
    s.add(q.limited_visibility_polygon(p, range(rng), 0.05));
    const std::string where = map.name + " seed " + std::to_string(seed) + " update " +
                              std::to_string(k) + " at (" + std::to_string(p.x) + ", " +
                              std::to_string(p.y) + ")";
    ASSERT_TRUE(s.is_valid()) << where << ": " << s.validity_diagnostic();
    ASSERT_GE(s.explored_area(), previous) << where;
    ASSERT_LE(s.explored_area(), s.free_area()) << where;
    ASSERT_NE(s.locate(p), Side::kOutside) << where;
    for (const Polyline& line : s.frontier()) {
      for (std::size_t j = 1; j < line.size(); ++j) {
        ASSERT_EQ(q.locate(0.5 * (line[j - 1] + line[j])), Side::kInside) << where;
      }
    }
    previous = s.explored_area();
  }
}

TEST(ExploredSetStress, LibraryMaps) {
  for (const char* name : {"convex_15x10", "four_rooms_15x10", "passage_1.2", "one_obstacle_10x6",
                           "narrow_passage_0.6"}) {
    stress(test::library_map(name), 7);
  }
}

TEST(ExploredSetStress, GeneratedObstacleFields) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    stress(make_obstacle_field(20, 20, 4, 4, static_cast<int>(3 + seed), seed), seed);
  }
}

}  // namespace
}  // namespace dcv
