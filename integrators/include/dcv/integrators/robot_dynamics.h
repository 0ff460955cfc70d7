#pragma once
/// \file
/// The robot dynamics with state of their own (section 4.2.6, 4.3.7): the unicycle (4.38)/(4.52)
/// and the double integrator p̈ = u, each with the control law that makes it track the
/// reference velocity w_i of the normalised law (section 5.2: ‖w_i‖ = v toward the target,
/// slower only to reach the centroid in fallback, 5.2.2). Pure functions of one robot's state;
/// the closed-loop model (closed_loop_model.h) assembles them. See docs/time-integration.md.

#include "dcv/engine/visibility/contracted_visibility.h"
#include "dcv/maps/polygon_map.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// How far p is from leaving Q_ε: `clearance` = d(p, ∂Q) − ε (m, over every edge of the boundary
/// and the obstacles), `normal` the unit vector from the nearest wall point toward p (the
/// direction away from that wall; zero if p is on the wall). Numerical (double arithmetic, no
/// topological decision): it only shapes the braking terms below.
struct WallClearance {
  double clearance = 0.0;
  Vec2 normal{};
};
WallClearance wall_clearance(const ContractedVisibility& walls, Vec2 p, double epsilon);

/// A velocity w that slides along the nearest wall instead of entering the band of width
/// `distance` inside ∂Q_ε: with the approach speed a = −w·n toward that wall and the clearance
/// c, the approach component is limited to (‖w‖/distance)·max(c, 0) and the tangential
/// component kept,
///   w' = w + max(0, a − ‖w‖·max(c, 0)/distance)·n,
/// so w' = w farther than `distance` from ∂Q_ε, the clearance decays at most exponentially
/// (rate ‖w‖/distance) and p never leaves Q_ε; a robot heading at a wall or a pillar corner
/// moves on along it at ‖w‖·sin of the angle of incidence (the continuous-time counterpart of
/// the sliding discrete steps, docs/time-integration.md). `distance` > 0.
Vec2 wall_sliding_velocity(Vec2 w, const WallClearance& wall, double distance);

/// Gains of the unicycle's heading-tracking controller.
struct UnicycleGains {
  double turn_rate_gain = 2.0;  ///< k_ω, 1/s
  double max_turn_rate = 2.0;   ///< ω_max, rad/s
};

/// The unicycle's inputs u_i = (v_i, ω_i) of (4.38).
struct UnicycleInput {
  double v = 0.0;      ///< m/s, ≥ 0
  double omega = 0.0;  ///< rad/s
};

/// Heading-tracking controller for (4.38): a variant of Cortés et al. [50, §V] (after Astolfi
/// [22]) with the reference velocity w of the normalised law. With δ_des = atan2(w) and the
/// heading error e = wrap(δ_des − δ):
///   ω = sat_{ω_max}(k_ω·e),    v = ‖w‖·max(0, cos e)
/// (v is the projection of w onto the heading, never negative, never above ‖w‖ ≤ v_max). For a
/// constant δ_des the error decays as e(t) = e(0)·exp(−k_ω t) once |k_ω e| ≤ ω_max, and at the
/// constant rate ω_max before. w = 0 gives (0, 0). Wall barrier: while the heading points toward
/// the nearest wall, v is limited so that the approach speed −v·(cos δ, sin δ)·n ≤ k_ω·clearance,
/// hence the clearance decays at most exponentially and the robot stays in Q_ε.
UnicycleInput unicycle_input(Vec2 reference_velocity, double heading, const WallClearance& wall,
                             const UnicycleGains& gains);

/// Gains of the double integrator's PD law.
struct DoubleIntegratorGains {
  double velocity_gain = 2.0;     ///< k_d, 1/s
  double max_acceleration = 0.5;  ///< a_max, m/s²
};

/// PD law for p̈ = u (section 4.2.6, Cortés et al. [50]: u = −k_p ∂H/∂p − k_d ṗ) with the
/// proportional term replaced by the normalised reference k_d·w:
///   u = sat_{a_max}(k_d·(w − ṗ)) = sat_{a_max}(k_d·w − k_d·ṗ),
/// so ṗ → w and ‖ṗ‖ ≤ v_max is invariant (d‖ṗ‖²/dt ≤ 2s·k_d‖ṗ‖(‖w‖ − ‖ṗ‖), s ∈ (0, 1] the
/// saturation factor). Braking (momentum can carry the robot out of Q_ε where w turns): with
/// the approach speed a = −ṗ·n toward the nearest wall, c the clearance and the weight
/// σ = clamp(a/(k_d·c) − 1, 0, 1), the inward component of the PD term is scaled by (1 − σ)
/// and σ·(a²/c)·n is added. σ = 0 unless the robot closes in faster than k_d·c (within
/// v_max/k_d = 0.1 m of a wall for the defaults); for a ≥ 2k_d·c, σ = 1 and a/c cannot grow,
/// so a ≤ max(2k_d, a(0)/c(0))·c and the clearance decays at most exponentially: the robot
/// stays in Q_ε. The braking term is a safety layer outside a_max and only reduces ‖ṗ‖.
/// A trial state with clearance ≤ 0 uses c = 1e-9 m.
Vec2 double_integrator_acceleration(Vec2 reference_velocity, Vec2 velocity,
                                    const WallClearance& wall, const DoubleIntegratorGains& gains);

}  // namespace dcv
