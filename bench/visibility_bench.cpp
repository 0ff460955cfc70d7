// Visibility benchmarks (see docs/visibility.md): TEV visibility query, r-limited visibility
// by edge/circle cutting, V*ε_{i,r̄} star domains, and in the same run the baseline
// "r-limited = TEV polygon ∩ 64-gon disk by CGAL's exact general boolean operation".
// Maps: four rooms 15 × 10 and a generated obstacle field with 1028 vertices, 64 holes.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.

#include <benchmark/benchmark.h>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cmath>
#include <iterator>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/generated_maps.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/kernel.h"

namespace dcv {
namespace {

/// The thesis's four-room map, from the map library (the same file the CLI loads).
PolygonMap four_rooms() {
  return load_map(std::string(DCV_SOURCE_DIR) + "/maps/library/four_rooms_15x10.json");
}

/// A map with its indices and 64 query points in Q_0.1 (seeded).
struct Scene {
  PolygonMap map;
  VisibilityIndex visibility;
  ContractedVisibility contracted;
  std::vector<Vec2> points;

  explicit Scene(PolygonMap m) : map(std::move(m)), visibility(map), contracted(map) {
    double w = 0, h = 0;
    for (const Vec2& v : map.boundary) w = std::max(w, v.x), h = std::max(h, v.y);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> x(0, w), y(0, h);
    while (points.size() < 64) {
      const Vec2 p{x(rng), y(rng)};
      if (contracted.locate(p) == Side::kInside && contracted.boundary_distance(p) >= 0.1)
        points.push_back(p);
    }
  }
};

const Scene& scene(int which) {
  static const Scene rooms(four_rooms());
  static const Scene field(make_obstacle_field(40, 40, 8, 8, 16, 3));
  return which == 0 ? rooms : field;
}

void label(benchmark::State& state) {
  state.SetLabel(state.range(0) == 0 ? "four_rooms" : "obstacle_field_1028");
}

void BM_VisibilityPolygon(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0, vertices = 0;
  for (auto _ : state) {
    const Ring r = s.visibility.visibility_polygon(s.points[i++ % s.points.size()]);
    vertices += r.size();
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices) / static_cast<double>(state.iterations());
  label(state);
}

void BM_LimitedVisibility(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0, vertices = 0;
  for (auto _ : state) {
    const LimitedVisibility lv = s.visibility.limited_visibility(s.points[i++ % s.points.size()], 2.0);
    vertices += lv.ring.size();
    benchmark::DoNotOptimize(lv.ring.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices) / static_cast<double>(state.iterations());
  label(state);
}

/// Baseline: the exact TEV polygon (Epeck) cut by the same disk clip, the r-limited set as it
/// was computed before the range-limited expansion (docs/visibility.md).
void BM_LimitedVisibilityExactTevBaseline(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0, vertices = 0;
  for (auto _ : state) {
    const Vec2 q = s.points[i++ % s.points.size()];
    const Ring vis = s.visibility.visibility_polygon(q);
    const LimitedVisibility lv = clip_star_polygon_to_disk(
        vis, std::vector<EdgeKind>(vis.size(), EdgeKind::kWall), q, 2.0, 1e-3);
    vertices += lv.ring.size();
    benchmark::DoNotOptimize(lv.ring.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices) / static_cast<double>(state.iterations());
  label(state);
}

/// Baseline: the TEV polygon intersected with a 64-gon disk by CGAL's exact boolean operation.
void BM_LimitedVisibilityBooleanBaseline(benchmark::State& state) {
  using Polygon = CGAL::Polygon_2<Kernel>;
  using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0, vertices = 0;
  for (auto _ : state) {
    const Vec2 q = s.points[i++ % s.points.size()];
    const Ring vis = s.visibility.visibility_polygon(q);
    Polygon polygon, disk;
    for (const Vec2& v : vis) polygon.push_back(to_point(v));
    for (int k = 0; k < 64; ++k) {
      const double a = 2 * std::numbers::pi * k / 64;
      disk.push_back(Point(q.x + 2.0 * std::cos(a), q.y + 2.0 * std::sin(a)));
    }
    std::vector<PolygonWithHoles> out;
    CGAL::intersection(polygon, disk, std::back_inserter(out));
    for (const auto& p : out) vertices += p.outer_boundary().size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices) / static_cast<double>(state.iterations());
  label(state);
}

void BM_ContractedDomain(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const double epsilon = static_cast<double>(state.range(1)) / 100.0;
  std::size_t i = 0, sectors = 0;
  for (auto _ : state) {
    const StarDomain d = s.contracted.domain(s.points[i++ % s.points.size()], 0.5, epsilon);
    sectors += d.sectors.size();
    benchmark::DoNotOptimize(d.sectors.data());
  }
  state.counters["sectors"] = static_cast<double>(sectors) / static_cast<double>(state.iterations());
  state.SetLabel(std::string(state.range(0) == 0 ? "four_rooms" : "obstacle_field_1028") +
                 " rbar=0.5 eps=" + std::to_string(epsilon).substr(0, 4));
}

void BM_ContractedDomainUnlimited(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0, sectors = 0;
  for (auto _ : state) {
    const StarDomain d = s.contracted.unlimited_domain(s.points[i++ % s.points.size()], 0.1);
    sectors += d.sectors.size();
    benchmark::DoNotOptimize(d.sectors.data());
  }
  state.counters["sectors"] = static_cast<double>(sectors) / static_cast<double>(state.iterations());
  label(state);
}

BENCHMARK(BM_VisibilityPolygon)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LimitedVisibility)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LimitedVisibilityExactTevBaseline)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LimitedVisibilityBooleanBaseline)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContractedDomain)
    ->Args({0, 0})
    ->Args({0, 10})
    ->Args({1, 0})
    ->Args({1, 10})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContractedDomainUnlimited)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dcv
