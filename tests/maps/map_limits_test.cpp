// The documented limits on map input (dcv/maps/map_limits.h, docs/map-format.md "Limits"):
// the coordinate range, measurable areas, grid sizes and extents.

#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/map_limits.h"
#include "dcv/maps/ring.h"

namespace dcv {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

std::string square(double x0, double y0, double side) {
  auto n = [](double v) { return nlohmann::json(v).dump(); };
  return "{\"boundary\": [[" + n(x0) + "," + n(y0) + "],[" + n(x0 + side) + "," + n(y0) + "],[" +
         n(x0 + side) + "," + n(y0 + side) + "],[" + n(x0) + "," + n(y0 + side) +
         "]], \"obstacles\": []}";
}

TEST(CoordinateRange, TheEdgeOfTheRangeIsAcceptedBeyondItNot) {
  const PolygonMap m = parse_map(square(-kMaxCoordinate, -kMaxCoordinate, 2 * kMaxCoordinate), "edge.json");
  EXPECT_DOUBLE_EQ(free_area(m), 4e12);
  EXPECT_EQ(error_of([] { parse_map(square(0, 0, 1000001), "big.json"); }),
            "big.json: boundary[1]: (1000001, 0) lies outside the supported coordinate range "
            "|x|, |y| <= 1e6 m");
}

TEST(CoordinateRange, NearTheLargestDoubleTheVertexIsNamed) {
  // Accepted before the range existed: area inf, and a run on it crashed.
  const std::string text =
      R"({"boundary": [[0,0],[1,0],[1,1],[0,1]], "obstacles": [[[0.2,0.2],[0.4,0.2],[0.3,1e308]]]})";
  EXPECT_EQ(error_of([&] { parse_map(text, "huge.json"); }),
            "huge.json: obstacles[0][2]: (0.3, 1e+308) lies outside the supported coordinate "
            "range |x|, |y| <= 1e6 m");
}

TEST(CoordinateRange, StartPointsAndGridsAreHeldToTheSameRange) {
  const std::string text = R"({"boundary": [[0,0],[1,0],[1,1],[0,1]], "obstacles": [], "start": [[-1e300, 0.5]]})";
  EXPECT_NE(error_of([&] { parse_map(text, "s.json"); }).find("start[0]: (-1e+300, 0.5) lies outside"),
            std::string::npos);
  OccupancyGrid g = parse_ascii_grid("..\n..\n", "g.txt", 1.0);
  g.origin = {999999.5, 0};
  EXPECT_NE(error_of([&] { grid_to_map(g); }).find("reach beyond the supported coordinate range"),
            std::string::npos);
}

TEST(MeasurableMap, AnAreaThatUnderflowsIsRefused) {
  EXPECT_EQ(error_of([] { parse_map(square(0, 0, 1e-200), "tiny.json"); }),
            "tiny.json: the area of the free space is not a positive finite number in double "
            "precision (0 m\u00b2); scale the map to metres");
  // Small but measurable: accepted.
  EXPECT_EQ(error_of([] { parse_map(square(0, 0, 1e-100), "small.json"); }), "accepted");
}

TEST(GridLimits, AsciiResolutionMustKeepTheGridInRange) {
  EXPECT_EQ(error_of([] { parse_ascii_grid("...\n...\n", "g.txt", 1e308); }),
            "g.txt: 3 x 2 cells of 1e+308 m from (0, 0) reach beyond the supported coordinate "
            "range |x|, |y| <= 1e6 m");
  EXPECT_NE(error_of([] { parse_ascii_grid("...\n", "g.txt", std::numeric_limits<double>::infinity()); })
                .find("resolution must be a positive number"),
            std::string::npos);
  EXPECT_EQ(error_of([] { parse_ascii_grid(std::string(kMaxGridSide + 1, '.'), "wide.txt", 0.01); }),
            "wide.txt: grid of 100001 x 1 cells: a grid must have 1 to 100000 cells per side and "
            "at most 50000000 cells");
}

TEST(GridLimits, AHugePgmHeaderIsRefusedBeforeAllocating) {
  const auto t0 = std::chrono::steady_clock::now();
  // 100000 × 100000 would be 10 GB of cells; the image holds 3 bytes.
  EXPECT_NE(error_of([] { parse_pgm("P5 100000 100000 255\n\x01\x02\x03", "big.pgm", 0.05, {}, 0.65, 0.196, false); })
                .find("at most 50000000 cells"),
            std::string::npos);
  // Within the cell limit, but the data cannot hold the pixels: no 50 MB allocation either.
  EXPECT_EQ(error_of([] { parse_pgm("P5 5000 10000 255\n\x01\x02\x03", "short.pgm", 0.05, {}, 0.65, 0.196, false); }),
            "short.pgm: pixel (row 0, column 3): image data ends early (expected 50000000 pixels)");
  EXPECT_EQ(error_of([] { parse_pgm("P2 5000 10000 255\n0 0 0", "short.pgm", 0.05, {}, 0.65, 0.196, false); }),
            "short.pgm: PGM header: image data ends early (6 bytes cannot hold 50000000 pixels)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
}

TEST(GridLimits, PgmResolutionAndOriginKeepTheMapInRange) {
  const std::string pgm = "P2 2 1 255\n254 254\n";
  EXPECT_EQ(error_of([&] { parse_pgm(pgm, "a.pgm", 0.05, {1e6, 0}, 0.65, 0.196, false); }),
            "a.pgm: PGM header: 2 x 1 cells of 0.05 m from (1e+06, 0) reach beyond the supported "
            "coordinate range |x|, |y| <= 1e6 m");
  EXPECT_EQ(error_of([&] { parse_pgm(pgm, "a.pgm", 0.05, {-1e6, -1e6}, 0.65, 0.196, false); }), "accepted");
}

}  // namespace
}  // namespace dcv
