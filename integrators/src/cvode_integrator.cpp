#include "dcv/integrators/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <utility>
#include <stdexcept>
#include <string>

namespace dcv {
namespace {

// RAII deleters for the SUNDIALS handles (STYLE.md §7).
struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct SolverDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, SolverDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;

std::string flag_text(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS, ours to free
  std::string s = name ? name : "CV_UNKNOWN";
  std::free(name);
  return s + " (" + std::to_string(flag) + ")";
}

/// Setup calls must succeed: a failure here is a programming error, not user input.
void check(int flag, const char* call) {
  if (flag < 0) throw std::logic_error(std::string(call) + " failed: " + flag_text(flag));
}

std::span<const double> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
}
std::span<double> view_mut(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
}

}  // namespace

struct CvodeIntegrator::Impl {
  const OdeSystem* system = nullptr;
  CvodeOptions options;
  int n = 0;
  int n_events = 0;
  ContextPtr context;
  VectorPtr y;
  SolverPtr nonlinear_solver;
  CvodePtr cvode;
  double t = 0.0;
  SolverStatistics finished;  // counters of segments before the last re-initialisation
  std::string rhs_error;      // message of a fatal exception thrown by the model
  std::exception_ptr model_exception;  // that exception, rethrown by step()
  std::string solver_message;  // CVODE's own text of its last error (instead of stderr)

  /// CVODE's error handler: keeps the text for the step's failure message instead of
  /// printing it (a failed step is a status of the run, recorded in the trace).
  static void error_handler(int, const char* module, const char* function, char* message,
                            void* user) {
    auto* self = static_cast<Impl*>(user);
    self->solver_message = std::string(module ? module : "CVODE") + "." +
                           (function ? function : "") + ": " + (message ? message : "");
  }

  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->system->rhs(t, view(y), view_mut(ydot));
      return 0;
    } catch (const RecoverableRhsError&) {
      return 1;  // CVRhsFn > 0: recoverable, CVODE retries with a smaller step
    } catch (...) {
      self->rhs_error = "exception in the right-hand side";
      self->model_exception = std::current_exception();
      return -1;
    }
  }

  static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->system->event_values(t, view(y),
                                 std::span<double>(g, static_cast<std::size_t>(self->n_events)));
      return 0;
    } catch (...) {
      self->rhs_error = "exception in the event functions";
      self->model_exception = std::current_exception();
      return -1;
    }
  }

  void configure() {
    void* mem = cvode.get();
    check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    check(CVodeSStolerances(mem, options.relative_tolerance, options.absolute_tolerance),
          "CVodeSStolerances");
    check(CVodeSetMaxOrd(mem, options.max_order), "CVodeSetMaxOrd");
    check(CVodeSetMaxNumSteps(mem, options.max_steps_per_call), "CVodeSetMaxNumSteps");
    if (options.max_step > 0.0) check(CVodeSetMaxStep(mem, options.max_step), "CVodeSetMaxStep");
    if (options.initial_step > 0.0) {
      check(CVodeSetInitStep(mem, options.initial_step), "CVodeSetInitStep");
    }
    nonlinear_solver.reset(SUNNonlinSol_FixedPoint(y.get(), 0, context.get()));
    if (!nonlinear_solver) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(mem, nonlinear_solver.get()), "CVodeSetNonlinearSolver");
    const std::vector<EventSpec> specs = system->events();
    n_events = static_cast<int>(specs.size());
    if (n_events > 0) {
      check(CVodeRootInit(mem, n_events, &Impl::roots), "CVodeRootInit");
      std::vector<int> dirs;
      for (const EventSpec& s : specs) {
        dirs.push_back(s.direction == Crossing::kRising    ? 1
                       : s.direction == Crossing::kFalling ? -1
                                                           : 0);
      }
      check(CVodeSetRootDirection(mem, dirs.data()), "CVodeSetRootDirection");
    }
  }

  SolverStatistics current_segment() const {
    SolverStatistics s;
    void* mem = cvode.get();
    CVodeGetNumSteps(mem, &s.steps);
    CVodeGetNumRhsEvals(mem, &s.rhs_evaluations);
    CVodeGetNumGEvals(mem, &s.event_evaluations);
    CVodeGetNumErrTestFails(mem, &s.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures);
    return s;
  }
};

CvodeIntegrator::CvodeIntegrator(const OdeSystem& system, double t0,
                                 std::span<const double> x0, const CvodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.system = &system;
  m.options = options;
  m.n = system.dimension();
  if (static_cast<int>(x0.size()) != m.n) {
    throw std::invalid_argument("CvodeIntegrator: state size does not match the system");
  }
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  m.context.reset(ctx);
  m.y.reset(N_VNew_Serial(m.n, ctx));
  if (!m.y) throw std::runtime_error("N_VNew_Serial failed");
  std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(m.y.get()));
  m.cvode.reset(CVodeCreate(CV_ADAMS, ctx));
  if (!m.cvode) throw std::runtime_error("CVodeCreate failed");
  check(CVodeInit(m.cvode.get(), &Impl::rhs, t0, m.y.get()), "CVodeInit");
  check(CVodeSetErrHandlerFn(m.cvode.get(), &Impl::error_handler, &m), "CVodeSetErrHandlerFn");
  m.t = t0;
  m.configure();
}

CvodeIntegrator::~CvodeIntegrator() {
  if (!impl_) return;
  // CVODE memory refers to the solver and the context: free it first, context last.
  impl_->cvode.reset();
  impl_->nonlinear_solver.reset();
  impl_->y.reset();
  impl_->context.reset();
}
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

StepResult CvodeIntegrator::step(double t_stop) {
  Impl& m = *impl_;
  StepResult result;
  if (!(t_stop > m.t)) {
    result.status = StepStatus::kReachedStop;
    result.t = m.t;
    return result;
  }
  check(CVodeSetStopTime(m.cvode.get(), t_stop), "CVodeSetStopTime");
  const std::vector<double> before = state();
  double t_reached = m.t;
  m.solver_message.clear();
  const int flag = CVode(m.cvode.get(), t_stop, m.y.get(), &t_reached, CV_ONE_STEP);
  result.t = t_reached;
  // CVODE 6.4 does not always propagate a negative RHS return (seen when the failure
  // happens while it recovers from an error-test failure): a fatal model error recorded
  // by the trampoline ends the step as a failure whatever the flag says.
  if (flag < 0 || !m.rhs_error.empty()) {
    result.status = StepStatus::kFailure;
    result.message = flag < 0 ? flag_text(flag) : std::string("CV_RHSFUNC_FAIL");
    if (flag < 0 && !m.solver_message.empty()) result.message += " (" + m.solver_message + ")";
    m.solver_message.clear();
    if (!m.rhs_error.empty()) result.message += ": " + m.rhs_error;
    result.t = m.t;  // roll back to the last state known good
    std::copy(before.begin(), before.end(), N_VGetArrayPointer(m.y.get()));
    // An exception of the model (other than RecoverableRhsError) is an error of the model,
    // not of the solver: it leaves step() as itself.
    if (m.model_exception) {
      std::exception_ptr e = std::exchange(m.model_exception, nullptr);
      m.rhs_error.clear();
      std::rethrow_exception(e);
    }
    return result;
  }
  m.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    result.status = StepStatus::kEvent;
    std::vector<int> found(static_cast<std::size_t>(m.n_events), 0);
    CVodeGetRootInfo(m.cvode.get(), found.data());
    for (int k = 0; k < m.n_events; ++k) {
      if (found[static_cast<std::size_t>(k)] != 0) result.fired_events.push_back(k);
    }
  } else if (flag == CV_TSTOP_RETURN || t_reached >= t_stop) {
    result.status = StepStatus::kReachedStop;
  } else {
    result.status = StepStatus::kStep;
  }
  return result;
}

double CvodeIntegrator::time() const { return impl_->t; }

std::vector<double> CvodeIntegrator::state() const {
  const auto v = view(impl_->y.get());
  return {v.begin(), v.end()};
}

std::vector<double> CvodeIntegrator::interpolate(double t) const {
  Impl& m = *impl_;
  VectorPtr out(N_VNew_Serial(m.n, m.context.get()));
  const int flag = CVodeGetDky(m.cvode.get(), t, 0, out.get());
  if (flag < 0) {
    throw std::out_of_range("CvodeIntegrator::interpolate: t outside the last step: " +
                            flag_text(flag));
  }
  const auto v = view(out.get());
  return {v.begin(), v.end()};
}

void CvodeIntegrator::reinitialise(double t, std::span<const double> x) {
  Impl& m = *impl_;
  if (static_cast<int>(x.size()) != m.n) {
    throw std::invalid_argument("CvodeIntegrator::reinitialise: state size mismatch");
  }
  const SolverStatistics seg = m.current_segment();
  m.finished.steps += seg.steps;
  m.finished.rhs_evaluations += seg.rhs_evaluations;
  m.finished.event_evaluations += seg.event_evaluations;
  m.finished.error_test_failures += seg.error_test_failures;
  m.finished.nonlinear_failures += seg.nonlinear_failures;
  m.finished.reinitialisations += 1;
  std::copy(x.begin(), x.end(), N_VGetArrayPointer(m.y.get()));
  check(CVodeReInit(m.cvode.get(), t, m.y.get()), "CVodeReInit");
  m.t = t;
  m.rhs_error.clear();
}

void CvodeIntegrator::reinitialise(double t, std::span<const double> x, double initial_step) {
  reinitialise(t, x);
  check(CVodeSetInitStep(impl_->cvode.get(), initial_step), "CVodeSetInitStep");
}

double CvodeIntegrator::last_step() const {
  double h = 0.0;
  check(CVodeGetLastStep(impl_->cvode.get(), &h), "CVodeGetLastStep");
  return h;
}

SolverStatistics CvodeIntegrator::statistics() const {
  const SolverStatistics seg = impl_->current_segment();
  SolverStatistics s = impl_->finished;
  s.steps += seg.steps;
  s.rhs_evaluations += seg.rhs_evaluations;
  s.event_evaluations += seg.event_evaluations;
  s.error_test_failures += seg.error_test_failures;
  s.nonlinear_failures += seg.nonlinear_failures;
  return s;
}

}  // namespace dcv
