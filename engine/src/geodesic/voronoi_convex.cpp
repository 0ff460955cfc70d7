// Voronoi cells in convex maps: bisector clipping (Algorithm A.1) and the r̄-limited cell
// as a star domain (Def. 2.13, eq. 4.2).
#include <cmath>
#include <numbers>

#include "dcv/engine/geodesic/voronoi.h"
#include "dcv/maps/angles.h"

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kWall = -1;

/// A convex polygon whose edge k (vertex k → k+1) carries the label of the constraint that
/// produced it: kWall for the region's walls, j for the bisector against robot j.
struct LabelledPolygon {
  std::vector<Vec2> v;
  std::vector<int> label;
};

/// Clips to {q : (q − m)·n ≤ 0} (Sutherland–Hodgman on one half-plane); new edges along
/// the clip line get `clip_label`.
LabelledPolygon clip(const LabelledPolygon& poly, Vec2 m, Vec2 n, int clip_label) {
  LabelledPolygon out;
  const std::size_t k = poly.v.size();
  for (std::size_t a = 0; a < k; ++a) {
    const std::size_t b = (a + 1) % k;
    const double fa = dot(poly.v[a] - m, n), fb = dot(poly.v[b] - m, n);
    const auto cut = [&] { return poly.v[a] + (fa / (fa - fb)) * (poly.v[b] - poly.v[a]); };
    if (fa <= 0) {
      out.v.push_back(poly.v[a]);
      if (fb <= 0) {
        out.label.push_back(poly.label[a]);
      } else {  // leaves the half-plane: the part up to the cut keeps its label
        out.label.push_back(poly.label[a]);
        out.v.push_back(cut());
        out.label.push_back(clip_label);
      }
    } else if (fb <= 0) {  // enters: from the cut point on, the original edge
      out.v.push_back(cut());
      out.label.push_back(poly.label[a]);
    }
  }
  // Drop repeated points produced by cuts exactly at vertices.
  LabelledPolygon clean;
  for (std::size_t a = 0; a < out.v.size(); ++a) {
    const std::size_t b = (a + 1) % out.v.size();
    if (out.v[a] == out.v[b]) continue;
    clean.v.push_back(out.v[a]);
    clean.label.push_back(out.label[a]);
  }
  if (clean.v.size() < 3) return {};
  return clean;
}

/// Algorithm A.1 with edge labels. Coincident robots: the lower index keeps the cell.
LabelledPolygon labelled_cell(const Ring& region, const std::vector<Vec2>& robots, int i) {
  LabelledPolygon cell{region, std::vector<int>(region.size(), kWall)};
  const Vec2 pi = robots.at(static_cast<std::size_t>(i));
  for (int j = 0; j < static_cast<int>(robots.size()) && !cell.v.empty(); ++j) {
    if (j == i) continue;
    const Vec2 pj = robots[j];
    if (pj == pi) {
      if (j < i) return {};
      continue;
    }
    cell = clip(cell, 0.5 * (pi + pj), pj - pi, j);  // keep the side of p_i
  }
  return cell;
}

}  // namespace

Ring convex_voronoi_cell(const Ring& region, const std::vector<Vec2>& robots, int i) {
  return labelled_cell(region, robots, i).v;
}

StarDomain limited_voronoi_cell(const Ring& region, const std::vector<Vec2>& robots, int i,
                                double r_bar) {
  const LabelledPolygon cell = labelled_cell(region, robots, i);
  const Vec2 p = robots.at(static_cast<std::size_t>(i));
  StarDomain dom{p, {}};
  if (cell.v.empty()) return dom;
  auto emit = [&](double a, double b, const RadialBound& bound) {
    if (!(b > a)) return;
    if (!dom.sectors.empty() && bound.kind == RadialBound::Kind::kCircle &&
        dom.sectors.back().bound.kind == RadialBound::Kind::kCircle &&
        dom.sectors.back().theta_end == a) {
      dom.sectors.back().theta_end = b;  // merge adjacent circle pieces
      return;
    }
    dom.sectors.push_back({a, b, bound});
  };
  const std::size_t k = cell.v.size();
  const Vec2 d0 = cell.v[0] - p;
  double theta = std::atan2(d0.y, d0.x);
  for (std::size_t e = 0; e < k; ++e) {
    const Vec2 va = cell.v[e], vb = cell.v[(e + 1) % k];
    const Vec2 a = va - p, b = vb - p;
    const double sweep = std::atan2(cross(a, b), dot(a, b));
    const double t0 = theta, t1 = theta + sweep;
    theta = t1;
    const Vec2 edge = vb - va;
    const double len = norm(edge);
    const double h = cross(edge, p - va) / len;  // distance from p to the edge's line
    if (!(sweep > 0) || !(h > 0)) continue;       // p on this edge's line: ρ = 0 here
    const int j = cell.label[e];
    const RadialBound wall_or_bisector =
        j == kWall ? RadialBound::line(va, Vec2{edge.y / len, -edge.x / len})
                   : RadialBound::geodesic_bisector(robots[j], 0.0);
    if (!(h < r_bar)) {  // the edge lies beyond the range everywhere
      emit(t0, t1, RadialBound::circle(r_bar));
      continue;
    }
    // ρ_edge(θ) = h / cos(θ − θ_n) ≤ r̄  ⇔  |θ − θ_n| ≤ acos(h / r̄).
    const double theta_n = wrap_near(std::atan2(-edge.x, edge.y), 0.5 * (t0 + t1));
    const double alpha = std::acos(h / r_bar);
    const double l0 = std::max(t0, theta_n - alpha), l1 = std::min(t1, theta_n + alpha);
    if (!(l1 > l0)) {
      emit(t0, t1, RadialBound::circle(r_bar));
      continue;
    }
    emit(t0, l0, RadialBound::circle(r_bar));
    emit(l0, l1, wall_or_bisector);
    emit(l1, t1, RadialBound::circle(r_bar));
  }
  return dom;
}

}  // namespace dcv
