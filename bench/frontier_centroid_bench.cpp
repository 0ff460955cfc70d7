// The hot path of one right-hand-side evaluation (ARCHITECTURE.md "Where the time goes"):
// the weighted centroid of one robot's domain V*ε_{i,r̄} (eq. 4.21) under the real frontier
// density (4.5), φ(q) = exp(−d_g(q, s̃)²/2σ²) in S and 1 outside, with d_g from the
// frontier distance field (Remark 4.1) and S from the explored set after a few mapping
// updates. On four rooms and on a generated 1028-vertex, 64-hole map. Baseline in the same
// run: the same domain under a constant density (closed form, no density calls).

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/engine/domains/density.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/geodesic/geodesic.h"
#include "dcv/engine/domains/quadrature.h"
#include "dcv/engine/visibility/visibility.h"
#include "dcv/maps/generated_maps.h"
#include "dcv/maps/map_io.h"

namespace dcv {
namespace {

/// A map after a robot sensed (r = 2 m) at a few points: the explored set, its frontier as
/// segments and their geodesic distance field, and the robot's current position.
struct Scene {
  explicit Scene(PolygonMap m, std::vector<Vec2> path)
      : map(std::move(m)), visibility(map), contracted(map), geodesic(map), explored(map) {
    for (const Vec2& p : path) explored.add(visibility.limited_visibility_polygon(p, 2.0));
    std::vector<Segment2> segments;
    for (const Polyline& line : explored.frontier()) {
      for (std::size_t k = 0; k + 1 < line.size(); ++k) segments.push_back({line[k], line[k + 1]});
    }
    frontier_segments = segments.size();
    field = std::make_unique<SegmentDistanceField>(geodesic, std::move(segments));
    robot = path.back();
  }
  PolygonMap map;
  VisibilityIndex visibility;
  ContractedVisibility contracted;
  GeodesicMap geodesic;
  ExploredSet explored;
  std::unique_ptr<SegmentDistanceField> field;
  std::size_t frontier_segments = 0;
  Vec2 robot;
};

const Scene& scene(int which) {
  static const Scene rooms(load_map(std::string(DCV_SOURCE_DIR) + "/maps/library/four_rooms_15x10.json"),
                           {{2, 2}, {2.6, 2.3}, {3.2, 2.6}});
  static const Scene field(make_obstacle_field(40, 40, 8, 8, 16, 1),
                           {{0.25, 0.25}, {1.0, 0.25}, {1.75, 0.25}});  // bottom corridor
  return which == 0 ? rooms : field;
}

void label(benchmark::State& state, const Scene& s) {
  state.SetLabel((state.range(0) == 0 ? std::string("four_rooms") : std::string("obstacle_field_1028v")) +
                 ", frontier segments " + std::to_string(s.frontier_segments));
}

void BM_CentroidFrontierDensity(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const double rel_tol = state.range(1) == 3 ? 1e-3 : 1e-4;
  const FrontierDensity density([&](Vec2 q) { return s.field->distance(q); },
                                [&](Vec2 q) { return s.explored.locate(q) != Side::kOutside; },
                                2.0);
  QuadratureTolerance tol;
  tol.relative = rel_tol;
  int evaluations = 0;
  for (auto _ : state) {
    const StarDomain domain = s.contracted.domain(s.robot, 0.5, 0.0);
    const WeightedMoments m = weighted_moments(domain, density, tol);
    evaluations = m.evaluations;
    benchmark::DoNotOptimize(m.first_moment);
  }
  state.counters["density_evaluations"] = evaluations;
  label(state, s);
}
BENCHMARK(BM_CentroidFrontierDensity)
    ->ArgsProduct({{0, 1}, {3, 4}})
    ->ArgNames({"map", "tol_exp"})
    ->Unit(benchmark::kMicrosecond);

void BM_CentroidConstantDensity(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const ConstantDensity density(1.0);
  for (auto _ : state) {
    const StarDomain domain = s.contracted.domain(s.robot, 0.5, 0.0);
    benchmark::DoNotOptimize(weighted_moments(domain, density).first_moment);
  }
  label(state, s);
}
BENCHMARK(BM_CentroidConstantDensity)->Arg(0)->Arg(1)->ArgName("map")->Unit(benchmark::kMicrosecond);

void BM_FrontierDensityValue(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const Vec2 q = s.robot + Vec2{0.3, 0.2};
  for (auto _ : state) benchmark::DoNotOptimize(s.field->distance(q));
  label(state, s);
}
BENCHMARK(BM_FrontierDensityValue)->Arg(0)->Arg(1)->ArgName("map");

}  // namespace
}  // namespace dcv
