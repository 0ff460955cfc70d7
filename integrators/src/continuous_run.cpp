// Continuous time (ARCHITECTURE.md "Time"): CVODE one step at a time on the closed-loop
// model of the frozen snapshot; after each step the mapping update senses along the path
// travelled (dense output), the snapshot is rebuilt and the integrator re-initialised.
// Where CVODE's steps fall below solver.min_step the right-hand side is discontinuous (the
// normalised law chatters across a switching surface, e.g. where the visible part of the
// integration domain changes at a reflex corner, or at a deadlock of Fig. 4.13a): there the
// run takes explicit Euler steps of min_step instead, a time-stepping approximation of the
// Filippov (sliding) motion, until the robots have travelled one mapping spacing or
// max_step has passed, and then gives CVODE the next segment again.
#include <algorithm>
#include <cstddef>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "dcv/integrators/cvode_integrator.h"
#include "dcv/integrators/runge_kutta_integrator.h"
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

/// Outcome of an explicit-Euler streak (see the file comment).
struct EulerStreak {
  double t = 0.0;                 ///< time reached
  std::vector<double> x;          ///< state reached
  std::vector<int> fired_events;  ///< robots whose separatrix event fired at the last step
  long steps = 0;
  long evaluations = 0;
};

/// Explicit Euler steps of length h on the frozen model from (t, x) until every robot's path
/// reaches `path_limit`, `duration` has passed, t_stop, or a separatrix event (falling
/// crossing of g) fires. A robot whose step would leave Q_ε or cross a wall slides along the
/// boundary (positions-only dynamics, ExplorationLoop::admissible_move) or takes the largest
/// admissible fraction 2^-j (j ≤ 10) of it, or stays.
EulerStreak euler_streak(const ClosedLoopModel& model, const detail::ExplorationLoop& loop,
                         DynamicsKind dynamics, double t, std::vector<double> x, double h,
                         double duration, double path_limit, double t_stop) {
  EulerStreak s;
  const std::size_t n = static_cast<std::size_t>(model.dimension());
  const std::size_t robots = loop.snapshot().robot_count();
  std::vector<double> dxdt(n), g(robots), g_before(robots, 1.0);
  std::vector<double> path(robots, 0.0);
  const double t_end = std::min(t + duration, t_stop);
  bool first = true;
  while (t < t_end) {
    model.evaluate(x, dxdt, g);
    ++s.evaluations;
    if (!first) {
      for (std::size_t i = 0; i < robots; ++i) {
        if (g_before[i] > 0.0 && g[i] <= 0.0) s.fired_events.push_back(static_cast<int>(i));
      }
      if (!s.fired_events.empty()) break;
    }
    first = false;
    g_before = g;
    const double step = std::min(h, t_end - t);
    // Every robot's block advances by the largest fraction 2^-j (j ≤ 10) of the step that
    // keeps it in Q_ε without crossing a wall; a robot for which none does stays (contact
    // with ∂Q_ε, e.g. MinDist steering at a frontier point on a reflex corner).
    const std::size_t stride = state_stride(dynamics);
    const std::vector<Vec2> from = state_positions(dynamics, x);
    for (std::size_t i = 0; i < robots; ++i) {
      if (stride == 2) {
        // Position-only dynamics: the step slides along ∂Q_ε where it is blocked, as in
        // discrete time (ExplorationLoop::admissible_move), before it is shortened.
        const Vec2 to = loop.admissible_move(
            from[i], step * Vec2{dxdt[stride * i], dxdt[stride * i + 1]});
        x[stride * i] = to.x;
        x[stride * i + 1] = to.y;
        path[i] += distance(from[i], to);
        continue;
      }
      double fraction = 1.0;
      for (int halvings = 0; halvings <= 10; ++halvings, fraction *= 0.5) {
        const Vec2 to{x[stride * i] + fraction * step * dxdt[stride * i],
                      x[stride * i + 1] + fraction * step * dxdt[stride * i + 1]};
        if (loop.admissible(from[i], to)) {
          for (std::size_t k = stride * i; k < stride * (i + 1); ++k) {
            x[k] += fraction * step * dxdt[k];
          }
          path[i] += distance(from[i], to);
          break;
        }
      }
    }
    t += step;
    ++s.steps;
    if (*std::max_element(path.begin(), path.end()) >= path_limit) break;
  }
  s.t = t;
  s.x = std::move(x);
  return s;
}

/// The integrator of config.solver.integrator (docs/time-integration.md, "Choice of
/// integrator"). Every step ends in a mapping update and a re-initialisation: with the
/// solver's own estimate each segment would restart from a tiny step and the steps would
/// never grow, so each segment starts at max_step and the error test shrinks it where needed.
/// The Runge–Kutta steps are also bounded by the time the fastest robot needs for one
/// mapping spacing, so that no step uses a snapshot older than one mapping spacing of travel
/// (CVODE's restarted first-order steps stay far below that bound anyway).
std::unique_ptr<StepIntegrator> make_integrator(const RunConfig& config, const OdeSystem& system,
                                                double t, const std::vector<double>& x) {
  const CvodeOptions& c = config.solver.cvode;
  if (config.solver.integrator == IntegratorKind::kCvode) {
    CvodeOptions options = c;
    options.initial_step = c.max_step;
    return std::make_unique<CvodeIntegrator>(system, t, x, options);
  }
  RungeKuttaOptions options;
  options.relative_tolerance = c.relative_tolerance;
  options.absolute_tolerance = c.absolute_tolerance;
  const double spacing_time = config.solver.mapping_spacing / control_settings(config).speed_bound();
  options.max_step = std::min(c.max_step, std::max(config.solver.min_step, spacing_time));
  options.initial_step = options.max_step;
  return std::make_unique<RungeKuttaIntegrator>(system, t, x, options);
}

/// The separatrix event's threshold: the configured one for the exploration strategies; −1
/// (the measure is ≥ 0, so g ≥ 1 never crosses) for static coverage, whose equilibria are
/// the goal (section 3.1) and must not be perturbed.
double separatrix_threshold(const RunConfig& config) {
  return is_coverage(config.strategy) ? -1.0 : config.separatrix.gradient_threshold;
}

SolverStatistics sum(const SolverStatistics& a, const SolverStatistics& b) {
  SolverStatistics s;
  s.steps = a.steps + b.steps;
  s.rhs_evaluations = a.rhs_evaluations + b.rhs_evaluations;
  s.event_evaluations = a.event_evaluations + b.event_evaluations;
  s.error_test_failures = a.error_test_failures + b.error_test_failures;
  s.nonlinear_failures = a.nonlinear_failures + b.nonlinear_failures;
  s.reinitialisations = a.reinitialisations + b.reinitialisations;
  return s;
}

}  // namespace

ExplorationResult run_continuous(const RunConfig& config, const MapIndices& indices,
                                 const std::vector<Vec2>& all_starts,
                                 const MappingUpdateObserver& observer) {
  detail::ExplorationLoop loop(config, indices, observer);
  // Robots failing at t = 0 never sense (config.failures): the survivors' run.
  std::vector<Vec2> starts = all_starts;
  for (const std::size_t k : loop.apply_failures(0.0, starts)) {
    starts.erase(starts.begin() + static_cast<std::ptrdiff_t>(k));
  }
  const DynamicsKind dynamics = config.dynamics;
  // State layout: state_stride(dynamics) numbers per robot (ode_state.h).
  std::vector<double> x =
      initial_state(dynamics, starts, std::vector<double>(starts.size(), 0.0));
  double t = 0.0;
  long next_sample = 1;
  SolverStatistics stats;
  const auto record_statistics = [&](const SolverStatistics& s) {
    static_cast<SolverStatistics&>(loop.trace().solver) = s;
  };
  const auto finish = [&](RunStatus status, std::string message) {
    record_statistics(stats);
    const std::vector<Vec2> p = state_positions(dynamics, x);
    if (loop.trace().samples.empty() || loop.trace().samples.back().t < t) {
      // After a solver failure the state may lie outside Q_ε, where the strategies are not
      // defined: the trace then ends with the last good sample, and the status says why.
      bool admissible = true;
      for (const Vec2 q : p) admissible = admissible && in_q_epsilon(indices, q, config.epsilon);
      if (admissible || status != RunStatus::kSolverFailure) {
        loop.sample(t, p, state_headings(dynamics, x));
      }
    }
    return loop.finish(t, status, std::move(message), p);
  };
  {  // An exception here is an error of the engine (exit 1); CVODE's failures are statuses.
    loop.sense(t, starts);
    loop.rebuild(t, starts);
    // The unicycle starts at the loop's initial heading (δ* for orientation, else 0).
    x = initial_state(dynamics, starts, loop.headings());
    loop.sample(t, starts, state_headings(dynamics, x));
    const ControlSettings control = loop.control();
    const auto model_of_snapshot = [&] {
      return std::make_unique<ClosedLoopModel>(loop.snapshot(), loop.strategy(), control,
                                               loop.headings(), separatrix_threshold(config),
                                               loop.escape_commands());
    };
    auto model = model_of_snapshot();
    // The system's dimension is the team's: a robot failure replaces system and integrator.
    auto system = std::make_unique<SegmentedSystem>(model->dimension());
    system->use(model.get());
    std::unique_ptr<StepIntegrator> integrator = make_integrator(config, *system, t, x);
    SolverStatistics retired;  // the counters of integrators replaced after failures
    const auto statistics = [&] { return sum(retired, integrator->statistics()); };
    // The end of a segment at t_end with the state x: the mapping update at the robots'
    // positions, the seeded perturbation of the robots whose separatrix event fired, the
    // headings, the new snapshot and its model, and CVODE restarted with `initial_step`.
    const auto end_segment = [&](double t_end, const std::vector<int>& fired,
                                 double initial_step, const char* kind = "separatrix") {
      std::vector<Vec2> p = state_positions(dynamics, x);
      loop.sense(t_end, p);
      const std::vector<Vec2> at_event = p;  // the separatrix's Hessian sees these
      for (const int i : fired) {
        const auto k = static_cast<std::size_t>(i);
        if (std::string_view(kind) == "separatrix") {
          if (const std::optional<Vec2> q = loop.separatrix_event(t_end, k, at_event)) p[k] = *q;
        } else {
          p[k] = loop.perturb(t_end, k, p[k], kind);
        }
      }
      set_state_positions(dynamics, p, x);
      t = t_end;
      if (dynamics == DynamicsKind::kUnicycle) loop.set_headings(state_headings(dynamics, x));
      loop.rebuild(t, p);
      model = model_of_snapshot();
      system->use(model.get());
      integrator->reinitialise(t, x, initial_step);
    };
    // Robot failures due at t (config.failures): the failed robots' blocks leave the state,
    // the survivors' partition is rebuilt, and a new integrator of the team's dimension
    // starts at max_step.
    const auto apply_failures = [&] {
      const std::vector<std::size_t> removed =
          loop.apply_failures(t, state_positions(dynamics, x));
      if (removed.empty()) return;
      const std::size_t stride = state_stride(dynamics);
      for (const std::size_t k : removed) {
        const auto at = x.begin() + static_cast<std::ptrdiff_t>(stride * k);
        x.erase(at, at + static_cast<std::ptrdiff_t>(stride));
      }
      if (dynamics == DynamicsKind::kUnicycle) loop.set_headings(state_headings(dynamics, x));
      loop.rebuild(t, state_positions(dynamics, x));
      retired = statistics();
      model = model_of_snapshot();
      system = std::make_unique<SegmentedSystem>(model->dimension());
      system->use(model.get());
      integrator = make_integrator(config, *system, t, x);
    };
    const double min_step = config.solver.min_step;
    {
      // A robot that starts on a separatrix (Cor. 4.2/4.4, e.g. at the centre of its first
      // sensed disk in a symmetric room): the root functions see only crossings, so the start
      // is checked as the discrete loop checks every iterate, with the same rule (frontier
      // left, not orientation, whose heading law has no such equilibrium in p).
      std::vector<double> g(starts.size());
      model->event_values(t, x, g);
      std::vector<int> on_separatrix;
      for (std::size_t i = 0; i < g.size(); ++i) {
        if (g[i] <= 0.0 && config.strategy != StrategyType::kOrientation) {
          on_separatrix.push_back(static_cast<int>(i));
        }
      }
      if (!on_separatrix.empty()) end_segment(t, on_separatrix, config.solver.cvode.max_step);
    }
    bool euler_mode = false;  // the last CVODE step fell below min_step
    double last_failure_t = -1.0;  // time of the last CVODE failure: a second one there ends the run
    while (true) {
      apply_failures();
      if (loop.explored()) return finish(RunStatus::kExplored, "explored fraction reached the target");
      if (loop.stalled(t)) {
        if (const auto kicked = loop.stall_kick(t); !kicked.empty()) {
          end_segment(t, std::vector<int>(kicked.begin(), kicked.end()), min_step, "stall_perturbation");
          continue;
        }
        if (loop.begin_escape(t)) {
          end_segment(t, {}, min_step);  // the model of the escape's commands
          continue;
        }
        return finish(RunStatus::kStalled,
                      "no progress with frontier left (docs/time-integration.md)");
      }
      if (t >= config.t_max) return finish(RunStatus::kTMax, "t_max reached with frontier left");
      if (euler_mode) {
        EulerStreak e = euler_streak(*model, loop, dynamics, t, x, min_step,
                                     config.solver.cvode.max_step, config.solver.mapping_spacing,
                                     std::min(config.t_max, loop.next_failure_time()));
        loop.trace().solver.euler_steps += e.steps;
        loop.trace().solver.euler_evaluations += e.evaluations;
        while (static_cast<double>(next_sample) * config.sample_spacing <= e.t) {
          // Samples inside the streak: the end state (the streak spans ≤ one mapping spacing).
          loop.sample(static_cast<double>(next_sample) * config.sample_spacing,
                      state_positions(dynamics, e.x), state_headings(dynamics, e.x));
          ++next_sample;
        }
        x = std::move(e.x);
        end_segment(e.t, e.fired_events, 2.0 * min_step);
        euler_mode = false;
        continue;
      }
      const StepResult r = integrator->step(std::min(config.t_max, loop.next_failure_time()));
      stats = statistics();
      if (r.status == StepStatus::kFailure) {
        // CVODE gave up on a step (a discontinuity of the law): redo the segment from the last
        // good state with the checked explicit steps (docs/time-integration.md).
        if (last_failure_t == t) return finish(RunStatus::kSolverFailure, r.message);
        last_failure_t = t;
        ++loop.trace().solver.cvode_failures;
        loop.trace().events.push_back({t, "cvode_failure", -1, r.message});
        integrator->reinitialise(t, x, min_step);
        euler_mode = true;
        continue;
      }
      const double h_taken = integrator->last_step();
      const double t0 = t;
      const double t1 = r.t;
      {
        // CVODE accepts a step on its error estimate without evaluating the model at the
        // step's end, which may lie outside Q_ε (or across a wall corner): such a step is
        // discarded and the segment redone with the admissibility-checked explicit steps.
        const std::vector<Vec2> from = state_positions(dynamics, x);
        const std::vector<Vec2> to = state_positions(dynamics, integrator->state());
        bool admissible = true;
        for (std::size_t i = 0; i < from.size() && admissible; ++i) {
          admissible = loop.admissible(from[i], to[i]);
        }
        if (!admissible) {
          integrator->reinitialise(t, x, min_step);
          euler_mode = true;
          continue;
        }
      }
      // Samples inside the step, interpolated with the snapshot the step was taken with.
      while (static_cast<double>(next_sample) * config.sample_spacing <= t1) {
        const double ts = static_cast<double>(next_sample) * config.sample_spacing;
        const std::vector<double> xs = integrator->interpolate(ts);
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
        loop.sense(tk, state_positions(dynamics, integrator->interpolate(tk)));
      }
      x = integrator->state();
      // The next segment starts at twice the step just taken (the error test shrinks it
      // where needed), which saves the rejections of a restart at max_step.
      euler_mode = h_taken < min_step;
      end_segment(t1, r.status == StepStatus::kEvent ? r.fired_events : std::vector<int>{},
                  std::clamp(2.0 * h_taken, min_step, config.solver.cvode.max_step));
    }
  }
}

}  // namespace dcv
