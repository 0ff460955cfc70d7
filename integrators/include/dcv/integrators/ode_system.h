#pragma once
/// \file
/// The interface between a continuous-time model and the solver (STYLE.md §6: the solver
/// is a plug-in behind the model). The model knows nothing of SUNDIALS.

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace dcv {

/// Thrown by a right-hand side that cannot be evaluated at this state but might be at a
/// nearby one (CVODE then retries with a smaller step: CVRhsFn return value > 0).
class RecoverableRhsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Direction in which an event function must cross zero to fire.
enum class Crossing { kRising, kFalling, kEither };

/// A named witness function g(t, x) whose zero crossing is an event (STYLE.md §8).
struct EventSpec {
  std::string name;
  Crossing direction = Crossing::kEither;
};

/// ẋ = F(t, x) with optional event functions g_k(t, x). Implementations are const and
/// hold no mutable caches (STYLE.md §5): a discrete change of the model (a mapping update)
/// is made by the caller between integration segments, followed by a re-initialisation.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int dimension() const = 0;
  virtual void rhs(double t, std::span<const double> x, std::span<double> dxdt) const = 0;
  virtual std::vector<EventSpec> events() const { return {}; }
  /// g[k] for each event of `events()`; called only when events() is non-empty.
  virtual void event_values(double /*t*/, std::span<const double> /*x*/,
                            std::span<double> /*g*/) const {}
};

}  // namespace dcv
