// MinDist (section 5.2.1): nearest frontier point of the own share along e(p, q*).
#include "dcv/engine/strategies/min_dist.h"

#include <algorithm>
#include <cmath>

#include "dcv/engine/strategies/centroidal.h"

namespace dcv {
namespace {

/// The first leg of the shortest path in Q_ε (ε > 0) past a point w that the path in Q
/// bends at, on its way on to `next`: the tangent from p to the circle of radius ε about w,
/// on the side that keeps w inside the turn (Q_ε's boundary is that circle at a reflex
/// vertex, Cor. 2.1). Far from w it is nearly e(p, w); on the circle it is the tangent, so a
/// robot on ∂Q_ε goes round the corner instead of pressing into it. A path that does not
/// turn at w keeps e(p, w).
Vec2 leg_past_corner(Vec2 p, Vec2 w, Vec2 next, double epsilon) {
  const Vec2 to_w = w - p;
  const double d = norm(to_w);
  const Vec2 u = (1.0 / d) * to_w;
  const double turn = cross(to_w, next - w);
  if (turn == 0.0) return u;
  // Turning left at w (turn > 0) keeps w on the left: rotate e(p, w) clockwise by β.
  const double beta = std::asin(std::min(1.0, epsilon / d)) * (turn > 0.0 ? -1.0 : 1.0);
  const double c = std::cos(beta), s = std::sin(beta);
  return Vec2{c * u.x - s * u.y, s * u.x + c * u.y};
}

}  // namespace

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
    Vec2 e = (1.0 / len) * leg;
    // With ε > 0 the robot moves in Q_ε (documented reading, docs/strategies.md): the path
    // of (3.27) bends at a reflex vertex w = first waypoint, or ends at an end of a frontier
    // segment (on a wall, often at a corner): the heading passes it at distance ε instead
    // of pointing at it, which at ∂Q_ε points into the wall.
    if (parameters_.epsilon > 0.0) {
      if (nearest.first_waypoint != nearest.nearest) {
        e = leg_past_corner(p, nearest.first_waypoint, nearest.nearest, parameters_.epsilon);
      } else if (nearest.segment >= 0) {
        const Segment2& s =
            snapshot.share_field(i).segments()[static_cast<std::size_t>(nearest.segment)];
        if (nearest.nearest == s.a || nearest.nearest == s.b) {
          const Vec2 other = nearest.nearest == s.a ? s.b : s.a;
          e = leg_past_corner(p, nearest.nearest, other, parameters_.epsilon);
        }
      }
    }
    c.velocity_direction = e;
    c.step = nearest.distance * e;
    c.gradient = -1.0 * e;
    c.gradient_norm = 1.0;
    c.heading = std::atan2(e.y, e.x);
  }
  return c;
}

}  // namespace dcv
