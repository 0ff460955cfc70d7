#pragma once
/// \file
/// Continuous time with an embedded explicit Runge–Kutta pair: Bogacki–Shampine 3(2)
/// (Bogacki & Shampine 1989; MATLAB's ode23), error control on the third-order solution
/// (local extrapolation), cubic Hermite dense output from the values and slopes at the two
/// ends of a step, and event functions located within a step.
///
/// Why beside CVODE: the closed loop restarts its solver after every step (a mapping
/// update changes the model), and a restarted multistep method takes its first, order-1
/// step every time; a one-step method of order 3 takes the step its tolerance allows from
/// the start. The four stages of a step are k1 = F(t, x) and k4 = F(t + h, x_{n+1}) at the
/// step's ends and two inside: the event functions are read at the two ends, where a model
/// that caches its last evaluation (ClosedLoopModel) answers them without new work.
/// docs/time-integration.md has the comparison with CVODE.

#include <span>
#include <vector>

#include "dcv/integrators/ode_system.h"
#include "dcv/integrators/step_integrator.h"

namespace dcv {

struct RungeKuttaOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  double max_step = 0.0;      ///< 0: no limit
  double initial_step = 0.0;  ///< 0: max_step if set, else 1e-3 · max(1, |t0|)
  int max_rejections = 40;    ///< rejected trial steps per step() call before a failure
};

/// Error test: the weighted RMS norm of the embedded error estimate,
///   ‖e‖ = sqrt(mean_i (e_i / (rtol·max(|x_n,i|, |x_{n+1},i|) + atol))²) ≤ 1,
/// and the next step h·min(5, max(0.2, 0.9·‖e‖^(−1/3))) (½ after a trial state the model
/// cannot evaluate, RecoverableRhsError). Events: an event function whose values at the
/// two ends of an accepted step cross zero in its direction fires; its root is the zero of
/// the linear interpolant of those two values, the step is cut there and the state is the
/// dense output at the root (no extra evaluation; the root is accurate to O(h²) in time,
/// the state to the method's interpolation error). Of several crossings the earliest root
/// wins; all crossings at that root fire. An event that fired stays disarmed until a step
/// ends strictly past its crossing (the state at a root has g ≈ 0 of either sign) or the
/// integrator is re-initialised.
class RungeKuttaIntegrator final : public StepIntegrator {
 public:
  /// \throws std::invalid_argument on a state of the wrong size or non-positive tolerances.
  RungeKuttaIntegrator(const OdeSystem& system, double t0, std::span<const double> x0,
                       const RungeKuttaOptions& options = {});

  StepResult step(double t_stop) override;
  double time() const override { return t_; }
  std::vector<double> state() const override { return x_; }
  /// Cubic Hermite x(t) for t in the last step [t0, t1] (before an event cut it); throws
  /// std::out_of_range outside it.
  std::vector<double> interpolate(double t) const override;
  void reinitialise(double t, std::span<const double> x) override;
  /// Restarts at (t, x) with the smaller of `initial_step` and the step the error control
  /// proposed last (a restart after a mapping update keeps what the error test learnt).
  void reinitialise(double t, std::span<const double> x, double initial_step) override;
  double last_step() const override { return last_h_; }
  SolverStatistics statistics() const override { return stats_; }

 private:
  /// F at (t, x) into k; false if the model threw RecoverableRhsError.
  bool evaluate(double t, std::span<const double> x, std::vector<double>& k);
  void event_values(double t, std::span<const double> x, std::vector<double>& g);
  double error_norm(const std::vector<double>& err, const std::vector<double>& x0,
                    const std::vector<double>& x1) const;

  const OdeSystem* system_;
  RungeKuttaOptions options_;
  std::vector<EventSpec> events_;
  int n_ = 0;
  double t_ = 0.0;
  std::vector<double> x_;
  double h_ = 0.0;       ///< the next trial step
  double last_h_ = 0.0;  ///< the last step taken (cut at an event root)
  std::vector<double> k1_;  ///< F(t_, x_), valid while has_k1_ (first-same-as-last)
  bool has_k1_ = false;
  // The last accepted step, for dense output: [t0, t1], values and slopes at both ends.
  double dense_t0_ = 0.0, dense_t1_ = 0.0;
  std::vector<double> dense_x0_, dense_x1_, dense_f0_, dense_f1_;
  std::vector<bool> armed_;          ///< per event: may fire (see step())
  std::vector<bool> fired_falling_;  ///< per event: its last firing was a falling crossing
  SolverStatistics stats_;
};

}  // namespace dcv
