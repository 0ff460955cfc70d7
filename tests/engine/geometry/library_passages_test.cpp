// δ_split and δ_max (Cor. 2.2, Thm 4.6, eq. 4.9) of every map in maps/library/, loaded from
// file through dcv::load_map, so the normalised vertex order, start vertex and orientation of
// the loaded rings are what gets analysed (not the inline copies of geometry_test_maps.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "dcv/engine/geometry/contraction.h"
#include "dcv/maps/map_io.h"

namespace dcv {
namespace {

constexpr double kExact = 1e-9;  // the medial-axis answers are exact up to double rounding

/// Generous time budget for one analyse_passages call on a library map (measured: ~2 ms in
/// Release; exact constructions with CORE::Expr took 2–14 s here). Catches that regression
/// without being sensitive to a loaded CI machine.
constexpr double kBudgetSeconds = 1.0;

std::filesystem::path library_file(const std::string& name) {
  return std::filesystem::path(DCV_SOURCE_DIR) / "maps" / "library" / (name + ".json");
}

PassageAnalysis timed_analysis(const PolygonMap& map, const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  PassageAnalysis result = analyse_passages(map);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_LT(elapsed.count(), kBudgetSeconds) << name;
  return result;
}

PassageAnalysis analyse_file(const std::string& name) {
  return timed_analysis(load_map(library_file(name)), name);
}

TEST(PassagesLibraryFile, EveryLibraryMapIsCovered) {
  // Adding a map to maps/library/ must come with its known answer below.
  const std::set<std::string> known = {"convex_15x10",       "epuck_lab_1x1",
                                       "four_rooms_15x10",   "narrow_passage_0.6",
                                       "one_obstacle_10x6",  "passage_1.2",
                                       "obstacle_field_15x10"};
  std::set<std::string> found;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(DCV_SOURCE_DIR) / "maps" / "library")) {
    if (entry.path().extension() == ".json") found.insert(entry.path().stem().string());
  }
  EXPECT_EQ(found, known);
}

TEST(PassagesLibraryFile, Convex) {
  const PassageAnalysis p = analyse_file("convex_15x10");
  EXPECT_FALSE(p.delta_split.has_value());
  EXPECT_NEAR(p.delta_max, 5.0, kExact);
}

TEST(PassagesLibraryFile, FourRooms) {
  const PassageAnalysis p = analyse_file("four_rooms_15x10");
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.narrowest_passage(), 3.0, kExact);
  // Disk on a doorway's axis touching the far wall and both jambs: (1.5² + 4.9²)/(2·4.9).
  EXPECT_NEAR(p.delta_max, (1.5 * 1.5 + 4.9 * 4.9) / (2 * 4.9), kExact);
}

TEST(PassagesLibraryFile, NarrowPassage06) {
  const PassageAnalysis p = analyse_file("narrow_passage_0.6");
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.narrowest_passage(), 0.6, kExact);
  EXPECT_NEAR(p.delta_max, (3.9 * 3.9 + 0.3 * 0.3) / (2 * 3.9), kExact);
}

TEST(PassagesLibraryFile, Passage12) {
  const PassageAnalysis p = analyse_file("passage_1.2");
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.narrowest_passage(), 1.2, kExact);
  EXPECT_NEAR(p.delta_max, (3.9 * 3.9 + 0.6 * 0.6) / (2 * 3.9), kExact);
}

TEST(PassagesLibraryFile, OneObstacle) {
  const PassageAnalysis p = analyse_file("one_obstacle_10x6");
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 1.0, kExact);
  EXPECT_NEAR(p.delta_max, 2.0, kExact);
}

// [0,1]² around an L-shaped obstacle (bars [0.3,0.4]×[0.3,0.7] and [0.3,0.7]×[0.3,0.4]).
// The left and bottom corridors and the strips above and right of the L's arms are 0.3 wide
// (clearance 0.15 on their mid-lines). Above δ = 0.15 the top-right room stays (largest disk
// centred at (0.7, 0.7), radius 0.3, touching both walls and both arms) and three corner
// pockets split off — top-left, bottom-left, bottom-right — each bounded by two walls and an
// obstacle corner 0.3 from both: its largest clearance t solves t = √2 (0.3 − t), so
// t = 0.3 (2 − √2) ≈ 0.1757.
TEST(PassagesLibraryFile, EpuckLab) {
  const PolygonMap map = load_map(library_file("epuck_lab_1x1"));
  const PassageAnalysis p = timed_analysis(map, "epuck_lab_1x1");
  ASSERT_TRUE(p.delta_split.has_value());
  EXPECT_NEAR(*p.delta_split, 0.15, kExact);
  EXPECT_NEAR(p.delta_max, 0.3, kExact);

  const double pocket = 0.3 * (2.0 - std::sqrt(2.0));
  EXPECT_EQ(count_contraction_components(map, 0.14), 1);
  EXPECT_EQ(count_contraction_components(map, 0.16), 4);
  EXPECT_EQ(count_contraction_components(map, pocket - 1e-6), 4);
  EXPECT_EQ(count_contraction_components(map, pocket + 1e-6), 1);
  EXPECT_EQ(count_contraction_components(map, 0.3 - 1e-6), 1);
  EXPECT_EQ(count_contraction_components(map, 0.3 + 1e-6), 0);
}

/// Distance between two rings (closed polylines), by brute force over their edges.
double ring_gap(const Ring& a, const Ring& b) {
  const auto point_segment = [](Vec2 p, Vec2 s, Vec2 e) {
    const Vec2 d = e - s;
    const double t = std::clamp(dot(p - s, d) / dot(d, d), 0.0, 1.0);
    return distance(p, s + t * d);
  };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 a0 = a[i], a1 = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Vec2 b0 = b[j], b1 = b[(j + 1) % b.size()];
      best = std::min({best, point_segment(a0, b0, b1), point_segment(a1, b0, b1),
                       point_segment(b0, a0, a1), point_segment(b1, a0, a1)});
    }
  }
  return best;
}

// The generated obstacle field (scripts/make_obstacle_field.py): no closed form, but the
// narrowest passage where Q_δ splits is a gap between two of its 13 rings (no three
// obstacles close in on one point here), at least the smallest gap, and 2δ_max ≥ it.
TEST(PassagesLibraryFile, ObstacleField) {
  const PolygonMap map = load_map(library_file("obstacle_field_15x10"));
  const PassageAnalysis p = timed_analysis(map, "obstacle_field_15x10");
  ASSERT_TRUE(p.delta_split.has_value());
  std::vector<Ring> rings{map.boundary};
  rings.insert(rings.end(), map.obstacles.begin(), map.obstacles.end());
  std::vector<double> gaps;
  for (std::size_t a = 0; a < rings.size(); ++a) {
    for (std::size_t b = a + 1; b < rings.size(); ++b) gaps.push_back(ring_gap(rings[a], rings[b]));
  }
  const double narrowest = *p.narrowest_passage();
  EXPECT_GE(narrowest, *std::min_element(gaps.begin(), gaps.end()) - kExact);
  double nearest = std::numeric_limits<double>::infinity();
  for (const double g : gaps) nearest = std::min(nearest, std::abs(g - narrowest));
  EXPECT_LT(nearest, 1e-6) << "narrowest passage " << narrowest << " is no gap between rings";
  EXPECT_GE(2.0 * p.delta_max, narrowest);
}

}  // namespace
}  // namespace dcv
