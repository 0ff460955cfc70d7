#pragma once
/// \file
/// The vocabulary of the strategies: which strategy (StrategyType), its density, its heading
/// search, its integration domain, and every parameter (StrategyParameters). A light header
/// (no geometry): the run config (integrators/run_config.h) is written in these types.
/// The strategies themselves are in strategy.h and its siblings; docs/strategies.md.

#include <memory>

#include "dcv/engine/domains/quadrature_tolerance.h"

namespace dcv {

class Density;

enum class StrategyType {
  kCentroidal,       ///< centroidal DisCoverage (4.1)/(4.22), gradient (4.7)/(4.23)
  kOrientation,      ///< orientation DisCoverage (4.39)/(4.49), heading law (4.44)
  kMinDist,          ///< nearest frontier point along e(p, q*) (section 5.2.1)
  kFallback,         ///< unlimited centroidal search, sections 4.2.5, 5.2.2
  kCoverageCover,    ///< H_cover (3.14), gradient (3.16)
  kCoverageArea,     ///< H_area (3.18), gradient (3.19)
  kCoverageLimited,  ///< H_lim (3.21), gradient (3.22)
};

/// The static coverage strategies of section 3.1: no exploration goal; their equilibrium (a
/// centroidal Voronoi configuration) is the result, so a run of one never stalls and is
/// never perturbed at a separatrix.
constexpr bool is_coverage(StrategyType s) {
  return s == StrategyType::kCoverageCover || s == StrategyType::kCoverageArea ||
         s == StrategyType::kCoverageLimited;
}

/// The density of the centroidal DisCoverage objective.
enum class FrontierDensityKind {
  kGaussian,          ///< (4.5): exp(−d_g²/2σ²) in S, 1 outside
  kNegativeDistance,  ///< (4.6): −d_g
};
/// How δ* is found (Remark 4.17, Fig. 4.24).
enum class HeadingSearchMode {
  kLocal,   ///< follow the local maximum uphill from the current heading δ_i
  kGlobal,  ///< global maximum: dense scan, then golden-section refinement
};
/// Which integration domain the centroidal strategies use.
enum class DomainModel {
  kAuto,        ///< (4.1)/(3.21) r̄-limited Voronoi cell if Q is convex, else (4.21)/(4.22)
  kVoronoi,     ///< V_{i,r̄} of (4.2) (convex maps only; ε ignored)
  kVisibility,  ///< V*ε_{i,r̄} of (4.21) ∩ geodesic Voronoi cell
};

/// MinDist on the grid frontier (frontier_cell > 0): the distance to a frontier cell.
enum class GridMetric {
  kGeodesic,  ///< the exact d_g to the cell's point, the path's first segment (GeodesicSource)
  kOctile,    ///< shortest 8-connected path over free grid cells (grid_paths.h), its first cell
};

/// Parameters of all strategies (engine's own struct: engine does not see the run config).
struct StrategyParameters {
  double integration_range = 0.5;  ///< r̄, m (also the range r of H_area / H_lim)
  double epsilon = 0.0;            ///< ε, m
  double sigma = 2.0;              ///< σ, m: density (4.5) and distance component of (4.41)
  double theta = 0.5;              ///< θ, rad: opening angle of (4.41)
  FrontierDensityKind density = FrontierDensityKind::kGaussian;
  HeadingSearchMode heading_search = HeadingSearchMode::kLocal;
  DomainModel domain = DomainModel::kAuto;
  QuadratureTolerance quadrature{};
  /// Largest angular step (rad) at which the active Voronoi anchor is sampled along the
  /// domain boundary in nonconvex maps (switch angles are then bisected to 1e-12 rad); an
  /// anchor active on a shorter angular interval than this may be missed.
  double voronoi_angular_step = 0.02;
  /// Longest piece (m) of the fixed Gauss–Legendre rule over s̃_i used to search δ*.
  double orientation_node_spacing = 0.05;
  /// MinDist only: the frontier as a set of grid cells of this size (m), as in the thesis's
  /// 0.2 m grid simulator (frontier_cells.h); 0: the exact frontier.
  double frontier_cell = 0.0;
  /// MinDist with frontier_cell > 0: how the distance to a frontier cell is measured.
  GridMetric grid_metric = GridMetric::kGeodesic;
  /// A-priori density φ(q) of the orientation objective (Remark 4.15); null: φ ≡ 1.
  std::shared_ptr<const Density> prior_density;
  /// Density of the coverage objectives (section 3.1); null: φ ≡ 1.
  std::shared_ptr<const Density> coverage_density;
};

/// Throws std::invalid_argument naming the first impossible field (r̄ ≤ 0 — +∞ allowed —,
/// ε < 0, σ ≤ 0, θ ≤ 0, steps ≤ 0, non-finite values).
void validate(const StrategyParameters& parameters);

}  // namespace dcv
