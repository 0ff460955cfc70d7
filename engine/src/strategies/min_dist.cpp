// MinDist (section 5.2.1): nearest frontier point of the own share along e(p, q*).
#include "dcv/engine/strategies/min_dist.h"

#include <cmath>

#include "dcv/engine/strategies/centroidal.h"

namespace dcv {

MinDistStrategy::MinDistStrategy(StrategyParameters parameters)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
}

Command MinDistStrategy::do_command(const WorldView& view, std::size_t i) const {
  const WorldSnapshot& snapshot = view.snapshot();
  const FrontierShare& share = snapshot.share(i);
  if (share.empty()) return fallback_command(view, i, parameters_);
  const Vec2 p = view.position(i);
  const SegmentDistance nearest = snapshot.share_field(i).query(p);
  // A share no path reaches: the fallback law (has_reachable_share).
  if (!std::isfinite(nearest.distance)) return fallback_command(view, i, parameters_);
  Command c;
  c.mode = RobotMode::kExplore;
  c.frontier_length = share.length;
  c.heading = view.heading(i);
  c.target = nearest.nearest;
  c.H = nearest.distance;
  const Vec2 leg = nearest.first_waypoint - p;
  const double len = norm(leg);
  if (len > 0 && nearest.distance > 0) {
    const Vec2 e = (1.0 / len) * leg;
    c.velocity_direction = e;
    c.step = nearest.distance * e;
    c.gradient = -1.0 * e;
    c.gradient_norm = 1.0;
    c.heading = std::atan2(e.y, e.x);
  }
  return c;
}

}  // namespace dcv
