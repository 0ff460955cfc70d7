/// \file
/// Frontier chords grouped into arcs of circles for the nearest-point scan (arc_runs.h).
#include "dcv/engine/geodesic/arc_runs.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>
#include <utility>

namespace dcv {
namespace {

/// Added to every run's slack: far above the rounding of the angles, projections and
/// distances below (coordinates ≤ 1e6 m), so a bound never cuts off a chord it should not.
/// It only makes the scans a little longer.
constexpr double kMargin = 1e-6;
/// A run has at least this many chords (shorter chains are scanned segment by segment).
constexpr int kMinChords = 4;
/// A run is kept only if its slack is at most this fraction of its mean chord length: the
/// bound then leaves a run after one or two chords past the nearest. Decides speed only.
constexpr double kSlackPerChord = 0.1;
/// Angular width of a run below π: the distance from q to the circle point at angle ψ is
/// monotone in the angle between ψ and q's angle only up to π.
constexpr double kMaxSpan = 0.9 * std::numbers::pi;
/// A fitted circle larger than this (metres) is a straight chain: fitted by a line.
constexpr double kMaxRadius = 1e4;

double squared(Vec2 v) { return dot(v, v); }

/// A strictly increasing function of the angle of v about the run's centre, measured from
/// `ref`, on (−π, π] (the "diamond angle", in (−2, 2]): orders angles as atan2 does at a
/// fraction of its cost. 0 for v = 0.
double pseudo_angle(Vec2 ref, Vec2 v) {
  const double x = dot(ref, v), y = cross(ref, v);
  const double s = std::abs(x) + std::abs(y);
  if (!(s > 0.0)) return 0.0;
  if (x >= 0.0) return y / s;
  return y >= 0.0 ? 2.0 - y / s : -2.0 - y / s;
}

/// A run fitted to the vertices v[first, first + chords] of a chain: its circle, slack and
/// vertex angles in chain order. nullopt if the chain does not follow one circle closely.
struct Fit {
  Vec2 center;  ///< a line: its origin
  double slack;
  Vec2 ref;     ///< a line: its unit direction
  std::vector<double> psi;  ///< a line: the parameters of the vertices along it
  bool increasing;
  bool line = false;
};

/// A run along a straight line through the first and last vertex (a chain whose circle
/// would be too large): the vertices' parameters along it must increase strictly, and
/// every chord point lies within `slack` of the line, at the parameter of its foot point.
std::optional<Fit> fit_line(const std::vector<Vec2>& v, int first, int chords) {
  const Vec2 a = v[first], c = v[first + chords];
  const double l = norm(c - a);
  if (!(l > 0.0)) return std::nullopt;
  Fit fit{a, 0.0, (1.0 / l) * (c - a), {}, true, true};
  fit.psi.reserve(static_cast<std::size_t>(chords) + 1);
  double off = 0.0, length = 0.0;
  for (int k = first; k <= first + chords; ++k) {
    const Vec2 w = v[k] - a;
    fit.psi.push_back(dot(fit.ref, w));
    off = std::max(off, std::abs(cross(fit.ref, w)));  // a chord's points: between its ends'
    if (k > first) {
      if (!(fit.psi.back() > fit.psi[fit.psi.size() - 2])) return std::nullopt;
      length += norm(v[k] - v[k - 1]);
    }
  }
  fit.slack = off + kMargin;
  if (!(fit.slack <= kSlackPerChord * length / chords)) return std::nullopt;
  return fit;
}

std::optional<Fit> fit_run(const std::vector<Vec2>& v, int first, int chords) {
  const Vec2 a = v[first], b = v[first + chords / 2], c = v[first + chords];
  // Circumcentre of a, b, c.
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * cross(ab, ac);
  if (!(std::abs(d) > 0.0)) return fit_line(v, first, chords);
  const double lab = squared(ab), lac = squared(ac);
  const Vec2 center = a + Vec2{(ac.y * lab - ab.y * lac) / d, (ab.x * lac - ac.x * lab) / d};
  const double radius = norm(a - center);
  if (!(radius < kMaxRadius)) return fit_line(v, first, chords);
  const Vec2 mid = b - center;
  const double mid_length = norm(mid);
  if (!(mid_length > 0.0)) return std::nullopt;
  Fit fit{center, 0.0, (1.0 / mid_length) * mid, {}, true};
  fit.psi.reserve(static_cast<std::size_t>(chords) + 1);
  double outside = 0.0, inside = 0.0, length = 0.0;
  for (int k = first; k <= first + chords; ++k) {
    const Vec2 w = v[k] - center;
    outside = std::max(outside, std::abs(norm(w) - radius));
    fit.psi.push_back(pseudo_angle(fit.ref, w));
    if (k == first) continue;
    // Chord points lie between the radius of their nearest point to the centre and that of
    // their ends; their angles between those of the ends (the span is below π).
    inside = std::max(inside, radius - norm(nearest_on_segment(center, v[k - 1], v[k]) - center));
    length += norm(v[k] - v[k - 1]);
  }
  fit.increasing = fit.psi.back() > fit.psi.front();
  for (std::size_t k = 1; k < fit.psi.size(); ++k) {
    if ((fit.psi[k] > fit.psi[k - 1]) != fit.increasing || fit.psi[k] == fit.psi[k - 1]) {
      return std::nullopt;
    }
  }
  // The angular width, by the true angles of the ends from ref (monotone in between).
  const auto angle = [&](Vec2 p) {
    const Vec2 w = p - center;
    return std::atan2(cross(fit.ref, w), dot(fit.ref, w));
  };
  if (!(std::abs(angle(v[first + chords]) - angle(v[first])) < kMaxSpan)) return std::nullopt;
  fit.slack = std::max(outside, inside) + kMargin;
  if (!(fit.slack <= kSlackPerChord * length / chords)) return std::nullopt;
  return fit;
}

}  // namespace

ArcRuns::ArcRuns(const std::vector<Segment2>& segments, const std::vector<int>& candidates,
                 const std::vector<double>& lower)
    : segments_(&segments) {
  std::vector<std::pair<int, double>> by_index;  // (segment, lower)
  by_index.reserve(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) by_index.push_back({candidates[k], lower[k]});
  std::sort(by_index.begin(), by_index.end());
  std::vector<Vec2> vertices;
  std::size_t start = 0;
  while (start < by_index.size()) {
    // A chain: consecutive segment indices that share their ends.
    std::size_t end = start + 1;
    while (end < by_index.size() && by_index[end].first == by_index[end - 1].first + 1 &&
           segments[by_index[end - 1].first].b == segments[by_index[end].first].a) {
      ++end;
    }
    const int n = static_cast<int>(end - start);
    vertices.clear();
    vertices.push_back(segments[by_index[start].first].a);
    for (std::size_t k = start; k < end; ++k) vertices.push_back(segments[by_index[k].first].b);
    // Greedy runs: from chord i, the longest doubling of kMinChords chords that fits.
    int i = 0;
    while (i < n) {
      std::optional<Fit> best;
      int best_chords = 0;
      for (int chords = kMinChords; chords <= n - i; chords *= 2) {
        std::optional<Fit> f = fit_run(vertices, i, chords);
        if (!f) break;
        best = std::move(f), best_chords = chords;
      }
      // The tail of the chain, if the last doubling overshot it and the whole tail fits.
      if (best && best_chords < n - i && best_chords * 2 > n - i) {
        if (std::optional<Fit> f = fit_run(vertices, i, n - i)) best = std::move(f), best_chords = n - i;
      }
      if (!best) {
        const auto& [segment, low] = by_index[start + static_cast<std::size_t>(i)];
        items_.push_back({low, -1, segment});
        ++i;
        continue;
      }
      Run run{best->center, best->slack, best->ref, static_cast<int>(psi_.size()),
              static_cast<int>(chord_.size()), best_chords, best->line};
      double low = by_index[start + static_cast<std::size_t>(i)].second;
      for (int k = 0; k < best_chords; ++k) {
        low = std::min(low, by_index[start + static_cast<std::size_t>(i + k)].second);
      }
      const double radius = norm(vertices[i] - best->center);
      for (int k = 0; k <= best_chords; ++k) {
        const int vk = best->increasing ? i + k : i + best_chords - k;
        const Vec2 w = vertices[vk] - best->center;
        const double psi = best->psi[static_cast<std::size_t>(vk - i)];
        psi_.push_back(psi);
        // The vertex moved onto the circle (radially) or onto the line (its foot point).
        on_circle_.push_back(best->line ? best->center + psi * best->ref
                                        : best->center + (radius / norm(w)) * w);
      }
      for (int k = 0; k < best_chords; ++k) {
        const int ck = best->increasing ? i + k : i + best_chords - 1 - k;
        chord_.push_back(by_index[start + static_cast<std::size_t>(ck)].first);
      }
      items_.push_back({low, static_cast<int>(runs_.size()), -1});
      runs_.push_back(run);
      i += best_chords;
    }
    start = end;
  }
  std::sort(items_.begin(), items_.end(), [](const Item& l, const Item& r) {
    return std::tie(l.lower, l.run, l.segment) < std::tie(r.lower, r.run, r.segment);
  });
}

ArcRuns::Nearest ArcRuns::point_of(int segment, Vec2 q) const {
  const Segment2& s = (*segments_)[segment];
  const Vec2 y = nearest_on_segment(q, s.a, s.b);
  return {squared(q - y), y, segment};
}

/// Visits the chords of `run` that may lie within √limit() of q (limit() read again after
/// every visit, so a visitor may lower it), from the chord at q's angle outwards.
template <class Visit, class Limit>
void ArcRuns::scan_run(const Run& run, Vec2 q, Visit&& visit, Limit&& limit) const {
  const double* psi = psi_.data() + run.first_vertex;
  const Vec2* on_circle = on_circle_.data() + run.first_vertex;
  const int* chord = chord_.data() + run.first_chord;
  const int m = run.chords;
  // Every chord at angle ψ_k or beyond (away from q's angle) is at least
  // |q − on_circle[k]| − slack from q: stop there once that reaches the limit.
  const auto beyond = [&](int k) {
    const double bound = norm(q - on_circle[k]) - run.slack;
    return bound > 0.0 && bound * bound >= limit();
  };
  const Vec2 w = q - run.center;
  // A line: the distance from q to the line's point at parameter t grows with |t − t_q|.
  const double psi_q = run.line ? dot(run.ref, w) : pseudo_angle(run.ref, w);
  const auto chord_at = [&](double angle) {
    const auto it = std::upper_bound(psi, psi + m + 1, angle);
    return std::clamp(static_cast<int>(it - psi) - 1, 0, m - 1);
  };
  // Outward from the chord at q's angle (chord k's vertex nearest in angle: k going up,
  // k + 1 going down).
  const auto up_from = [&](int j) {
    for (int k = j; k < m && !beyond(k); ++k) visit(chord[k]);
  };
  const auto down_from = [&](int j) {
    for (int k = j; k >= 0 && !beyond(k + 1); --k) visit(chord[k]);
  };
  if (psi_q >= psi[0] && psi_q <= psi[m]) {
    const int j = chord_at(psi_q);
    visit(chord[j]);
    up_from(j + 1);
    down_from(j - 1);
    return;
  }
  if (run.line) {
    if (psi_q < psi[0]) {
      up_from(0);
    } else {
      down_from(m - 1);
    }
    return;
  }
  // q's angle outside the run: the angle to q grows from the nearer end, up to q's
  // antipode if the run holds it, and shrinks beyond it.
  const double antipode = pseudo_angle(run.ref, Vec2{} - w);
  if (antipode >= psi[0] && antipode <= psi[m]) {
    const int j = chord_at(antipode);
    // Chord j holds the antipode: the upward scan bounds its part before it, the
    // downward scan its part after it; it is visited once.
    int k = 0;
    for (; k <= j && !beyond(k); ++k) visit(chord[k]);
    const bool j_visited = k > j;
    for (k = m - 1; k >= j && !beyond(k + 1); --k) {
      if (k == j && j_visited) break;
      visit(chord[k]);
    }
    return;
  }
  // The end nearer in angle to q has the larger cosine with w (the span is below π).
  if (dot(on_circle[0] - on_circle[m], w) >= 0.0) {
    up_from(0);
  } else {
    down_from(m - 1);
  }
}

/// Every item that may hold a point within √limit() of q, least lower bound first.
template <class Visit, class Limit>
void ArcRuns::scan(Vec2 q, double delta, Visit&& visit, Limit&& limit) const {
  for (const Item& item : items_) {
    const double gap = item.lower - delta;
    if (gap > 0.0 && gap * gap > limit()) break;
    if (item.run >= 0) {
      scan_run(runs_[static_cast<std::size_t>(item.run)], q, visit, limit);
    } else {
      visit(item.segment);
    }
  }
}

ArcRuns::Nearest ArcRuns::nearest(Vec2 q, double delta) const {
  Nearest best;
  scan(
      q, delta,
      [&](int segment) {
        const Nearest n = point_of(segment, q);
        if (n.squared < best.squared) best = n;
      },
      [&] { return best.squared; });
  return best;
}

void ArcRuns::within(Vec2 q, double delta, double limit, std::vector<Nearest>& out) const {
  out.clear();
  const double limit2 = limit * limit;
  scan(
      q, delta,
      [&](int segment) {
        const Nearest n = point_of(segment, q);
        if (n.squared < limit2) out.push_back(n);
      },
      [&] { return limit2; });
}

}  // namespace dcv
