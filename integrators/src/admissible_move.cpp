// Steps and perturbations blocked by ∂Q_ε (see admissible_move.h).
#include "dcv/integrators/admissible_move.h"

#include <cmath>
#include <numbers>

namespace dcv {

Vec2 admissible_move(const AdmissibleStep& admissible, Vec2 p, Vec2 d) {
  if (admissible(p, p + d)) return p + d;
  for (int k = 1; k <= 5; ++k) {
    const double a = k * std::numbers::pi / 12.0, c = std::cos(a), s = std::sin(a);
    for (const double sign : {1.0, -1.0}) {
      const Vec2 slide = c * Vec2{c * d.x - sign * s * d.y, sign * s * d.x + c * d.y};
      if (admissible(p, p + slide)) return p + slide;
    }
  }
  for (int k = 0; k < 30; ++k, d = 0.5 * d) {
    if (admissible(p, p + d)) return p + d;
  }
  return p;
}

Vec2 perturbation_move(const AdmissibleStep& admissible, Vec2 p, Vec2 d) {
  const Vec2 q = admissible_move(admissible, p, d);
  if (!(q == p)) return q;
  return admissible_move(admissible, p, -1.0 * d);
}

}  // namespace dcv
