#pragma once
/// \file
/// Exploration and coverage strategies: one small interface (STYLE.md §4), siblings under
/// engine/include/dcv/engine/strategies/. A strategy maps a WorldView (snapshot + current
/// positions and headings) and a robot index to a Command: what the robot's control law
/// (strategies/control_law.h) needs to compute ṗ_i. See docs/strategies.md.
///
/// Strategies are immutable (their parameters are fixed at construction) and hold no caches:
/// `command` is const and may be called from several threads on the same object.

#include <memory>
#include <string>

#include "dcv/engine/domains/density.h"
#include "dcv/engine/domains/quadrature.h"
#include "dcv/engine/strategies/strategy_parameters.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// Whether the robot explores its own frontier share or, having none, does the fallback
/// centroidal search (sections 4.2.5, 5.2.2). Coverage strategies always report kExplore.
enum class RobotMode { kExplore, kFallback };

/// What a strategy reports of its objective at the robot's state: read by the trace, the
/// separatrix test and analysis, never by the control law. Per strategy (docs/strategies.md):
/// | field | centroidal, fallback, coverage cover/lim | MinDist | orientation | coverage area |
/// | H | J_φ(D, p) | d_g(p, q*) | H_orient,i(δ*) | −A_φ(V_i ∩ B̄(p, r)) |
/// | gradient | 2A_φ(p − m_φ) | −e(p, q*) | 0 | (3.19) |
/// | gradient_norm | ‖gradient‖ | 1 | \|∂H_orient/∂δ\| at δ_i | ‖gradient‖ |
/// | mass | A_φ(D) | 0 | 0 | A_φ(V_i ∩ B̄(p, r)) |
struct ObjectiveReport {
  /// H_i: J_φ(D, p) = ∫_D ‖q − p‖² φ dq (first term of (4.1)/(4.22), (3.14), (3.21); the
  /// r̄²·A_φ(V_i \ D) term of (4.1)/(3.21) is not computed: it does not enter the gradient);
  /// d_g(p, q*) for MinDist; H_orient,i(δ*) (4.39)/(4.49); −A_φ(V_i ∩ B̄(p, r)) (3.18).
  double H = 0.0;
  /// ∂H_i/∂p_i as the thesis writes it before folding: 2A_φ(D)(p − m_φ(D)) (Cortés et al.:
  /// H = Σ∫_D ‖q − p‖² φ dq ⇒ ∂H/∂p = 2A_φ(p − m_φ)); −e(p, q*) for MinDist
  /// (∂d_g(p, q*)/∂p); (3.19) for coverage area; zero for orientation (its variable is δ).
  Vec2 gradient{};
  /// ‖gradient‖; for orientation |∂H_orient/∂δ| at the robot's current heading (4.43).
  double gradient_norm = 0.0;
  /// A_φ(D) of the integration domain (0 for MinDist and orientation).
  double mass = 0.0;
  /// Bound of the error of `H` from the cubature's own estimate (WeightedMoments: the
  /// polar moment's error ≤ error_estimate·R²; −A_φ's ≤ error_estimate); 0 where H is not
  /// an integral of ours (MinDist: d_g is exact up to rounding) or not estimated (orientation).
  double H_error = 0.0;
  /// Bound of the error of `mass` (WeightedMoments::error_estimate).
  double mass_error = 0.0;
};

/// The per-robot result of a strategy, for robot i at position p: what the control law
/// (control_law.h) needs — mode, target, step, direction, heading — and, apart, what the
/// strategy reports of its objective.
struct Command {
  RobotMode mode = RobotMode::kExplore;
  /// What the robot steers for: the weighted centroid m_φ (centroidal, fallback, coverage
  /// cover/limited), the nearest frontier point q* (MinDist), p + ρ·u(δ*) with ρ the free
  /// range along the heading (orientation), p + step (coverage area).
  Vec2 target{};
  /// u of section 5.2 before normalisation: m_φ − p (centroidal (4.7)/(4.23) with the 2A_φ
  /// folded into the gain, fallback, coverage cover/limited (3.16)/(3.22)); for the negative
  /// density (4.6) (A_φ < 0) the sign follows the true gradient: sign(A_φ)·(m_φ − p);
  /// T_p(q*) − p = d_g(p, q*)·e(p, q*) (MinDist, Def. 4.1); u(δ*) (orientation, 4.44);
  /// −∂H_area/∂p (coverage area (3.19), nothing to fold).
  Vec2 step{};
  /// The unit direction of motion of the normalised law: step/‖step‖ (e(p, q*) for MinDist,
  /// u(δ*) for orientation), or zero when step is zero (an equilibrium).
  Vec2 velocity_direction{};
  /// δ* for orientation; otherwise the direction of `step` (atan2), or the robot's current
  /// heading when step is zero.
  double heading = 0.0;
  /// Length of the robot's frontier share s̃_i (m); 0 for coverage and in fallback mode.
  double frontier_length = 0.0;
  ObjectiveReport objective;
};

/// How far a command is from an equilibrium ∂H_i/∂p_i = 0, as the separatrix event
/// (Cor. 4.2/4.4) measures it: with a mass A_φ ≠ 0 (centroidal, fallback, coverage) the
/// distance to the weighted centroid ‖m_φ − p‖ = ‖∂H/∂p‖/(2|A_φ|) in metres — scale-free,
/// whereas ‖∂H/∂p‖ itself shrinks with the density (exp(−d_g²/2σ²) of (4.5) is ~1e-7 at
/// d_g = 11 m, σ = 2 m) and falls below any fixed threshold far from the frontier although
/// the centroid is well off p; otherwise (MinDist, orientation) ‖gradient‖ as reported.
inline double equilibrium_measure(const Command& c) {
  return c.objective.mass != 0.0 ? norm(c.step) : c.objective.gradient_norm;
}

/// The interface (STYLE.md §4): public non-virtual `command` checks, private `do_command`
/// computes.
class Strategy {
 public:
  virtual ~Strategy() = default;
  /// The command of robot i. Checks that i is a robot of the view and that the robot is not
  /// outside Q (ContractedVisibility and the geodesic queries refine this with typed errors
  /// of their own); the result is checked to be finite.
  /// \throws std::out_of_range for a bad index; std::invalid_argument outside Q.
  Command command(const WorldView& view, std::size_t i) const;
  /// Stable name ("centroidal", "orientation", "mindist", "fallback", "coverage-cover", …).
  std::string name() const { return do_name(); }

 private:
  virtual Command do_command(const WorldView& view, std::size_t i) const = 0;
  virtual std::string do_name() const = 0;
};


}  // namespace dcv
