#pragma once
/// \file
/// The second-order test of an equilibrium ∂H_i/∂p_i = 0 ((4.11), (4.25)): the Hessian (4.12)
/// of robot i's objective H_i at a point p, by central differences of the strategy's own
/// analytic gradient (Command::objective.gradient: 2A_φ(p − m_φ) of (4.7)/(4.23),
/// (3.16)/(3.22); −e(p, q*) for MinDist; (3.19)) with robot i moved to p ± h·e_k and
/// everything else — the frozen snapshot (Assumption 4.1), the other robots — fixed; its
/// eigenvalues in closed form; and the class of the point:
///   maximum    both eigenvalues < −tol: (4.12) negative definite, the unstable equilibrium
///              of Fig. 4.6a that Cor. 4.2/4.4 leave by a perturbation;
///   saddle     one < −tol, the other > tol (unstable too: the flow leaves along the first);
///   minimum    both > tol: a stable equilibrium, the centroidal configuration the law seeks;
///   degenerate otherwise (an eigenvalue within ±tol: a line of equilibria as in Fig. 4.6b,
///              or a point the test cannot decide).
///
/// The step and the tolerance (docs/field.md, "Tolerances"). The gradients are computed with
/// a quadrature tightened to `HessianOptions::quadrature` (relative 1e-7; a run uses 1e-4).
/// With ε_G the gradient's own error bound — from the cubature's estimates, |δ(2A_φ(p − m_φ))|
/// ≤ 2√2·error_estimate·R with R the domain's radius scale (WeightedMoments), i.e.
/// 2√2·√(H_error·mass_error) — a central difference of step h is off by at most ε_G/h
/// (2ε_G/h one-sided) from the difference of exact gradients, and that by O(h²·|∇³H|) from
/// the Hessian. With h = 1e-2·L (L = r̄, or the map's diagonal for unlimited domains) the
/// truncation is ~(h/L)² = 1e-4 of the Hessian's scale 2|A_φ| (the Hessian of a coverage
/// objective with φ ≡ 1 is exactly 2A·I), the noise ≤ 2√2·1e-7·L/h ≈ 3e-5 of it. An
/// eigenvalue counts as zero within tol = max(relative_tolerance·scale, 10·(noise bound)),
/// relative_tolerance = 1e-3: ten times the truncation, thirty times the noise, and a
/// twentieth of the eigenvalues of Fig. 4.6a (≈ −0.026·2A at r̄ = 0.5 m, r = 1 m, σ = 2 m).
/// (The density (4.5) of a polygonal frontier has kinks along the medial axis of the
/// frontier, where the degree-7 cubature converges slowly: relative 1e-7 costs ~20–70 ms
/// a command in the disk of Fig. 4.6a, 1e-8 reaches the evaluation cap; hence these values.)

#include <array>
#include <cstddef>
#include <memory>

#include "dcv/engine/domains/quadrature_tolerance.h"
#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/strategies/strategy_parameters.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/maps/vec2.h"

namespace dcv {

enum class CriticalPointClass { kMaximum, kSaddle, kMinimum, kDegenerate };

/// "maximum", "saddle", "minimum", "degenerate" (the names of docs/field.md and traces).
const char* to_string(CriticalPointClass kind);

/// A symmetric 2×2 matrix [[xx, xy], [xy, yy]].
struct SymmetricMatrix2 {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

/// Eigenvalues in ascending order with unit eigenvectors (vectors[k] belongs to values[k]).
struct SymmetricEigen2 {
  std::array<double, 2> values{};
  std::array<Vec2, 2> vectors{};
};

/// Closed form: λ = (xx + yy)/2 ∓ √(((xx − yy)/2)² + xy²) (the larger root computed without
/// cancellation, the smaller from the determinant where that is more accurate); the
/// eigenvector of λ_max at angle ½·atan2(2xy, xx − yy), the other orthogonal to it.
SymmetricEigen2 symmetric_eigen(const SymmetricMatrix2& m);

/// The class of a critical point with these eigenvalues (ascending), an eigenvalue within
/// ±tolerance counting as zero (see the file comment).
CriticalPointClass classify(const std::array<double, 2>& eigenvalues, double tolerance);

struct HessianOptions {
  /// h, m; 0 selects 1e-2·L with L = r̄ when finite, else the map's bounding-box diagonal.
  double step = 0.0;
  /// An eigenvalue |λ| ≤ relative_tolerance·scale counts as zero (scale = 2|A_φ| where the
  /// strategy integrates a domain, else 1).
  double relative_tolerance = 1e-3;
  /// The quadrature of the gradients differenced (tighter than a run's 1e-4: see the file
  /// comment).
  QuadratureTolerance quadrature{.absolute = 1e-14, .relative = 1e-7, .max_evaluations = 400000};
};

/// The Hessian (4.12) of H_i at one point and what it says.
struct HessianReport {
  Vec2 position{};
  /// (J + Jᵀ)/2 of the Jacobian J_kl = ∂G_k/∂p_l of the analytic gradient G.
  SymmetricMatrix2 hessian;
  /// |J_xy − J_yx|/2: how far the analytic field is from a true gradient at this step (it is
  /// one under Assumption 4.2, and J is symmetric when H_i is C²).
  double asymmetry = 0.0;
  SymmetricEigen2 eigen;
  CriticalPointClass kind = CriticalPointClass::kDegenerate;
  double step = 0.0;         ///< h used, m
  double scale = 1.0;        ///< 2|A_φ(D)| at p, or 1 without a domain
  double tolerance = 0.0;    ///< the absolute tolerance applied to the eigenvalues
  double error_bound = 0.0;  ///< the noise bound ε_G/h (2ε_G/h one-sided) of the entries
  /// A difference was taken one-sided because p + h·e_k or p − h·e_k is not in Q_ε.
  bool one_sided = false;
  /// Neither p + h·e_k nor p − h·e_k is in Q_ε for some axis: no Hessian (class degenerate).
  bool undefined = false;
  /// The command at p with the tightened quadrature (the analytic gradient there).
  Command command;
};

/// p ∈ Q_ε: finite, strictly inside Q and dist(p, ∂Q) ≥ ε (where every strategy accepts a
/// robot; the integrators' in_q_epsilon without the finiteness check, which engine cannot see).
bool in_q_epsilon_for_probe(const MapIndices& indices, Vec2 p, double epsilon);

/// A strategy built with the tightened quadrature, moved about one robot at a time.
/// Immutable; as thread-safe as the strategies (const, no caches).
class HessianProbe {
 public:
  /// \throws std::invalid_argument for impossible parameters or options (h < 0, tolerance
  ///         ≤ 0, non-finite values).
  HessianProbe(StrategyType type, StrategyParameters parameters, HessianOptions options = {});
  ~HessianProbe();
  HessianProbe(HessianProbe&&) noexcept;
  HessianProbe& operator=(HessianProbe&&) noexcept;

  StrategyType type() const { return type_; }
  /// The strategy's parameters with `options().quadrature` in place of theirs.
  const StrategyParameters& parameters() const { return parameters_; }
  const HessianOptions& options() const { return options_; }
  const Strategy& strategy() const { return *strategy_; }
  /// h for this map (options().step, or its default).
  double step(const MapIndices& indices) const;

  /// Robot i's command with robot i at p instead of view.position(i): the view's snapshot,
  /// other positions and headings unchanged (its Voronoi cells recomputed for the move).
  /// \pre in_q_epsilon_for_probe(p).
  Command command_at(const WorldView& view, std::size_t i, Vec2 p) const;

  /// The Hessian of H_i at p (robot i moved there). \pre in_q_epsilon_for_probe(p).
  HessianReport hessian(const WorldView& view, std::size_t i, Vec2 p) const;
  /// At robot i's own position.
  HessianReport hessian(const WorldView& view, std::size_t i) const {
    return hessian(view, i, view.position(i));
  }

 private:
  StrategyType type_;
  StrategyParameters parameters_;
  HessianOptions options_;
  std::unique_ptr<Strategy> strategy_;
};

/// ε_G: the bound of the error of a command's analytic gradient from the cubature's own
/// estimates, 2√2·√(H_error·mass_error) (0 where the gradient is closed form: φ constant,
/// MinDist).
double gradient_error_bound(const Command& command);

}  // namespace dcv
