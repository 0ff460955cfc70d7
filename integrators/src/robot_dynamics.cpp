// Unicycle (4.38)/(4.52) and double-integrator (section 4.2.6) control laws tracking the
// normalised reference velocity (see robot_dynamics.h).
#include "dcv/integrators/robot_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dcv/maps/angles.h"

namespace dcv {
WallClearance wall_clearance(const ContractedVisibility& walls, Vec2 p, double epsilon) {
  const Vec2 nearest = walls.nearest_boundary_point(p);
  const double best = distance(p, nearest);
  WallClearance w;
  w.clearance = best - epsilon;
  if (best > 0.0 && std::isfinite(best)) w.normal = (1.0 / best) * (p - nearest);
  return w;
}

Vec2 wall_sliding_velocity(Vec2 w, const WallClearance& wall, double distance) {
  const double approach = -dot(w, wall.normal);
  const double allowed = norm(w) * std::max(wall.clearance, 0.0) / distance;
  return approach > allowed ? w + (approach - allowed) * wall.normal : w;
}

UnicycleInput unicycle_input(Vec2 reference_velocity, double heading, const WallClearance& wall,
                             const UnicycleGains& gains) {
  const double speed = norm(reference_velocity);
  if (speed == 0.0) return {};
  const double error = wrap_angle(std::atan2(reference_velocity.y, reference_velocity.x) - heading);
  UnicycleInput u;
  u.omega = std::clamp(gains.turn_rate_gain * error, -gains.max_turn_rate, gains.max_turn_rate);
  u.v = speed * std::max(0.0, std::cos(error));
  // Barrier: approach speed toward the nearest wall ≤ k_ω·clearance.
  const double toward_wall = -dot(Vec2{std::cos(heading), std::sin(heading)}, wall.normal);
  if (toward_wall > 0.0 && u.v * toward_wall > gains.turn_rate_gain * wall.clearance) {
    u.v = std::max(0.0, gains.turn_rate_gain * wall.clearance / toward_wall);
  }
  return u;
}

Vec2 double_integrator_acceleration(Vec2 reference_velocity, Vec2 velocity,
                                    const WallClearance& wall, const DoubleIntegratorGains& gains) {
  Vec2 u = saturate(gains.velocity_gain * (reference_velocity - velocity), gains.max_acceleration);
  // Braking, weight σ = clamp(a/(k_d·c) − 1, 0, 1): none while the approach speed a is below
  // k_d·c, full from 2k_d·c on (there a' ≤ −a²/c, so a/c cannot grow).
  const double approach = -dot(velocity, wall.normal);
  const double clearance = std::max(wall.clearance, 1e-9);
  const double weight =
      approach > 0.0 ? std::clamp(approach / (gains.velocity_gain * clearance) - 1.0, 0.0, 1.0)
                     : 0.0;
  if (weight > 0.0) {
    const double inward = dot(u, wall.normal);
    if (inward < 0.0) u = u - (weight * inward) * wall.normal;
    u = u + (weight * approach * approach / clearance) * wall.normal;
  }
  return u;
}

}  // namespace dcv
