// One right-hand-side evaluation of the closed loop (ClosedLoopModel::rhs): every robot's
// command from the strategy on the frozen snapshot, then the control law — what CVODE pays
// per evaluation in a continuous run. Three robots in four rooms after they sensed along
// the first metre of their paths (r = 2 m, sagitta 1 mm, the README main job's setting).
// Baseline in the same run: MinDist, whose command is one distance query per robot.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/map_io.h"

namespace dcv {
namespace {

struct Scene {
  Scene()
      : indices(load_map(std::string(DCV_SOURCE_DIR) + "/maps/library/four_rooms_15x10.json")),
        explored(indices.map()) {
    // The map's starts (2, 2), (13, 2), (7.5, 8.5), each robot sensing along 1 m of its path.
    const std::vector<Vec2> starts = indices.map().start;
    const std::vector<Vec2> steps = {{0.05, 0.05}, {-0.05, 0.05}, {0.0, -0.07}};
    for (int k = 0; k <= 14; ++k) {
      for (std::size_t i = 0; i < starts.size(); ++i) {
        explored.add(indices.visibility().limited_visibility_polygon(
            starts[i] + static_cast<double>(k) * steps[i], 2.0, 1e-3));
      }
    }
    for (std::size_t i = 0; i < starts.size(); ++i) positions.push_back(starts[i] + 14.0 * steps[i]);
    snapshot = std::make_unique<WorldSnapshot>(
        WorldSnapshot::from_explored_set(indices, explored, positions));
  }
  MapIndices indices;
  ExploredSet explored;
  std::vector<Vec2> positions;
  std::unique_ptr<WorldSnapshot> snapshot;
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_RightHandSide(benchmark::State& state) {
  const Scene& s = scene();
  static constexpr StrategyType kKinds[] = {StrategyType::kMinDist, StrategyType::kCentroidal,
                                            StrategyType::kOrientation};
  RunConfig config;
  config.map = "four_rooms_15x10";
  config.strategy = kKinds[state.range(0)];
  const auto strategy = make_strategy(config.strategy, strategy_parameters(config));
  const ClosedLoopModel model(*s.snapshot, *strategy, control_settings(config),
                              std::vector<double>(s.positions.size(), 0.0),
                              config.separatrix.gradient_threshold);
  const std::vector<double> x = pack_positions(s.positions);
  std::vector<double> dxdt(x.size());
  for (auto _ : state) {
    model.rhs(0.0, x, dxdt);
    benchmark::DoNotOptimize(dxdt.data());
  }
  state.SetLabel(std::string(to_string(config.strategy)) + ", 3 robots, frontier " +
                 std::to_string(s.snapshot->frontier().size()) + " polylines");
}
BENCHMARK(BM_RightHandSide)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dcv
