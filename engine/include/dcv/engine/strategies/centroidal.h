#pragma once
/// \file
/// Centroidal search-based DisCoverage (section 4.2) and its fallback (sections 4.2.5,
/// 5.2.2), plus the centroid-to-command helper shared with the coverage strategies.

#include <string>

#include "dcv/engine/domains/density.h"
#include "dcv/engine/domains/quadrature.h"
#include "dcv/engine/domains/star_domain.h"
#include "dcv/engine/strategies/strategy.h"

namespace dcv {

/// The command of a centroidal search on `domain` (star-shaped around p = domain.center)
/// under φ: A_φ, m_φ and J_φ(D, p) by weighted_moments (quadrature.h, to `tolerance`), then
///   gradient = 2A_φ(p − m_φ) = 2(A_φ p − ∫_D q φ)   (3.16)/(3.22)/(4.7)/(4.23),
///   step     = −gradient/(2|A_φ|)                   (= m_φ − p for A_φ > 0),
///   target   = p + step,  H = J_φ(D, p).
/// A domain of zero mass (empty cell, coincident robots) gives step = gradient = 0,
/// target = p. `heading` is reported when step is zero.
Command centroid_command(const StarDomain& domain, const Density& density,
                         const QuadratureTolerance& tolerance, double heading);

/// Fallback of sections 4.2.5 / 5.2.2: the unlimited centroidal search in V_i^{*ε} ∩ V_i
/// (all neighbours) with φ ≡ 1; mode = kFallback. The control law limits ‖u‖ ≤ 1
/// (control_law.h). Used by every exploration strategy for a robot whose frozen share s̃_i
/// is empty; it resumes exploring as soon as a snapshot gives it frontier again.
class FallbackStrategy final : public Strategy {
 public:
  explicit FallbackStrategy(StrategyParameters parameters);

 private:
  Command do_command(const WorldView& view, std::size_t i) const override;
  std::string do_name() const override { return "fallback"; }
  StrategyParameters parameters_;
};

/// The fallback command itself (what FallbackStrategy returns).
Command fallback_command(const WorldView& view, std::size_t i,
                         const StrategyParameters& parameters);

/// Robot i has frontier in its cell that it can reach: s̃_i ≠ ∅ and d_g(p_i, s̃_i) < ∞. A
/// share that no path reaches (behind a gap narrower than 2ε on a grid map, where Q_ε splits)
/// gives the robot nothing to move to; it then takes the fallback law like an unemployed
/// robot (section 4.2.5) instead of an infinite objective.
bool has_reachable_share(const WorldView& view, std::size_t i);

/// Centroidal search-based DisCoverage: convex maps, objective (4.1) with gradient (4.7) on
/// the r̄-limited Voronoi cell V_{i,r̄} (4.2); any map, objective (4.22) with gradient (4.23)
/// on V*ε_{i,r̄} (4.21) ∩ V_i (domains.h). Density (4.5) with d_g(·, s̃_i) from the
/// snapshot's frozen share and φ = 1 outside S, or (4.6). Empty share → fallback.
class CentroidalDisCoverage final : public Strategy {
 public:
  explicit CentroidalDisCoverage(StrategyParameters parameters);

 private:
  Command do_command(const WorldView& view, std::size_t i) const override;
  std::string do_name() const override { return "centroidal"; }
  StrategyParameters parameters_;
};

}  // namespace dcv
