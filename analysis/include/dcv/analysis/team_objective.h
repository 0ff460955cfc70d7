#pragma once
/// \file
/// The objective H of the theorem in question, evaluated at a state of one frozen snapshot,
/// with the quadrature's error bound, the gradients and the velocities of the law actually
/// used (docs/analysis.md, "Which H"):
/// | strategy (robot mode) | H_i | equation |
/// | centroidal, convex map | J_φ(V_{i,r̄}, p_i) + r̄²·A_φ(V_i \ V_{i,r̄}) | (4.1) |
/// | centroidal, nonconvex map | J_φ(V*ε_{i,r̄} ∩ V_i, p_i) | (4.22) |
/// | fallback (s̃_i = ∅) | J_1(V*ε_i ∩ V_i, p_i), φ ≡ 1 | (3.14) on the visible cell, §4.2.5 |
/// | coverage cover / area | J_φ(V_i, p_i) / −A_φ(V_i ∩ B̄(p_i, r)) | (3.14) / (3.18) |
/// | coverage limited, convex map | J_φ(V_{i,r}, p_i) + r²·A_φ(V_i \ V_{i,r}) | (3.21) |
/// | MinDist (and stall escapes) | d_g(p_i, q*_i) | Def. 4.1 |
/// | orientation | H_orient,i(δ*) (a function of the heading, not of p) | (4.39)/(4.49) |

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/run_config.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// The team's objective and law at one state of one snapshot.
struct TeamEvaluation {
  std::vector<Command> commands;  ///< each robot's command (the escape's while escaping)
  std::vector<double> H;          ///< H_i (see the table above)
  /// Bound of |H_i − exact H_i| from the cubature's own error estimates (0 for MinDist).
  std::vector<double> H_error;
  /// The r̄²·A_φ(V_i \ V_{i,r̄}) term of (4.1) (r² of (3.21)) within H_i; 0 where H has none.
  std::vector<double> outer;
  double total_H = 0.0;           ///< Σ H_i
  double total_outer = 0.0;       ///< Σ outer
  /// Σ_i [J_φ(D_i, p_i) − r̄²·A_φ(D_i)] over the robots exploring with an r̄-limited domain
  /// (centroidal, coverage limited; J_φ alone for the others): the completed objective
  /// J_φ(D) + r̄²·A_φ(V_i \ D) without its Σ r̄²·A_φ(V_i), which is constant in p only for one
  /// density shared by all robots. Its gradient is (4.7)/(4.23) exactly up to the shadow
  /// boundaries of D behind reflex vertices (Assumption 4.2; vector_field.h).
  double total_reduced = 0.0;
  double total_reduced_error = 0.0;
  double total_error = 0.0;       ///< Σ H_error
  /// ṗ_i of the law in use: the closed-loop model's right-hand side for first-order
  /// dynamics (normalised, single integrator); empty for the unicycle and the double
  /// integrator, whose velocities are state, not a function of the positions.
  std::vector<Vec2> velocities;
  /// Ḣ = Σ_i ∂H_i/∂p_i · ṗ_i (4.13)/(4.32) with ∂H_i/∂p_i = Command::objective.gradient;
  /// NaN when `velocities` is empty or the strategy has no p-gradient (orientation).
  double H_dot = 0.0;
};

/// Evaluates H for a run's config on one map. Immutable; thread-compatible.
class TeamObjective {
 public:
  TeamObjective(const RunConfig& config, const MapIndices& indices);
  ~TeamObjective();
  /// Names of the objective (e.g. "H_discover (4.1)") and of the predicted rate.
  const std::string& objective_name() const { return objective_name_; }
  const std::string& rate_name() const { return rate_name_; }
  /// H, errors, gradients and velocities at `positions` on `snapshot`, with the loop's
  /// `headings` and the robots in `escaping` following MinDist (stall escape).
  TeamEvaluation evaluate(const WorldSnapshot& snapshot, const std::vector<Vec2>& positions,
                          const std::vector<double>& headings,
                          const std::vector<std::size_t>& escaping = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string objective_name_;
  std::string rate_name_;
};

}  // namespace dcv
