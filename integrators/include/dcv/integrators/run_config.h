#pragma once
/// \file
/// A run, fully described (ARCHITECTURE.md "Configuration and traces"): a plain struct with
/// the defaults of the thesis's chapter 5 (section 5.3), written in the engine's vocabulary
/// (StrategyType, FrontierDensityKind, HeadingSearchMode, QuadratureTolerance) and the
/// integrator's (CvodeOptions). Its fields are listed once, in run_config_fields.h, which
/// drives the JSON reader and writer, the flags of `discoverage run` and validate().

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dcv/engine/strategies/control_law.h"
#include "dcv/engine/strategies/strategy_parameters.h"
#include "dcv/integrators/cvode_integrator.h"
#include "dcv/integrators/robot_dynamics.h"
#include "dcv/maps/vec2.h"

namespace dcv {

enum class DynamicsKind {
  kNormalised,        ///< constant speed v toward the target (section 5.2); default
  kSingleIntegrator,  ///< ṗ = u, u = −k ∂H/∂p saturated at u_max (3.13), (4.36)/(4.37)
  kUnicycle,          ///< (4.38)/(4.52) with a heading-tracking controller
  kDoubleIntegrator,  ///< p̈ = u with a PD law (section 4.2.6)
};

enum class TimeMode { kContinuous, kDiscrete };

/// What a run does when the stall criterion still holds after the rounds of stall
/// perturbations (docs/time-integration.md, "Stall escape").
enum class StallEscape {
  kNone,             ///< the run ends `stalled` (the thesis's loop; deadlocks of Fig. 4.12a/4.13a)
  kNearestFrontier,  ///< robots with frontier left follow MinDist (5.2.1) until new area is sensed
};

/// Which separatrix events (Cor. 4.2/4.4) are perturbed. Every event records the class of the
/// Hessian (4.12) of H_i at the robot (engine/strategies/critical_point.h).
enum class SeparatrixPerturb {
  kAlways,   ///< every event (the thesis's rule: "an arbitrary perturbation must be added")
  kByClass,  ///< maxima and saddles only; minima and degenerate points are left to the law
};

/// The continuous run's solver: CVODE's tolerances on the positions (m) and headings (rad)
/// and its largest step, and the loop's own step rules. The defaults bound the local error
/// per step by 1e-4 relative + 10 µm, far below the other approximations of a run (the
/// explored set frozen between mapping updates, sensing every `mapping_spacing`); the solver
/// restarts after every mapping update, so tighter values mostly buy tiny first-order steps
/// (docs/time-integration.md). Each segment starts with a step of cvode.max_step.
/// The solver between mapping updates in continuous time (docs/time-integration.md,
/// "Choice of integrator").
enum class IntegratorKind {
  kCvode,         ///< CVODE's Adams method with fixed-point iteration, cvode_integrator.h
  kRungeKutta23,  ///< Bogacki–Shampine 3(2), runge_kutta_integrator.h
};

struct SolverConfig {
  IntegratorKind integrator = IntegratorKind::kRungeKutta23;
  /// The tolerances and the largest step of either integrator (the CVODE names are kept:
  /// the error test of both is a weighted RMS norm with these weights).
  CvodeOptions cvode{.relative_tolerance = 1e-4, .absolute_tolerance = 1e-5, .max_step = 0.5};
  double mapping_spacing = 0.05;     ///< m; sensing samples along a step's path
  /// s; below this CVODE step length the run takes explicit Euler steps of this length
  /// (a discontinuous right-hand side: sliding modes, chattering at deadlocks). Euler's local
  /// error ½h²·v·|δ̇| is ~1e-5 m at v = 0.2 m/s and a turn rate of 1 rad/s.
  double min_step = 1e-2;
};

struct SeparatrixConfig {
  /// equilibrium_measure (strategy.h: ‖m_φ − p_i‖ in m for the centroidal strategies, else
  /// ‖∂H_i/∂p_i‖) below this with frontier left → event
  double gradient_threshold = 1e-6;
  double perturbation = 0.05;        ///< m; magnitude of the seeded random displacement
  StallEscape stall_escape = StallEscape::kNearestFrontier;
  SeparatrixPerturb perturb = SeparatrixPerturb::kAlways;
};

/// A robot that fails at time t (docs/run-config.md, "Robot failures"): from t on it stands
/// still, senses nothing and drops out of the partition (the others' geodesic Voronoi cells
/// take its place); what it explored stays explored. In discrete time the failure takes
/// effect at the first iteration k ≥ t.
struct RobotFailure {
  int robot = 0;     ///< index into the run's starts
  double t = 0.0;    ///< s (or iterations), ≥ 0
};

struct RunConfig {
  std::string map;                      ///< path of the map file
  StrategyType strategy = StrategyType::kCentroidal;  ///< any but kFallback
  DynamicsKind dynamics = DynamicsKind::kNormalised;
  TimeMode time = TimeMode::kContinuous;
  FrontierDensityKind density = FrontierDensityKind::kGaussian;
  HeadingSearchMode heading_search = HeadingSearchMode::kLocal;

  std::optional<int> robots;            ///< N; with no `start`, random starts uniform in Q_ε
  std::vector<Vec2> start;              ///< explicit start positions (else the map's, else random)
  std::uint64_t seed = 1;
  /// Robots that fail during the run (chapter 1's robustness claim): at most N − 1, each
  /// robot at most once.
  std::vector<RobotFailure> failures;

  double sensing_range = 2.0;           ///< r, m (section 5.3)
  double integration_range = 0.5;       ///< r̄, m
  double epsilon = 0.0;                 ///< ε, m (0 in the thesis's simulations)
  double sigma = 2.0;                   ///< σ of the density (4.5), m
  double theta = 0.5;                   ///< θ, opening of the performance function (4.41)
  double speed = 0.2;                   ///< v, m/s (or m per iteration)
  /// The fallback law's speed (section 5.2.2 as written, or v up to the centroid).
  FallbackSpeed fallback_speed = FallbackSpeed::kSaturated;
  double gain = 1.0;                    ///< k in u = −k ∂H/∂p
  double max_speed = 0.2;               ///< u_max of the saturation (3.13), m/s
  double sagitta = 1e-3;                ///< chord tolerance of sensing arcs, m
  /// MinDist's frontier as grid cells of this size (m; the thesis's simulator: 0.2), or 0
  /// for the exact frontier (results/chapter5/README.md, "MinDist on a grid").
  double frontier_cell = 0.0;
  /// With frontier_cell > 0: exact distances to the cells, or paths on the 8-connected grid.
  GridMetric grid_metric = GridMetric::kGeodesic;

  double t_max = 2000.0;                ///< s (or iterations)
  double target_fraction = 1.0 - 1e-6;  ///< explored when |S|/|Q| ≥ this
  /// With h > 0 the trace's explored fraction and milestones count grid cells of size h
  /// lying in Q that lie entirely in S, as the thesis's grid simulator does; the run still
  /// ends on |S|/|Q| ≥ target_fraction. 0: |S|/|Q|.
  double measure_cell = 0.0;
  double sample_spacing = 1.0;          ///< s between trace samples
  /// Record every mapping update (time, positions, headings, sensing points) in the trace's
  /// mapping_log, from which the analysis rebuilds each snapshot (docs/analysis.md).
  bool record_mapping_log = false;
  SolverConfig solver;
  /// Tolerance of the adaptive cubature of A_φ, m_φ, H over the integration domain (3.14),
  /// (4.22): the main cost lever of one right-hand-side evaluation (docs/integration.md).
  QuadratureTolerance quadrature{.absolute = 1e-12, .relative = 1e-4, .max_evaluations = 200000};
  SeparatrixConfig separatrix;
  UnicycleGains unicycle;                   ///< k_ω, ω_max of the unicycle (robot_dynamics.h)
  DoubleIntegratorGains double_integrator;  ///< k_d, a_max of the PD law (robot_dynamics.h)

  std::string out;                      ///< trace file (empty: none)
  std::string svg;                      ///< picture file (empty: none)
};

/// The engine's strategy parameters for a run config (r̄, ε, σ, θ, density, heading search,
/// quadrature; the integration domain is chosen automatically, eq. 4.1 vs 4.22).
StrategyParameters strategy_parameters(const RunConfig& config);

/// Stable names used in configs, flags and traces (run_config_fields.h lists them).
const char* to_string(StrategyType);
const char* to_string(DynamicsKind);
const char* to_string(TimeMode);
const char* to_string(FrontierDensityKind);
const char* to_string(HeadingSearchMode);
const char* to_string(StallEscape);
const char* to_string(SeparatrixPerturb);
const char* to_string(IntegratorKind);
const char* to_string(FallbackSpeed);
const char* to_string(GridMetric);

/// Checks every value (σ > 0, ranges > 0, ε ≥ 0, N ≥ 1, tolerances > 0, ...: the lower
/// bounds of run_config_fields.h) and the relations between fields. Throws
/// InputError(where, field, fault) naming the first impossible field.
void validate(const RunConfig& config, const std::string& where);

}  // namespace dcv
