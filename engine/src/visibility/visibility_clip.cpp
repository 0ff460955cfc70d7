// The r-limited visibility set (Def. 2.11): a star-shaped polygon cut to the disk of
// radius r around its kernel point q by walking its edges (no general boolean operation).
// Circular arcs become chords inscribed in the circle (the result is a subset of the true
// set up to rounding of its vertices).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dcv/engine/visibility/visibility.h"

namespace dcv {
namespace {

/// The part of an input edge that lies in the disk: from `start` to `end`, where `start`
/// is the edge's first vertex or its entry point on the circle and `end` its last vertex
/// or its exit point.
struct InsidePiece {
  Vec2 start, end;
  EdgeKind kind;
};

/// Largest central angle of a chord with sagitta ≤ `sagitta` on a circle of radius r:
/// r(1 − cos(α/2)) ≤ sagitta; capped at 2π/3 so a full circle has at least 3 chords.
double max_chord_angle(double r, double sagitta) {
  const double cap = 2.0 * std::numbers::pi / 3.0;
  if (sagitta >= r) return cap;
  return std::min(cap, 2.0 * std::acos(1.0 - sagitta / r));
}

/// Appends the chord vertices strictly between the circle points at angles `from` and
/// `from + sweep` (sweep > 0, counter-clockwise), each followed by a chord edge.
void append_arc_interior(Vec2 q, double r, double from, double sweep, double max_angle,
                         Ring& ring, std::vector<EdgeKind>& kinds) {
  const auto n = static_cast<long>(std::ceil(sweep / max_angle));
  for (long k = 1; k < n; ++k) {
    const double a = from + sweep * static_cast<double>(k) / static_cast<double>(n);
    ring.push_back({q.x + r * std::cos(a), q.y + r * std::sin(a)});
    kinds.push_back(EdgeKind::kArcChord);
  }
}

double angle_of(Vec2 v, Vec2 q) { return std::atan2(v.y - q.y, v.x - q.x); }

/// Counter-clockwise sweep from angle a to angle b in [0, 2π).
double ccw_sweep(double a, double b) {
  double d = b - a;
  while (d < 0.0) d += 2.0 * std::numbers::pi;
  while (d >= 2.0 * std::numbers::pi) d -= 2.0 * std::numbers::pi;
  return d;
}

}  // namespace

LimitedVisibility clip_star_polygon_to_disk(const Ring& polygon, const std::vector<EdgeKind>& kinds,
                                            Vec2 q, double r, double sagitta) {
  if (!(r > 0.0) || !(sagitta > 0.0))
    throw std::invalid_argument("clip_star_polygon_to_disk: r and sagitta must be positive");
  if (kinds.size() != polygon.size())
    throw std::invalid_argument("clip_star_polygon_to_disk: one kind per edge required");
  const double max_angle = max_chord_angle(r, sagitta);
  const double r2 = r * r;

  // 1. Cut every edge with the circle |x − q| = r: solve |A + sD|² = r² for s ∈ [0, 1].
  std::vector<InsidePiece> pieces;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const Vec2 A = a - q, D = b - a;
    const double dd = dot(D, D);
    if (dd == 0.0) continue;
    const bool a_in = dot(A, A) <= r2;
    const bool b_in = dot(b - q, b - q) <= r2;
    const double half_b = dot(A, D);
    const double disc = half_b * half_b - dd * (dot(A, A) - r2);
    if (disc <= 0.0 && !(a_in && b_in)) continue;  // misses or only touches the circle
    const double root = std::sqrt(std::max(disc, 0.0));
    // Numerically stable roots of dd·s² + 2·half_b·s + c = 0.
    double s_lo = 0.0, s_hi = 1.0;
    if (!(a_in && b_in)) {
      const double qq = -(half_b + std::copysign(root, half_b));
      double s1 = qq / dd, s2 = (dd * (dot(A, A) - r2)) / (qq * dd);
      if (qq == 0.0) s1 = s2 = 0.0;
      if (s1 > s2) std::swap(s1, s2);
      s_lo = a_in ? 0.0 : std::clamp(s1, 0.0, 1.0);
      s_hi = b_in ? 1.0 : std::clamp(s2, 0.0, 1.0);
      if (!(s_lo < s_hi)) continue;
    }
    InsidePiece piece{a_in ? a : a + s_lo * D, b_in ? b : a + s_hi * D, kinds[i]};
    pieces.push_back(piece);
  }

  LimitedVisibility out;
  if (pieces.empty()) {
    // The polygon boundary stays outside the circle: the disk lies in the star polygon.
    append_arc_interior(q, r, 0.0, 2.0 * std::numbers::pi, max_angle, out.ring, out.kinds);
    out.ring.push_back({q.x + r, q.y});
    out.kinds.push_back(EdgeKind::kArcChord);
    std::rotate(out.ring.rbegin(), out.ring.rbegin() + 1, out.ring.rend());
    return out;
  }

  // 2. Chain the pieces; where one ends off the next one's start, the boundary ran outside
  //    the disk, so it is replaced by the counter-clockwise arc between them (the polygon is
  //    star-shaped around q, so along that arc the polygon contains the disk sector).
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const InsidePiece& cur = pieces[k];
    const InsidePiece& next = pieces[(k + 1) % pieces.size()];
    out.ring.push_back(cur.start);
    out.kinds.push_back(cur.kind);
    if (cur.end == next.start) continue;
    out.ring.push_back(cur.end);
    out.kinds.push_back(EdgeKind::kArcChord);
    const double from = angle_of(cur.end, q);
    append_arc_interior(q, r, from, ccw_sweep(from, angle_of(next.start, q)), max_angle,
                        out.ring, out.kinds);
  }

  // 3. Remove consecutive duplicates (a cut point that rounds onto a vertex).
  LimitedVisibility clean;
  for (std::size_t i = 0; i < out.ring.size(); ++i) {
    if (!clean.ring.empty() && clean.ring.back() == out.ring[i]) {
      clean.kinds.back() = out.kinds[i];
      continue;
    }
    clean.ring.push_back(out.ring[i]);
    clean.kinds.push_back(out.kinds[i]);
  }
  while (clean.ring.size() > 1 && clean.ring.back() == clean.ring.front()) {
    clean.ring.pop_back();
    clean.kinds.pop_back();
  }
  return clean;
}

}  // namespace dcv
