#pragma once
/// \file
/// Plain double-precision 2-D point/vector used across module boundaries.
///
/// Map files store coordinates as doubles; every double is exactly representable in
/// CGAL's exact kernels, so code that needs exact predicates converts a `Vec2` to
/// `dcv::Point` (`dcv/maps/kernel.h`, included from .cpp files only) or calls
/// `exact_orientation` (`dcv/maps/exact_orientation.h`) without losing anything.
/// Keeping this type free of CGAL keeps CGAL headers out of widely included headers.

#include <cmath>

namespace dcv {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr bool operator==(const Vec2&, const Vec2&) = default;
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
};

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z-component of the 3-D cross product (a, 0) × (b, 0).
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// Euclidean length by √(x² + y²): map coordinates are metres, so neither overflow nor
/// underflow is a concern, and std::hypot's guard against them made it 10–40 % of a run's
/// time (the frontier density's distance queries).
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
/// u scaled down to length `limit` if longer (the saturation of (3.13)), else u itself.
inline Vec2 saturate(Vec2 u, double limit) {
  const double len = norm(u);
  return len > limit ? (limit / len) * u : u;
}
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }

/// The point of the closed segment [a, b] nearest to q (a == b allowed), in double
/// precision. Where the projection clamps, the end point itself (b, not a + 1·(b − a)), so
/// that a caller may compare the answer with a or b exactly (MinDist does).
inline Vec2 nearest_on_segment(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 == 0.0) return a;
  const double t = dot(q - a, d) / len2;
  if (!(t > 0.0)) return a;
  if (!(t < 1.0)) return b;
  return a + t * d;
}

/// Euclidean distance from p to the closed segment [a, b] (a == b allowed), in double
/// precision: a measure, never a topological decision.
inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  return distance(p, nearest_on_segment(p, a, b));
}

}  // namespace dcv
