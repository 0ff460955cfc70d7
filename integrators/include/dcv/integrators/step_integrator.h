#pragma once
/// \file
/// What the continuous run needs of an ODE solver: one step at a time with dense output
/// inside the last step, event functions (OdeSystem::events) located within a step, and a
/// restart after a discrete change of the model. Two implementations: CVODE's Adams method
/// (cvode_integrator.h) and the Bogacki–Shampine 3(2) pair (runge_kutta_integrator.h);
/// docs/time-integration.md compares them.

#include <span>
#include <string>
#include <vector>

namespace dcv {

/// Outcome of one call of `StepIntegrator::step`.
enum class StepStatus {
  kStep,          ///< one internal step taken, t < t_stop
  kReachedStop,   ///< t == t_stop
  kEvent,         ///< stopped at a root of an event function (see fired_events)
  kFailure,       ///< the solver failed (message says why); the state is the last good one;
                  ///< call reinitialise() before stepping again. An exception of the model
                  ///< (other than RecoverableRhsError) is not a status: step() rolls the
                  ///< state back and rethrows it.
};

struct StepResult {
  StepStatus status = StepStatus::kStep;
  double t = 0.0;
  std::vector<int> fired_events;  ///< indices into OdeSystem::events(), for kEvent
  std::string message;            ///< the solver's reason, for kFailure
};

struct SolverStatistics {
  long steps = 0;              ///< accepted internal steps, summed over re-initialisations
  long rhs_evaluations = 0;
  long event_evaluations = 0;
  long error_test_failures = 0;  ///< rejected steps
  long nonlinear_failures = 0;
  long reinitialisations = 0;
};

class StepIntegrator {
 public:
  virtual ~StepIntegrator() = default;
  /// Takes one internal step, never past `t_stop`.
  virtual StepResult step(double t_stop) = 0;
  /// Current time and state (after the last step or re-initialisation).
  virtual double time() const = 0;
  virtual std::vector<double> state() const = 0;
  /// Dense output x(t) for t within the last step.
  virtual std::vector<double> interpolate(double t) const = 0;
  /// Restarts at (t, x) after a discrete change of the model (a mapping update).
  virtual void reinitialise(double t, std::span<const double> x) = 0;
  /// Re-initialises like reinitialise(t, x) and starts the new segment with step h (> 0).
  virtual void reinitialise(double t, std::span<const double> x, double initial_step) = 0;
  /// Length of the last internal step taken (0 before the first).
  virtual double last_step() const = 0;
  virtual SolverStatistics statistics() const = 0;
};

}  // namespace dcv
