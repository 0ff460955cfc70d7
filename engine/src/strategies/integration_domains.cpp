// Integration domains of the centroidal strategies restricted to the Voronoi cell
// (eq. 4.2 in convex maps, eq. 4.21 ∩ V_i otherwise; fallback domain of §4.2.5).
#include "dcv/engine/strategies/integration_domains.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dcv/engine/domains/star_domain_ops.h"

namespace dcv {
namespace {

constexpr double kSwitchTolerance = 1e-12;  // rad

/// Active anchor (index into `anchors`, −1 for none) along direction θ of sector `s`.
int active_anchor(const GeodesicVoronoi& voronoi, int i,
                  const std::vector<VoronoiAnchor>& anchors, const StarSector& s, Vec2 p,
                  double theta) {
  const double t_max = sector_radius(s, p, theta);
  if (!(t_max > 0) || !std::isfinite(t_max)) return -1;
  int active = -1;
  voronoi.voronoi_radius(i, anchors, theta, t_max, &active);
  return active;
}

struct Piece {
  double begin;
  double end;
  int anchor;
};

/// Splits [a, b] (labels la at a, lb at b) at the switch angles of the active anchor,
/// bisected to kSwitchTolerance; appends pieces in order.
void split(const GeodesicVoronoi& voronoi, int i, const std::vector<VoronoiAnchor>& anchors,
           const StarSector& s, Vec2 p, double a, int la, double b, int lb,
           std::vector<Piece>& out) {
  if (la == lb) {
    if (!out.empty() && out.back().anchor == la && out.back().end == a) {
      out.back().end = b;
    } else {
      out.push_back({a, b, la});
    }
    return;
  }
  if (b - a <= kSwitchTolerance) {
    const double mid = 0.5 * (a + b);
    split(voronoi, i, anchors, s, p, a, la, mid, la, out);
    split(voronoi, i, anchors, s, p, mid, lb, b, lb, out);
    return;
  }
  const double mid = 0.5 * (a + b);
  const int lm = active_anchor(voronoi, i, anchors, s, p, mid);
  split(voronoi, i, anchors, s, p, a, la, mid, lm, out);
  split(voronoi, i, anchors, s, p, mid, lm, b, lb, out);
}

void append(StarDomain& out, const StarDomain& part) {
  out.sectors.insert(out.sectors.end(), part.sectors.begin(), part.sectors.end());
}

/// Boundary between the finite part of a kDiskEntry sector and its rounding zone at the
/// tangent end `t_inf` (ρ = +∞ there), from a finite interior angle `t_fin`: bisection to
/// machine resolution.
double finite_edge(const RadialBound& b, Vec2 p, double t_fin, double t_inf) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (t_fin + t_inf);
    if (mid == t_fin || mid == t_inf) break;
    (std::isfinite(radial_distance(b, p, mid)) ? t_fin : t_inf) = mid;
  }
  return t_fin;
}

}  // namespace

StarDomain close_tangent_windows(const StarDomain& domain) {
  const Vec2 p = domain.center;
  StarDomain out{p, {}};
  for (const StarSector& s : domain.sectors) {
    if (s.bound.kind != RadialBound::Kind::kDiskEntry) {
      out.sectors.push_back(s);
      continue;
    }
    const Vec2 w = s.bound.c - p;
    const RadialBound tangent =
        RadialBound::circle(std::sqrt(std::max(0.0, dot(w, w) - s.bound.r * s.bound.r)));
    const double mid = 0.5 * (s.theta_begin + s.theta_end);
    if (!std::isfinite(radial_distance(s.bound, p, mid))) {  // a sliver: all of it
      out.sectors.push_back({s.theta_begin, s.theta_end, tangent});
      continue;
    }
    double a = s.theta_begin, b = s.theta_end;
    if (!std::isfinite(radial_distance(s.bound, p, a))) {
      a = finite_edge(s.bound, p, mid, a);
      out.sectors.push_back({s.theta_begin, a, tangent});
    }
    const bool open_end = !std::isfinite(radial_distance(s.bound, p, b));
    if (open_end) b = finite_edge(s.bound, p, mid, b);
    out.sectors.push_back({a, b, s.bound});
    if (open_end) out.sectors.push_back({b, s.theta_end, tangent});
  }
  return out;
}

StarDomain restrict_to_voronoi_cell(const StarDomain& domain, const GeodesicVoronoi& voronoi,
                                    const GeodesicMap& map, int i, double reach,
                                    double angular_step) {
  const std::vector<Vec2>& robots = voronoi.robots();
  const Vec2 p = robots.at(static_cast<std::size_t>(i));
  for (int j = 0; j < i; ++j) {
    if (robots[j] == p) return StarDomain{p, {}};  // the lower index keeps the cell
  }
  std::vector<int> near;  // robots that can cut the domain (proof in the header)
  for (int j = 0; j < static_cast<int>(robots.size()); ++j) {
    if (j != i && robots[j] != p && distance(robots[j], p) < 2.0 * reach) near.push_back(j);
  }
  if (near.empty()) return domain;

  if (map.reflex_vertices().empty()) {  // convex: every anchor is p_j, always visible
    StarDomain out = domain;
    for (int j : near) out = clip(out, RadialBound::geodesic_bisector(robots[j], 0.0));
    return out;
  }

  std::vector<VoronoiAnchor> anchors;
  for (const VoronoiAnchor& a : voronoi.anchors(i)) {
    if (std::find(near.begin(), near.end(), a.robot) != near.end()) anchors.push_back(a);
  }
  StarDomain out{p, {}};
  for (const StarSector& s : domain.sectors) {
    const double width = s.theta_end - s.theta_begin;
    if (!(width > 0)) continue;
    const int steps = std::max(1, static_cast<int>(std::ceil(width / angular_step)));
    std::vector<Piece> pieces;
    double a = s.theta_begin;
    int la = active_anchor(voronoi, i, anchors, s, p, a);
    for (int k = 1; k <= steps; ++k) {
      const double b = k == steps ? s.theta_end : s.theta_begin + width * k / steps;
      const int lb = active_anchor(voronoi, i, anchors, s, p, b);
      split(voronoi, i, anchors, s, p, a, la, b, lb, pieces);
      a = b, la = lb;
    }
    for (const Piece& piece : pieces) {
      if (!(piece.end > piece.begin)) continue;
      // A sliver inside the rounding zone of a tangency (see sector_radius) has no area.
      if (!std::isfinite(radial_distance(s.bound, p, 0.5 * (piece.begin + piece.end)))) continue;
      const StarDomain sub{p, {{piece.begin, piece.end, s.bound}}};
      if (piece.anchor < 0) {
        append(out, sub);
      } else {
        append(out, clip(sub, anchors[static_cast<std::size_t>(piece.anchor)].bound()));
      }
    }
  }
  return out;
}

StarDomain centroidal_domain(const WorldView& view, std::size_t i, double range,
                             const StrategyParameters& parameters) {
  const MapIndices& indices = view.indices();
  const Vec2 p = view.position(i);
  const bool use_voronoi =
      parameters.domain == DomainModel::kVoronoi ||
      (parameters.domain == DomainModel::kAuto && indices.convex());
  if (use_voronoi) {
    if (!indices.convex()) {
      throw std::invalid_argument(
          "centroidal_domain: the r̄-limited Voronoi cell (4.2) needs a convex map");
    }
    const int ii = static_cast<int>(i);
    if (std::isinf(range)) {
      const Ring cell = convex_voronoi_cell(indices.map().boundary, view.positions(), ii);
      if (cell.empty()) return StarDomain{p, {}};
      return polygon_to_star_domain(cell, p);
    }
    return limited_voronoi_cell(indices.map().boundary, view.positions(), ii, range);
  }
  const StarDomain visible = close_tangent_windows(
      std::isinf(range) ? indices.contracted().unlimited_domain(p, parameters.epsilon)
                        : indices.contracted().domain(p, range, parameters.epsilon));
  return restrict_to_voronoi_cell(visible, view.voronoi(), indices.geodesic(),
                                  static_cast<int>(i), range, parameters.voronoi_angular_step);
}

}  // namespace dcv
