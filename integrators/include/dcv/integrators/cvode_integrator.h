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
#include "dcv/integrators/step_integrator.h"

namespace dcv {

struct CvodeOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  double max_step = 0.0;          ///< 0: no limit
  double initial_step = 0.0;      ///< 0: CVODE's estimate
  int max_order = 12;             ///< Adams order limit (1..12)
  long max_steps_per_call = 5000; ///< internal steps per step() call before a failure
};

/// Owns every SUNDIALS handle (RAII). Not copyable; movable.
class CvodeIntegrator final : public StepIntegrator {
 public:
  CvodeIntegrator(const OdeSystem& system, double t0, std::span<const double> x0,
                  const CvodeOptions& options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Takes one internal step, never past `t_stop`.
  StepResult step(double t_stop) override;
  double time() const override;
  std::vector<double> state() const override;
  /// Dense output x(t) for t within the last step [t − h, t] (CVodeGetDky, order k).
  std::vector<double> interpolate(double t) const override;
  void reinitialise(double t, std::span<const double> x) override;
  void reinitialise(double t, std::span<const double> x, double initial_step) override;
  double last_step() const override;
  SolverStatistics statistics() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcv
