// Known answers for the Bogacki–Shampine 3(2) integrator (runge_kutta_integrator.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dcv/integrators/runge_kutta_integrator.h"
#include "support/test_ode_systems.h"

namespace dcv {
namespace {

using test::Decay;
using test::Oscillator;
using test::run_to;
using test::Throwing;

/// Admissible only for x ≤ 1 (ẋ = 1): a step that would cross x = 1 is retried shorter.
class Wall final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void rhs(double, std::span<const double> x, std::span<double> dx) const override {
    if (x[0] > 1.0) throw RecoverableRhsError("beyond the wall");
    dx[0] = 1.0;
  }
};

TEST(RungeKuttaIntegrator, DecayMatchesClosedFormWithinTolerance) {
  Decay sys;
  const double x0[] = {2.0};
  RungeKuttaOptions opt;
  opt.relative_tolerance = 1e-9;
  opt.absolute_tolerance = 1e-12;
  RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
  const double x = run_to(integ, 3.0);
  EXPECT_NEAR(x, 2.0 * std::exp(-3.0), 1e-7);
  EXPECT_DOUBLE_EQ(integ.time(), 3.0);
  EXPECT_GT(integ.statistics().steps, 10);
}

TEST(RungeKuttaIntegrator, TighterToleranceGivesSmallerError) {
  Decay sys;
  const double x0[] = {1.0};
  double previous = INFINITY;
  for (double tol : {1e-3, 1e-6, 1e-9}) {
    RungeKuttaOptions opt;
    opt.relative_tolerance = tol;
    opt.absolute_tolerance = tol * 1e-2;
    RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
    const double err = std::abs(run_to(integ, 2.0) - std::exp(-2.0));
    EXPECT_LT(err, previous);
    previous = err;
  }
}

// With tolerances so loose that every step is max_step, halving the step divides the
// global error by 2³ = 8 (a third-order method); an error of the tableau breaks this.
TEST(RungeKuttaIntegrator, GlobalErrorIsThirdOrderInTheStep) {
  Oscillator sys;
  const double x0[] = {1.0, 0.0};
  std::vector<double> errors;
  for (double h : {0.1, 0.05, 0.025}) {
    RungeKuttaOptions opt;
    opt.relative_tolerance = 1.0;
    opt.absolute_tolerance = 1.0;
    opt.max_step = h;
    RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
    double t = 0.0;
    while (t < 1.0) {
      const StepResult r = integ.step(1.0);
      ASSERT_NE(r.status, StepStatus::kFailure) << r.message;
      if (r.status == StepStatus::kEvent) continue;
      t = r.t;
    }
    errors.push_back(std::abs(integ.state()[0] - std::cos(1.0)));
  }
  EXPECT_NEAR(errors[0] / errors[1], 8.0, 1.0);
  EXPECT_NEAR(errors[1] / errors[2], 8.0, 1.0);
}

TEST(RungeKuttaIntegrator, FallingZeroCrossingFiresAtHalfPi) {
  Oscillator sys;
  const double x0[] = {1.0, 0.0};
  RungeKuttaOptions opt;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
  std::vector<double> event_times;
  std::vector<double> event_states;
  for (int guard = 0; guard < 1000000 && integ.time() < 10.0; ++guard) {
    const StepResult r = integ.step(10.0);
    ASSERT_NE(r.status, StepStatus::kFailure) << r.message;
    if (r.status == StepStatus::kEvent) {
      ASSERT_EQ(r.fired_events, std::vector<int>{0});
      event_times.push_back(r.t);
      event_states.push_back(integ.state()[0]);
    }
    if (r.status == StepStatus::kReachedStop) break;
  }
  // cos t falls through 0 at π/2 and 5π/2 (the rising crossing at 3π/2 does not fire); the
  // linear root of a step of h ≈ 1e-3 is within h²/8 ≈ 1e-7 of the true one.
  ASSERT_EQ(event_times.size(), 2u);
  EXPECT_NEAR(event_times[0], std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(event_times[1], 5 * std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(event_states[0], 0.0, 1e-6);
}

TEST(RungeKuttaIntegrator, DenseOutputInsideLastStep) {
  Oscillator sys;
  const double x0[] = {1.0, 0.0};
  RungeKuttaOptions opt;
  opt.relative_tolerance = 1e-8;
  opt.absolute_tolerance = 1e-10;
  RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
  for (int i = 0; i < 20; ++i) integ.step(1.0);
  const double t1 = integ.time();
  const double tm = t1 - 0.5 * integ.last_step();
  EXPECT_NEAR(integ.interpolate(tm)[0], std::cos(tm), 1e-7);
  EXPECT_DOUBLE_EQ(integ.interpolate(t1)[0], integ.state()[0]);
  EXPECT_THROW(integ.interpolate(t1 + 1.0), std::out_of_range);
}

TEST(RungeKuttaIntegrator, ReinitialiseRestartsAndAccumulatesStatistics) {
  Decay sys;
  const double x0[] = {1.0};
  RungeKuttaOptions opt;
  opt.relative_tolerance = 1e-8;
  opt.absolute_tolerance = 1e-10;
  RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
  run_to(integ, 1.0);
  const long steps_first = integ.statistics().steps;
  const double jump[] = {5.0};  // a discrete event: the state is reset
  integ.reinitialise(1.0, jump, 0.01);
  const double x = run_to(integ, 2.0);
  EXPECT_NEAR(x, 5.0 * std::exp(-1.0), 1e-6);
  const SolverStatistics s = integ.statistics();
  EXPECT_EQ(s.reinitialisations, 1);
  EXPECT_GT(s.steps, steps_first);
  // Four stages per accepted step, three per rejected one, one more per restart (k1).
  EXPECT_EQ(s.rhs_evaluations, 3 * (s.steps + s.error_test_failures) + 2);
}

TEST(RungeKuttaIntegrator, ModelExceptionLeavesStepAsItselfNotAsAStatus) {
  Throwing sys;
  const double x0[] = {0.0};
  RungeKuttaOptions opt;
  opt.max_step = 0.1;
  RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
  bool thrown = false;
  for (int i = 0; i < 1000 && !thrown; ++i) {
    try {
      const StepResult r = integ.step(1.0);
      ASSERT_NE(r.status, StepStatus::kFailure) << r.message;
      if (r.status != StepStatus::kStep) break;
    } catch (const std::runtime_error& e) {
      thrown = true;
      EXPECT_NE(std::string(e.what()).find("model broke"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(thrown);
  EXPECT_LE(integ.time(), 0.5 + 1e-12);
}

// A trial state the model cannot evaluate shortens the step; a state from which no step
// of any length is admissible ends in a failure status at the last good state.
TEST(RungeKuttaIntegrator, InadmissibleTrialStatesShortenTheStepThenFail) {
  Wall sys;
  const double x0[] = {0.0};
  RungeKuttaOptions opt;
  opt.max_step = 0.3;
  RungeKuttaIntegrator integ(sys, 0.0, x0, opt);
  StepResult r;
  for (int i = 0; i < 1000; ++i) {
    r = integ.step(10.0);
    if (r.status != StepStatus::kStep) break;
  }
  ASSERT_EQ(r.status, StepStatus::kFailure);
  EXPECT_LE(integ.state()[0], 1.0);
  EXPECT_GT(integ.state()[0], 0.99);  // it crept up to the wall before giving up
  EXPECT_GT(integ.statistics().error_test_failures, 0);
  EXPECT_FALSE(r.message.empty());
}

}  // namespace
}  // namespace dcv
