// Geodesic distance and Voronoi membership: point–point d_g, d_g(q, frontier) per point,
// owner(q) for 3 robots — on four rooms and on a 64-hole obstacle field (1028 vertices).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dcv/engine/geodesic/geodesic.h"
#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/maps/generated_maps.h"
#include "dcv/maps/map_io.h"

namespace dcv {
namespace {

/// The thesis's four-room map, from the map library (the same file the CLI loads).
PolygonMap four_rooms() {
  return load_map(std::string(DCV_SOURCE_DIR) + "/maps/library/four_rooms_15x10.json");
}

struct Scene {
  PolygonMap map;
  GeodesicMap geo;
  std::vector<Vec2> points;       ///< random free points (rejection against the map)
  std::vector<Segment2> frontier; ///< ~36 short segments in free space
  std::vector<Vec2> robots;       ///< 3 robots

  explicit Scene(PolygonMap m) : map(std::move(m)), geo(map) {
    double x1 = 0, y1 = 0;
    for (Vec2 v : map.boundary) x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(0, x1), uy(0, y1);
    // Free points: inside the rings and reachable from a known free point.
    const Vec2 anchor = map.start.empty() ? Vec2{1, 1} : map.start.front();
    while (points.size() < 1024) {
      const Vec2 p{ux(rng), uy(rng)};
      if (inside(p) && std::isfinite(geo.distance(anchor, p))) points.push_back(p);
    }
    for (std::size_t k = 0; k + 1 < points.size() && frontier.size() < 36; k += 2) {
      const Vec2 a = points[k], b = a + 0.05 * (points[k + 1] - a);
      if (geo.visible(a, b)) frontier.push_back({a, b});
    }
    robots = {points[100], points[200], points[300]};
  }
  bool inside(Vec2 p) const {  // even-odd crossing test over all rings
    bool in = false;
    auto ring = [&](const Ring& r) {
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Vec2 a = r[k], b = r[(k + 1) % r.size()];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
      }
    };
    ring(map.boundary);
    for (const Ring& o : map.obstacles) ring(o);
    return in;
  }
};

const Scene& scene(int which) {
  static const Scene rooms(four_rooms());
  static const Scene field(make_obstacle_field(40, 40, 8, 8, 16, 1));
  return which == 0 ? rooms : field;
}

void BM_PointPointDistance(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.geo.distance(s.points[k % 1024], s.points[(k * 7 + 3) % 1024]));
    ++k;
  }
  state.SetLabel(state.range(0) == 0 ? "four_rooms" : "obstacle_field_8x8x16");
}

void BM_FrontierDistancePerPoint(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const SegmentDistanceField field(s.geo, s.frontier);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(field.query(s.points[k++ % 1024]).distance);
  state.SetLabel((state.range(0) == 0 ? "four_rooms, " : "obstacle_field_8x8x16, ") +
                 std::to_string(s.frontier.size()) + " segments");
}

void BM_FrontierFieldBuild(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    SegmentDistanceField field(s.geo, s.frontier);
    benchmark::DoNotOptimize(&field);
  }
}

void BM_OwnerThreeRobots(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const GeodesicVoronoi vor(s.geo, s.robots);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(vor.owner(s.points[k++ % 1024]));
}

void BM_OwnerThreeRobotsNoPrecomputation(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(owner(s.geo, s.points[k++ % 1024], s.robots));
}

void BM_GeodesicMapBuild(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    GeodesicMap g(s.map);
    benchmark::DoNotOptimize(&g);
  }
}

BENCHMARK(BM_PointPointDistance)->Arg(0)->Arg(1);
BENCHMARK(BM_FrontierDistancePerPoint)->Arg(0)->Arg(1);
BENCHMARK(BM_FrontierFieldBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OwnerThreeRobots)->Arg(0)->Arg(1);
BENCHMARK(BM_OwnerThreeRobotsNoPrecomputation)->Arg(0)->Arg(1);
BENCHMARK(BM_GeodesicMapBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dcv
