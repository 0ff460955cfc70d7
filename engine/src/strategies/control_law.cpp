// Control laws: normalised (section 5.2, 5.2.2, 4.44) and single integrator (3.13).
#include "dcv/engine/strategies/control_law.h"

#include <cmath>

namespace dcv {
Vec2 normalised_velocity(const Command& command, double speed, FallbackSpeed fallback) {
  if (command.mode == RobotMode::kFallback) {
    // Section 5.2.2: p^{k+1} = p^k + v·u^k, u^k = m − p^k with ‖u^k‖ ≤ 1 (kSaturated).
    return fallback == FallbackSpeed::kSaturated ? speed * saturate(command.step, 1.0)
                                                 : saturate(command.step, speed);
  }
  return speed * command.velocity_direction;
}

Vec2 single_integrator_velocity(const Command& command, double gain, double max_speed,
                                GainConvention convention) {
  const Vec2 u = convention == GainConvention::kFolded || command.objective.gradient == Vec2{0, 0}
                     ? gain * command.step
                     : -gain * command.objective.gradient;
  return saturate(u, max_speed);
}

}  // namespace dcv
