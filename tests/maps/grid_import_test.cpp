#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"

namespace dcv {
namespace {

const std::filesystem::path kGridData = std::filesystem::path(DCV_SOURCE_DIR) / "tests" / "data" / "grids";

std::size_t total_vertices(const PolygonMap& m) {
  std::size_t n = m.boundary.size();
  for (const Ring& o : m.obstacles) n += o.size();
  return n;
}

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dcv_grid_import_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                    "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(GridImport, HandMadeAsciiGridIsReproducedExactly) {
  // Two 2×3 rooms joined by a one-cell door; by hand (cells of 0.5 m):
  // outline (1,1) (3,1) (3,2) (4,2) (4,1) (6,1) (6,4) (4,4) (4,3) (3,3) (3,4) (1,4) in cells,
  // 13 free cells = 3.25 m².
  const std::string grid =
      "#######\n"
      "#..#..#\n"
      "#.....#\n"
      "#..#..#\n"
      "#######\n";
  const PolygonMap m = grid_to_map(parse_ascii_grid(grid, "rooms.txt", 0.5));
  EXPECT_EQ(m.name, "rooms");
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_EQ(m.boundary, (Ring{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.0}, {2.0, 1.0}, {2.0, 0.5}, {3.0, 0.5},
                              {3.0, 2.0}, {2.0, 2.0}, {2.0, 1.5}, {1.5, 1.5}, {1.5, 2.0}, {0.5, 2.0}}));
  EXPECT_DOUBLE_EQ(free_area(m), 3.25);
}

// Opening with k × k blocks: a free cell stays iff an all-free k × k block covers it.
TEST(GridImport, OpeningRemovesFeaturesNarrowerThanTheBlockAndKeepsTheRest) {
  // A 4 × 4 room (bottom) with a one-cell slit three cells deep and a two-cell-wide bay.
  const std::string text =
      "#.#..#\n"
      "#.#..#\n"
      "#.#..#\n"
      "#....#\n"
      "#....#\n"
      "#....#\n"
      "#....#\n";
  OccupancyGrid g = parse_ascii_grid(text, "slit.txt", 1.0);
  EXPECT_EQ(open_free_cells(g, 1), 0);  // k ≤ 1: nothing to do
  EXPECT_EQ(open_free_cells(g, 2), 3);  // the slit; the 2-wide bay stays
  long free_cells = 0;
  for (const GridCell c : g.cells) free_cells += c == GridCell::kFree ? 1 : 0;
  EXPECT_EQ(free_cells, 16 + 6);
  OccupancyGrid wide = parse_ascii_grid(text, "slit.txt", 1.0);
  EXPECT_EQ(open_free_cells(wide, 3), 3 + 6);  // the bay is narrower than 3 cells too
  // Through grid_to_map: the same with min_width in metres, and a note.
  std::vector<std::string> notes;
  GridImportOptions options;
  options.min_width = 0.2;  // 2 cells of 0.1 m
  const PolygonMap m = grid_to_map(parse_ascii_grid(text, "slit.txt", 0.1), options, &notes);
  EXPECT_NEAR(free_area(m), 22 * 0.01, 1e-12);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("removed 3 free cells"), std::string::npos) << notes[0];
}

// Two rooms that share one corner cell: room A (3 × 3, bottom left) and room B (4 × 4, top
// right) overlap in cell (2, 2). Every cell lies in an all-free 2 × 2 block, so the opening
// keeps all 24 cells, and they are one 4-connected component; but no chain of 2 × 2 blocks
// one cell apart joins A to B (the neck is one cell wide), so they are two parts.
TEST(GridImport, BlockPartsSeparateRoomsJoinedOnlyThroughANarrowerNeck) {
  const std::string text =
      "##....\n"
      "##....\n"
      "##....\n"
      "......\n"
      "...###\n"
      "...###\n";
  OccupancyGrid g = parse_ascii_grid(text, "neck.txt", 1.0);
  OccupancyGrid opened = g;
  EXPECT_EQ(open_free_cells(opened, 2), 0);
  const BlockParts parts = block_parts(g, 2);
  ASSERT_EQ(parts.cells.size(), 2u);
  EXPECT_EQ(parts.cells[0], 9);   // A: its first block is at the bottom
  EXPECT_EQ(parts.cells[1], 16);  // B
  EXPECT_EQ(part_covering(parts, 0, 0), 0);
  EXPECT_EQ(part_covering(parts, 2, 2), 1);  // the shared cell: the larger part
  EXPECT_EQ(part_covering(parts, 5, 0), -1);
  OccupancyGrid b = g;
  EXPECT_EQ(keep_block_part(b, parts, 1), 8);  // A without the shared cell
  // A 1 × 1 block never separates anything: one part, the whole component.
  EXPECT_EQ(block_parts(g, 1).cells, std::vector<long>{24});

  GridImportOptions options;
  options.min_width = 2.0;
  std::vector<std::string> notes;
  const PolygonMap m = grid_to_map(g, options, &notes);
  EXPECT_EQ(m.boundary, (Ring{{2, 2}, {6, 2}, {6, 6}, {2, 6}}));
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[1].find("2 parts joined only through necks narrower than 2 m (areas 9, 16 m\u00b2)"),
            std::string::npos)
      << notes[1];
  options.component = ComponentChoice::kContainingPoint;
  options.point = {0.5, 0.5};
  EXPECT_EQ(grid_to_map(g, options).boundary, (Ring{{0, 0}, {3, 0}, {3, 3}, {0, 3}}));
  options.point = {5.5, 0.5};  // an occupied cell
  EXPECT_THROW(grid_to_map(g, options), InputError);
  options.component = ComponentChoice::kRequireSingle;
  try {
    grid_to_map(g, options);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 separate parts at least min-width wide"),
              std::string::npos)
        << e.what();
  }
  // Wider than every feature: an error, not an empty map.
  options.component = ComponentChoice::kLargest;
  options.min_width = 5.0;
  EXPECT_THROW(grid_to_map(g, options), InputError);
}

TEST(GridImport, OpeningCellsRoundUpAndRejectImpossibleWidths) {
  EXPECT_EQ(opening_cells(0.0, 0.05), 0);
  EXPECT_EQ(opening_cells(0.1, 0.05), 2);  // 2.0000000000000004 cells in doubles
  EXPECT_EQ(opening_cells(0.2, 0.05), 4);
  EXPECT_EQ(opening_cells(0.11, 0.05), 3);
  EXPECT_EQ(opening_cells(0.01, 0.05), 1);
  EXPECT_THROW(opening_cells(-0.1, 0.05), InputError);
  EXPECT_THROW(opening_cells(std::numeric_limits<double>::infinity(), 0.05), InputError);
  EXPECT_THROW(opening_cells(1000.0, 0.05), InputError);  // 20000 cells
}

TEST(GridImport, InteriorObstacleBecomesAHoleAndCollinearVerticesMerge) {
  const std::string grid =
      ".....\n"
      ".##..\n"
      ".##..\n"
      ".....\n";
  const PolygonMap m = grid_to_map(parse_ascii_grid(grid, "hole.txt", 1.0));
  EXPECT_EQ(m.boundary, (Ring{{0, 0}, {5, 0}, {5, 4}, {0, 4}}));
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_EQ(m.obstacles[0].size(), 4u);
  EXPECT_DOUBLE_EQ(free_area(m), 16.0);
  EXPECT_LT(signed_area(m.obstacles[0]), 0.0);
}

TEST(GridImport, DiagonalObstacleCellsGiveOnePinchedHole) {
  const std::string grid =
      "....\n"
      ".#..\n"
      "..#.\n"
      "....\n";
  std::vector<std::string> notes;
  const PolygonMap m = grid_to_map(parse_ascii_grid(grid, "diag.txt", 1.0), {}, &notes);
  ASSERT_EQ(m.obstacles.size(), 1u);
  const Ring& hole = m.obstacles[0];
  EXPECT_EQ(hole.size(), 8u);
  EXPECT_EQ(std::count(hole.begin(), hole.end(), Vec2{2, 2}), 2);  // the pinch
  EXPECT_DOUBLE_EQ(free_area(m), 14.0);
  EXPECT_EQ(total_vertices(m), 12u);
  // Normalised output is a fixed point.
  EXPECT_EQ(map_to_json(parse_map(map_to_json(m), "again")), map_to_json(m));
}

TEST(GridImport, ObstacleCellTouchingTheOutsideAtACornerIsFoldedIntoTheBoundary) {
  const std::string grid =
      "...\n"
      ".#.\n"
      "#..\n";
  const PolygonMap m = grid_to_map(parse_ascii_grid(grid, "corner.txt", 1.0));
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_DOUBLE_EQ(free_area(m), 7.0);
  EXPECT_EQ(std::count(m.boundary.begin(), m.boundary.end(), Vec2{1, 1}), 2);
  EXPECT_EQ(map_to_json(parse_map(map_to_json(m), "again")), map_to_json(m));
}

TEST(GridImport, FreeCellsMeetingAtACornerAreSeparateComponents) {
  const OccupancyGrid g = parse_ascii_grid(".#\n#.\n", "two.txt", 1.0);
  std::vector<std::string> notes;
  const PolygonMap largest = grid_to_map(g, {}, &notes);
  EXPECT_DOUBLE_EQ(free_area(largest), 1.0);
  EXPECT_EQ(largest.boundary, (Ring{{1, 0}, {2, 0}, {2, 1}, {1, 1}}));  // first in row order
  ASSERT_EQ(notes.size(), 1u);
  GridImportOptions pick;
  pick.component = ComponentChoice::kContainingPoint;
  pick.point = {0.5, 1.5};
  EXPECT_EQ(grid_to_map(g, pick).boundary, (Ring{{0, 1}, {1, 1}, {1, 2}, {0, 2}}));
  pick.point = {1.5, 1.5};
  EXPECT_THROW(grid_to_map(g, pick), InputError);
  GridImportOptions single;
  single.component = ComponentChoice::kRequireSingle;
  try {
    grid_to_map(g, single);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 separate components (areas 1, 1 m\u00b2)"), std::string::npos);
  }
}

TEST(GridImport, LargestComponentIsKept) {
  const PolygonMap m = grid_to_map(parse_ascii_grid("..#...\n..#...\n", "g.txt", 2.0));
  EXPECT_DOUBLE_EQ(free_area(m), 6 * 4.0);
  EXPECT_EQ(m.boundary, (Ring{{6, 0}, {12, 0}, {12, 4}, {6, 4}}));
}

TEST(GridImport, PseudoRandomGridsGiveTheExactCellAreaAndAFixedPoint) {
  // Cross-check against counting: the kept component's area is its cell count times the
  // cell area, whatever touching and diagonal contacts the random obstacles make.
  unsigned state = 12345;
  auto next = [&] { return (state = state * 1103515245u + 12345u) >> 16; };
  for (int trial = 0; trial < 6; ++trial) {
    const int w = 30, h = 24;
    std::string text;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) text += (next() % 100 < 30) ? '#' : '.';
      text += '\n';
    }
    const OccupancyGrid g = parse_ascii_grid(text, "random.txt", 0.25);
    // Largest 4-connected component by flood fill, counted independently.
    std::vector<int> seen(g.cells.size(), 0);
    long best = 0;
    for (std::size_t s0 = 0; s0 < g.cells.size(); ++s0) {
      if (g.cells[s0] != GridCell::kFree || seen[s0]) continue;
      long count = 0;
      std::vector<std::size_t> todo{s0};
      seen[s0] = 1;
      while (!todo.empty()) {
        const std::size_t c = todo.back();
        todo.pop_back();
        ++count;
        const int i = static_cast<int>(c % w), j = static_cast<int>(c / w);
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int ni = i + di[k], nj = j + dj[k];
          if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
          const std::size_t n = static_cast<std::size_t>(nj * w + ni);
          if (g.cells[n] == GridCell::kFree && !seen[n]) seen[n] = 1, todo.push_back(n);
        }
      }
      best = std::max(best, count);
    }
    const PolygonMap m = grid_to_map(g);
    EXPECT_DOUBLE_EQ(free_area(m), static_cast<double>(best) * 0.0625) << "trial " << trial;
    EXPECT_EQ(map_to_json(parse_map(map_to_json(m), "again")), map_to_json(m)) << "trial " << trial;
  }
}

TEST(GridImport, AsciiErrorsNameLineAndColumn) {
  try {
    parse_ascii_grid("...\n.x.\n", "bad.txt", 1.0);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "bad.txt: line 2, column 2: unexpected character 'x' (use '#' for an obstacle cell, '.' for a free cell)");
  }
  EXPECT_THROW(parse_ascii_grid("...\n..\n", "ragged.txt", 1.0), InputError);
  EXPECT_THROW(parse_ascii_grid("...\n", "res.txt", 0.0), InputError);
  EXPECT_THROW(grid_to_map(parse_ascii_grid("###\n", "full.txt", 1.0)), InputError);
}

// A 5×4 image (first row = top): 0 occupied, 254 free, 205 unknown (p = 50/255 ≈ 0.19608).
const char* kPixels[4][5] = {{"0", "0", "0", "0", "0"},
                             {"0", "254", "254", "205", "0"},
                             {"0", "254", "254", "254", "0"},
                             {"0", "0", "0", "0", "0"}};

std::string pgm(bool binary) {
  std::string s = binary ? "P5\n# made by the test\n5 4\n255\n" : "P2\n5 4\n# comment\n255\n";
  for (const auto& row : kPixels) {
    for (const char* v : row) {
      if (binary) {
        s += static_cast<char>(std::stoi(v));
      } else {
        s += std::string(v) + " ";
      }
    }
    if (!binary) s += "\n";
  }
  return s;
}

std::filesystem::path write_ros_map(const std::filesystem::path& dir, const std::string& name,
                                    bool binary, const std::string& extra) {
  std::ofstream(dir / (name + ".pgm"), std::ios::binary) << pgm(binary);
  const auto yaml = dir / (name + ".yaml");
  std::ofstream(yaml) << "image: " << name << ".pgm  # relative to this file\n"
                      << "resolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n" << extra;
  return yaml;
}

TEST(GridImport, RosMapHonoursResolutionOriginThresholdsAndNegate) {
  const auto dir = scratch_dir();
  // Default thresholds (0.65 / 0.196): free = 5 cells, an L; 205 is unknown.
  for (bool binary : {true, false}) {
    const PolygonMap m = import_ros_map(
        write_ros_map(dir, binary ? "p5" : "p2", binary, "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n"));
    EXPECT_NEAR(free_area(m), 5 * 0.05 * 0.05, 1e-15);
    EXPECT_EQ(m.boundary.size(), 6u);
    EXPECT_TRUE(m.obstacles.empty());
    const auto [xmin, xmax] = std::minmax_element(m.boundary.begin(), m.boundary.end(),
                                                  [](Vec2 a, Vec2 b) { return a.x < b.x; });
    const auto [ymin, ymax] = std::minmax_element(m.boundary.begin(), m.boundary.end(),
                                                  [](Vec2 a, Vec2 b) { return a.y < b.y; });
    EXPECT_DOUBLE_EQ(xmin->x, -1.0 + 1 * 0.05);
    EXPECT_DOUBLE_EQ(xmax->x, -1.0 + 4 * 0.05);
    EXPECT_DOUBLE_EQ(ymin->y, 2.0 + 1 * 0.05);
    EXPECT_DOUBLE_EQ(ymax->y, 2.0 + 3 * 0.05);
  }
  // free_thresh 0.2: the 205 pixel (p ≈ 0.196) becomes free: a 3×2 rectangle.
  const PolygonMap wider = import_ros_map(write_ros_map(dir, "t", true, "occupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  EXPECT_NEAR(free_area(wider), 6 * 0.0025, 1e-15);
  EXPECT_EQ(wider.boundary.size(), 4u);
  // negate: black is free; 254 and 205 are occupied: a frame around a 3×2 hole.
  const PolygonMap negated = import_ros_map(write_ros_map(dir, "n", false, "negate: 1\n"));
  EXPECT_NEAR(free_area(negated), 14 * 0.0025, 1e-15);
  EXPECT_EQ(negated.boundary.size(), 4u);
  ASSERT_EQ(negated.obstacles.size(), 1u);
  EXPECT_EQ(negated.obstacles[0].size(), 4u);
  std::filesystem::remove_all(dir);
}

TEST(GridImport, RosErrorsNameTheLine) {
  const auto dir = scratch_dir();
  try {
    import_ros_map(write_ros_map(dir, "bad", true, "negate: maybe\n"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml: line 4: negate: expected 0 or 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(import_ros_map(write_ros_map(dir, "yaw", true, "").parent_path() / "missing.yaml"), InputError);
  std::ofstream(dir / "short.pgm", std::ios::binary) << "P5 5 4 255\n\x01\x02";
  EXPECT_THROW(parse_pgm("P5 5 4 255\n\x01\x02", "short.pgm", 1.0, {}, 0.65, 0.196, false), InputError);
  EXPECT_THROW(parse_pgm("P6 5 4 255\n", "color.ppm", 1.0, {}, 0.65, 0.196, false), InputError);
  std::filesystem::remove_all(dir);
}

TEST(GridImport, PgmPixelValuesAreNonNegativeIntegers) {
  try {
    parse_pgm("P2 2 1 255\n0 -5\n", "neg.pgm", 1.0, {}, 0.65, 0.196, false);
    ADD_FAILURE() << "a negative pixel was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "neg.pgm: pixel (row 0, column 1): expected a pixel value (a non-negative integer)");
  }
}

TEST(GridImport, RosKeysBeyondTheSevenAreIgnoredWithANote) {
  // nav2's maps carry map_type; map_server ignores keys it does not use, and so do we.
  const std::filesystem::path yaml = kGridData / "room_map_type.yaml";
  std::vector<std::string> notes;
  const PolygonMap m = import_ros_map(yaml, {}, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "line 9: map_type: unknown key ignored");
  // 8 × 6 interior cells, a 2 × 2 pillar; the 205 pixel is free with free_thresh 0.25.
  EXPECT_NEAR(free_area(m), 44 * 0.05 * 0.05, 1e-12);
  ASSERT_EQ(m.obstacles.size(), 1u);
  const RosMapYaml y = parse_ros_yaml("image: a.pgm\nresolution: 1\nfoo: [1, 2]\nbar: x\n", "k.yaml");
  EXPECT_EQ(y.image, "a.pgm");  // no notes wanted: none collected, nothing thrown
}

TEST(GridImport, RosYamlLimits) {
  auto error_of = [](const std::string& yaml) {
    try {
      parse_ros_yaml(yaml, "l.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error_of("image: a.pgm\nresolution: 1e999\n"),
            "l.yaml: line 2: resolution: expected a number, got \"1e999\"");
  EXPECT_EQ(error_of("image: a.pgm\nresolution: nan\n"),
            "l.yaml: line 2: resolution: expected a number, got \"nan\"");
  EXPECT_EQ(error_of("image: a.pgm\nresolution: -0.05\n"),
            "l.yaml: line 2: resolution must be a positive number of metres per cell");
  EXPECT_EQ(error_of("image: a.pgm\nresolution: 0.05\norigin: [1e300, 0, 0]\n"),
            "l.yaml: line 3: origin: lies outside the supported coordinate range |x|, |y| <= 1e6 m");
  EXPECT_EQ(error_of("image: a.pgm\nresolution: 0.05\norigin: [inf, 0, 0]\n"),
            "l.yaml: line 3: origin: expected [x, y, yaw] of numbers");
  // The image is read through the same reader as a file would be, from memory here.
  const OccupancyGrid g = parse_ros_map(
      "image: mem.pgm\nresolution: 0.5\n", "mem.yaml",
      [](const std::string& image) { return RosImage{image, "P2 2 1 255\n254 0\n"}; });
  EXPECT_EQ(g.width, 2);
  EXPECT_EQ(g.at(0, 0), GridCell::kFree);
  EXPECT_EQ(g.at(1, 0), GridCell::kOccupied);
}

}  // namespace
}  // namespace dcv
