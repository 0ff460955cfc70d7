// One right-hand-side evaluation of the closed loop (ClosedLoopModel::rhs): every robot's
// command from the strategy on the frozen snapshot, then the control law — what CVODE pays
// per evaluation in a continuous run. The state is tests/support/closed_loop_scene.h's
// (three robots in four rooms after they sensed along the first metre of their paths), the
// one whose physics PhysicsReference.* pins.
// Baseline in the same run: MinDist, whose command is one distance query per robot.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/run_exploration.h"
#include "support/closed_loop_scene.h"

namespace dcv {
namespace {

void BM_RightHandSide(benchmark::State& state) {
  const test::ClosedLoopScene& s = test::closed_loop_scene();
  static constexpr StrategyType kKinds[] = {StrategyType::kMinDist, StrategyType::kCentroidal,
                                            StrategyType::kOrientation};
  RunConfig config;
  config.map = "four_rooms_15x10";
  config.strategy = kKinds[state.range(0)];
  const auto strategy = make_strategy(config.strategy, strategy_parameters(config));
  const ClosedLoopModel model(*s.snapshot, *strategy, control_settings(config),
                              std::vector<double>(s.positions.size(), 0.0),
                              config.separatrix.gradient_threshold);
  // Two states 1 µm apart, alternated: the model reuses the commands of the state it was
  // last asked for (CVODE's root function and right-hand side at one point), and a
  // benchmark at one fixed state would time that reuse, not the evaluation.
  const std::vector<double> x0 = pack_positions(s.positions);
  std::vector<double> x1 = x0;
  for (double& v : x1) v += 1e-6;
  std::vector<double> dxdt(x0.size());
  bool odd = false;
  for (auto _ : state) {
    model.rhs(0.0, odd ? x1 : x0, dxdt);
    odd = !odd;
    benchmark::DoNotOptimize(dxdt.data());
  }
  state.SetLabel(std::string(to_string(config.strategy)) + ", 3 robots, frontier " +
                 std::to_string(s.snapshot->frontier().size()) + " polylines");
}
BENCHMARK(BM_RightHandSide)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dcv
