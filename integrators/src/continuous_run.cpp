// Continuous time (ARCHITECTURE.md "Time"): CVODE one step at a time on the closed-loop
// model of the frozen snapshot; after each step the mapping update senses along the path
// travelled (dense output), the snapshot is rebuilt and the integrator re-initialised.
#include <cmath>
#include <exception>
#include <memory>

#include "dcv/integrators/cvode_integrator.h"
#include "exploration_loop.h"

namespace dcv {
namespace {

/// The hybrid system seen by the solver: forwards to the closed-loop model of the current
/// snapshot. The model is swapped only between integration segments (stop, swap,
/// re-initialise), never during a step.
class SegmentedSystem final : public OdeSystem {
 public:
  explicit SegmentedSystem(int dimension) : dimension_(dimension) {}
  void use(const ClosedLoopModel* model) { model_ = model; }
  int dimension() const override { return dimension_; }
  void rhs(double t, std::span<const double> x, std::span<double> dxdt) const override {
    model_->rhs(t, x, dxdt);
  }
  std::vector<EventSpec> events() const override { return model_->events(); }
  void event_values(double t, std::span<const double> x, std::span<double> g) const override {
    model_->event_values(t, x, g);
  }

 private:
  int dimension_;
  const ClosedLoopModel* model_ = nullptr;
};

}  // namespace

ExplorationResult run_continuous(const RunConfig& config, const MapIndices& indices,
                                 const std::vector<Vec2>& starts) {
  detail::ExplorationLoop loop(config, indices);
  const DynamicsKind dynamics = config.dynamics;
  // State layout: state_stride(dynamics) numbers per robot (exploration.h).
  std::vector<double> x =
      initial_state(dynamics, starts, std::vector<double>(starts.size(), 0.0));
  double t = 0.0;
  long next_sample = 1;
  SolverStatistics stats;
  const auto record_statistics = [&](const SolverStatistics& s) {
    loop.trace().solver.steps = s.steps;
    loop.trace().solver.rhs_evaluations = s.rhs_evaluations;
    loop.trace().solver.event_evaluations = s.event_evaluations;
    loop.trace().solver.reinitialisations = s.reinitialisations;
  };
  const auto finish = [&](RunStatus status, std::string message) {
    record_statistics(stats);
    const std::vector<Vec2> p = state_positions(dynamics, x);
    if (loop.trace().samples.empty() || loop.trace().samples.back().t < t) {
      loop.sample(t, p, state_headings(dynamics, x));
    }
    return loop.finish(t, status, std::move(message), p);
  };
  try {
    loop.sense(starts);
    loop.rebuild(t, starts);
    // The unicycle starts at the loop's initial heading (δ* for orientation, else 0).
    x = initial_state(dynamics, starts, loop.headings());
    loop.sample(t, starts, state_headings(dynamics, x));
    const ControlSettings control = loop.control();
    auto model = std::make_unique<ClosedLoopModel>(loop.snapshot(), loop.strategy(), control,
                                                   loop.headings(),
                                                   config.separatrix.gradient_threshold);
    SegmentedSystem system(model->dimension());
    system.use(model.get());
    CvodeOptions options;
    options.relative_tolerance = config.solver.relative_tolerance;
    options.absolute_tolerance = config.solver.absolute_tolerance;
    options.max_step = config.solver.max_step;
    // Every step ends in a mapping update and a re-initialisation: with CVODE's own
    // estimate each segment would restart from a tiny step and the steps would never grow.
    // Start each segment at max_step; the error test shrinks it where needed.
    options.initial_step = config.solver.max_step;
    CvodeIntegrator integrator(system, t, x, options);
    while (true) {
      if (loop.explored()) return finish(RunStatus::kExplored, "explored fraction reached the target");
      if (loop.stalled(t)) {
        return finish(RunStatus::kStalled,
                      "no progress with frontier left (docs/time-integration.md)");
      }
      if (t >= config.t_max) return finish(RunStatus::kTMax, "t_max reached with frontier left");
      const StepResult r = integrator.step(config.t_max);
      stats = integrator.statistics();
      if (r.status == StepStatus::kFailure) return finish(RunStatus::kSolverFailure, r.message);
      const double t0 = t;
      const double t1 = r.t;
      // Samples inside the step, interpolated with the snapshot the step was taken with.
      while (static_cast<double>(next_sample) * config.sample_spacing <= t1) {
        const double ts = static_cast<double>(next_sample) * config.sample_spacing;
        const std::vector<double> xs = integrator.interpolate(ts);
        loop.sample(ts, state_positions(dynamics, xs), state_headings(dynamics, xs));
        ++next_sample;
      }
      // Mapping update along the path: ‖ṗ_i‖ ≤ speed_bound, so sub-steps of
      // (t1 − t0)/n keep the sensing points ≤ mapping_spacing apart.
      const double path = control.speed_bound() * (t1 - t0);
      const int pieces =
          std::max(1, static_cast<int>(std::ceil(path / config.solver.mapping_spacing)));
      for (int k = 1; k < pieces; ++k) {
        const double tk = t0 + (t1 - t0) * k / pieces;
        loop.sense(state_positions(dynamics, integrator.interpolate(tk)));
      }
      x = integrator.state();
      std::vector<Vec2> p = state_positions(dynamics, x);
      loop.sense(p);
      if (r.status == StepStatus::kEvent) {
        for (const int i : r.fired_events) {
          p[static_cast<std::size_t>(i)] = loop.perturb(t1, static_cast<std::size_t>(i),
                                                        p[static_cast<std::size_t>(i)]);
        }
        set_state_positions(dynamics, p, x);
      }
      t = t1;
      if (dynamics == DynamicsKind::kUnicycle) loop.set_headings(state_headings(dynamics, x));
      loop.rebuild(t, p);
      model = std::make_unique<ClosedLoopModel>(loop.snapshot(), loop.strategy(), control,
                                                loop.headings(),
                                                config.separatrix.gradient_threshold);
      system.use(model.get());
      integrator.reinitialise(t, x);
    }
  } catch (const std::exception& e) {
    return finish(RunStatus::kSolverFailure, e.what());
  }
}

}  // namespace dcv
