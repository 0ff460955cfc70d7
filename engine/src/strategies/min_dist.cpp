// MinDist (section 5.2.1): nearest frontier point of the own share along e(p, q*).
#include "dcv/engine/strategies/min_dist.h"

#include <algorithm>
#include <cmath>

#include "dcv/engine/strategies/centroidal.h"
#include "dcv/maps/exact_orientation.h"

namespace dcv {
namespace {

/// A frontier end that the explored set cut at a corner of Q lies within its wall margin η
/// (≤ 1e-7 m, explored_set.h) and a lattice unit of that corner: the corner lookup's
/// tolerance, m.
constexpr double kCornerTolerance = 2e-7;

/// Which way the heading from p passes the corner w on the way on to `next`: +1 keeps w on
/// the robot's left (the heading turns clockwise off e(p, w)), −1 on its right, 0 straight
/// at w. Decided with exact orientation predicates:
///  1. The walls at w, when w is a vertex v of Q (MapCorners, within kCornerTolerance): if
///     every edge leaving v lies left of the line from p through v, or on it beyond v, the
///     obstacle at v is on the left and the heading passes v with v on its left, away from
///     the obstacle; likewise on the right. This settles the frontier end at a corner, whose
///     `next` (the frontier segment's other end) is no continuation of the path: a shadow
///     edge cast by the corner is nearly collinear with p and w, so the turn below has no
///     meaningful sign there, and the wrong side points into the wall, where the slide along
///     it leaves no motion (the depot in continuous time, docs/real-maps.md).
///  2. Otherwise (w inside an edge, walls on both sides of the line, or an edge running back
///     toward p) the turn p → w → next decides: a shortest path bends round a reflex vertex
///     with the obstacle inside the turn.
int pass_side(Vec2 p, Vec2 w, Vec2 next, const MapCorners& corners) {
  const std::vector<MapCorner> at_w = corners.near(w, kCornerTolerance);
  if (!at_w.empty()) {
    const Vec2 v = at_w.front().vertex;
    bool left = false, right = false, undecided = false;
    for (const MapCorner& corner : at_w) {
      for (const Vec2 n : {corner.previous, corner.next}) {
        switch (exact_orientation(p, v, n)) {
          case CGAL::LEFT_TURN: left = true; break;
          case CGAL::RIGHT_TURN: right = true; break;
          default: undecided = undecided || dot(n - v, v - p) <= 0.0; break;
        }
      }
    }
    if (!undecided && left != right) return left ? 1 : -1;
  }
  switch (exact_orientation(p, w, next)) {
    case CGAL::LEFT_TURN: return 1;
    case CGAL::RIGHT_TURN: return -1;
    default: return 0;
  }
}

/// The first leg of the shortest path in Q_ε (ε > 0) past a point w that the path in Q
/// bends at: the tangent from p to the circle of radius ε about w on the side `side`
/// (pass_side; Q_ε's boundary is that circle at a reflex vertex, Cor. 2.1). Far from w it
/// is nearly e(p, w); on the circle it is the tangent, so a robot on ∂Q_ε goes round the
/// corner instead of pressing into it. Side 0 keeps e(p, w).
Vec2 leg_past_corner(Vec2 p, Vec2 w, int side, double epsilon) {
  const Vec2 to_w = w - p;
  const double d = norm(to_w);
  const Vec2 u = (1.0 / d) * to_w;
  if (side == 0) return u;
  // w on the left (side > 0): rotate e(p, w) clockwise by β.
  const double beta = std::asin(std::min(1.0, epsilon / d)) * (side > 0 ? -1.0 : 1.0);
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
      const MapCorners& corners = snapshot.indices().corners();
      if (nearest.first_waypoint != nearest.nearest) {
        const Vec2 w = nearest.first_waypoint;
        e = leg_past_corner(p, w, pass_side(p, w, nearest.nearest, corners),
                            parameters_.epsilon);
      } else if (nearest.segment >= 0) {
        const Segment2& s =
            snapshot.share_field(i).segments()[static_cast<std::size_t>(nearest.segment)];
        if (nearest.nearest == s.a || nearest.nearest == s.b) {
          const Vec2 other = nearest.nearest == s.a ? s.b : s.a;
          const Vec2 w = nearest.nearest;
          e = leg_past_corner(p, w, pass_side(p, w, other, corners), parameters_.epsilon);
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
