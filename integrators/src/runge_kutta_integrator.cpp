// Bogacki–Shampine 3(2) with error control, dense output and events
// (runge_kutta_integrator.h).
#include "dcv/integrators/runge_kutta_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dcv {
namespace {

// Butcher tableau of Bogacki & Shampine (1989): c = (0, 1/2, 3/4, 1), the third-order
// weights b = (2/9, 1/3, 4/9, 0) (its last row, so k4 = F(t + h, x_{n+1}): first same as
// last), and the error weights b − b̂ with b̂ = (7/24, 1/4, 1/3, 1/8) of the embedded
// second-order solution.
constexpr double kA21 = 0.5;
constexpr double kA32 = 0.75;
constexpr double kB1 = 2.0 / 9.0, kB2 = 1.0 / 3.0, kB3 = 4.0 / 9.0;
constexpr double kE1 = -5.0 / 72.0, kE2 = 1.0 / 12.0, kE3 = 1.0 / 9.0, kE4 = -1.0 / 8.0;

bool crosses(Crossing direction, double g0, double g1) {
  switch (direction) {
    case Crossing::kFalling: return g0 > 0.0 && g1 <= 0.0;
    case Crossing::kRising: return g0 < 0.0 && g1 >= 0.0;
    case Crossing::kEither: return (g0 > 0.0 && g1 <= 0.0) || (g0 < 0.0 && g1 >= 0.0);
  }
  return false;
}

}  // namespace

RungeKuttaIntegrator::RungeKuttaIntegrator(const OdeSystem& system, double t0,
                                           std::span<const double> x0,
                                           const RungeKuttaOptions& options)
    : system_(&system), options_(options), events_(system.events()), n_(system.dimension()) {
  if (static_cast<int>(x0.size()) != n_) {
    throw std::invalid_argument("RungeKuttaIntegrator: state size mismatch");
  }
  if (!(options.relative_tolerance > 0.0) || !(options.absolute_tolerance > 0.0)) {
    throw std::invalid_argument("RungeKuttaIntegrator: tolerances must be > 0");
  }
  t_ = t0;
  x_.assign(x0.begin(), x0.end());
  armed_.assign(events_.size(), true);
  fired_falling_.assign(events_.size(), false);
  h_ = options.initial_step > 0.0 ? options.initial_step
       : options.max_step > 0.0   ? options.max_step
                                  : 1e-3 * std::max(1.0, std::abs(t0));
}

bool RungeKuttaIntegrator::evaluate(double t, std::span<const double> x, std::vector<double>& k) {
  k.assign(static_cast<std::size_t>(n_), 0.0);
  ++stats_.rhs_evaluations;
  try {
    system_->rhs(t, x, k);
  } catch (const RecoverableRhsError&) {
    return false;
  }
  return true;
}

void RungeKuttaIntegrator::event_values(double t, std::span<const double> x,
                                        std::vector<double>& g) {
  g.assign(events_.size(), 0.0);
  if (events_.empty()) return;
  ++stats_.event_evaluations;
  system_->event_values(t, x, g);
}

double RungeKuttaIntegrator::error_norm(const std::vector<double>& err,
                                        const std::vector<double>& x0,
                                        const std::vector<double>& x1) const {
  double sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double w = options_.relative_tolerance * std::max(std::abs(x0[k]), std::abs(x1[k])) +
                     options_.absolute_tolerance;
    const double e = err[k] / w;
    sum += e * e;
  }
  return n_ > 0 ? std::sqrt(sum / n_) : 0.0;
}

StepResult RungeKuttaIntegrator::step(double t_stop) {
  StepResult result;
  if (!(t_stop > t_)) {
    result.status = StepStatus::kReachedStop;
    result.t = t_;
    return result;
  }
  const auto n = static_cast<std::size_t>(n_);
  if (!has_k1_) {
    if (!evaluate(t_, x_, k1_)) {
      result.status = StepStatus::kFailure;
      result.t = t_;
      result.message = "the right-hand side cannot be evaluated at the initial state";
      return result;
    }
    has_k1_ = true;
  }
  std::vector<double> g0;
  event_values(t_, x_, g0);
  std::vector<double> k2, k3, k4, xs(n), x1(n), err(n);
  // The smallest step worth trying: below it t + h == t in double.
  const double h_floor = 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_));
  for (int rejections = 0;; ++rejections) {
    if (rejections > options_.max_rejections || !(h_ > h_floor)) {
      result.status = StepStatus::kFailure;
      result.t = t_;
      result.message = "step size fell to " + std::to_string(h_) + " s at t = " +
                       std::to_string(t_) + " (error test or trial states failed repeatedly)";
      return result;
    }
    double h = h_;
    if (options_.max_step > 0.0) h = std::min(h, options_.max_step);
    const bool to_stop = t_ + h >= t_stop;
    if (to_stop) h = t_stop - t_;
    for (std::size_t i = 0; i < n; ++i) xs[i] = x_[i] + h * kA21 * k1_[i];
    bool ok = evaluate(t_ + 0.5 * h, xs, k2);
    if (ok) {
      for (std::size_t i = 0; i < n; ++i) xs[i] = x_[i] + h * kA32 * k2[i];
      ok = evaluate(t_ + 0.75 * h, xs, k3);
    }
    if (ok) {
      for (std::size_t i = 0; i < n; ++i) {
        x1[i] = x_[i] + h * (kB1 * k1_[i] + kB2 * k2[i] + kB3 * k3[i]);
      }
      ok = evaluate(t_ + h, x1, k4);
    }
    if (!ok) {  // a trial state the model cannot evaluate: halve and retry
      ++stats_.error_test_failures;
      h_ = 0.5 * h;
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      err[i] = h * (kE1 * k1_[i] + kE2 * k2[i] + kE3 * k3[i] + kE4 * k4[i]);
    }
    const double e = error_norm(err, x_, x1);
    const double grow = e > 0.0 ? 0.9 * std::pow(e, -1.0 / 3.0) : 5.0;
    if (!(e <= 1.0)) {
      ++stats_.error_test_failures;
      h_ = h * std::clamp(grow, 0.2, 0.9);
      continue;
    }
    // Accepted.
    ++stats_.steps;
    const double next = h * std::clamp(grow, 0.2, 5.0);
    h_ = to_stop ? std::max(h_, next) : next;  // a step cut at t_stop says nothing of h
    dense_t0_ = t_, dense_t1_ = t_ + h;
    dense_x0_ = x_, dense_x1_ = x1, dense_f0_ = k1_, dense_f1_ = k4;
    const double t0 = t_;
    t_ = to_stop ? t_stop : t_ + h;
    x_ = x1;
    k1_ = k4;  // first same as last, valid until the model changes (reinitialise)
    last_h_ = t_ - t0;
    result.t = t_;
    result.status = to_stop ? StepStatus::kReachedStop : StepStatus::kStep;
    if (!events_.empty()) {
      std::vector<double> g1;
      event_values(t_, x_, g1);
      // Each armed crossing's root on the linear interpolant of g; the earliest fires, with
      // every crossing at that same time.
      std::vector<double> roots(events_.size(), std::numeric_limits<double>::infinity());
      for (std::size_t k = 0; k < events_.size(); ++k) {
        if (!armed_[k] || !crosses(events_[k].direction, g0[k], g1[k])) continue;
        const double s = g0[k] / (g0[k] - g1[k]);  // in (0, 1]
        roots[k] = t0 + std::clamp(s, 0.0, 1.0) * (t_ - t0);
      }
      const double root = *std::min_element(roots.begin(), roots.end());
      if (root < std::numeric_limits<double>::infinity()) {
        for (std::size_t k = 0; k < events_.size(); ++k) {
          if (roots[k] != root) continue;
          result.fired_events.push_back(static_cast<int>(k));
          armed_[k] = false;
          fired_falling_[k] = g0[k] > 0.0;
        }
        if (root < t_) {
          x_ = interpolate(root);
          t_ = root;
          has_k1_ = false;  // F at the cut state is not known
          last_h_ = t_ - t0;
        }
        result.t = t_;
        result.status = StepStatus::kEvent;
      }
      // A disarmed event re-arms once a step ends strictly past its crossing (from the next
      // step on), so the state at a root, whose g is ~0 of either sign, does not fire it again.
      for (std::size_t k = 0; k < events_.size(); ++k) {
        if (!armed_[k] && result.status != StepStatus::kEvent && g1[k] != 0.0 &&
            (g1[k] < 0.0) == fired_falling_[k]) {
          armed_[k] = true;
        }
      }
    }
    return result;
  }
}

std::vector<double> RungeKuttaIntegrator::interpolate(double t) const {
  const double h = dense_t1_ - dense_t0_;
  if (!(h > 0.0) || t < dense_t0_ || t > dense_t1_) {
    throw std::out_of_range("RungeKuttaIntegrator::interpolate: t = " + std::to_string(t) +
                            " outside the last step");
  }
  // Cubic Hermite basis in s = (t − t0)/h.
  const double s = (t - dense_t0_) / h;
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
  const double h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s);
  const double h11 = s * s * (s - 1.0);
  std::vector<double> out(static_cast<std::size_t>(n_));
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = h00 * dense_x0_[i] + h * h10 * dense_f0_[i] + h01 * dense_x1_[i] +
             h * h11 * dense_f1_[i];
  }
  return out;
}

void RungeKuttaIntegrator::reinitialise(double t, std::span<const double> x) {
  if (static_cast<int>(x.size()) != n_) {
    throw std::invalid_argument("RungeKuttaIntegrator::reinitialise: state size mismatch");
  }
  t_ = t;
  x_.assign(x.begin(), x.end());
  has_k1_ = false;
  armed_.assign(events_.size(), true);  // a new model: every event may fire
  ++stats_.reinitialisations;
}

void RungeKuttaIntegrator::reinitialise(double t, std::span<const double> x, double initial_step) {
  reinitialise(t, x);
  // The controller's proposal carries over a restart (the model changed a little: the error
  // behaviour did not), unless the caller asks for less.
  if (initial_step > 0.0) h_ = std::min(h_, initial_step);
}

}  // namespace dcv
