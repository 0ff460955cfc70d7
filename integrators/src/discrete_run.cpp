// Discrete time (section 5.2): p^{k+1} = p^k + v·u^k/‖u^k‖ (MinDist, centroidal and
// orientation DisCoverage) and the fallback law p^{k+1} = p^k + v·u^k, ‖u^k‖ ≤ 1 (5.2.2),
// one mapping update per iteration; time counted in iterations.
#include <cmath>
#include <cstddef>
#include <optional>

#include "exploration_loop.h"

namespace dcv {

ExplorationResult run_discrete(const RunConfig& config, const MapIndices& indices,
                               const std::vector<Vec2>& starts,
                               const MappingUpdateObserver& observer) {
  detail::ExplorationLoop loop(config, indices, observer);
  // Static coverage (section 3.1): its equilibria are the goal, never perturbed.
  const bool coverage = is_coverage(config.strategy);
  std::vector<Vec2> p = starts;
  double t = 0.0;
  // Robots failing at t = 0 never sense (config.failures): the survivors' run.
  for (const std::size_t k : loop.apply_failures(t, p)) {
    p.erase(p.begin() + static_cast<std::ptrdiff_t>(k));
  }
  long next_sample = 1;
  const auto take_samples = [&] {
    while (static_cast<double>(next_sample) * config.sample_spacing <= t) {
      loop.sample(t, p);  // the iterate is constant between iterations
      ++next_sample;
    }
  };
  {  // An exception here is an error of the engine (exit 1), never a run status.
    loop.sense(t, p);
    loop.rebuild(t, p);
    loop.sample(t, p);
    while (true) {
      // Robot failures due by this iteration (config.failures): the team shrinks, and the
      // survivors' partition is rebuilt at once.
      if (const auto removed = loop.apply_failures(t, p); !removed.empty()) {
        for (const std::size_t k : removed) p.erase(p.begin() + static_cast<std::ptrdiff_t>(k));
        loop.rebuild(t, p);
      }
      if (loop.explored()) break;
      if (loop.stalled(t)) {
        if (const auto kicked = loop.stall_kick(t); !kicked.empty()) {
          for (const std::size_t i : kicked) p[i] = loop.perturb(t, i, p[i], "stall_perturbation");
          loop.sense(t, p);
          loop.rebuild(t, p);
          continue;
        }
        if (loop.begin_escape(t)) continue;
        if (loop.trace().samples.back().t < t) loop.sample(t, p);
        return loop.finish(t, RunStatus::kStalled,
                           "no progress with frontier left (docs/time-integration.md)", p);
      }
      if (t >= config.t_max) {
        if (loop.trace().samples.back().t < t) loop.sample(t, p);
        return loop.finish(t, RunStatus::kTMax, "t_max reached with frontier left", p);
      }
      const WorldView view(loop.snapshot(), p, loop.headings());
      std::vector<Vec2> next = p;
      double longest = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Command c = loop.command(view, i);
        // A robot with frontier left whose gradient vanished sits on a separatrix
        // (Cor. 4.2/4.4): the seeded perturbation replaces its step (by_class: only at a
        // maximum or saddle of H_i, ExplorationLoop::separatrix_event).
        std::optional<Vec2> perturbed;
        if (!loop.snapshot().share(i).empty() &&
            equilibrium_measure(c) < config.separatrix.gradient_threshold && !coverage &&
            config.strategy != StrategyType::kOrientation) {
          perturbed = loop.separatrix_event(t, i, p);
        }
        next[i] = perturbed ? *perturbed
                            : loop.admissible_move(p[i], control_velocity(c, loop.control()));
        longest = std::max(longest, distance(p[i], next[i]));
      }
      // Sense along the step at spacing ≤ mapping_spacing (the end point included).
      const int pieces = std::max(1, static_cast<int>(std::ceil(longest /
                                                                config.solver.mapping_spacing)));
      std::vector<double> times;
      std::vector<std::vector<Vec2>> along;
      for (int k = 1; k <= pieces; ++k) {
        const double s = static_cast<double>(k) / pieces;
        std::vector<Vec2>& q = along.emplace_back(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) q[i] = p[i] + s * (next[i] - p[i]);
        times.push_back(t + s);
      }
      loop.sense_along(times, along);
      p = std::move(next);
      t += 1.0;
      ++loop.trace().solver.steps;
      ++loop.trace().solver.rhs_evaluations;
      loop.rebuild(t, p);
      take_samples();
    }
  }
  if (loop.trace().samples.back().t < t) loop.sample(t, p);
  return loop.finish(t, RunStatus::kExplored, "explored fraction reached the target", p);
}

ExplorationResult run_exploration(const RunConfig& config, const MapIndices& indices,
                                  const std::vector<Vec2>& starts,
                                  const MappingUpdateObserver& observer) {
  return config.time == TimeMode::kDiscrete ? run_discrete(config, indices, starts, observer)
                                            : run_continuous(config, indices, starts, observer);
}

}  // namespace dcv
