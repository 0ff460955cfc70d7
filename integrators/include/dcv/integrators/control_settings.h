#pragma once
/// \file
/// The dynamics block of Fig. 4.8: how a strategy's Command becomes the robot's reference
/// velocity ṗ_i — the normalised law of section 5.2, the saturated single integrator (3.13),
/// the wall slide of the constant-speed heading laws — with its settings from the run config.
#include "dcv/engine/strategies/control_law.h"
#include "dcv/engine/strategies/strategy.h"
#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/integrators/robot_dynamics.h"
#include "dcv/integrators/run_config.h"

namespace dcv {

/// How a Command becomes ṗ_i (the dynamics block of Fig. 4.8).
struct ControlSettings {
  DynamicsKind dynamics = DynamicsKind::kNormalised;
  double speed = 0.2;      ///< v (normalised law of section 5.2)
  double gain = 1.0;       ///< k of u = −k ∂H/∂p (3.13), folded convention
  double max_speed = 0.2;  ///< u_max of the saturation (3.13)
  UnicycleGains unicycle{};                    ///< kUnicycle: k_ω, ω_max
  DoubleIntegratorGains double_integrator{};   ///< kDoubleIntegrator: k_d, a_max
  double epsilon = 0.0;    ///< ε of Q_ε, for the wall terms of robot_dynamics.h
  /// The fallback law's speed under the normalised law (control_law.h).
  FallbackSpeed fallback_speed = FallbackSpeed::kSaturated;
  /// Orientation in continuous time: the heading law (4.44) ṗ = v·u(δ*) would drive a robot
  /// heading at a wall out of Q. Within wall_slide_distance (r̄) of ∂Q_ε its velocity slides
  /// along the nearest wall (wall_sliding_velocity, robot_dynamics.h): the approach speed is
  /// limited, the tangential part kept, so the robot never reaches ∂Q_ε and never stops
  /// against a wall it meets at an angle. MinDist in continuous time slides the same way
  /// (its heading points into the wall at a corner waypoint). 0: off.
  double wall_slide_distance = 0.0;
  /// Upper bound of ‖ṗ_i‖ (u_max for the single integrator, else v): bounds the path
  /// travelled in a step.
  double speed_bound() const;
};
ControlSettings control_settings(const RunConfig& config);

/// The reference velocity of robot i at p: control_velocity for the normalised and
/// single-integrator laws, normalised_velocity for the state-carrying dynamics, sliding along
/// the nearest wall (ControlSettings::wall_slide_distance) in explore mode. `wall`:
/// wall_clearance(walls, p, ε) if the caller has it already (one edge scan instead of two).
Vec2 reference_velocity(const Command& command, Vec2 p, const ControlSettings& control,
                        const ContractedVisibility& walls, const WallClearance* wall = nullptr);

/// ṗ_i for one command: normalised_velocity (kNormalised: constant speed v toward the
/// target, fallback law of section 5.2.2) or single_integrator_velocity (kSingleIntegrator).
/// \throws std::invalid_argument for the dynamics that have state of their own (unicycle,
///         double integrator): only ClosedLoopModel integrates them (continuous time).
Vec2 control_velocity(const Command& command, const ControlSettings& control);

}  // namespace dcv
