// The first leg of a path in Q_ε past a corner (corner_heading.h).
#include "strategies/corner_heading.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "dcv/maps/exact_orientation.h"

namespace dcv::corner_heading {

int walls_side(Vec2 p, Vec2 w, const MapCorners& corners) {
  const std::span<const MapCorner> at_w = corners.near(w, kCornerTolerance);
  if (at_w.empty()) return 0;
  const Vec2 v = at_w.front().vertex;
  bool left = false, right = false;
  for (const MapCorner& corner : at_w) {
    for (const Vec2 n : {corner.previous, corner.next}) {
      switch (exact_orientation(p, v, n)) {
        case CGAL::LEFT_TURN: left = true; break;
        case CGAL::RIGHT_TURN: right = true; break;
        default:
          if (dot(n - v, v - p) <= 0.0) return 0;  // along the line, back toward p
          break;
      }
    }
  }
  return left == right ? 0 : (left ? 1 : -1);
}

int turn_side(Vec2 p, Vec2 w, Vec2 next) {
  switch (exact_orientation(p, w, next)) {
    case CGAL::LEFT_TURN: return 1;
    case CGAL::RIGHT_TURN: return -1;
    default: return 0;
  }
}

int pass_side(int walls, Vec2 p, Vec2 w, Vec2 next) {
  return walls != 0 ? walls : turn_side(p, w, next);
}

int pass_side(Vec2 p, Vec2 w, Vec2 next, const MapCorners& corners) {
  return pass_side(walls_side(p, w, corners), p, w, next);
}

Vec2 leg_past_corner(Vec2 p, Vec2 w, int side, double epsilon) {
  const Vec2 to_w = w - p;
  const double d = norm(to_w);
  const Vec2 u = (1.0 / d) * to_w;
  if (side == 0) return u;
  const double beta = std::asin(std::min(1.0, epsilon / d)) * (side > 0 ? -1.0 : 1.0);
  const double c = std::cos(beta), s = std::sin(beta);
  return Vec2{c * u.x - s * u.y, s * u.x + c * u.y};
}

}  // namespace dcv::corner_heading
