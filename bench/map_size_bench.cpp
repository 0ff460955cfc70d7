// Cost of a discrete iteration of the closed loop against the size of the map: obstacle
// fields of k × k hexagons in cells of 2.5 m (a (2.5k m)² square, 4 + 6k² vertices, every
// obstacle vertex reflex), three robots from seeded random starts, r = 2, r̄ = 0.5, σ = 2,
// v = 0.2. One benchmark iteration is a run of kIterations discrete iterations (mapping
// updates, snapshot rebuilds, commands); the map's indices (visibility, the reflex graph
// and its all-pairs table) are built once per map, outside the timing. Google Benchmark
// fits the complexity in the vertex count (BigO, RMS in the output).

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "dcv/integrators/run_exploration.h"
#include "dcv/integrators/start_positions.h"
#include "dcv/maps/generated_maps.h"

namespace dcv {
namespace {

constexpr int kIterations = 10;
constexpr double kCell = 2.5;

const MapIndices& field_indices(int k) {
  static std::map<int, std::unique_ptr<MapIndices>> cache;
  auto& slot = cache[k];
  if (!slot) slot = std::make_unique<MapIndices>(make_obstacle_field(kCell * k, kCell * k, k, k, 6, 7));
  return *slot;
}

void BM_DiscreteIteration(benchmark::State& state) {
  static constexpr StrategyType kKinds[] = {StrategyType::kMinDist, StrategyType::kCentroidal,
                                            StrategyType::kOrientation};
  const int k = static_cast<int>(state.range(1));
  const MapIndices& indices = field_indices(k);
  RunConfig config;
  config.map = "obstacle_field";
  config.strategy = kKinds[state.range(0)];
  config.time = TimeMode::kDiscrete;
  config.robots = 3;
  config.seed = 11;
  config.t_max = kIterations;
  const std::vector<Vec2> starts = random_starts(indices, 3, config.epsilon, config.seed);
  for (auto _ : state) {
    const ExplorationResult r = run_exploration(config, indices, starts);
    benchmark::DoNotOptimize(r.trace.samples.size());
  }
  const auto vertices = static_cast<std::int64_t>(4 + 6 * k * k);
  state.SetComplexityN(vertices);
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["per_iteration"] = benchmark::Counter(
      kIterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(to_string(config.strategy)));
}

BENCHMARK(BM_DiscreteIteration)
    ->ArgsProduct({{0}, {2, 4, 8, 12, 16}})
    ->Complexity()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(BM_DiscreteIteration)
    ->ArgsProduct({{1}, {2, 4, 8, 12, 16}})
    ->Complexity()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(BM_DiscreteIteration)
    ->ArgsProduct({{2}, {2, 4, 8, 12, 16}})
    ->Complexity()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
}  // namespace dcv
