#pragma once
/// \file
/// Static coverage on a known map (section 3.1): continuous-time Lloyd (3.13) toward a
/// centroidal Voronoi configuration. No frontier, no mapping; the density is
/// StrategyParameters::coverage_density (constant 1 by default, or e.g. a Gaussian mixture).

#include <string>

#include "dcv/engine/strategies/strategy.h"

namespace dcv {

enum class CoverageObjective {
  kCover,    ///< H_cover (3.14) on V_i, gradient (3.16)
  kArea,     ///< H_area (3.18) on V_i ∩ B̄(p_i, r), gradient (3.19)
  kLimited,  ///< H_lim (3.21) on V_{i,r} = V_i ∩ B̄(p_i, r), gradient (3.22)
};

/// Domains: in a convex map (DomainModel kAuto/kVoronoi) the convex Voronoi cell
/// (Algorithm A.1) or the r-limited cell (limited_voronoi_cell); otherwise the visibility
/// sets V_i^{*ε} ∩ V_i or V*ε_{i,r} ∩ V_i (domains.h), with r = integration_range.
/// kCover/kLimited: centroid_command (H = J_φ; the r²·A_φ(V_i \ V_{i,r}) term of (3.21) is
/// not computed — it does not enter the gradient).
/// kArea: ∂H_area/∂p = −∫_{V_i ∩ ∂B̄(p,r)} n_out φ ds = −∫ u(θ) φ(p + r u(θ)) r dθ over the
/// sectors of the domain bounded by the circle (3.19) — closed form for a constant density,
/// adaptive Gauss–Kronrod in θ (to the quadrature tolerance) otherwise; step = −∂H/∂p,
/// target = p + step, H = −A_φ(domain).
class CoverageStrategy final : public Strategy {
 public:
  CoverageStrategy(CoverageObjective objective, StrategyParameters parameters);

 private:
  Command do_command(const WorldView& view, std::size_t i) const override;
  std::string do_name() const override;
  CoverageObjective objective_;
  StrategyParameters parameters_;
};

}  // namespace dcv
