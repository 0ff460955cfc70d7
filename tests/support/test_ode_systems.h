#pragma once
/// \file
/// Small ODE systems with closed-form solutions, and a driver to a stop time, shared by the
/// tests of both step integrators (cvode_integrator_test.cpp, runge_kutta_integrator_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "dcv/integrators/ode_system.h"
#include "dcv/integrators/step_integrator.h"

namespace dcv::test {

/// ẋ = −x: x(t) = x0 e^{−t}.
class Decay final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void rhs(double, std::span<const double> x, std::span<double> dx) const override {
    dx[0] = -x[0];
  }
};

/// Harmonic oscillator x'' = −x from (1, 0): x = cos t. Event: x crosses 0 falling.
class Oscillator final : public OdeSystem {
 public:
  int dimension() const override { return 2; }
  void rhs(double, std::span<const double> x, std::span<double> dx) const override {
    dx[0] = x[1];
    dx[1] = -x[0];
  }
  std::vector<EventSpec> events() const override { return {{"x_down", Crossing::kFalling}}; }
  void event_values(double, std::span<const double> x, std::span<double> g) const override {
    g[0] = x[0];
  }
};

/// ẋ = 1 until t = 0.5, then an error of the model (not a solver failure).
class Throwing final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void rhs(double t, std::span<const double>, std::span<double> dx) const override {
    if (t > 0.5) throw std::runtime_error("model broke at t > 0.5");
    dx[0] = 1.0;
  }
};

/// Steps `integ` to `t_end` and returns x[0] there; a failure is a test failure (NaN).
inline double run_to(StepIntegrator& integ, double t_end) {
  for (int guard = 0; guard < 1000000; ++guard) {
    const StepResult r = integ.step(t_end);
    if (r.status == StepStatus::kReachedStop) return integ.state()[0];
    if (r.status == StepStatus::kFailure) {
      ADD_FAILURE() << r.message;
      return NAN;
    }
  }
  ADD_FAILURE() << "did not reach t_end";
  return NAN;
}

}  // namespace dcv::test
