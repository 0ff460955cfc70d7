// The dynamics block of Fig. 4.8 (control_settings.h).
#include "dcv/integrators/control_settings.h"

#include <stdexcept>
#include <string>

#include "dcv/engine/strategies/control_law.h"

namespace dcv {

double ControlSettings::speed_bound() const {
  return dynamics == DynamicsKind::kSingleIntegrator ? max_speed : speed;
}

ControlSettings control_settings(const RunConfig& c) {
  ControlSettings s{c.dynamics,  c.speed,     c.gain, c.max_speed, c.unicycle,
                    c.double_integrator, c.epsilon};
  s.fallback_speed = c.fallback_speed;
  // The two constant-speed heading laws slide along walls in continuous time: orientation
  // (4.44) and MinDist (3.27), whose heading at the first waypoint of the geodesic path
  // points into the wall when that waypoint is a corner or a frontier end on the wall.
  // The slide distance is r̄ for both (docs/strategies.md).
  if ((c.strategy == StrategyType::kOrientation || c.strategy == StrategyType::kMinDist) &&
      c.time == TimeMode::kContinuous) {
    s.wall_slide_distance = c.integration_range;
  }
  return s;
}

Vec2 reference_velocity(const Command& command, Vec2 p, const ControlSettings& control,
                        const ContractedVisibility& walls, const WallClearance* wall) {
  const bool state_carrying = control.dynamics == DynamicsKind::kUnicycle ||
                              control.dynamics == DynamicsKind::kDoubleIntegrator;
  const Vec2 v = state_carrying ? normalised_velocity(command, control.speed, control.fallback_speed)
                                : control_velocity(command, control);
  if (control.wall_slide_distance > 0.0 && command.mode == RobotMode::kExplore) {
    return wall_sliding_velocity(v, wall ? *wall : wall_clearance(walls, p, control.epsilon),
                                 control.wall_slide_distance);
  }
  return v;
}

Vec2 control_velocity(const Command& command, const ControlSettings& control) {
  switch (control.dynamics) {
    case DynamicsKind::kNormalised:
      return normalised_velocity(command, control.speed, control.fallback_speed);
    case DynamicsKind::kSingleIntegrator:
      return single_integrator_velocity(command, control.gain, control.max_speed);
    case DynamicsKind::kUnicycle:
    case DynamicsKind::kDoubleIntegrator: break;
  }
  throw std::invalid_argument(std::string("dynamics ") + to_string(control.dynamics) +
                              " has state of its own: only the continuous closed loop "
                              "integrates it");
}

}  // namespace dcv
