// The vector field of a strategy at one state, its critical points (Newton on the analytic
// gradient with the difference Hessian (4.12)), the separatrix of Fig. 4.7 (the ridge of
// d_g(·, s̃_i), marching squares) and the measurement of Assumption 4.2 (vector_field.h;
// docs/field.md).
#include "dcv/analysis/vector_field.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "dcv/engine/strategies/centroidal.h"
#include "dcv/engine/strategies/strategy_factory.h"

namespace dcv {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegree = 180.0 / std::numbers::pi;

/// ∠(a, b) in degrees; NaN if either is zero.
double angle_deg(Vec2 a, Vec2 b) {
  const double na = norm(a), nb = norm(b);
  if (!(na > 0) || !(nb > 0)) return kNaN;
  // atan2 of cross and dot: accurate at small and at large angles alike.
  return std::atan2(std::abs(cross(a, b)), dot(a, b)) * kDegree;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Robot i's command with robot i at p (snapshot and the other robots fixed).
Command moved_command(const Strategy& strategy, const WorldView& view, std::size_t i, Vec2 p) {
  std::vector<Vec2> positions = view.positions();
  positions.at(i) = p;
  const WorldView moved(view.snapshot(), std::move(positions), view.headings());
  return strategy.command(moved, i);
}

/// The strategies whose command integrates a domain (a mass A_φ and a gradient 2A_φ(p − m_φ)
/// or (3.19)): the ones with critical points in the sense of Cor. 4.2/4.4.
bool has_domain(StrategyType type) {
  return type != StrategyType::kOrientation && type != StrategyType::kMinDist;
}

// ------------------------------------------------------------------ Assumption 4.2

/// H*_i of the measurement (vector_field.h) and its error bound, for one command.
struct StarObjective {
  double value = 0.0;
  double error = 0.0;
};

StarObjective star_objective(StrategyType type, const Command& c, double range) {
  const ObjectiveReport& o = c.objective;
  const bool limited = std::isfinite(range) && c.mode == RobotMode::kExplore &&
                       (type == StrategyType::kCentroidal || type == StrategyType::kCoverageLimited);
  if (limited) return {o.H - range * range * o.mass, o.H_error + range * range * o.mass_error};
  return {o.H, o.H_error};
}

/// How far robot i's domain reaches from p: another robot closer than twice this can cut it
/// (integration_domains.h); +∞ for unlimited domains, 0 where V_i does not enter (MinDist).
double domain_reach(StrategyType type, const Command& c, double range) {
  switch (type) {
    case StrategyType::kMinDist: return 0.0;
    case StrategyType::kCoverageCover: return kInf;
    case StrategyType::kCoverageArea:
    case StrategyType::kCoverageLimited: return range;
    default: return c.mode == RobotMode::kFallback ? kInf : range;
  }
}

HessianOptions probe_options(const AssumptionOptions& a) {
  HessianOptions h;
  h.step = a.step;
  h.quadrature = a.quadrature;
  return h;
}

// ------------------------------------------------------------------ the separatrix

/// Direction of the shortest path from q to robot i's share (−∇d_g), if defined.
std::optional<Vec2> path_direction(const SegmentDistanceField& field, Vec2 q) {
  const SegmentDistance s = field.query(q);
  if (!std::isfinite(s.distance) || !(s.distance > 0)) return std::nullopt;
  const Vec2 d = s.first_waypoint - q;
  const double n = norm(d);
  if (!(n > 0)) return std::nullopt;
  return (1.0 / n) * d;
}

/// The ridge crossing on the edge [a, b] whose end directions differ by more than the angle,
/// or nothing if the bisection finds a smooth turn (see vector_field.h).
std::optional<Vec2> ridge_crossing(const SegmentDistanceField& field, Vec2 a, Vec2 ua, Vec2 b,
                                   Vec2 ub, double threshold_deg) {
  Vec2 lo = a, hi = b, ulo = ua, uhi = ub;
  for (int k = 0; k < 40; ++k) {
    const Vec2 mid = 0.5 * (lo + hi);
    const std::optional<Vec2> um = path_direction(field, mid);
    if (!um) return mid;  // on the share itself: the ridge meets the frontier here
    if (dot(*um, ulo) >= dot(*um, uhi)) {
      lo = mid, ulo = *um;
    } else {
      hi = mid, uhi = *um;
    }
  }
  if (angle_deg(ulo, uhi) > threshold_deg) return 0.5 * (lo + hi);
  return std::nullopt;
}

/// Crossing points on grid edges, keyed by edge id (2·node + 0 for the edge to the right,
/// + 1 for the edge upward), joined per cell and chained into polylines.
std::vector<Polyline> chain_crossings(const std::map<long long, Vec2>& crossings, int nx, int ny) {
  const long long nodes = static_cast<long long>(nx) * ny;
  std::map<long long, Vec2> position = crossings;
  std::vector<std::pair<long long, long long>> links;
  std::map<long long, std::vector<long long>> cells;  // cell id → crossing ids on its edges
  for (const auto& [id, point] : crossings) {
    const long long node = id / 2;
    const int ix = static_cast<int>(node % nx), iy = static_cast<int>(node / nx);
    if (id % 2 == 0) {  // edge (ix, iy)–(ix+1, iy): bottom of cell (ix, iy), top of (ix, iy−1)
      if (iy < ny - 1) cells[node].push_back(id);
      if (iy > 0) cells[node - nx].push_back(id);
    } else {            // edge (ix, iy)–(ix, iy+1): left of cell (ix, iy), right of (ix−1, iy)
      if (ix < nx - 1) cells[node].push_back(id);
      if (ix > 0) cells[node - 1].push_back(id);
    }
  }
  for (const auto& [cell, ids] : cells) {
    if (ids.size() == 2) {
      links.emplace_back(ids[0], ids[1]);
    } else if (ids.size() >= 3) {
      Vec2 mean{};
      for (long long id : ids) mean = mean + position.at(id);
      const long long junction = 2 * nodes + cell;
      position[junction] = (1.0 / static_cast<double>(ids.size())) * mean;
      for (long long id : ids) links.emplace_back(junction, id);
    }
  }
  std::map<long long, std::vector<std::size_t>> incident;
  for (std::size_t k = 0; k < links.size(); ++k) {
    incident[links[k].first].push_back(k);
    incident[links[k].second].push_back(k);
  }
  std::vector<bool> used(links.size(), false);
  std::vector<Polyline> lines;
  const auto walk = [&](long long start, std::size_t first) {
    Polyline line{position.at(start)};
    long long at = start;
    std::size_t link = first;
    while (true) {
      used[link] = true;
      at = links[link].first == at ? links[link].second : links[link].first;
      line.push_back(position.at(at));
      const std::vector<std::size_t>& next = incident.at(at);
      if (next.size() != 2) break;
      const std::size_t other = next[0] == link ? next[1] : next[0];
      if (used[other]) break;
      link = other;
    }
    lines.push_back(std::move(line));
  };
  for (const auto& [node, ks] : incident) {  // open chains and branches first
    if (ks.size() == 2) continue;
    for (std::size_t k : ks) {
      if (!used[k]) walk(node, k);
    }
  }
  for (const auto& [node, ks] : incident) {  // then closed loops
    for (std::size_t k : ks) {
      if (!used[k]) walk(node, k);
    }
  }
  return lines;
}

// ------------------------------------------------------------------ critical points

/// −J⁺g with the pseudo-inverse of the symmetric part of J over the eigenvalues beyond
/// `cutoff`·max|λ| (and beyond `floor`): directions of a (nearly) singular Jacobian — the
/// line of Fig. 4.6b — are left alone.
Vec2 newton_step(const SymmetricMatrix2& j, Vec2 g, double cutoff, double floor) {
  const SymmetricEigen2 e = symmetric_eigen(j);
  const double big = std::max(std::abs(e.values[0]), std::abs(e.values[1]));
  Vec2 delta{};
  for (int k = 0; k < 2; ++k) {
    const double lambda = e.values[k];
    if (!(std::abs(lambda) > cutoff * big) || !(std::abs(lambda) > floor)) continue;
    delta = delta - (dot(e.vectors[k], g) / lambda) * e.vectors[k];
  }
  return delta;
}

/// One Newton step from p with the Jacobian `jacobian`: ≤ `spacing`, halved until the
/// measure decreases and the point stays in the domain. True if it moved (p and c updated).
bool newton_move(const HessianProbe& probe, const WorldView& view, std::size_t i, Vec2& p,
                 Command& c, const SymmetricMatrix2& jacobian, double spacing,
                 const std::function<bool(Vec2)>& in_domain) {
  const double m = equilibrium_measure(c);
  Vec2 delta = newton_step(jacobian, c.objective.gradient, 1e-2, 0.0);
  const double len = norm(delta);
  if (len > spacing) delta = (spacing / len) * delta;
  for (int halving = 0; halving < 10 && norm(delta) > 0; ++halving, delta = 0.5 * delta) {
    const Vec2 q = p + delta;
    if (!in_domain(q)) continue;
    Command cq = probe.command_at(view, i, q);
    if (equilibrium_measure(cq) < m) {
      p = q, c = std::move(cq);
      return true;
    }
  }
  return false;
}

/// The measure's own noise: the centroid's error 2√2·error_estimate·R/(2|A_φ|), in m.
double measure_noise(const Command& c) {
  return c.objective.mass != 0.0 ? gradient_error_bound(c) / (2.0 * std::abs(c.objective.mass))
                                 : 0.0;
}

/// Newton's method on the analytic gradient from `start` (vector_field.h), in two phases:
/// first with the run's quadrature (`coarse`, cheap) until the measure reaches ten times its
/// own noise or the threshold, then with the Hessian's (`fine`) until it is below the
/// threshold, polished to a thousandth of it or until no more progress, so that the point,
/// not only its measure, is accurate. The Jacobian is first the grid's, replaced once per
/// phase by the difference Hessian at the current point when a step makes no progress. The
/// final point's Hessian classifies it.
std::optional<CriticalPoint> refine(const HessianProbe& fine, const HessianProbe& coarse,
                                    const WorldView& view, std::size_t i, Vec2 start,
                                    SymmetricMatrix2 jacobian, double spacing, double threshold,
                                    int iterations, const std::function<bool(Vec2)>& in_domain) {
  const bool coverage = is_coverage(fine.type());
  const auto exploring = [&](const Command& c) { return coverage || c.mode == RobotMode::kExplore; };
  Vec2 p = start;
  int it = 0;
  // Phase 1: the run's quadrature.
  Command c = coarse.command_at(view, i, p);
  bool refreshed = false;
  for (; it < iterations; ++it) {
    if (!exploring(c)) return std::nullopt;
    const double m = equilibrium_measure(c);
    if (m < std::max(threshold, 10.0 * measure_noise(c))) break;
    if (newton_move(coarse, view, i, p, c, jacobian, spacing, in_domain)) continue;
    if (refreshed) return std::nullopt;
    const HessianReport r = coarse.hessian(view, i, p);
    if (r.undefined) return std::nullopt;
    jacobian = r.hessian;
    refreshed = true;
  }
  if (it >= iterations) return std::nullopt;
  // Phase 2: the Hessian's quadrature, starting from its Hessian at p (Newton then converges
  // in a few steps); refreshed once where a step does not halve the measure. Eight steps at
  // most: a zero that Newton does not reach so (a kink of the field across a ridge) is none.
  c = fine.command_at(view, i, p);
  if (!exploring(c)) return std::nullopt;
  if (!(equilibrium_measure(c) < 1e-3 * threshold)) {
    const HessianReport r = fine.hessian(view, i, p);
    if (r.undefined) return std::nullopt;
    jacobian = r.hessian;
  }
  int refreshes = 0;
  bool polishing_failed = false;
  for (int k = 0; k <= 8; ++k, ++it) {
    if (!exploring(c)) return std::nullopt;
    const double m = equilibrium_measure(c);
    if (m < 1e-3 * threshold || k == 8 || (m < threshold && polishing_failed)) {
      if (!(m < threshold)) return std::nullopt;
      HessianReport r = fine.hessian(view, i, p);
      return CriticalPoint{p, i, m, it, std::move(r)};
    }
    const bool moved = newton_move(fine, view, i, p, c, jacobian, spacing, in_domain);
    if (moved && equilibrium_measure(c) < 0.5 * m) continue;
    if (!moved && m < threshold) {
      polishing_failed = true;
      continue;
    }
    if (refreshes == 1) {
      if (moved) continue;
      return std::nullopt;
    }
    const HessianReport r = fine.hessian(view, i, p);
    if (r.undefined) return std::nullopt;
    jacobian = r.hessian;
    ++refreshes;
  }
  return std::nullopt;
}

/// A grid cell that may hold a zero of the analytic gradient: every component's corner
/// values, widened by their error bounds, bracket 0. Its start point is the zero of the
/// cell's linear model, kept in the cell.
struct Candidate {
  std::size_t robot = 0;
  double measure = 0.0;  ///< the least corner measure (processing order)
  Vec2 start{};
  SymmetricMatrix2 jacobian;
};

}  // namespace

// ------------------------------------------------------------------ Assumption 4.2

AssumptionProbe::AssumptionProbe(StrategyType type, StrategyParameters parameters,
                                 AssumptionOptions options)
    : probe_(type, std::move(parameters), probe_options(options)), options_(options) {
  if (type == StrategyType::kOrientation) {
    throw std::invalid_argument(
        "Assumption 4.2 is measured on a p-gradient; orientation's variable is the heading");
  }
  if (!std::isfinite(options_.resolved_factor) || !(options_.resolved_factor > 0)) {
    throw std::invalid_argument("AssumptionOptions.resolved_factor must be finite and > 0");
  }
}

double AssumptionProbe::step(const MapIndices& indices) const {
  // The probe's default is 1e-2·L; the differences of H* take a tenth of it, 1e-3·L.
  return options_.step > 0 ? options_.step : 0.1 * probe_.step(indices);
}

AssumptionSample AssumptionProbe::measure(const WorldView& view, std::size_t i, Vec2 p) const {
  const MapIndices& indices = view.indices();
  const StrategyType type = probe_.type();
  const double range = probe_.parameters().integration_range;
  const double eps = probe_.parameters().epsilon;
  const double h = step(indices);
  AssumptionSample s;
  s.position = p;
  s.robot = i;
  const Command c0 = probe_.command_at(view, i, p);
  s.analytic = c0.objective.gradient;
  s.fallback = c0.mode == RobotMode::kFallback && !is_coverage(type);
  const StarObjective f0 = star_objective(type, c0, range);
  double fd[2] = {0.0, 0.0}, err[2] = {0.0, 0.0};
  bool consistent = true;
  for (int k = 0; k < 2; ++k) {
    const Vec2 e = k == 0 ? Vec2{h, 0.0} : Vec2{0.0, h};
    const bool plus = in_q_epsilon_for_probe(indices, p + e, eps);
    const bool minus = in_q_epsilon_for_probe(indices, p - e, eps);
    if (!plus && !minus) {
      consistent = false;
      continue;
    }
    StarObjective fp = f0, fm = f0;
    if (plus) {
      const Command c = probe_.command_at(view, i, p + e);
      consistent = consistent && c.mode == c0.mode;
      fp = star_objective(type, c, range);
    }
    if (minus) {
      const Command c = probe_.command_at(view, i, p - e);
      consistent = consistent && c.mode == c0.mode;
      fm = star_objective(type, c, range);
    }
    const double width = (plus && minus) ? 2.0 * h : h;
    fd[k] = (fp.value - fm.value) / width;
    err[k] = (fp.error + fm.error) / width;
    if (!(plus && minus)) s.one_sided = true;
  }
  s.finite_difference = {fd[0], fd[1]};
  s.error_bound = std::hypot(err[0], err[1]) + gradient_error_bound(c0);
  const double n_fd = norm(s.finite_difference);
  s.relative_error = n_fd > 0 ? norm(s.analytic - s.finite_difference) / n_fd : kNaN;
  s.angle_deg = angle_deg(s.analytic, s.finite_difference);
  const double reach = domain_reach(type, c0, range);
  for (std::size_t j = 0; j < view.robot_count(); ++j) {
    if (j != i && distance(view.position(j), p) < 2.0 * (reach + h)) s.voronoi_cut = true;
  }
  s.resolved = consistent && n_fd > options_.resolved_factor * s.error_bound &&
               norm(s.analytic) > 0 && std::isfinite(s.angle_deg);
  return s;
}

AssumptionSample measure_assumption_4_2(StrategyType type, const StrategyParameters& parameters,
                                        const WorldView& view, std::size_t i,
                                        const AssumptionOptions& options) {
  return AssumptionProbe(type, parameters, options).measure(view, i);
}

AssumptionStatistics summarise_assumption(const std::vector<AssumptionSample>& samples) {
  AssumptionStatistics st;
  st.samples = samples.size();
  std::vector<double> angles, errors;
  std::size_t over = 0;
  for (const AssumptionSample& s : samples) {
    if (s.fallback) {
      ++st.excluded_fallback;
    } else if (s.voronoi_cut) {
      ++st.excluded_voronoi;
    } else if (!s.resolved) {
      ++st.excluded_unresolved;
    }
    if (!s.counted()) continue;
    angles.push_back(s.angle_deg);
    errors.push_back(s.relative_error);
    if (s.angle_deg > 90.0) {
      ++over;
      st.over_90_deg.push_back(s.position);
    }
  }
  st.counted = angles.size();
  if (angles.empty()) {
    st.max_angle_deg = st.median_angle_deg = st.median_relative_error = kNaN;
    st.max_relative_error = st.share_over_90_deg = kNaN;
    return st;
  }
  st.max_angle_deg = *std::max_element(angles.begin(), angles.end());
  st.max_relative_error = *std::max_element(errors.begin(), errors.end());
  st.median_angle_deg = median(angles);
  st.median_relative_error = median(errors);
  st.share_over_90_deg = static_cast<double>(over) / static_cast<double>(angles.size());
  return st;
}

// ------------------------------------------------------------------ the field

FieldGrid field_grid(const PolygonMap& map, double resolution, std::size_t max_nodes) {
  if (!std::isfinite(resolution) || !(resolution > 0)) {
    throw std::invalid_argument("field resolution must be finite and > 0");
  }
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (const Vec2& v : map.boundary) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  if (map.boundary.empty()) throw std::invalid_argument("field_grid: empty map boundary");
  const double kx0 = std::floor(x0 / resolution), kx1 = std::ceil(x1 / resolution);
  const double ky0 = std::floor(y0 / resolution), ky1 = std::ceil(y1 / resolution);
  const double nx = std::max(1.0, kx1 - kx0), ny = std::max(1.0, ky1 - ky0);
  if (!(nx * ny <= static_cast<double>(max_nodes))) {
    std::ostringstream msg;
    msg << "a resolution of " << resolution << " m gives " << nx * ny
        << " grid nodes over the map's bounding box, at most " << max_nodes;
    throw std::invalid_argument(msg.str());
  }
  FieldGrid g;
  g.spacing = resolution;
  g.origin = {(kx0 + 0.5) * resolution, (ky0 + 0.5) * resolution};
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  return g;
}

FieldAnalysis analyse_field(StrategyType type, const StrategyParameters& parameters,
                            const WorldView& view, const FieldOptions& options) {
  const MapIndices& indices = view.indices();
  const WorldSnapshot& snapshot = view.snapshot();
  const std::size_t n = view.robot_count();
  if (!std::isfinite(options.critical_threshold) || !(options.critical_threshold > 0)) {
    throw std::invalid_argument("critical_threshold must be finite and > 0");
  }
  if (!std::isfinite(options.ridge_angle_deg) || !(options.ridge_angle_deg > 0) ||
      options.ridge_angle_deg >= 180.0) {
    throw std::invalid_argument("ridge_angle_deg must be in (0, 180)");
  }
  if (options.newton_iterations < 0) throw std::invalid_argument("newton_iterations must be >= 0");
  FieldAnalysis out;
  std::vector<bool> selected(n, options.robots.empty());
  for (std::size_t i : options.robots) {
    if (i >= n) {
      throw std::invalid_argument("robot " + std::to_string(i) + " of " + std::to_string(n));
    }
    selected[i] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (selected[i]) out.robots.push_back(i);
  }
  out.grid = field_grid(indices.map(), options.resolution, options.max_nodes);
  const FieldGrid& grid = out.grid;
  const double H = grid.spacing;
  const std::unique_ptr<Strategy> strategy = make_strategy(type, parameters);
  const HessianProbe hessian(type, parameters, options.hessian);
  HessianOptions coarse_options = options.hessian;
  coarse_options.quadrature = parameters.quadrature;
  const HessianProbe coarse(type, parameters, coarse_options);
  out.hessian_step = hessian.step(indices);
  std::optional<AssumptionProbe> assumption;
  if (options.assumption) {
    assumption.emplace(type, parameters, options.assumption_options);
    out.assumption_step = assumption->step(indices);
  }
  const auto node_position = [&](int ix, int iy) {
    return grid.origin + Vec2{ix * H, iy * H};
  };
  // The domain S ∩ V_i ∩ Q_ε of the state (V_i of the state's positions).
  const auto owner_in_domain = [&](Vec2 q) -> int {
    if (!in_q_epsilon_for_probe(indices, q, parameters.epsilon) || !snapshot.is_explored(q)) return -1;
    return view.voronoi().owner(q);
  };

  // ---- the field at every node of the domain
  const long long nodes = static_cast<long long>(grid.nx) * grid.ny;
  std::vector<int> node_point(static_cast<std::size_t>(nodes), -1);
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const Vec2 q = node_position(ix, iy);
      const int o = owner_in_domain(q);
      if (o < 0 || !selected[static_cast<std::size_t>(o)]) continue;
      const std::size_t i = static_cast<std::size_t>(o);
      FieldPoint fp;
      fp.position = q, fp.ix = ix, fp.iy = iy, fp.robot = i;
      try {
        const Command c = moved_command(*strategy, view, i, q);
        fp.field = type == StrategyType::kOrientation ? c.velocity_direction
                                                      : -1.0 * c.objective.gradient;
        fp.measure = equilibrium_measure(c);
        fp.gradient_error = gradient_error_bound(c);
        fp.H = c.objective.H;
        fp.mode = c.mode;
        if (assumption) fp.assumption = assumption->measure(view, i, q);
      } catch (const std::invalid_argument&) {
        ++out.failed_nodes;  // e.g. a node on ∂Q_ε up to rounding
        continue;
      }
      node_point[static_cast<std::size_t>(iy) * grid.nx + ix] = static_cast<int>(out.points.size());
      out.points.push_back(std::move(fp));
    }
  }
  const auto point_at = [&](int ix, int iy) -> const FieldPoint* {
    if (ix < 0 || iy < 0 || ix >= grid.nx || iy >= grid.ny) return nullptr;
    const int k = node_point[static_cast<std::size_t>(iy) * grid.nx + ix];
    return k < 0 ? nullptr : &out.points[static_cast<std::size_t>(k)];
  };

  // ---- critical points
  const auto explores = [&](std::size_t i) {
    return is_coverage(type) || has_reachable_share(view, i);
  };
  if (options.critical_points && has_domain(type)) {
    std::vector<Candidate> candidates;
    for (int iy = 0; iy + 1 < grid.ny; ++iy) {
      for (int ix = 0; ix + 1 < grid.nx; ++ix) {
        // Corners a (ix, iy), b (ix+1, iy), c (ix, iy+1), d (ix+1, iy+1).
        const FieldPoint* k[4] = {point_at(ix, iy), point_at(ix + 1, iy), point_at(ix, iy + 1),
                                  point_at(ix + 1, iy + 1)};
        int present = 0;
        std::size_t robot = 0;
        for (const FieldPoint* q : k) {
          if (q && present == 0) robot = q->robot;
          if (q) ++present;
        }
        if (present < 3) continue;
        bool same_robot = true, exploring = true;
        for (const FieldPoint* q : k) {
          if (!q) continue;
          same_robot = same_robot && q->robot == robot;
          exploring = exploring && q->mode == RobotMode::kExplore;
        }
        if (!same_robot || !exploring || !explores(robot)) continue;
        // The cell's corners see each other along its edges: no wall runs through it.
        bool open = true;
        for (const auto& [u, v] : {std::pair{0, 1}, std::pair{2, 3}, std::pair{0, 2}, std::pair{1, 3}}) {
          if (k[u] && k[v] && !indices.geodesic().visible(k[u]->position, k[v]->position)) open = false;
        }
        if (!open) continue;
        bool brackets = true;
        double least = kInf;
        Vec2 mean{};
        for (int comp = 0; comp < 2 && brackets; ++comp) {
          double lo = kInf, hi = -kInf;
          for (const FieldPoint* q : k) {
            if (!q) continue;
            const double g = comp == 0 ? -q->field.x : -q->field.y;
            lo = std::min(lo, g - q->gradient_error);
            hi = std::max(hi, g + q->gradient_error);
          }
          brackets = lo <= 0.0 && hi >= 0.0;
        }
        if (!brackets) continue;
        for (const FieldPoint* q : k) {
          if (!q) continue;
          least = std::min(least, q->measure);
          mean = mean + (1.0 / present) * (-1.0 * q->field);
        }
        // The Jacobian from the cell's edges (each column from the edges along its axis).
        Vec2 dx{}, dy{};
        int nxe = 0, nye = 0;
        const auto g = [&](int c) { return -1.0 * k[c]->field; };
        if (k[0] && k[1]) dx = dx + (1.0 / H) * (g(1) - g(0)), ++nxe;
        if (k[2] && k[3]) dx = dx + (1.0 / H) * (g(3) - g(2)), ++nxe;
        if (k[0] && k[2]) dy = dy + (1.0 / H) * (g(2) - g(0)), ++nye;
        if (k[1] && k[3]) dy = dy + (1.0 / H) * (g(3) - g(1)), ++nye;
        if (nxe == 0 || nye == 0) continue;
        dx = (1.0 / nxe) * dx, dy = (1.0 / nye) * dy;
        Candidate cand;
        cand.robot = robot;
        cand.measure = least;
        cand.jacobian = {dx.x, 0.5 * (dx.y + dy.x), dy.y};
        const Vec2 centre = node_position(ix, iy) + Vec2{0.5 * H, 0.5 * H};
        Vec2 start = centre + newton_step(cand.jacobian, mean, 1e-2, 0.0);
        start.x = std::clamp(start.x, centre.x - 0.5 * H, centre.x + 0.5 * H);
        start.y = std::clamp(start.y, centre.y - 0.5 * H, centre.y + 0.5 * H);
        cand.start = owner_in_domain(start) == static_cast<int>(robot) ? start : centre;
        if (owner_in_domain(cand.start) != static_cast<int>(robot)) continue;
        candidates.push_back(cand);
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.measure < b.measure; });
    for (const Candidate& cand : candidates) {
      const auto near_found = [&](Vec2 q) {
        for (const CriticalPoint& kept : out.critical_points) {
          if (kept.robot == cand.robot && distance(kept.position, q) < 0.5 * H) return true;
        }
        return false;
      };
      if (near_found(cand.start)) continue;
      const std::size_t i = cand.robot;
      const auto in_domain = [&](Vec2 q) { return owner_in_domain(q) == static_cast<int>(i); };
      std::optional<CriticalPoint> cp =
          refine(hessian, coarse, view, i, cand.start, cand.jacobian, H,
                 options.critical_threshold, options.newton_iterations, in_domain);
      if (cp && !near_found(cp->position)) out.critical_points.push_back(std::move(*cp));
    }
    std::sort(out.critical_points.begin(), out.critical_points.end(),
              [](const CriticalPoint& a, const CriticalPoint& b) {
                if (a.robot != b.robot) return a.robot < b.robot;
                if (a.position.x != b.position.x) return a.position.x < b.position.x;
                return a.position.y < b.position.y;
              });
  }

  // ---- the separatrix: the ridge of d_g(·, s̃_i)
  if (options.separatrix && !is_coverage(type)) {
    for (std::size_t i : out.robots) {
      if (!has_reachable_share(view, i)) continue;
      const SegmentDistanceField& field = snapshot.share_field(i);
      std::vector<std::optional<Vec2>> direction(out.points.size());
      for (std::size_t k = 0; k < out.points.size(); ++k) {
        if (out.points[k].robot == i) direction[k] = path_direction(field, out.points[k].position);
      }
      std::map<long long, Vec2> crossings;
      for (std::size_t k = 0; k < out.points.size(); ++k) {
        const FieldPoint& a = out.points[k];
        if (a.robot != i || !direction[k]) continue;
        for (int up = 0; up < 2; ++up) {
          const FieldPoint* b = point_at(a.ix + (up ? 0 : 1), a.iy + (up ? 1 : 0));
          // An edge through a wall joins two sides whose paths differ for that reason alone.
          if (!b || b->robot != i || !indices.geodesic().visible(a.position, b->position)) continue;
          const std::size_t kb = static_cast<std::size_t>(b - out.points.data());
          if (!direction[kb] || !(angle_deg(*direction[k], *direction[kb]) > options.ridge_angle_deg)) {
            continue;
          }
          const std::optional<Vec2> x = ridge_crossing(field, a.position, *direction[k], b->position,
                                                       *direction[kb], options.ridge_angle_deg);
          if (x) {
            const long long node = static_cast<long long>(a.iy) * grid.nx + a.ix;
            crossings[2 * node + up] = *x;
          }
        }
      }
      for (Polyline& line : chain_crossings(crossings, grid.nx, grid.ny)) {
        out.separatrix.push_back({i, std::move(line)});
      }
    }
  }

  if (assumption) {
    std::vector<AssumptionSample> samples;
    for (const FieldPoint& fp : out.points) {
      if (fp.assumption) samples.push_back(*fp.assumption);
    }
    out.assumption = summarise_assumption(samples);
  }
  return out;
}

}  // namespace dcv
