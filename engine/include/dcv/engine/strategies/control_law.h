#pragma once
/// \file
/// Per-robot control laws: from a strategy's Command to the velocity ṗ_i (the dynamics
/// block of Fig. 4.8). The unicycle and double-integrator models, which have state of their
/// own, are the time loop's business; they track `Command::velocity_direction`.

#include "dcv/engine/strategies/strategy.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// How fast a robot in fallback mode moves toward the centroid m of its visibility set.
enum class FallbackSpeed {
  /// Section 5.2.2 as written: ṗ = v·u, u = m − p limited to ‖u‖ ≤ 1 — speed v·min(1 m,
  /// ‖m − p‖)/1 m, slower than v within 1 m of the centroid (the default).
  kSaturated,
  /// The other reading: speed v until within v·(1 s or one iteration) of the centroid,
  /// ṗ = u limited to ‖u‖ ≤ v (a discrete step then lands on m).
  kFull,
};

/// The normalised law of section 5.2 in continuous time: constant speed v along
/// velocity_direction (centroidal, MinDist, coverage; for orientation this is the heading
/// law (4.44) ṗ = v(cos δ*, sin δ*)); in fallback mode the law of `fallback`.
/// \pre speed ≥ 0.
Vec2 normalised_velocity(const Command& command, double speed,
                         FallbackSpeed fallback = FallbackSpeed::kSaturated);

/// How the gain of the single integrator meets the gradient.
enum class GainConvention {
  /// u = k·step = k(m_φ − p): the thesis folds 2A_φ into k_i ((3.16), (4.7), (4.23)).
  kFolded,
  /// u = −k·∂H/∂p = 2kA_φ(m_φ − p) (Cortés et al.), the unfolded gradient.
  kFullGradient,
};

/// Single integrator ṗ = u, u = −k ∂H/∂p saturated at u_max (3.13), (4.36)/(4.37):
/// u = k·step (kFolded) or −k·gradient (kFullGradient), scaled down to ‖u‖ = u_max when
/// longer. For orientation (no position gradient) this is v = min(k, u_max) along δ*.
/// \pre gain ≥ 0, max_speed ≥ 0.
Vec2 single_integrator_velocity(const Command& command, double gain, double max_speed,
                                GainConvention convention = GainConvention::kFolded);

}  // namespace dcv
