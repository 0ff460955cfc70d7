#pragma once
/// \file
/// The vector field of a strategy at one state, its critical points and separatrix, and the
/// measurement of Assumption 4.2 (docs/field.md).
///
/// Field (Figs. 4.6, 4.7, 4.9, 4.19–4.21). At the nodes of a grid of spacing H (the centres
/// (k + ½)H of the lattice cells) that lie in S ∩ V_i ∩ Q_ε — explored, in robot i's geodesic
/// Voronoi cell of the state's positions, and in Q_ε — robot i is moved to the node, the
/// snapshot and the other robots fixed, and the strategy's command gives −∂H_i/∂p_i
/// (Command::objective.gradient; for orientation, whose objective is a function of the
/// heading, the direction u(δ*) of the heading law (4.44)).
///
/// Critical points (Cor. 4.2/4.4: ∂H_i/∂p_i = 0 with s̃_i ≠ ∅). Candidates are the grid cells
/// (three or four corners in one robot's domain, no wall across an edge) over which each component of the analytic
/// gradient, widened by its error bound, takes both signs; each starts at the zero of the
/// cell's linear model and is refined by Newton's method on the analytic gradient with the
/// grid's Jacobian, replaced by the difference Hessian of critical_point.h where a step
/// stalls (a pseudo-inverse: near-zero eigenvalues are skipped, so a line of equilibria is
/// reached across it), steps ≤ H halved until the measure (strategy.h: ‖m_φ − p‖ in m for
/// the centroidal strategies) decreases and the point stays in the domain. A point counts
/// when its measure, at the Hessian's quadrature, is below `critical_threshold`; it is
/// classified by its Hessian (4.12); points closer than H/2 are one (cells are taken in
/// order of their least corner measure). A line of critical points (Fig. 4.6b) gives one per
/// cell it crosses. A robot whose share is empty or unreachable has none (its law is the
/// fallback), nor have orientation (no p-gradient) and MinDist (‖∇d_g‖ = 1).
///
/// Separatrix (Fig. 4.7: the points of maximal distance to the frontier, the "maximum
/// clearance" set). The ridge of d_g(·, s̃_i): where the direction of the shortest path to the
/// share — toward SegmentDistance::first_waypoint, the negative gradient of d_g — jumps. A grid
/// edge (not through a wall: there the paths differ because of the wall) whose end directions differ by more than `ridge_angle_deg` is bisected (40 halvings)
/// on which end the midpoint's direction is nearer to; if the directions at the final
/// bracket still differ by that angle the edge crosses the ridge there (a smooth turn, near
/// the centre of a round frontier, narrows below it and is no crossing). The crossings are
/// joined per grid cell as in marching squares (two crossings: a segment; three or four: each
/// to their mean, a junction) and the segments chained into polylines. Resolution: the
/// ridge is located to ~1e-12·H along each crossed edge and drawn straight across cells; a
/// ridge piece shorter than H, or one whose two sides' directions differ by less than the
/// angle, may be missed.
///
/// Assumption 4.2 measured. The proofs differentiate H*_i as if V*ε_{i,r̄} did not move with
/// p_i; Remark 4.8 argues that away from walls it does not matter. Here the analytic gradient
/// (4.23) 2A_φ(p − m_φ) is compared with central differences of
///   H*_i(p) = J_φ(D(p), p) − r̄²·A_φ(D(p))   (+ r̄²·A_φ(V_i), constant in p),
/// D(p) = V*ε_{i,r̄}(p) ∩ V_i recomputed at p ± h·e_k: (4.22) completed with the r̄² term of
/// (4.1)/(3.21), whose boundary integral over the moving r̄-circle cancels that of the first
/// term, so that with no wall in reach — or in a convex map, where D = V_{i,r̄} of (4.2) and
/// (4.7) is exact — the two agree to the difference error. What remains is the moving shadow
/// boundary of D behind reflex vertices, ∮(‖q − p‖² − r̄²)φ v·n ds: Assumption 4.2's error.
/// Unlimited domains (fallback, coverage cover) use H*_i = J_φ(D(p), p); coverage area and
/// MinDist their own H (−A_φ, d_g). Where another robot is within 2·reach of p (reach = r̄, ∞
/// for unlimited domains) the Voronoi cell moves too and adds a bisector term that is not
/// Assumption 4.2's: such points are reported but left out of the statistics, as are points
/// where ‖finite difference‖ is not 10 times its error bound (near critical points).
/// The differences use the quadrature of AssumptionOptions (relative 1e-8, tighter than the
/// run's 1e-4): with the objective's own error bounds δH (H_error + r̄²·mass_error) the noise
/// of a central difference is ≤ (δH₊ + δH₋)/2h per component, reported per point as
/// `error_bound` and required to be a tenth of ‖finite difference‖ for the point to count;
/// at h = 1e-3·L (L = r̄) the measured disagreement where Assumption 4.2 holds exactly (no
/// reflex vertex within r̄) is ≤ 1e-5 relative, against 2e-2 beside a reflex vertex
/// (tests/analysis/vector_field_test.cpp; 1e-7 gives 4e-5, 1e-9 costs 2.5× the time).

#include <cstddef>
#include <optional>
#include <vector>

#include "dcv/engine/domains/quadrature_tolerance.h"
#include "dcv/engine/strategies/critical_point.h"
#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/strategies/strategy_parameters.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/maps/vec2.h"

namespace dcv {

// ------------------------------------------------------------------ Assumption 4.2

struct AssumptionOptions {
  /// h of the differences of H*, m; 0 selects 1e-3·L (L = r̄ when finite, else the map's
  /// bounding-box diagonal).
  double step = 0.0;
  /// The quadrature of every H* and gradient compared.
  QuadratureTolerance quadrature{.absolute = 1e-14, .relative = 1e-8, .max_evaluations = 400000};
  /// A point enters the statistics when ‖finite difference‖ > this × its error bound.
  double resolved_factor = 10.0;
};

/// The analytic gradient against the difference gradient of H*_i at one point.
struct AssumptionSample {
  Vec2 position{};
  std::size_t robot = 0;
  Vec2 analytic{};           ///< ∂H_i/∂p_i as the strategy computes it ((4.23), (4.7), ...)
  Vec2 finite_difference{};  ///< central differences of H*_i with the domain moving
  double relative_error = 0.0;  ///< ‖analytic − finite_difference‖ / ‖finite_difference‖
  double angle_deg = 0.0;       ///< ∠(analytic, finite_difference), degrees (NaN if a norm is 0)
  /// Bound of ‖finite_difference − difference of exact H*‖ + the analytic gradient's error,
  /// from the cubature's estimates (not the truncation, O(h²)).
  double error_bound = 0.0;
  bool one_sided = false;    ///< a neighbour p ± h·e_k was outside Q_ε
  /// Another robot within 2·reach of p: the Voronoi cell moves with p (left out).
  bool voronoi_cut = false;
  /// The robot runs the fallback (empty share) at p, or the strategy has no p-gradient.
  bool fallback = false;
  /// ‖finite_difference‖ > resolved_factor·error_bound and the norms are non-zero.
  bool resolved = false;
  /// In the statistics: resolved, not voronoi_cut, not fallback.
  bool counted() const { return resolved && !voronoi_cut && !fallback; }
};

/// Statistics of the counted samples (NaN where there are none).
struct AssumptionStatistics {
  std::size_t samples = 0;    ///< all samples
  std::size_t counted = 0;    ///< in the statistics
  std::size_t excluded_voronoi = 0;
  std::size_t excluded_unresolved = 0;
  std::size_t excluded_fallback = 0;
  double max_angle_deg = 0.0;
  double median_angle_deg = 0.0;
  double median_relative_error = 0.0;
  double max_relative_error = 0.0;
  double share_over_90_deg = 0.0;  ///< counted samples with angle > 90°: the law ascends H*
  std::vector<Vec2> over_90_deg;   ///< their positions
};

/// The strategy, with the tightened quadrature, and the difference of H*_i.
class AssumptionProbe {
 public:
  /// \throws std::invalid_argument for orientation (no p-gradient to compare), impossible
  ///         parameters or options.
  AssumptionProbe(StrategyType type, StrategyParameters parameters, AssumptionOptions options = {});
  double step(const MapIndices& indices) const;
  const AssumptionOptions& options() const { return options_; }
  /// Robot i moved to p (snapshot and other robots fixed). \pre in_q_epsilon_for_probe(p).
  AssumptionSample measure(const WorldView& view, std::size_t i, Vec2 p) const;
  AssumptionSample measure(const WorldView& view, std::size_t i) const {
    return measure(view, i, view.position(i));
  }

 private:
  HessianProbe probe_;  ///< the strategy at the assumption's quadrature (its Hessian unused)
  AssumptionOptions options_;
};

/// Assumption 4.2 at one state for one robot (e.g. along a run from a mapping-log replay):
/// AssumptionProbe(type, parameters, options).measure(view, i).
AssumptionSample measure_assumption_4_2(StrategyType type, const StrategyParameters& parameters,
                                        const WorldView& view, std::size_t i,
                                        const AssumptionOptions& options = {});

AssumptionStatistics summarise_assumption(const std::vector<AssumptionSample>& samples);

// ------------------------------------------------------------------ the field

struct FieldOptions {
  double resolution = 0.25;          ///< H, m
  std::vector<std::size_t> robots;   ///< robots evaluated; empty: all
  HessianOptions hessian;            ///< the Hessian of the critical points
  /// Equilibrium measure below which a refined point is critical (the run's
  /// separatrix.gradient_threshold by default in the CLI).
  double critical_threshold = 1e-6;
  int newton_iterations = 30;
  double ridge_angle_deg = 60.0;     ///< direction jump that marks the separatrix
  bool critical_points = true;
  bool separatrix = true;
  bool assumption = false;           ///< measure Assumption 4.2 at every node
  AssumptionOptions assumption_options;
  std::size_t max_nodes = 4'000'000;  ///< grid nodes over the map's bounding box, at most
};

/// The nodes (k + ½)·H of the lattice over the map's bounding box: node (ix, iy) is at
/// origin + (ix·H, iy·H).
struct FieldGrid {
  Vec2 origin{};
  double spacing = 0.0;
  int nx = 0, ny = 0;
};

/// One node of the field.
struct FieldPoint {
  Vec2 position{};
  int ix = 0, iy = 0;
  std::size_t robot = 0;
  Vec2 field{};           ///< −∂H_i/∂p_i (orientation: u(δ*))
  double measure = 0.0;   ///< equilibrium_measure of the command
  /// Bound of the error of ∂H_i/∂p_i from the cubature (gradient_error_bound).
  double gradient_error = 0.0;
  double H = 0.0;
  RobotMode mode = RobotMode::kExplore;
  std::optional<AssumptionSample> assumption;
};

struct CriticalPoint {
  Vec2 position{};
  std::size_t robot = 0;
  double measure = 0.0;   ///< equilibrium measure at the point
  int iterations = 0;     ///< Newton iterations from its grid candidate
  HessianReport hessian;  ///< at the point: class, eigenvalues, step, tolerance
};

struct SeparatrixLine {
  std::size_t robot = 0;
  Polyline points;
};

struct FieldAnalysis {
  FieldGrid grid;
  std::vector<std::size_t> robots;  ///< the robots evaluated
  std::vector<FieldPoint> points;   ///< row by row (iy, then ix)
  /// Nodes of the domain where the strategy refused the moved robot (e.g. ρ unbounded at a
  /// tangency); not in `points`.
  std::size_t failed_nodes = 0;
  std::vector<CriticalPoint> critical_points;  ///< by robot, then x, then y
  std::vector<SeparatrixLine> separatrix;
  std::optional<AssumptionStatistics> assumption;
  double hessian_step = 0.0;     ///< h of the Hessians (m)
  double assumption_step = 0.0;  ///< h of the differences of H* (m; 0 without the measurement)
};

/// The grid over the map's bounding box. \throws std::invalid_argument for H ≤ 0, H not
/// finite, or more than max_nodes nodes.
FieldGrid field_grid(const PolygonMap& map, double resolution, std::size_t max_nodes);

/// The field, critical points, separatrix and (options.assumption) the Assumption 4.2
/// measurement of `type` at the state `view` (see the file comment).
/// \throws std::invalid_argument for a robot index out of range or impossible options;
///         AssumptionProbe's for the measurement with orientation.
FieldAnalysis analyse_field(StrategyType type, const StrategyParameters& parameters,
                            const WorldView& view, const FieldOptions& options);

}  // namespace dcv
