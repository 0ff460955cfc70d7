#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dcv/integrators/cvode_integrator.h"
#include "support/test_ode_systems.h"

namespace dcv {
namespace {

using test::Decay;
using test::Oscillator;
using test::run_to;
using test::Throwing;

/// ẋ = 1 at t = 0 only: every later right-hand side is a recoverable error, so CVODE
/// shrinks the first step until it gives up.
class Inadmissible final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void rhs(double t, std::span<const double>, std::span<double> dx) const override {
    if (t > 0.0) throw RecoverableRhsError("state outside the admissible set");
    dx[0] = 1.0;
  }
};

TEST(CvodeIntegrator, DecayMatchesClosedFormWithinTolerance) {
  Decay sys;
  const double x0[] = {2.0};
  CvodeOptions opt;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  CvodeIntegrator integ(sys, 0.0, x0, opt);
  const double x = run_to(integ, 3.0);
  EXPECT_NEAR(x, 2.0 * std::exp(-3.0), 1e-8);
  EXPECT_DOUBLE_EQ(integ.time(), 3.0);
  EXPECT_GT(integ.statistics().steps, 10);
}

TEST(CvodeIntegrator, TighterToleranceGivesSmallerError) {
  Decay sys;
  const double x0[] = {1.0};
  double previous = INFINITY;
  for (double tol : {1e-4, 1e-7, 1e-10}) {
    CvodeOptions opt;
    opt.relative_tolerance = tol;
    opt.absolute_tolerance = tol * 1e-2;
    CvodeIntegrator integ(sys, 0.0, x0, opt);
    const double err = std::abs(run_to(integ, 2.0) - std::exp(-2.0));
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(CvodeIntegrator, FallingZeroCrossingFiresAtHalfPi) {
  Oscillator sys;
  const double x0[] = {1.0, 0.0};
  CvodeOptions opt;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  CvodeIntegrator integ(sys, 0.0, x0, opt);
  std::vector<double> event_times;
  while (integ.time() < 10.0) {
    const StepResult r = integ.step(10.0);
    ASSERT_NE(r.status, StepStatus::kFailure) << r.message;
    if (r.status == StepStatus::kEvent) {
      ASSERT_EQ(r.fired_events, std::vector<int>{0});
      event_times.push_back(r.t);
    }
    if (r.status == StepStatus::kReachedStop) break;
  }
  // cos t falls through 0 at π/2 and 5π/2 (rising crossings at 3π/2 are ignored).
  ASSERT_EQ(event_times.size(), 2u);
  EXPECT_NEAR(event_times[0], std::numbers::pi / 2, 1e-8);
  EXPECT_NEAR(event_times[1], 5 * std::numbers::pi / 2, 1e-8);
}

TEST(CvodeIntegrator, DenseOutputInsideLastStep) {
  Oscillator sys;
  const double x0[] = {1.0, 0.0};
  CvodeOptions opt;
  opt.relative_tolerance = 1e-10;
  opt.absolute_tolerance = 1e-12;
  CvodeIntegrator integ(sys, 0.0, x0, opt);
  for (int i = 0; i < 20; ++i) integ.step(10.0);
  const double t1 = integ.time();
  const double tm = t1 - 1e-3 * t1;  // inside the last step for these small steps
  const std::vector<double> x = integ.interpolate(tm);
  EXPECT_NEAR(x[0], std::cos(tm), 1e-7);
  EXPECT_THROW(integ.interpolate(t1 + 1.0), std::out_of_range);
}

TEST(CvodeIntegrator, ReinitialiseRestartsAndAccumulatesStatistics) {
  Decay sys;
  const double x0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, x0);
  run_to(integ, 1.0);
  const long steps_first = integ.statistics().steps;
  const double jump[] = {5.0};  // a discrete event: the state is reset
  integ.reinitialise(1.0, jump);
  const double x = run_to(integ, 2.0);
  EXPECT_NEAR(x, 5.0 * std::exp(-1.0), 1e-5);
  const SolverStatistics s = integ.statistics();
  EXPECT_EQ(s.reinitialisations, 1);
  EXPECT_GT(s.steps, steps_first);
}

// An exception of the model (other than RecoverableRhsError) is an error of the model, not a
// solver failure: it leaves step() as itself, with the state rolled back to the last good step.
TEST(CvodeIntegrator, ModelExceptionLeavesStepAsItselfNotAsAStatus) {
  Throwing sys;
  const double x0[] = {0.0};
  CvodeIntegrator integ(sys, 0.0, x0);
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

// A failed step is a status with CVODE's own explanation in its message; CVODE prints
// nothing itself (the run records the failure in its trace).
TEST(CvodeIntegrator, FailureIsAStatusWithCvodesTextAndNothingOnStderr) {
  Inadmissible sys;
  const double x0[] = {0.0};
  CvodeIntegrator integ(sys, 0.0, x0);
  ::testing::internal::CaptureStderr();
  StepResult r;
  for (int i = 0; i < 1000; ++i) {
    r = integ.step(1.0);
    if (r.status != StepStatus::kStep) break;
  }
  const std::string printed = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(r.status, StepStatus::kFailure);
  EXPECT_EQ(printed, "");
  EXPECT_NE(r.message.find("CVode"), std::string::npos) << r.message;
  EXPECT_EQ(integ.time(), 0.0);
}

}  // namespace
}  // namespace dcv
