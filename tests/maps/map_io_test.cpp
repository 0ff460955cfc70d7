#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"

namespace dcv {
namespace {

const std::filesystem::path kSource = DCV_SOURCE_DIR;
const std::filesystem::path kLibrary = kSource / "maps" / "library";
const std::filesystem::path kCorpus = kSource / "tests" / "data" / "maps";

bool same_geometry(const PolygonMap& a, const PolygonMap& b) {
  return a.boundary == b.boundary && a.obstacles == b.obstacles && a.start == b.start;
}

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dcv_map_io_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                    "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

void expect_normalised_orientation(const PolygonMap& m) {
  EXPECT_GT(signed_area(m.boundary), 0.0);
  for (const Ring& o : m.obstacles) EXPECT_LT(signed_area(o), 0.0);
}

struct LibraryCase {
  const char* file;
  double area;
  std::size_t boundary_vertices;
  std::vector<std::size_t> obstacle_vertices;
  std::size_t starts;
};

class LibraryMap : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(LibraryMap, LoadsWithKnownAreaAndVertexCounts) {
  const LibraryCase& c = GetParam();
  std::vector<std::string> notes;
  const PolygonMap m = load_map(kLibrary / c.file, &notes);
  EXPECT_TRUE(notes.empty()) << notes.front();
  EXPECT_EQ(m.name + ".json", c.file);
  EXPECT_FALSE(m.description.empty());
  EXPECT_FALSE(m.source.empty());
  EXPECT_NEAR(free_area(m), c.area, 1e-9);
  EXPECT_EQ(m.boundary.size(), c.boundary_vertices);
  ASSERT_EQ(m.obstacles.size(), c.obstacle_vertices.size());
  for (std::size_t k = 0; k < m.obstacles.size(); ++k) EXPECT_EQ(m.obstacles[k].size(), c.obstacle_vertices[k]);
  EXPECT_EQ(m.start.size(), c.starts);
  expect_normalised_orientation(m);
}

TEST_P(LibraryMap, RoundTripsExactlyAndIdempotently) {
  const PolygonMap m = load_map(kLibrary / GetParam().file);
  const std::string text = map_to_json(m);
  const PolygonMap again = parse_map(text, "again");
  EXPECT_TRUE(same_geometry(m, again));
  EXPECT_EQ(m.name, again.name);
  EXPECT_EQ(m.description, again.description);
  EXPECT_EQ(m.source, again.source);
  EXPECT_EQ(map_to_json(again), text);
}

INSTANTIATE_TEST_SUITE_P(
    Library, LibraryMap,
    ::testing::Values(LibraryCase{"convex_15x10.json", 150.0, 4, {}, 3},
                      LibraryCase{"four_rooms_15x10.json", 147.44, 20, {12}, 3},
                      LibraryCase{"narrow_passage_0.6.json", 32.0 - 2 * 0.2 * 1.7, 12, {}, 1},
                      LibraryCase{"passage_1.2.json", 32.0 - 2 * 0.2 * 1.4, 12, {}, 2},
                      LibraryCase{"one_obstacle_10x6.json", 60.0 - 4.0, 4, {4}, 1},
                      LibraryCase{"epuck_lab_1x1.json", 1.0 - (0.4 * 0.1 + 0.1 * 0.3), 4, {6}, 2}),
    // Test names by map file (Library/LibraryMap.…/four_rooms_15x10), not by parameter bytes.
    [](const ::testing::TestParamInfo<LibraryCase>& info) {
      std::string name = std::filesystem::path(info.param.file).stem().string();
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

TEST(MapIo, EitherOrientationIsAcceptedAndNormalised) {
  const PolygonMap m = parse_map(R"({"boundary": [[0,0],[0,6],[10,6],[10,0]],
      "obstacles": [[[4,2],[6,2],[6,4],[4,4]]]})", "cw.json");
  expect_normalised_orientation(m);
  EXPECT_EQ(m.name, "cw");
  EXPECT_EQ(m.boundary, (Ring{{10, 0}, {10, 6}, {0, 6}, {0, 0}}));
  EXPECT_EQ(m.obstacles[0], (Ring{{4, 4}, {6, 4}, {6, 2}, {4, 2}}));
}

TEST(MapIo, FullDoublePrecisionRoundTrips) {
  PolygonMap m;
  m.name = "precise";
  const double a = 0.1 + 0.2, b = 1.0 / 3.0;
  m.boundary = {{0, 0}, {a * 10, 0}, {a * 10, b * 9}, {0, b * 9}};
  m.start = {{b, a}};
  const PolygonMap back = parse_map(map_to_json(m), "precise.json");
  EXPECT_EQ(back.boundary, normalise_map(m, "m").boundary);
  EXPECT_EQ(back.start, m.start);
}

TEST(MapIo, OverlappingTouchingAndDiagonalObstaclesMergeExactly) {
  std::vector<std::string> notes;
  const PolygonMap m = load_map(kCorpus / "overlapping_obstacles.json", &notes);
  // [2,5]² ∪ [4,7]² ∪ [7,8]²: 9 + 9 − 1 + 1, the last one touching at the corner (7,7).
  EXPECT_DOUBLE_EQ(free_area(m), 100.0 - 18.0);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_EQ(m.obstacles[0].size(), 8u + 4u);  // 8-gon of the union, spliced square at (7,7)
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "obstacles[0], obstacles[1], obstacles[2] touch or overlap: merged into one obstacle");
  expect_normalised_orientation(m);

  const PolygonMap d = load_map(kCorpus / "diagonal_obstacles.json");
  ASSERT_EQ(d.obstacles.size(), 1u);
  EXPECT_EQ(d.obstacles[0], (Ring{{1, 1}, {1, 2}, {2, 2}, {2, 3}, {3, 3}, {3, 2}, {2, 2}, {2, 1}}));
  EXPECT_DOUBLE_EQ(free_area(d), 14.0);
}

TEST(MapIo, NestedObstacleIsMergedIntoItsContainer) {
  std::vector<std::string> notes;
  const PolygonMap m = parse_map(R"({"boundary": [[0,0],[10,0],[10,10],[0,10]],
      "obstacles": [[[3,3],[4,3],[4,4],[3,4]], [[2,2],[8,2],[8,8],[2,8]]]})", "nested", &notes);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(free_area(m), 64.0);
  ASSERT_EQ(notes.size(), 1u);
}

TEST(MapIo, ObstacleTouchingTheBoundaryIsFoldedIntoIt) {
  std::vector<std::string> notes;
  const PolygonMap m = load_map(kCorpus / "touching_boundary.json", &notes);
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_DOUBLE_EQ(free_area(m), 100.0 - 4.0 - 1.0);
  // Notch of the flush square (4 new vertices) and the triangle spliced in at (10, 8),
  // which the boundary now passes twice.
  EXPECT_EQ(m.boundary.size(), 12u);
  EXPECT_EQ(std::count(m.boundary.begin(), m.boundary.end(), Vec2{10, 8}), 2);
  EXPECT_EQ(notes.size(), 2u);
  expect_normalised_orientation(m);
}

TEST(MapIo, ComponentHoldingTheStartsIsKept) {
  std::vector<std::string> notes;
  const PolygonMap m = load_map(kCorpus / "disconnected_with_start.json", &notes);
  EXPECT_DOUBLE_EQ(free_area(m), 30.0);
  EXPECT_EQ(m.boundary, (Ring{{5, 0}, {10, 0}, {10, 6}, {5, 6}}));
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("kept the one holding the start points (area 30 m"), std::string::npos);
}

TEST(MapIo, PocketEnclosedByObstaclesIsDroppedWhenTheStartsAreOutside) {
  // Four walls around [3,7]² leave a free pocket inside them.
  std::vector<std::string> notes;
  const PolygonMap m = parse_map(R"({"boundary": [[0,0],[10,0],[10,10],[0,10]],
      "obstacles": [[[2,2],[8,2],[8,3],[2,3]], [[2,7],[8,7],[8,8],[2,8]],
                    [[2,3],[3,3],[3,7],[2,7]], [[7,3],[8,3],[8,7],[7,7]]],
      "start": [[1,1]]})", "pocket", &notes);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(free_area(m), 100.0 - 36.0);
  EXPECT_THROW(parse_map(R"({"boundary": [[0,0],[10,0],[10,10],[0,10]],
      "obstacles": [[[2,2],[8,2],[8,3],[2,3]], [[2,7],[8,7],[8,8],[2,8]],
                    [[2,3],[3,3],[3,7],[2,7]], [[7,3],[8,3],[8,7],[7,7]]],
      "start": [[1,1],[5,5]]})", "pocket"), InputError);
}

TEST(MapIo, NewIntersectionVerticesAreRoundedAndTheResultIsAFixedPoint) {
  // Two triangles whose edges cross at points with non-terminating binary coordinates.
  const std::string text = R"({"boundary": [[0,0],[10,0],[10,10],[0,10]],
      "obstacles": [[[1,1],[7,2],[2,6]], [[3,0.5],[8,5],[4,7.3]]]})";
  const PolygonMap m = parse_map(text, "tri");
  ASSERT_EQ(m.obstacles.size(), 1u);
  const PolygonMap again = parse_map(map_to_json(m), "tri2");
  EXPECT_TRUE(same_geometry(m, again));
  EXPECT_EQ(map_to_json(m), map_to_json(again));
}

TEST(MapIo, SaveMapIsAtomicAndReloadsToTheSameGeometry) {
  const auto dir = scratch_dir();
  for (const char* f : {"diagonal_obstacles.json", "touching_boundary.json", "overlapping_obstacles.json",
                        "disconnected_with_start.json", "repeated_vertex.json"}) {
    const PolygonMap m = load_map(kCorpus / f);
    const auto out = dir / f;
    save_map(m, out);
    const PolygonMap back = load_map(out);
    EXPECT_TRUE(same_geometry(m, back)) << f;
    save_map(back, out);  // overwrite in place
    EXPECT_TRUE(same_geometry(m, load_map(out))) << f;
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
    ++files;
  }
  EXPECT_EQ(files, 5u);
  EXPECT_THROW(save_map(load_map(kCorpus / "diagonal_obstacles.json"), dir / "missing" / "x.json"), InputError);
  std::filesystem::remove_all(dir);
}

/// The malformed-map corpus (tests/data/maps/README.md lists the same table).
struct CorpusCase {
  const char* file;
  bool loads;
  const char* message;  ///< substring of the error (or of the notes when it loads)
};

class Corpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(Corpus, OutcomeAndMessage) {
  const CorpusCase& c = GetParam();
  const auto file = kCorpus / c.file;
  std::vector<std::string> notes;
  if (c.loads) {
    const PolygonMap m = load_map(file, &notes);
    std::string all;
    for (const auto& n : notes) all += n + "\n";
    EXPECT_NE(all.find(c.message), std::string::npos) << all;
    expect_normalised_orientation(m);
    return;
  }
  try {
    load_map(file, &notes);
    ADD_FAILURE() << c.file << " loaded but should fail";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find(file.string() + ": "), 0u) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, Corpus,
    ::testing::Values(
        CorpusCase{"not_json.json", false, "not valid JSON: parse error at line 4, column 1"},
        CorpusCase{"missing_boundary.json", false, "boundary: required field missing"},
        CorpusCase{"mistyped_vertex.json", false, "obstacles[1][2]: expected a vertex [x, y] of two numbers"},
        CorpusCase{"too_few_vertices.json", false, "boundary: fewer than 3 distinct vertices"},
        CorpusCase{"non_finite.json", false, "boundary[2][1]: coordinate is not a finite number"},
        CorpusCase{"repeated_vertex.json", true, "boundary[3]: repeated vertex dropped"},
        CorpusCase{"self_intersecting.json", false, "boundary: self-intersecting ring: edge 1\u20132 crosses edge 3\u20130"},
        CorpusCase{"zero_area.json", false, "obstacles[0]: zero area"},
        CorpusCase{"obstacle_outside.json", false, "obstacles[1]: lies outside the boundary"},
        CorpusCase{"obstacle_crossing_boundary.json", false, "obstacles[0]: crosses the boundary"},
        CorpusCase{"overlapping_obstacles.json", true, "obstacles[0], obstacles[1], obstacles[2] touch or overlap: merged"},
        CorpusCase{"diagonal_obstacles.json", true, "obstacles[0], obstacles[1] touch or overlap: merged"},
        CorpusCase{"touching_boundary.json", true, "obstacles[0] touches the boundary: folded into the boundary"},
        CorpusCase{"disconnected_no_start.json", false, "falls into 2 connected components (areas 30, 24 m\u00b2)"},
        CorpusCase{"disconnected_with_start.json", true, "kept the one holding the start points"},
        CorpusCase{"start_outside.json", false, "start[1]: (5, 1) lies outside the boundary"},
        CorpusCase{"start_in_obstacle.json", false, "start[1]: (1.5, 1.5) lies inside obstacles[0]"},
        CorpusCase{"start_on_wall.json", false, "start[0]: (2, 1.5) lies on the wall of obstacles[0]"},
        CorpusCase{"unknown_key.json", false, "robots: unknown key"},
        CorpusCase{"nested_too_deep.json", false, "JSON nested deeper than 64 levels (line 1, column 105)"},
        CorpusCase{"coordinate_out_of_range.json", false,
                   "boundary[1]: (1e+308, 0) lies outside the supported coordinate range"},
        CorpusCase{"too_small.json", false, "the area of the free space is not a positive finite number"}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(MapIo, MoreFaultsAreReportedPrecisely) {
  auto message = [](const std::string& text) {
    try {
      parse_map(text, "t.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  EXPECT_EQ(message(R"([1, 2])"), "t.json: expected a JSON object at the top level, got array [1,2]");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4]]})"),
            "t.json: obstacles: required field missing (use [] for a map without obstacles)");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4],[0,4]], "obstacles": {}})"),
            "t.json: obstacles: expected an array of rings, got object {}");
  EXPECT_EQ(message(R"({"name": 3, "boundary": [[0,0],[4,0],[4,4]], "obstacles": []})"),
            "t.json: name: expected a string, got number 3");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4],[0,4]], "obstacles": [[[1,1],[2,1],[2,2],[1.5,0.5]]]})"),
            "t.json: obstacles[0]: self-intersecting ring: edge 0\u20131 crosses edge 2\u20133");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4],[2,0],[0,4]], "obstacles": []})"),
            "t.json: boundary: self-intersecting ring: vertex 3 touches edge 0\u20131");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[2,0],[2,3]], "obstacles": []})"),
            "t.json: boundary: self-intersecting ring: edge 0\u20131 overlaps edge 1\u20132");
  // A figure eight crossing at a shared vertex (its lobes have opposite orientations).
  EXPECT_EQ(message(R"({"boundary": [[0,0],[2,2],[4,4],[4,0],[2,2],[0,4]], "obstacles": []})"),
            "t.json: boundary: self-intersecting ring: it crosses itself at vertex 1 (same point as vertex 4)");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4],[0,4]], "obstacles": [[[0,0],[4,0],[4,4],[0,4]]]})"),
            "t.json: obstacles: the obstacles cover the whole boundary: the free space is empty");
  EXPECT_EQ(message(R"({"boundary": [[1,1],[2,1],[2,2]], "obstacles": [[[0,0],[4,0],[4,4],[0,4]]]})"),
            "t.json: obstacles[0]: encloses the whole boundary; obstacles must lie inside it");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4],[0,4]], "obstacles": [[[4,1],[5,1],[5,2],[4,2]]]})"),
            "t.json: obstacles[0]: lies outside the boundary (touching it)");
  EXPECT_EQ(message(R"({"boundary": [[0,0],[4,0],[4,4],[0,4]], "obstacles": [], "start": [[0,2]]})"),
            "t.json: start[0]: (0, 2) lies on the boundary (edge 3\u20130); a start must be inside Q");
}

TEST(MapIo, ANameThatIsNotUtf8IsWrittenWithReplacementCharacters) {
  // The name defaults to the file's stem, and file names are bytes.
  const PolygonMap m = parse_map(R"({"boundary": [[0,0],[4,0],[4,4]], "obstacles": []})", "m\xff.json");
  ASSERT_EQ(m.name, "m\xff");
  std::string text;
  ASSERT_NO_THROW(text = map_to_json(m));  // threw nlohmann::type_error 316 before
  EXPECT_EQ(parse_map(text, "back.json").name, "m\xef\xbf\xbd");  // U+FFFD
}

TEST(MapIo, TwoRoomsMeetingAtAPointAreTwoComponents) {
  // A boundary ring pinched at (2,2) with both lobes inside: the interior is disconnected.
  const std::string text = R"({"boundary": [[0,0],[2,0],[2,2],[4,2],[4,4],[2,4],[2,2],[0,2]], "obstacles": [])";
  EXPECT_THROW(parse_map(text + "}", "pinch"), InputError);
  const PolygonMap m = parse_map(text + R"(, "start": [[3,3]]})", "pinch");
  EXPECT_EQ(m.boundary, (Ring{{2, 2}, {4, 2}, {4, 4}, {2, 4}}));
}

}  // namespace
}  // namespace dcv
