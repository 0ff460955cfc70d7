#include <algorithm>
#include <cmath>
#include <limits>

#include "dcv/engine/domains/star_domain.h"

namespace dcv {

double radial_distance(const RadialBound& bound, Vec2 p, double theta) {
  if (bound.kind == RadialBound::Kind::kCircle) return bound.r;
  return radial_distance(bound, p, Vec2{std::cos(theta), std::sin(theta)});
}

double radial_distance(const RadialBound& bound, Vec2 p, Vec2 u) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  switch (bound.kind) {
    case RadialBound::Kind::kCircle:
      return bound.r;
    case RadialBound::Kind::kLine: {
      const double denom = dot(bound.n, u);
      const double t = dot(bound.n, bound.c - p) / denom;
      return (denom == 0.0 || t < 0.0) ? kInf : t;
    }
    case RadialBound::Kind::kDiskEntry: {
      // |w − t u|² = r², w = c − p: t = u·w − sqrt((u·w)² − |w|² + r²), first root.
      const Vec2 w = bound.c - p;
      const double b = dot(u, w);
      const double disc = b * b - dot(w, w) + bound.r * bound.r;
      if (disc < 0.0) return kInf;
      const double t = b - std::sqrt(disc);
      if (t >= 0.0) return t;
      // p inside the disk: the domain is empty in this direction.
      return (b + std::sqrt(disc) >= 0.0) ? 0.0 : kInf;
    }
    case RadialBound::Kind::kGeodesicBisector: {
      // t = D + |w − t u|  ⇔  t = (|w|² − D²) / (2 (w·u − D)) for w·u > D.
      const Vec2 w = bound.c - p;
      const double D = bound.r;
      const double denom = 2.0 * (dot(w, u) - D);
      if (denom <= 0.0) return kInf;
      return (dot(w, w) - D * D) / denom;
    }
  }
  return kInf;
}

double sector_radius(const StarSector& sector, Vec2 p, double theta) {
  const double t = radial_distance(sector.bound, p, theta);
  if (std::isfinite(t) || sector.bound.kind != RadialBound::Kind::kDiskEntry) return t;
  const Vec2 w = sector.bound.c - p;
  return std::sqrt(std::max(0.0, dot(w, w) - sector.bound.r * sector.bound.r));
}

}  // namespace dcv
