// Lower envelope of radial pieces (lines, entry arcs of disks, the range circle) around a
// point: the polar form of V*ε_{i,r̄} (eq. 4.21). Between consecutive interval endpoints the
// set of active pieces is fixed; there the envelope is walked from its current piece to the
// earliest closed-form crossing with a piece that goes below it.

#include "visibility/contracted_visibility_envelope.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace dcv::detail {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Crossings closer than this to the current angle or the sub-interval end are the
/// current switch point (or an interval end) recomputed with rounding: not new crossings.
constexpr double kAngleGuard = 1e-13;

Vec2 dir(double theta) { return {std::cos(theta), std::sin(theta)}; }
Vec2 perp(Vec2 v) { return {-v.y, v.x}; }

double value(const RadialPiece& p, Vec2 u) {
  switch (p.type) {
    case RadialPiece::Type::kLine: {
      const double nu = dot(p.n, u);
      return nu > 0.0 ? p.d / nu : kInf;
    }
    case RadialPiece::Type::kDisk: {
      const double b = dot(p.w, u);
      const double disc = b * b - dot(p.w, p.w) + p.e * p.e;
      return b - std::sqrt(std::max(disc, 0.0));
    }
    case RadialPiece::Type::kCircle:
      return p.e;
    case RadialPiece::Type::kBlocked:
      return 0.0;
  }
  return kInf;
}

/// dρ/dθ of a piece at direction u (u' = perp(u)).
double derivative(const RadialPiece& p, Vec2 u) {
  const Vec2 up = perp(u);
  switch (p.type) {
    case RadialPiece::Type::kLine: {
      const double nu = dot(p.n, u);
      return -p.d * dot(p.n, up) / (nu * nu);
    }
    case RadialPiece::Type::kDisk: {
      const double b = dot(p.w, u), bp = dot(p.w, up);
      const double s = std::sqrt(std::max(b * b - dot(p.w, p.w) + p.e * p.e, 0.0));
      return bp * (1.0 - b / std::max(s, 1e-300));
    }
    case RadialPiece::Type::kCircle:
    case RadialPiece::Type::kBlocked:
      return 0.0;
  }
  return 0.0;
}

struct Points {
  std::array<Vec2, 2> x{};
  int count = 0;
  void add(Vec2 v) { x[static_cast<std::size_t>(count++)] = v; }
};

Points intersect_lines(const RadialPiece& a, const RadialPiece& b) {
  Points out;
  const double det = cross(a.n, b.n);
  if (det == 0.0) return out;
  out.add({(a.d * b.n.y - b.d * a.n.y) / det, (a.n.x * b.d - b.n.x * a.d) / det});
  return out;
}

/// Line n·x = d (points d·n + s·t, t = perp(n)) with the circle |x − w| = e.
Points intersect_line_circle(const RadialPiece& line, Vec2 w, double e) {
  Points out;
  const Vec2 t = perp(line.n);
  const Vec2 base = line.d * line.n;
  const double tw = dot(t, w - base);
  const Vec2 off = base - w;
  const double disc = tw * tw - (dot(off, off) - e * e);
  if (disc < 0.0) return out;
  const double root = std::sqrt(disc);
  out.add(base + (tw - root) * t);
  if (root > 0.0) out.add(base + (tw + root) * t);
  return out;
}

Points intersect_circles(Vec2 w1, double e1, Vec2 w2, double e2) {
  Points out;
  const Vec2 D = w2 - w1;
  const double dist2 = dot(D, D);
  if (dist2 == 0.0) return out;
  const double dist = std::sqrt(dist2);
  const double a = (e1 * e1 - e2 * e2 + dist2) / (2.0 * dist);
  const double h2 = e1 * e1 - a * a;
  if (h2 < 0.0) return out;
  const double h = std::sqrt(h2);
  const Vec2 mid = w1 + (a / dist) * D;
  const Vec2 off = (h / dist) * perp(D);
  out.add(mid - off);
  if (h > 0.0) out.add(mid + off);
  return out;
}

Vec2 centre(const RadialPiece& p) { return p.type == RadialPiece::Type::kDisk ? p.w : Vec2{}; }

/// Is the curve point x where the ray through x meets the piece first (entry arc)?
bool on_front(const RadialPiece& p, Vec2 x) {
  if (p.type != RadialPiece::Type::kDisk) return true;
  return dot(x, x - p.w) <= 1e-9 * (dot(x, x) + p.e * p.e);
}

/// Candidate crossing points of two pieces (curve intersections on both fronts).
Points crossing_points(const RadialPiece& a, const RadialPiece& b) {
  using T = RadialPiece::Type;
  Points raw;
  if (a.type == T::kBlocked || b.type == T::kBlocked) return raw;
  if (a.type == T::kLine && b.type == T::kLine) {
    raw = intersect_lines(a, b);
  } else if (a.type == T::kLine) {
    raw = intersect_line_circle(a, centre(b), b.e);
  } else if (b.type == T::kLine) {
    raw = intersect_line_circle(b, centre(a), a.e);
  } else {
    raw = intersect_circles(centre(a), a.e, centre(b), b.e);
  }
  Points out;
  for (int i = 0; i < raw.count; ++i) {
    const Vec2 x = raw.x[static_cast<std::size_t>(i)];
    if (on_front(a, x) && on_front(b, x)) out.add(x);
  }
  return out;
}

/// The piece among `candidates` that is lowest just after θ (ties at θ broken by the value
/// a short step further on, which resolves tangential contacts such as an offset wall
/// meeting its endpoint disk).
std::size_t lowest_after(const std::vector<RadialPiece>& pieces,
                         const std::vector<std::size_t>& candidates, double theta, double end) {
  const Vec2 u = dir(theta);
  double best = kInf;
  for (std::size_t i : candidates) best = std::min(best, value(pieces[i], u));
  std::vector<std::size_t> tied;
  for (std::size_t i : candidates)
    if (value(pieces[i], u) <= best + 1e-9 * std::max(best, 1e-300)) tied.push_back(i);
  if (tied.size() == 1) return tied.front();
  const Vec2 probe = dir(theta + std::min(1e-6, 0.5 * (end - theta)));
  std::size_t winner = tied.front();
  double winner_value = kInf;
  for (std::size_t i : tied) {
    const double v = value(pieces[i], probe);
    if (v < winner_value) winner = i, winner_value = v;
  }
  return winner;
}

/// Smallest and largest ρ of a piece over [a, b] ⊂ [lo, hi] (the largest only as an upper
/// bound): a line's ρ = d / cos(θ − θn) is convex, so its maximum is at an end; an entry arc
/// is never farther than its tangent length.
double min_over(const RadialPiece& p, double a, double b) {
  switch (p.type) {
    case RadialPiece::Type::kLine: {
      const double tn = std::atan2(p.n.y, p.n.x);
      for (double shift : {-2.0 * kPi, 0.0, 2.0 * kPi})
        if (tn + shift >= a && tn + shift <= b) return p.d;
      return std::min(value(p, dir(a)), value(p, dir(b)));
    }
    case RadialPiece::Type::kDisk:
      return norm(p.w) - p.e;
    case RadialPiece::Type::kCircle:
      return p.e;
    case RadialPiece::Type::kBlocked:
      return 0.0;
  }
  return 0.0;
}

double max_over(const RadialPiece& p, double a, double b) {
  switch (p.type) {
    case RadialPiece::Type::kLine:
      return std::max(value(p, dir(a)), value(p, dir(b)));
    case RadialPiece::Type::kDisk:
      return std::sqrt(std::max(dot(p.w, p.w) - p.e * p.e, 0.0));
    case RadialPiece::Type::kCircle:
      return p.e;
    case RadialPiece::Type::kBlocked:
      return 0.0;
  }
  return kInf;
}

/// Drops pieces that lie behind the envelope of nearer pieces everywhere on their interval:
/// pieces are taken nearest first; an upper bound of the envelope is kept on 1024 angular
/// bins (from the pieces covering a bin entirely); a piece whose smallest ρ exceeds the
/// bound on every bin it touches cannot appear. Exact in the sense that only pieces
/// strictly (relative 1e-9) above the envelope are dropped.
std::vector<RadialPiece> cull_hidden(const std::vector<RadialPiece>& pieces) {
  constexpr int kBins = 1024;
  constexpr double kWidth = 2.0 * kPi / kBins;
  std::vector<double> bound(kBins, kInf);
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i)
    order.emplace_back(min_over(pieces[i], pieces[i].lo, pieces[i].hi), i);
  std::sort(order.begin(), order.end());
  auto bin_of = [](double theta) {
    return std::clamp(static_cast<int>(std::floor((theta + kPi) / kWidth)), 0, kBins - 1);
  };
  std::vector<RadialPiece> kept;
  for (const auto& [nearest, i] : order) {
    const RadialPiece& p = pieces[i];
    const int first = bin_of(p.lo), last = bin_of(p.hi);
    bool hidden = true;
    for (int k = first; k <= last && hidden; ++k) hidden = nearest > bound[static_cast<std::size_t>(k)] * (1 + 1e-9);
    if (hidden) continue;
    kept.push_back(p);
    for (int k = first; k <= last; ++k) {
      const double a = -kPi + k * kWidth, b = a + kWidth;
      if (a < p.lo || b > p.hi) continue;  // bin not entirely covered
      double& ub = bound[static_cast<std::size_t>(k)];
      ub = std::min(ub, max_over(p, a, b));
    }
  }
  return kept;
}

}  // namespace

void add_piece_on_interval(RadialPiece piece, double lo, double width,
                           std::vector<RadialPiece>& pieces) {
  while (lo < -kPi) lo += 2.0 * kPi;
  while (lo >= kPi) lo -= 2.0 * kPi;
  if (width >= 2.0 * kPi) {
    piece.lo = -kPi, piece.hi = kPi;
    pieces.push_back(piece);
    return;
  }
  const double hi = lo + width;
  if (hi <= kPi) {
    piece.lo = lo, piece.hi = hi;
    pieces.push_back(piece);
    return;
  }
  RadialPiece first = piece;
  first.lo = lo, first.hi = kPi;
  pieces.push_back(first);
  piece.lo = -kPi, piece.hi = hi - 2.0 * kPi;
  pieces.push_back(piece);
}

std::vector<StarSector> lower_envelope(const std::vector<RadialPiece>& all_pieces) {
  const std::vector<RadialPiece> pieces = all_pieces.size() > 24 ? cull_hidden(all_pieces) : all_pieces;
  std::vector<double> events{-kPi, kPi};
  for (const RadialPiece& p : pieces) {
    events.push_back(p.lo);
    events.push_back(p.hi);
  }
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());

  std::vector<std::size_t> by_lo(pieces.size());
  for (std::size_t i = 0; i < by_lo.size(); ++i) by_lo[i] = i;
  std::sort(by_lo.begin(), by_lo.end(),
            [&](std::size_t a, std::size_t b) { return pieces[a].lo < pieces[b].lo; });

  std::vector<StarSector> sectors;
  std::vector<std::size_t> sector_piece;
  auto emit = [&](double from, double to, std::size_t piece) {
    if (!(to > from)) return;
    if (!sectors.empty() && sector_piece.back() == piece && sectors.back().theta_end == from) {
      sectors.back().theta_end = to;
      return;
    }
    sectors.push_back({from, to, pieces[piece].bound});
    sector_piece.push_back(piece);
  };

  std::vector<std::size_t> active;
  std::size_t next_to_open = 0;
  for (std::size_t k = 0; k + 1 < events.size(); ++k) {
    const double A = events[k], B = events[k + 1];
    std::erase_if(active, [&](std::size_t i) { return pieces[i].hi <= A; });
    while (next_to_open < by_lo.size() && pieces[by_lo[next_to_open]].lo <= A) {
      const std::size_t i = by_lo[next_to_open++];
      if (pieces[i].hi > A) active.push_back(i);
    }
    if (active.empty()) continue;
    if (std::any_of(active.begin(), active.end(), [&](std::size_t i) {
          return pieces[i].type == RadialPiece::Type::kBlocked;
        }))
      continue;  // ρ = 0 here: no sector

    double cur = A;
    std::size_t winner = lowest_after(pieces, active, A, B);
    for (;;) {
      double next = B;
      std::size_t next_winner = winner;
      double next_slope = 0.0;
      for (std::size_t i : active) {
        if (i == winner) continue;
        const Points xs = crossing_points(pieces[winner], pieces[i]);
        for (int c = 0; c < xs.count; ++c) {
          const Vec2 x = xs.x[static_cast<std::size_t>(c)];
          const double theta = std::atan2(x.y, x.x);
          if (!(theta > cur + kAngleGuard && theta < B - kAngleGuard)) continue;
          if (theta > next + kAngleGuard) continue;
          const Vec2 u = dir(theta);
          const double vw = value(pieces[winner], u), vi = value(pieces[i], u);
          if (std::abs(vw - vi) > 1e-6 * std::max(vw, vi)) continue;  // not on both curves
          // Does piece i go below the current winner after θ?
          const double sw = derivative(pieces[winner], u), si = derivative(pieces[i], u);
          bool below;
          if (std::abs(si - sw) > 1e-9 * (std::abs(si) + std::abs(sw) + vw)) {
            below = si < sw;
          } else {
            const Vec2 probe = dir(theta + std::min(1e-6, 0.5 * (B - theta)));
            below = value(pieces[i], probe) < value(pieces[winner], probe);
          }
          if (!below) continue;
          if (theta < next - kAngleGuard || next_winner == winner || si < next_slope) {
            next = theta;
            next_winner = i;
            next_slope = si;
          }
        }
      }
      emit(cur, next, winner);
      if (next_winner == winner) break;
      cur = next;
      winner = next_winner;
    }
  }
  return sectors;
}

}  // namespace dcv::detail
