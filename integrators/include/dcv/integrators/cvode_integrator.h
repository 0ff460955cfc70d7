#pragma once
/// \file
/// Continuous time: a CVODE (SUNDIALS 6) driver advancing an OdeSystem one internal step at
/// a time, with dense output, root-finding events and re-initialisation after discrete
/// events (ARCHITECTURE.md "Time"). Adams–Moulton with a fixed-point nonlinear solver: the
/// closed-loop systems are small and non-stiff.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dcv/integrators/ode_system.h"

namespace dcv {

struct CvodeOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  double max_step = 0.0;          ///< 0: no limit
  double initial_step = 0.0;      ///< 0: CVODE's estimate
  int max_order = 12;             ///< Adams order limit (1..12)
  long max_steps_per_call = 5000; ///< internal steps per step() call before a failure
};

/// Outcome of one call of `CvodeIntegrator::step`.
enum class StepStatus {
  kStep,          ///< one internal step taken, t < t_stop
  kReachedStop,   ///< t == t_stop
  kEvent,         ///< stopped at a root of an event function (see fired_events)
  kFailure,       ///< CVODE failed (message says why); the state is the last good one;
                  ///< call reinitialise() before stepping again. An exception of the model
                  ///< (other than RecoverableRhsError) is not a status: step() rolls the
                  ///< state back and rethrows it.
};

struct StepResult {
  StepStatus status = StepStatus::kStep;
  double t = 0.0;
  std::vector<int> fired_events;  ///< indices into OdeSystem::events(), for kEvent
  std::string message;            ///< CVODE's flag name and text, for kFailure
};

struct SolverStatistics {
  long steps = 0;              ///< internal steps, summed over re-initialisations
  long rhs_evaluations = 0;
  long event_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long reinitialisations = 0;
};

/// Owns every SUNDIALS handle (RAII). Not copyable; movable.
class CvodeIntegrator {
 public:
  CvodeIntegrator(const OdeSystem& system, double t0, std::span<const double> x0,
                  const CvodeOptions& options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Takes one internal step, never past `t_stop`.
  StepResult step(double t_stop);
  /// Current time and state (after the last step or re-initialisation).
  double time() const;
  std::vector<double> state() const;
  /// Dense output x(t) for t within the last step [t − h, t] (CVodeGetDky, order k).
  std::vector<double> interpolate(double t) const;
  /// Restarts at (t, x) after a discrete change of the model (a mapping update).
  void reinitialise(double t, std::span<const double> x);
  /// Re-initialises like reinitialise(t, x) and starts the new segment with step h (> 0).
  void reinitialise(double t, std::span<const double> x, double initial_step);
  /// Length of the last internal step taken (0 before the first).
  double last_step() const;
  SolverStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcv
